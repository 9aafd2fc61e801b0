#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `analyze` of a sweep file: one row per point with v1 ± SE and the points
# whose dt does not resolve detachment flagged with their warning; each
# point's numbers are those of `run --set` of its values (the same seed),
# and of `--point N`; the sweep summary's observables are analyze's
# (overview), whose outcomes are the figures' (static, translating, head-on);
# two files side by side give B - A with sqrt(SE_A^2 + SE_B^2); run --ablate;
# a stopped sweep with --incomplete.
. "$(dirname "$0")/common.bash"
cd "$TMP" || fail "cannot enter $TMP"

# k = 4 is not resolved at dt = 0.01 (k_off dt = 20.7), the others are.
cat >k.yaml <<'YAML'
name: kfive
cells: {count: 1, polarity: all_right}
mechanisms: {boundary: free, division: none}
run: {steps: 5000, samples: 8, seed: 3}
output: {every: 10}
sweep:
  product:
    params.k: [0.25, 0.5, 1, 1.5, 4]
YAML
run_cc 0 sweep k.yaml -o k.h5 --summary k.json --quiet
run_cc 0 analyze k.h5 --what speed
expect_in "$TMP/out" "kfive: speed, 5 point(s) of k.h5"
expect_in "$TMP/out" "v1 (um/min)"
expect_in "$TMP/out" "(!) 1 of 5 point(s) have settings that are valid but numerically unsound"
expect_in "$TMP/out" "k.h5:/points/000004: warning: detachment at the typical force k r_contr L0 = 4 nN is not resolved"
[ "$(grep -c 'params.k=' "$TMP/out")" -eq 6 ] || fail "expected 5 rows and one flagged point"
grep -F "params.k=4 " "$TMP/out" | grep -F "(!)" >/dev/null || fail "the row of k = 4 is not flagged"
grep -F "params.k=1 " "$TMP/out" | grep -F "(!)" >/dev/null && fail "k = 1 is resolved but flagged"

run_cc 0 analyze k.h5 --what speed --json
cp "$TMP/out" all.json
run_cc 0 analyze k.h5 --what speed --point 2 --json
cp "$TMP/out" p2.json
run_cc 0 run k.yaml --set params.k=1 -o k1.h5 --quiet
run_cc 0 analyze k1.h5 --what speed --json
cp "$TMP/out" k1.json
run_cc 0 analyze k.h5 k1.h5 --what speed --point 0 --json
cp "$TMP/out" cmp.json
run_cc 0 analyze k.h5 --what overview --json
cp "$TMP/out" ov.json
/usr/bin/python3 - <<'PY' || fail "the numbers of the sweep's points disagree"
import json, math
a = json.load(open("all.json")); p2 = json.load(open("p2.json"))
k1 = json.load(open("k1.json")); s = json.load(open("k.json"))
cmp = json.load(open("cmp.json")); ov = json.load(open("ov.json"))
assert a["n_points"] == 5 and len(a["points"]) == 5
assert [p["sweep"] for p in a["points"]] == ["params.k=%s" % k for k in ("0.25", "0.5", "1", "1.5", "4")]
assert [len(p["warnings"]) for p in a["points"]] == [0, 0, 0, 0, 1], [p["warnings"] for p in a["points"]]
for p in a["points"]:
    assert p["n_samples"] == 8 and p["v1"]["n"] == 8, p
# a point is the run of its values: the same samples, the same numbers
assert p2["point"] == 2 and p2["sweep"] == "params.k=1"
assert p2["v1_per_sample"] == a["points"][2]["v1_per_sample"] == k1["v1_per_sample"]
# v1 grows with k (SI Fig 5, 7.4 against 9.1 um/min): k = 0.25 against k = 4,
# beyond 3 standard errors of the difference
lo, hi = a["points"][0]["v1"], a["points"][4]["v1"]
assert hi["mean"] - lo["mean"] > 3 * math.hypot(lo["se"], hi["se"]), (lo, hi)
# the summary's observables are analyze's
assert s["observables"]["keys"][:2] == ["v1", "t_cycle"]
for i, pt in enumerate(s["points"]):
    for key in ("v1", "t_cycle", "com_shift", "cells_gained"):
        want = ov["points"][i][key]
        got = pt["observables"][key]
        assert got["n"] == want["n"], (key, got, want)
        assert abs(got["mean"] - want["mean"]) <= 1e-12 * abs(want["mean"]) + 1e-15, (key, got, want)
        assert abs(got["se"] - want["se"]) <= 1e-9 * want["se"] + 1e-15, (key, got, want)
    assert abs(pt["observables"]["v1"]["mean"] - a["points"][i]["v1"]["mean"]) < 1e-12
rows = [r for r in s["samples"] if r["point"] == 1]
assert [r["observables"]["v1"] for r in rows] == a["points"][1]["v1_per_sample"]
for r in s["samples"]:
    o = r["observables"]
    assert o["static"] + o["translating"] + o["head_on"] == 1, o
    assert o["cells_gained"] == 0 and o["translating"] == 1, o  # a free cell moves, never divides
# side by side: point 0 (k = 0.25) against the run at k = 1
row = cmp["rows"][0]
assert row["name"] == "v1" and cmp["a"]["sweep"] == "params.k=0.25" and cmp["b"]["point"] is None
assert abs(row["difference"] - (k1["v1"]["mean"] - a["points"][0]["v1"]["mean"])) < 1e-12
assert abs(row["difference_se"] - math.hypot(k1["v1"]["se"], a["points"][0]["v1"]["se"])) < 1e-12
PY

run_cc 0 analyze k.h5 k1.h5 --what speed --point 4
expect_in "$TMP/out" "B - A"
expect_in "$TMP/out" "A has settings that are valid but numerically unsound"
run_cc 2 analyze k.h5 --what speed --point 5
expect_in "$TMP/err" "k.h5:/points/000005: no such point (the file holds 5, 0 to 4)"
run_cc 2 analyze k1.h5 --what speed --point 0
expect_in "$TMP/err" "has no points"
run_cc 2 analyze k.h5 --what speed --point 1,2
expect_in "$TMP/err" "--point N,M is for two files"
run_cc 2 analyze k.h5 --what speed --point x
expect_in "$TMP/err" "--point needs N or N,M"

# Without the file there is nothing to read the observables from: said so.
run_cc 0 sweep k.yaml --no-output --summary n.json --quiet
/usr/bin/python3 -c '
import json; s = json.load(open("n.json"))
assert s["observables"] is None and "--no-output" in s["observables_note"]
assert "observables" not in s["points"][0]' || fail "a summary without a file claims observables"
# run --ablate: the model and each mechanism set to none, one sweep file.
cat >abl.yaml <<'YAML'
name: abl
cells: {count: 6, polarity: random}
mechanisms:
  cil: relocate
  division: {plugin: tension_threshold, T_div: 5}
run: {steps: 400, samples: 3, seed: 2}
output: {every: 20}
YAML
run_cc 0 run abl.yaml --ablate cil,division -o abl.h5 --summary abl.json --quiet
run_cc 0 analyze abl.h5 --what overview --json
cp "$TMP/out" abl_all.json
run_cc 0 run abl.yaml -o base.h5 --quiet
run_cc 0 analyze base.h5 --what overview --json
cp "$TMP/out" base.json
/usr/bin/python3 - <<'PY' || fail "run --ablate did not run the model and its ablations"
import json
a = json.load(open("abl_all.json")); base = json.load(open("base.json"))
s = json.load(open("abl.json"))
labels = [p["sweep"] for p in a["points"]]
assert len(labels) == 3, labels
assert "mechanisms.cil=relocate" in labels[0] and "tension_threshold" in labels[0], labels
assert "mechanisms.cil=none" in labels[1] and "tension_threshold" in labels[1], labels
assert "mechanisms.cil=relocate" in labels[2] and "mechanisms.division=none" in labels[2], labels
# point 0 is the model itself: the same samples as `run`
for key in ("com_shift_per_sample", "cells_gained_per_sample", "v1_per_sample"):
    assert a["points"][0][key] == base[key], key
# no division, no cells gained
assert all(v == 0 for v in a["points"][2]["cells_gained_per_sample"])
assert s["n_points"] == 3 and s["observables"] is not None
PY
# without a model file: the embedded default, as for run (and sweep)
run_cc 0 run --ablate cil --set cells.count=6 --set run.steps=200 -o emb.h5 --quiet
run_cc 0 analyze emb.h5 --what speed --json
/usr/bin/python3 -c '
import json, sys
a = json.load(open(sys.argv[1]))
labels = [p["sweep"] for p in a["points"]]
assert len(labels) == 2 and "mechanisms.cil=none" in labels[1], labels' "$TMP/out" ||
    fail "run --ablate without a model did not ablate the embedded default"
run_cc 2 run abl.yaml --ablate cil,walls -o x.h5 --quiet
expect_in "$TMP/err" "--ablate: 'walls' is not a mechanism kind"
run_cc 2 run k.yaml --ablate cil -o x.h5 --quiet
expect_in "$TMP/err" "has a sweep: block"
[ ! -e x.h5 ] || fail "a refused --ablate wrote a file"
# The domain outcome: a static tug-of-war (Fig 3a-c), a translating
# cluster (Fig 3d-f), and a head-on pair that never repolarises (a head
# stop without flips) against one that flips and leaves.
run_cc 0 run "$SRC/models/fig3_static_unequal.yaml" --samples 2 -o st.h5 --quiet
run_cc 0 run "$SRC/models/fig3_translating.yaml" --samples 2 -o tr.h5 --quiet
cat >pair.yaml <<'YAML'
name: pair
cells: {count: 2, polarity: [1, -1]}
run: {steps: 3000, samples: 4}
output: {every: 10}
sweep:
  product:
    mechanisms.cil: [relocate, head_stop_only]
YAML
run_cc 0 sweep pair.yaml -o pair.h5 --summary pair.json --quiet
for f in st tr; do
    run_cc 0 analyze $f.h5 --what overview --json
    cp "$TMP/out" $f.json
done
/usr/bin/python3 - <<'PY' || fail "the domain outcomes are not the figures'"
import json
st, tr = json.load(open("st.json")), json.load(open("tr.json"))
assert st["static_per_sample"] == [1, 1] and st["translating_per_sample"] == [0, 0], st
assert tr["translating_per_sample"] == [1, 1] and tr["static_per_sample"] == [0, 0], tr
s = json.load(open("pair.json"))
flip, stop = s["points"][0]["observables"], s["points"][1]["observables"]
assert flip["translating"] == {"mean": 1, "se": 0, "n": 4}, flip
assert flip["first_flip_time"]["n"] == 4 and flip["first_flip_time"]["mean"] > 0, flip
assert stop["head_on"] == {"mean": 1, "se": 0, "n": 4}, stop
assert stop["first_flip_time"]["n"] == 0 and stop["first_flip_time"]["mean"] is None, stop
PY

# A stopped sweep: with --incomplete the points it reached are read, the
# others are rows without numbers.
cat >long.yaml <<'YAML'
name: long
cells: {count: 20}
run: {steps: 10000000, samples: 1}
output: {every: 1000}
sweep:
  product:
    params.k: [0.5, 1, 2]
YAML
"$EXE" sweep long.yaml -o long.h5 --threads 1 --quiet >"$TMP/out" 2>"$TMP/err" &
pid=$!
for i in $(seq 100); do # the temporary file exists once the sweep began
    ls long.h5.*.tmp >/dev/null 2>&1 && break
    sleep 0.1
done
sleep 0.5
kill -s INT "$pid"
wait "$pid"
[ $? -eq 130 ] || fail "the sweep did not stop on SIGINT: $(cat "$TMP/err")"
run_cc 2 analyze long.h5 --what speed
expect_in "$TMP/err" "long.h5: incomplete output of a run stopped by signal 2"
run_cc 0 analyze long.h5 --what speed --incomplete
expect_in "$TMP/out" "(not reached before the sweep was stopped)"
grep -F "params.k=0.5 " "$TMP/out" | grep -F "not reached" >/dev/null && fail "point 0 was reached"
run_cc 2 analyze long.h5 --what speed --incomplete --point 2
expect_in "$TMP/err" "point 2 holds no samples (its sweep was stopped before it)"
echo "analyze_sweep: ok"
