# SPDX-License-Identifier: GPL-3.0-or-later
# models/frame_stats.py (the per-sample statistics of the reproduction page
# that no analyze kind gives) against what cellclutch itself reports for the
# same runs, and models/reproduce_report.py's rules against models/claims.json.
. "$(dirname "$0")/common.bash"
command -v h5dump >/dev/null || fail "h5dump not found (hdf5-tools)"
FS=$SRC/models/frame_stats.py

# A release: the time the central cells activate is the release-wave
# analysis's activation time of those cells; after the crossing, tension
# builds from the centre outward.
run_cc 0 run "$SRC/models/fig4bc_release.yaml" --samples 2 --set run.steps=4500 --set output.every=10 \
    -o "$TMP/rel.h5" --summary "$TMP/rel.json" --quiet
run_cc 0 analyze "$TMP/rel.h5" --what release-wave --json
cp "$TMP/out" "$TMP/rel.wave.json"
python3 "$FS" "$TMP/rel.h5" release >"$TMP/rel.fs.json" || fail "frame_stats.py release failed"
python3 - "$TMP/rel.wave.json" "$TMP/rel.fs.json" <<'EOF' || fail "release statistics disagree"
import json, sys
w, f = (json.load(open(p)) for p in sys.argv[1:])
S = f["samples"]
assert len(S) == 2 == w["n_samples"], (len(S), w["n_samples"])
act = w["activation_mean"]
n = len(act)
centre = max(act[n // 2 - 1], act[n // 2])
mean_meet = sum(s["meet_time"] for s in S) / 2
# the analysis averages each cell over samples; the mean of the per-sample
# maxima of two cells is at least the larger of the two cells' means
assert mean_meet >= centre - 1e-9, (mean_meet, centre)
assert abs(mean_meet - centre) < 1.0, (mean_meet, centre)
for s in S:
    assert 0 <= s["restopped"] <= 1, s
    assert s["tension_slope"] > 0, s
print("release ok", mean_meet, centre)
EOF

# A dividing cluster: the centre of mass shift of frame_stats com is the
# summary's com_shift; the divisions it places are the summary's divisions.
run_cc 0 run "$SRC/models/fig4de_division_reduced.yaml" --samples 2 --set run.steps=3000 \
    --set mechanisms.division.k_div=1 --set output.every=10 -o "$TMP/div.h5" --summary "$TMP/div.json" --quiet
python3 "$FS" "$TMP/div.h5" com >"$TMP/div.com.json" || fail "frame_stats.py com failed"
python3 "$FS" "$TMP/div.h5" division >"$TMP/div.div.json" || fail "frame_stats.py division failed"
python3 - "$TMP/div.json" "$TMP/div.com.json" "$TMP/div.div.json" <<'EOF' || fail "division statistics disagree"
import json, sys
s, c, d = (json.load(open(p)) for p in sys.argv[1:])
for a, b, e in zip(s["samples"], c["samples"], d["samples"]):
    assert abs(a["com_shift"] - b["shift"]) < 1e-6 * max(1, abs(a["com_shift"])), (a["com_shift"], b["shift"])
    assert e["divisions"] == a["divisions"] > 0, (e["divisions"], a["divisions"])
    assert 0 <= e["division_position"] <= 1, e
print("division ok")
EOF

# An elastic layer: frame_stats substrate is analyze --what substrate's mean
# |u| and energy, sample by sample; a rigid run is refused.
run_cc 0 run "$SRC/models/cluster50_random.yaml" --samples 2 --set cells.count=10 --set run.steps=400 \
    --set mechanisms.substrate.plugin=elastic_layer --set mechanisms.substrate.E_h=200 \
    --set mechanisms.substrate.kappa=0.005 -o "$TMP/el.h5" --quiet
run_cc 0 analyze "$TMP/el.h5" --what substrate --json
cp "$TMP/out" "$TMP/el.an.json"
python3 "$FS" "$TMP/el.h5" substrate >"$TMP/el.fs.json" || fail "frame_stats.py substrate failed"
python3 - "$TMP/el.an.json" "$TMP/el.fs.json" <<'EOF' || fail "substrate statistics disagree"
import json, sys
a, f = (json.load(open(p)) for p in sys.argv[1:])
assert f["parameters"]["E_h"] == 200 and f["parameters"]["kappa"] == 0.005, f["parameters"]
for key in ("mean_abs_u", "energy"):
    mine = [s[key] for s in f["samples"]]
    assert len(mine) == 2 and all(v > 0 for v in mine), (key, mine)
    for m, t in zip(mine, a[key + "_per_sample"]):
        assert abs(m - t) <= 1e-12 * abs(t), (key, m, t)
print("substrate ok")
EOF
python3 "$FS" "$TMP/div.h5" substrate >/dev/null 2>"$TMP/fs.err" && fail "frame_stats.py substrate read a rigid run"
grep -q "not a run on an elastic layer" "$TMP/fs.err" || fail "frame_stats.py substrate: $(cat "$TMP/fs.err")"

# Both readers, h5py's and h5dump's, give the same numbers, byte for byte.
for k in "rel.h5 release" "div.h5 com" "div.h5 division" "div.h5 edge" "el.h5 substrate"; do
    set -- $k
    /usr/bin/python3 -c 'import h5py' 2>/dev/null || fail "Debian's python3-h5py is missing"
    /usr/bin/python3 "$FS" "$TMP/$1" "$2" >"$TMP/fs.h5py.json" || fail "frame_stats.py $2 (h5py) failed"
    FRAME_STATS_READER=h5dump /usr/bin/python3 "$FS" "$TMP/$1" "$2" >"$TMP/fs.h5dump.json" ||
        fail "frame_stats.py $2 (h5dump) failed"
    cmp -s "$TMP/fs.h5py.json" "$TMP/fs.h5dump.json" || fail "frame_stats.py $2: the readers differ"
done

# The report: one row function per claim, every claim complete, the rules'
# helpers on data whose answer is known.
python3 - "$SRC/models" <<'EOF' || fail "reproduce_report.py and claims.json disagree"
import importlib.util, json, math, os, sys
here = sys.argv[1]
spec = importlib.util.spec_from_file_location("r", os.path.join(here, "reproduce_report.py"))
r = importlib.util.module_from_spec(spec)
spec.loader.exec_module(r)
cl = json.load(open(os.path.join(here, "claims.json")))
ids = [c["id"] for c in cl["claims"]]
assert len(ids) == len(set(ids)), "duplicate claim ids"
assert set(ids) == set(r.ROWS), (set(ids) ^ set(r.ROWS))
for c in cl["claims"]:
    for k in ["claim", "paper", "model", "statistic", "rule", "params", "runs", "changes", "quantitative"]:
        assert k in c, (c["id"], k)
    assert c["paper"]["words"] and c["paper"]["where"], c["id"]
    for g in c["runs"]:
        assert g in cl["runs"], (c["id"], g)
for g, v in cl["runs"].items():
    assert len(v["samples"]) == 2 and v["samples"][0] >= v["samples"][1] > 0, g
# the new results (no paper claim): each a known kind, its runs, a rule
# with at least two outcomes, and the date its rules were written
new = cl["new_results"]
assert new and cl["new_results_written"]["date"], "no new results or no date"
assert len({c["id"] for c in new}) == len(new), "duplicate new-result ids"
for c in new:
    for k in ["what", "model", "statistic", "rule", "outcomes", "params", "runs", "changes"]:
        assert k in c, (c["id"], k)
    assert c["kind"] in r.NEW_KINDS, (c["id"], c["kind"])
    assert len(c["outcomes"]) >= 2, c["id"]
    for g in c["runs"]:
        assert g in cl["runs"], (c["id"], g)
# 0.9 and 1.0 in different bins, 0 and 1 at the ends
assert r.hist11([0, 0.9, 1.0, 1.0, 0.5]) == [1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 2]
# the threshold that separates static (at or above) from translating
pairs = [(m, m >= 6) for m in range(0, 11)] * 3
assert r.threshold(pairs) == 6.0, r.threshold(pairs)
# a bootstrap SE of the mean is close to SD / sqrt(n)
v = [math.sin(7 * i) for i in range(400)]
se = r.boot(v, lambda x: sum(x) / len(x), 400)
want = r.sd(v) / math.sqrt(len(v))
assert abs(se / want - 1) < 0.2, (se, want)
print("report ok")
EOF
echo "ok: frame_stats.py and reproduce_report.py"
