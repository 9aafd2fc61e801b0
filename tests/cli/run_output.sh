# SPDX-License-Identifier: GPL-3.0-or-later
# A short run writes its HDF5 file and the summary JSON with the documented
# keys; the same seed gives the same results, byte for byte.
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
model="$SRC/models/two_cells_head_on.yaml"

run_cc 0 run "$model" --set run.steps=200 --seed 7 -o a.h5 --summary a.json
expect_in "$TMP/out" "output: a.h5"
[ -s a.h5 ] || fail "no a.h5"
[ -s a.json ] || fail "no a.json"
[ "$(head -c 8 a.h5 | od -An -tx1 | tr -d ' \n')" = "894844460d0a1a0a" ] ||
    fail "a.h5 does not start with the HDF5 signature"
ls | grep -q '\.tmp\|~$' && fail "temporary files left: $(ls)"

if command -v python3 >/dev/null 2>&1 && python3 -c 'import json' 2>/dev/null; then
    python3 - a.json <<'PY' || fail "a.json does not hold the documented keys"
import json, math, sys
s = json.load(open(sys.argv[1]))
def need(obj, key, kind, where):
    if key not in obj:
        sys.exit(f"{where}: no key '{key}'")
    if not isinstance(obj[key], kind) or isinstance(obj[key], bool):
        sys.exit(f"{where}: '{key}' is {obj[key]!r}, not {kind}")
need(s, "model", str, "top")
need(s, "seed", int, "top")
need(s, "wall_seconds", (int, float), "top")
need(s, "samples", list, "top")
assert s["model"] == "two_cells_head_on", s["model"]
assert s["seed"] == 7, s["seed"]
assert s["wall_seconds"] >= 0
assert len(s["samples"]) == 1, len(s["samples"])
x = s["samples"][0]
for key in ("sample", "steps", "cells_initial", "cells_final", "protrusions", "flips",
            "divisions"):
    need(x, key, int, "samples[0]")
for key in ("time_final", "com_initial", "com_final", "mean_cycle_time"):
    need(x, key, (int, float), "samples[0]")
if "first_flip_time" not in x:
    sys.exit("samples[0]: no key 'first_flip_time'")
assert x["first_flip_time"] is None or isinstance(x["first_flip_time"], (int, float))
assert x["sample"] == 0
assert x["steps"] == 200, x["steps"]
assert math.isclose(x["time_final"], 2.0), x["time_final"]
assert x["cells_initial"] == 2 and x["cells_final"] == 2
assert x["divisions"] == 0
assert x["protrusions"] > 0
PY
else
    for key in '"model"' '"seed": 7' '"wall_seconds"' '"samples"' '"sample": 0' '"steps": 200' \
        '"time_final"' '"cells_initial": 2' '"cells_final": 2' '"com_initial"' '"com_final"' \
        '"protrusions"' '"mean_cycle_time"' '"flips"' '"first_flip_time"' '"divisions": 0'; do
        expect_in a.json "$key"
    done
fi

# The same seed again: the same summary but for the wall time. (The HDF5
# files differ in HDF5's object timestamps; check_cli_repro compares their
# datasets and attributes one by one.)
run_cc 0 run "$model" --set run.steps=200 --seed 7 -o b.h5 --summary b.json --quiet
[ ! -s "$TMP/out" ] || fail "--quiet printed: $(cat "$TMP/out")"
grep -v '"wall_seconds"' a.json >a.cmp
grep -v '"wall_seconds"' b.json >b.cmp
cmp -s a.cmp b.cmp || { diff a.cmp b.cmp >&2; fail "same seed, different summaries"; }
[ "$(wc -c <a.h5)" -eq "$(wc -c <b.h5)" ] || fail "same seed, HDF5 files of different sizes"

# Another seed changes the run (the random polarity of the 50-cell cluster).
cluster="$SRC/models/cluster50_random.yaml"
run_cc 0 run "$cluster" --set run.steps=50 --seed 1 --no-output --summary c1.json -q
run_cc 0 run "$cluster" --set run.steps=50 --seed 2 --no-output --summary c2.json -q
grep -v '"wall_seconds"' c1.json | grep -v '"seed"' >c1.cmp
grep -v '"wall_seconds"' c2.json | grep -v '"seed"' >c2.cmp
if cmp -s c1.cmp c2.cmp; then fail "seeds 1 and 2 gave the same summary"; fi
[ ! -e cellclutch-out ] || fail "--no-output still wrote cellclutch-out/"

# Without -o the output goes to cellclutch-out/NAME.h5.
run_cc 0 run "$model" --set run.steps=20
[ -s cellclutch-out/two_cells_head_on.h5 ] || fail "no cellclutch-out/two_cells_head_on.h5"
expect_in "$TMP/out" "output: cellclutch-out/two_cells_head_on.h5"
echo "ok"
