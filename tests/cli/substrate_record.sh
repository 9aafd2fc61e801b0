# SPDX-License-Identifier: GPL-3.0-or-later
# An elastic substrate's record in the file (README "Output": anchors/,
# grid/): written with its offsets and units, absent on a rigid substrate
# and without the cells in output.observables; the grid settings validated
# with the file, line and column; the reader refusing hostile variants of
# the new datasets, naming the dataset; merge carrying them; analyze
# --what substrate giving the anchors' energy, equal to the cells'; plot
# --what substrate-displacement drawing the grid, or the cells' column of
# a file without it.
# usage: bash substrate_record.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
cd "$TMP" || exit 1
need_h5py

elastic=(--set cells.count=6 --set mechanisms.substrate.plugin=elastic_layer
    --set mechanisms.substrate.E_h=200 --set mechanisms.substrate.kappa=0.005
    --set run.steps=400 --set output.every=20)
model="$SRC/models/cluster50_random.yaml"
run_cc 0 run "$model" "${elastic[@]}" --set output.substrate_grid_spacing=0.5 \
    --set output.substrate_grid_margin=4 --samples 2 -o e.h5 -q
run_cc 0 run "$model" --set cells.count=6 --set run.steps=400 -o r.h5 -q
run_cc 0 run "$model" "${elastic[@]}" --set 'output.observables=[springs, events]' -o n.h5 -q
# output.substrate names which of the two are recorded (default both)
run_cc 0 run "$model" "${elastic[@]}" --set 'output.substrate=[grid]' -o only_grid.h5 -q
run_cc 0 run "$model" "${elastic[@]}" --set 'output.substrate=[anchors]' -o only_anchors.h5 -q
run_cc 0 run "$model" "${elastic[@]}" --set output.substrate=none -o neither.h5 -q

"$PY" - <<'EOF' || fail "the substrate's datasets"
import h5py, numpy as np
with h5py.File("e.h5") as f:
    for s in ("000000", "000001"):
        g = f["samples/" + s]
        fr, a, gr = g["frames"], g["anchors"], g["grid"]
        ao, go, co = fr["anchor_offset"][()], fr["grid_offset"][()], fr["cell_offset"][()]
        assert len(ao) == len(go) == len(co) == len(fr["step"]) + 1
        assert ao[0] == go[0] == 0 and ao[-1] == len(a["x"]) and go[-1] == len(gr["x"])
        for name, unit in (("x", "um"), ("u", "um"), ("force", "nN")):
            assert a[name].attrs["unit"] == unit, name
        assert gr["x"].attrs["unit"] == "um" and gr["u"].attrs["unit"] == "um"
        x, cx, L = gr["x"][()], g["cells/x"][()], g["cells/half_length"][()]
        for k in range(len(co) - 1):
            gx, c = x[go[k]:go[k + 1]], slice(co[k], co[k + 1])
            assert np.all(np.diff(gx) > 0) and np.all(gx / 0.5 == np.round(gx / 0.5))
            lo, hi = (cx[c] - L[c]).min() - 4, (cx[c] + L[c]).max() + 4
            assert lo <= gx[0] < lo + 0.5 and hi - 0.5 < gx[-1] <= hi, (k, gx[0], lo)
            ax = a["x"][ao[k]:ao[k + 1]]
            assert np.all(np.diff(ax) >= 0)
        e = 0.5 * a["u"][()] * a["force"][()]
        se = g["cells/strain_energy"][()]
        for k in range(1, len(co) - 1):
            want = se[co[k]:co[k + 1]].sum()
            assert abs(e[ao[k]:ao[k + 1]].sum() - want) <= 1e-12 * abs(want), k
        assert set(a["cell"][()]) <= set(g["cells/id"][()])
for name in ("r.h5", "n.h5", "neither.h5"):
    with h5py.File(name) as f:
        g = f["samples/000000"]
        assert "anchors" not in g and "grid" not in g, name
        assert "anchor_offset" not in g["frames"] and "grid_offset" not in g["frames"], name
        assert name != "neither.h5" or "cells" in g
with h5py.File("only_grid.h5") as f, h5py.File("only_anchors.h5") as h, h5py.File("e.h5") as e:
    g, a, full = f["samples/000000"], h["samples/000000"], e["samples/000000"]
    assert "grid" in g and "anchors" not in g and "anchor_offset" not in g["frames"]
    assert "anchors" in a and "grid" not in a and "grid_offset" not in a["frames"]
    # the same run otherwise: the anchors' record is the full file's
    for k in ("x", "u", "force", "cell"):
        assert np.array_equal(a["anchors/" + k][()], full["anchors/" + k][()]), k
    assert np.array_equal(g["cells/x"][()], full["cells/x"][()])
EOF

# ---- the grid settings, checked like every other key
cat >bad.yaml <<'EOF'
name: bad_grid
mechanisms:
  substrate: elastic_layer
output:
  substrate_grid_spacing: 0
  substrate_grid_margin: -2
EOF
run_cc 2 check bad.yaml
expect_in "$TMP/err" "bad.yaml:5:27"
expect_in "$TMP/err" "substrate_grid_spacing"
expect_in "$TMP/err" "bad.yaml:6:26"
expect_in "$TMP/err" "substrate_grid_margin"
run_cc 2 check "$model" --set output.substrate_grid_spacing=none
expect_in "$TMP/err" "substrate_grid_spacing"
cat >bad_words.yaml <<'EOF'
output:
  substrate: [anchors, grids]
EOF
run_cc 2 check bad_words.yaml
expect_in "$TMP/err" "bad_words.yaml:2:24"
expect_in "$TMP/err" "did you mean 'grid'"
run_cc 2 check "$model" --set output.substrate=7
expect_in "$TMP/err" "'substrate' must be a list of anchors, grid (or all | none)"

# ---- analyze and plot
run_cc 0 analyze e.h5 --what substrate --json
"$PY" - "$TMP/out" <<'EOF' || fail "analyze --what substrate: $(cat "$TMP/out")"
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("max_anchor_u", "anchor_energy"):
    assert k in d and len(d[k + "_per_sample"]) == 2, k
e, a = d["energy_per_sample"], d["anchor_energy_per_sample"]
assert all(abs(x - y) <= 1e-9 * abs(x) and x > 0 for x, y in zip(e, a)), (e, a)
assert all(m >= u for m, u in zip(d["max_anchor_u_per_sample"], [0, 0]))
EOF
run_cc 0 analyze e.h5 --what substrate
expect_in "$TMP/out" "largest |u| at an anchor (um)"
run_cc 0 plot e.h5 --what substrate-displacement -o grid.png
expect_in "$TMP/out" "wrote grid.png"
cp e.h5 old.h5
"$PY" -c '
import h5py
with h5py.File("old.h5", "r+") as f:
    for s in f["samples"].values():
        del s["anchors"], s["grid"], s["frames/anchor_offset"], s["frames/grid_offset"]' ||
    fail "an older file"
run_cc 0 plot old.h5 --what substrate-displacement -o cells.png
cmp -s grid.png cells.png && fail "the grid's kymograph is the cells' one"
run_cc 0 analyze old.h5 --what substrate
expect_in "$TMP/out" "largest |u| of a cell"
grep -qF "largest |u| at an anchor" "$TMP/out" && fail "an older file has no anchors to analyze"

# ---- hostile variants of the new datasets: refused, naming the dataset
craft() {
    cp e.h5 "$1.h5"
    "$PY" - "$1.h5" "$2" <<'EOF' || fail "crafting $1"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+")
S = "samples/000000"
def replace(path, data):
    del f[path]
    f.create_dataset(path, data=data)
exec(sys.argv[2])
f.close()
EOF
}
refused() {
    "$EXE" analyze "$1.h5" --what substrate >"$TMP/out" 2>"$TMP/err"
    local got=$?
    [ "$got" -eq 2 ] || { cat "$TMP/err" >&2; fail "$1: exit $got, expected 2"; }
    grep -qF -- "$2" "$TMP/err" || { cat "$TMP/err" >&2; fail "$1: stderr lacks: $2"; }
}
craft nan_u 'a = f[S + "/grid/u"][()]; a[3] = np.nan; replace(S + "/grid/u", a)'
refused nan_u "nan_u.h5:/samples/000000/grid/u: row 3 is nan where a finite displacement"
craft past_end 'a = f[S + "/frames/anchor_offset"][()]; a[-1] += 5; replace(S + "/frames/anchor_offset", a)'
refused past_end "past_end.h5:/samples/000000/frames/anchor_offset: ends at"
craft backwards 'a = f[S + "/frames/grid_offset"][()]; a[2] = a[1] - 1; replace(S + "/frames/grid_offset", a)'
refused backwards "backwards.h5:/samples/000000/frames/grid_offset: row 2"
craft two_d 'a = f[S + "/anchors/force"][()]; replace(S + "/anchors/force", np.stack([a, a]))'
refused two_d "two_d.h5:/samples/000000/anchors/force: has rank 2"
craft short 'a = f[S + "/anchors/u"][()]; replace(S + "/anchors/u", a[:-1])'
refused short "short.h5:/samples/000000/anchors/u: "
craft no_offset 'del f[S + "/frames/grid_offset"]'
refused no_offset "no_offset.h5:/samples/000000/frames/grid_offset: missing"
craft lone_offset 'del f[S + "/grid"]'
refused lone_offset "lone_offset.h5:/samples/000000/frames/grid_offset: present without its group"
craft bad_cell 'a = f[S + "/anchors/cell"][()]; a[0] = 10**9; replace(S + "/anchors/cell", a)'
refused bad_cell "bad_cell.h5:/samples/000000/anchors/cell: row 0 is 1000000000"
craft unsorted 'a = f[S + "/grid/x"][()]; o = f[S + "/frames/grid_offset"][()]; a[o[1]], a[o[1] + 1] = a[o[1] + 1], a[o[1]]; replace(S + "/grid/x", a)'
refused unsorted "unsorted.h5:/samples/000000/grid/x: row"
craft str_x 'replace(S + "/anchors/x", np.array([b"a"] * len(f[S + "/anchors/x"])))'
refused str_x "str_x.h5:/samples/000000/anchors/x: holds a string where floating-point numbers"

# ---- merge carries them: the merged sweep is the unsharded one
cat >sw.yaml <<'EOF'
name: elastic_sweep
cells: {count: 4}
mechanisms:
  substrate: {plugin: elastic_layer, E_h: 200, kappa: 0.005}
run: {steps: 200, samples: 2}
output: {every: 20}
sweep:
  product:
    params.k: [0.5, 1]
EOF
run_cc 0 sweep sw.yaml -o all.h5 -q
run_cc 0 sweep sw.yaml --shard 0/2 -o s0.h5 -q
run_cc 0 sweep sw.yaml --shard 1/2 -o s1.h5 -q
run_cc 0 merge m.h5 s0.h5 s1.h5 -q
for p in 000000 000001; do
    for s in 000000 000001; do
        for d in anchors grid frames/anchor_offset frames/grid_offset; do
            h5diff all.h5 m.h5 "/points/$p/samples/$s/$d" >/dev/null ||
                fail "merge: /points/$p/samples/$s/$d differs from the unsharded sweep's"
        done
    done
done
"$PY" -c '
import h5py
with h5py.File("m.h5") as f:
    assert len(f["points/000001/samples/000001/grid/u"]) > 0' || fail "merge: no grid"
