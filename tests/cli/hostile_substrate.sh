# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile elastic-substrate records (anchors/, grid/ and their offsets in
# frames/), crafted with h5py from a real elastic run with divisions and
# from a one-shard elastic sweep: offsets decreasing, past the rows, not
# starting at 0, of the wrong length; anchors/cell out of range, negative or
# not a cell of its frame; x out of order; NaN and inf; a grid not evenly
# spaced; a group without its offsets and offsets without their group; a
# column missing, short or long, a group or a link; wrong types; a 2-D or
# scalar dataset. Each is refused with one line naming the file and the
# dataset, never a crash, by analyze --what substrate and plot --what
# substrate-displacement (exit 2), by merge (exit 2, nothing written), by
# the Python package's Result.anchors() and grid() (CellclutchError) and by
# the C API's cellclutch_analyze_json (through the package,
# CELLCLUTCH_BAD_INPUT). And
# checkpoints of an elastic run with their anchors and displacements
# altered (NaN, inf, beyond the places a file may hold, off the adhesion's
# place, on a detached adhesion, an array short) or the frames recorded
# so far out of order, refused by resume.
# usage: bash hostile_substrate.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
cd "$TMP" || exit 1
need_h5py

"$EXE" run "$SRC/models/elastic_split_cluster.yaml" --set cells.count=3 --set run.steps=30 \
    --samples 1 --set output.substrate_grid_spacing=5 \
    --set mechanisms.division.plugin=tension_threshold --set mechanisms.division.T_div=0.01 \
    --set mechanisms.division.k_div=2 -o base.h5 --quiet 2>/dev/null || fail "base run"
cat >es.yaml <<'EOF'
name: elastic_sweep
cells: {count: 3, polarity: [-1, 1, 1]}
mechanisms:
  substrate: {plugin: elastic_layer, E_h: 200, kappa: 0.005}
run: {steps: 30, samples: 1}
output: {every: 10, substrate_grid_spacing: 5}
sweep:
  product:
    mechanisms.substrate.E_h: [100, 200]
EOF
"$EXE" sweep es.yaml --shard 0/1 -o shard.h5 --quiet || fail "the elastic shard"
for f in base shard; do
    "$PY" - "$f.h5" <<'EOF' || fail "$f.h5 lacks the substrate's records it is to be crafted from"
import sys, h5py
f = h5py.File(sys.argv[1], "r")
S = "samples/000000" if "samples" in f else "points/000000/samples/000000"
for d in ("frames/anchor_offset", "frames/grid_offset", "anchors/x", "anchors/cell", "grid/x"):
    assert len(f[S + "/" + d]) > 3, d
EOF
done
"$EXE" analyze base.h5 --what substrate >/dev/null || fail "the base file must analyze"
"$EXE" plot base.h5 --what substrate-displacement -o base.png >/dev/null || fail "the base file must plot"
"$EXE" merge merged.h5 shard.h5 >/dev/null || fail "the shard must merge"

# The cases: NAME DATASET CODE, one a line; CODE edits f (a copy opened r+)
# at its sample group S, with np and replace(PATH, DATA) at hand; DATASET
# is the object the refusal names (under the sample's group).
cat >cases.txt <<'EOF'
aoff_decreasing frames/anchor_offset v = f[S + "/frames/anchor_offset"]; a = v[()]; a[2] = a[1] - 1; v[...] = a
aoff_past_rows frames/anchor_offset v = f[S + "/frames/anchor_offset"]; a = v[()]; a[-1] += 5; v[...] = a
aoff_not_zero frames/anchor_offset v = f[S + "/frames/anchor_offset"]; a = v[()]; a[0] = 1; v[...] = a
aoff_short frames/anchor_offset replace(S + "/frames/anchor_offset", f[S + "/frames/anchor_offset"][:-1])
aoff_float frames/anchor_offset replace(S + "/frames/anchor_offset", f[S + "/frames/anchor_offset"][()].astype("f8"))
aoff_2d frames/anchor_offset replace(S + "/frames/anchor_offset", np.stack([f[S + "/frames/anchor_offset"][()]] * 2, axis=1))
goff_decreasing frames/grid_offset v = f[S + "/frames/grid_offset"]; a = v[()]; a[2] = a[1] - 1; v[...] = a
goff_past_rows frames/grid_offset v = f[S + "/frames/grid_offset"]; a = v[()]; a[-1] += 5; v[...] = a
goff_not_zero frames/grid_offset v = f[S + "/frames/grid_offset"]; a = v[()]; a[0] = 1; v[...] = a
goff_long frames/grid_offset replace(S + "/frames/grid_offset", np.append(f[S + "/frames/grid_offset"][()], 0))
acell_huge anchors/cell v = f[S + "/anchors/cell"]; a = v[()]; a[3] = 10**6; v[...] = a
acell_negative anchors/cell v = f[S + "/anchors/cell"]; a = v[()]; a[3] = -2; v[...] = a
acell_not_in_frame anchors/cell v = f[S + "/anchors/cell"]; a = v[()]; a[0] = f[S + "/cells/id"][()].max() + 1; v[...] = a
acell_float anchors/cell replace(S + "/anchors/cell", f[S + "/anchors/cell"][()].astype("f8"))
ax_unsorted anchors/x v = f[S + "/anchors/x"]; a = v[()]; a[1], a[2] = a[2] + 1, a[1]; v[...] = a
ax_inf anchors/x v = f[S + "/anchors/x"]; a = v[()]; a[-1] = np.inf; v[...] = a
ax_huge anchors/x v = f[S + "/anchors/x"]; a = v[()]; a[-1] = 1e300; v[...] = a
ax_int anchors/x replace(S + "/anchors/x", f[S + "/anchors/x"][()].astype("i4"))
au_nan anchors/u v = f[S + "/anchors/u"]; a = v[()]; a[4] = np.nan; v[...] = a
af_nan anchors/force v = f[S + "/anchors/force"]; a = v[()]; a[0] = np.nan; v[...] = a
au_short anchors/u replace(S + "/anchors/u", f[S + "/anchors/u"][:-1])
au_missing anchors/u del f[S + "/anchors/u"]
gx_unsorted grid/x v = f[S + "/grid/x"]; a = v[()]; a[1], a[2] = a[2], a[1]; v[...] = a
gx_nan grid/x v = f[S + "/grid/x"]; a = v[()]; a[0] = np.nan; v[...] = a
gx_uneven grid/x v = f[S + "/grid/x"]; a = v[()]; a[3] += 1.5; v[...] = a
gu_inf grid/u v = f[S + "/grid/u"]; a = v[()]; a[5] = -np.inf; v[...] = a
gu_long grid/u replace(S + "/grid/u", np.append(f[S + "/grid/u"][()], 0.))
gu_strings grid/u replace(S + "/grid/u", np.array([b"x"] * len(f[S + "/grid/u"]), dtype="S8"))
gu_2d grid/u replace(S + "/grid/u", np.stack([f[S + "/grid/u"][()]] * 2, axis=1))
gu_scalar grid/u replace(S + "/grid/u", 1.0)
anchors_no_offsets frames/anchor_offset del f[S + "/frames/anchor_offset"]
aoff_no_anchors frames/anchor_offset del f[S + "/anchors"]
grid_no_offsets frames/grid_offset del f[S + "/frames/grid_offset"]
goff_no_grid frames/grid_offset del f[S + "/grid"]
ax_group anchors/x del f[S + "/anchors/x"]; f.create_group(S + "/anchors/x")
au_external anchors/u del f[S + "/anchors/u"]; f[S + "/anchors/u"] = h5py.ExternalLink("base.h5", "/" + S + "/anchors/u")
gu_soft grid/u del f[S + "/grid/u"]; f[S + "/grid/u"] = h5py.SoftLink("/" + S + "/grid/x")
EOF
n_cases=$(wc -l <cases.txt)

# Every case, from the run (NAME.h5) and from the shard (NAME.shard.h5).
"$PY" - cases.txt <<'EOF' || fail "crafting the cases"
import shutil, sys, h5py, numpy as np
for line in open(sys.argv[1]):
    name, dataset, code = line.rstrip("\n").split(" ", 2)
    for base, out, S in (("base.h5", name + ".h5", "samples/000000"),
                         ("shard.h5", name + ".shard.h5", "points/000000/samples/000000")):
        shutil.copy(base, out)
        with h5py.File(out, "r+") as f:
            def replace(path, data):
                del f[path]
                f.create_dataset(path, data=data)
            exec(code)
EOF

# refused CASE TEXT ARGS...: cellclutch ARGS exits 2 (never a signal or a
# sanitizer's report) with one line on stderr that holds TEXT.
refused() {
    local name=$1 text=$2
    shift 2
    "$EXE" "$@" >"$TMP/out" 2>"$TMP/err"
    local got=$?
    [ "$got" -lt 128 ] || { cat "$TMP/err" >&2; fail "$name: killed by a signal ($got)"; }
    [ "$got" -eq 2 ] || { cat "$TMP/err" >&2; fail "$name: $1 exit $got, expected 2"; }
    grep -F -- "$text" "$TMP/err" >/dev/null || { cat "$TMP/err" >&2; fail "$name: $1: stderr lacks: $text"; }
    [ "$(wc -l <"$TMP/err")" -eq 1 ] || { cat "$TMP/err" >&2; fail "$name: $1: more than one line"; }
}

while read -r name dataset _; do
    refused "$name" "cellclutch analyze: $name.h5:/samples/000000/$dataset: " \
        analyze "$name.h5" --what substrate
    refused "$name" "cellclutch plot: $name.h5:/samples/000000/$dataset: " \
        plot "$name.h5" --what substrate-displacement -o "$name.png"
    [ ! -e "$name.png" ] || fail "$name: plot wrote $name.png from a refused file"
    refused "$name" "cellclutch: merge: $name.shard.h5:/points/000000/samples/000000/$dataset: " \
        merge "$name.merged.h5" "$name.shard.h5"
    [ ! -e "$name.merged.h5" ] || fail "$name: merge wrote a file from a refused shard"
done <cases.txt

# Two messages in full: what was expected, and where.
refused gx_uneven "gx_uneven.h5:/samples/000000/grid/x: row 3 is " analyze gx_uneven.h5 --what substrate
expect_in "$TMP/err" ", 6.5 from row 2 ("
expect_in "$TMP/err" ") of frame 0 where the grid's spacing 5 was expected (points x = k h)"
refused acell_not_in_frame "acell_not_in_frame.h5:/samples/000000/anchors/cell: row 0 is " \
    analyze acell_not_in_frame.h5 --what substrate
expect_in "$TMP/err" ", not a cell of its frame 0, where one of the frame's cells was expected"

# A file recording only one of the groups is a valid file (output.substrate).
"$EXE" run "$SRC/models/elastic_split_cluster.yaml" --set cells.count=3 --set run.steps=30 \
    --samples 1 --set 'output.substrate=[grid]' -o grid_only.h5 --quiet 2>/dev/null || fail "grid only run"
run_cc 0 analyze grid_only.h5 --what substrate
run_cc 0 plot grid_only.h5 --what substrate-displacement -o grid_only.png

# The Python package (h5py reader) and the C API (cellclutch_analyze_json)
# on the same files: an error naming the file and the dataset, nothing else.
lib=$(dirname "$EXE")/libcellclutch.so.1
if [ ! -e "$lib" ]; then
    echo "note: no $lib; the Python package's checks are not run" >&2
elif ldd "$lib" | grep -E 'libasan|libubsan' >/dev/null; then
    echo "note: $lib is a sanitizer build; the Python package's checks are not run" >&2
else
    PYTHONPATH="$SRC/python" CELLCLUTCH_LIBRARY="$lib" "$PY" - cases.txt "$n_cases" <<'EOF' || fail "Python reader"
import sys, warnings
import cellclutch
checked = 0
for line in open(sys.argv[1]):
    name, dataset, _ = line.rstrip("\n").split(" ", 2)
    path = name + ".h5"
    want = f"{path}:/samples/000000/{dataset}: "
    for what in ("anchors", "grid"):
        try:
            getattr(cellclutch.read(path), what)()
        except cellclutch.CellclutchError as e:
            assert str(e).startswith(want) and "\n" not in str(e), (name, what, str(e))
        else:
            raise AssertionError(f"{name}: Result.{what}() accepted the file")
    try:
        cellclutch.analyze(path, "substrate")
    except ValueError as e:
        assert str(e).startswith(want) and "\n" not in str(e), (name, "C API", str(e))
    else:
        raise AssertionError(f"{name}: cellclutch_analyze_json accepted the file")
    checked += 1
assert checked == int(sys.argv[2]), checked
r = cellclutch.read("shard.h5")
a, g = r.anchors(point=0), r.grid(point=0)
assert len(a) > 0 and len(g) > 0
r = cellclutch.read("grid_only.h5")
assert len(r.anchors()) == 0 and len(r.grid()) > 0
EOF
fi

# ---- checkpoints (format 8): an elastic run's anchors and displacements
# altered, the file sealed again with its SHA-256 (anyone can compute it):
# resume refuses each (exit 2) naming the checkpoint, the cell, the
# adhesion and the field, and writes nothing.

# stopped NAME ARGS...: `cellclutch run ARGS --checkpoint-every 2000 -o
# NAME.h5` stopped by SIGINT once its first checkpoint is there.
stopped() {
    local name=$1 tries=0
    shift
    "$EXE" run "$@" --checkpoint-every 2000 -o "$name.h5" -q 2>/dev/null &
    local pid=$!
    until [ -s "$name.h5.ckpt" ]; do
        sleep 0.02
        tries=$((tries + 1))
        [ "$tries" -lt 3000 ] || { kill -INT "$pid"; fail "$name: no checkpoint"; }
    done
    kill -INT "$pid" 2>/dev/null
    wait "$pid"
    [ -s "$name.h5.ckpt" ] || fail "$name: the run finished before it was stopped"
}
# three cells and no division (so three cells' adhesions end the file), 18 adhesions each
stopped elastic "$SRC/models/cluster50_random.yaml" --set cells.count=3 --set run.steps=200000 \
    --set output.every=5000 --set mechanisms.substrate.plugin=elastic_layer \
    --set mechanisms.substrate.kappa=0.005 --set output.substrate_grid_spacing=5
stopped rigid "$SRC/models/two_cells_head_on.yaml" --set run.steps=200000 --set output.every=5000

# The adhesions' arrays end a checkpoint of a sample in progress, before
# its digest (io/checkpoint_file.c): r, s (doubles), att, recent (bytes),
# anchor, u (doubles), order (4-byte), n cells x A adhesions each.
"$PY" - <<'EOF' || fail "crafting the checkpoints"
import hashlib, numpy as np
SPANS = {"s": (8, "f8"), "att": (16, "u1"), "anchor": (18, "f8"), "u": (26, "f8"), "order": (34, "u4")}
def crafted(src, n, A, cases):
    whole = open(src, "rb").read()
    body = len(whole) - 32
    assert hashlib.sha256(whole[:body]).digest() == whole[body:], src + ": not sealed"
    nA = n * A
    o = body - nA * 38
    def span(name):
        k, dt = SPANS[name]
        return o + k * nA, o + k * nA + nA * np.dtype(dt).itemsize, dt
    def get(b, name):
        lo, hi, dt = span(name)
        return np.frombuffer(bytes(b[lo:hi]), dt).copy()
    def put(b, name, v):
        lo, hi, dt = span(name)
        b[lo:hi] = np.asarray(v, dt).tobytes()
    att, anchor = get(whole, "att"), get(whole, "anchor")
    order = get(whole, "order").reshape(n, A)
    assert set(att.tolist()) <= {0, 1} and all(sorted(r) == list(range(A)) for r in order), src
    placed = np.flatnonzero((att == 1) & ~np.isnan(anchor))
    stale = np.flatnonzero((att == 0) & ~np.isnan(anchor))
    for name, what, pick, edit in cases:
        b = bytearray(whole[:body])
        i = int({"placed": placed, "stale": stale, "any": np.arange(nA)}[pick][0])
        if what == "cut":  # the u array 8 bytes short
            del b[span("u")[0]:span("u")[0] + 8]
        elif what == "anchor at s":  # s = anchor + u holds
            v = get(b, "anchor")
            v[i] = get(b, "s")[i]
            put(b, "anchor", v)
        else:
            v = get(b, what)
            v[i] = edit(v[i])
            put(b, what, v)
        b += hashlib.sha256(bytes(b)).digest()
        open(name + ".h5.ckpt", "wb").write(bytes(b))
        open(name + ".where", "w").write(f"cell {i // A}, adhesion {i % A}")
crafted("elastic.h5.ckpt", 3, 18, [
    ("ck_u_nan", "u", "placed", lambda x: np.nan),
    ("ck_anchor_inf", "anchor", "placed", lambda x: np.inf),
    ("ck_anchor_far", "anchor", "placed", lambda x: 1e13),
    ("ck_anchor_moved", "anchor", "placed", lambda x: x + 30),
    ("ck_u_moved", "u", "placed", lambda x: x + 0.5),
    ("ck_detached_anchor_inf", "anchor", "stale", lambda x: np.inf),
    ("ck_detached_u_nan", "u", "stale", lambda x: np.nan),
    ("ck_anchor_detached", "att", "placed", lambda x: 0),
    ("ck_u_short", "cut", "placed", None)])
# the frames recorded so far (the checkpoint's record of its sample, as
# resume writes them into its output): found by frame 0's anchors and grid
# of the output the stopped run wrote, then put out of order
import h5py
with h5py.File("elastic.h5", "r") as f:
    g = f["samples/000000"]
    ao, go = g["frames/anchor_offset"][()], g["frames/grid_offset"][()]
    ax, au = g["anchors/x"][:ao[1]], g["anchors/u"][:ao[1]]
    gx, ids = g["grid/x"][:go[1]], g["cells/id"][()]
whole = open("elastic.h5.ckpt", "rb").read()
def at(v):
    k = whole.find(v.tobytes())
    assert k > 0 and whole.find(v.tobytes(), k + 1) < 0, "not found once"
    return k
px, pu, pg = at(ax), at(au), at(gx)
rows = (pu - px) // 8  # the anchors' rows: x, u, force, cell columns of that many
def record(name, offset, value):
    b = bytearray(whole[:len(whole) - 32])
    b[offset:offset + 8] = value
    b += hashlib.sha256(bytes(b)).digest()
    open(name + ".h5.ckpt", "wb").write(bytes(b))
record("ck_record_anchor_cell", px + 3 * rows * 8, np.int64(ids.max() + 1).tobytes())
record("ck_record_anchor_x", px + 8 * 2, np.float64(ax[1] - 1).tobytes())
record("ck_record_grid_x", pg + 8 * 3, np.float64(gx[3] + 1.5).tobytes())
crafted("rigid.h5.ckpt", 2, 18, [("ck_rigid_anchor", "anchor at s", "any", None),
                                 ("ck_rigid_u", "u", "any", lambda x: 0.25)])
EOF

# ck_refused NAME TEXT: resume refuses NAME.h5.ckpt naming it, with TEXT, and writes nothing.
ck_refused() {
    local name=$1 text=$2
    "$EXE" resume "$name.h5.ckpt" -o "$name.out.h5" --no-summary -q >"$TMP/out" 2>"$TMP/err"
    local got=$?
    [ "$got" -eq 2 ] || { cat "$TMP/err" >&2; fail "$name: resume exit $got, expected 2"; }
    expect_in "$TMP/err" "checkpoint '$name.h5.ckpt' is refused: sample 0, $text"
    [ "$(wc -l <"$TMP/err")" -eq 1 ] || { cat "$TMP/err" >&2; fail "$name: more than one line"; }
    [ ! -e "$name.out.h5" ] || fail "$name: refused, but an output was written"
    [ -e "$name.h5.ckpt" ] || fail "$name: refused, but the checkpoint was removed"
}
expected="expected NaN or a place within 1e+12 um, and a displacement within it"
ck_refused ck_u_nan "$(cat ck_u_nan.where) (attached), field 'anchor' or 'u': "
expect_in "$TMP/err" ", nan, $expected"
ck_refused ck_anchor_inf "$(cat ck_anchor_inf.where) (attached), field 'anchor' or 'u': inf, "
ck_refused ck_anchor_far "$(cat ck_anchor_far.where) (attached), field 'anchor' or 'u': 1e+13, "
ck_refused ck_anchor_moved "$(cat ck_anchor_moved.where), field 'anchor' or 'u': anchor "
expect_in "$TMP/err" "is not the adhesion's place s = "
ck_refused ck_u_moved "$(cat ck_u_moved.where), field 'anchor' or 'u': anchor "
ck_refused ck_detached_anchor_inf \
    "$(cat ck_detached_anchor_inf.where) (detached), field 'anchor' or 'u': inf, "
ck_refused ck_detached_u_nan "$(cat ck_detached_u_nan.where) (detached), field 'anchor' or 'u': "
expect_in "$TMP/err" ", nan, $expected"
ck_refused ck_anchor_detached "$(cut -d, -f1 ck_anchor_detached.where), field 'attached': "
ck_refused ck_u_short "field 'adhesion order': "
ck_refused ck_rigid_anchor "$(cat ck_rigid_anchor.where), field 'anchor' or 'u': "
expect_in "$TMP/err" ", 0 on a rigid substrate, which leaves them NaN and 0"
ck_refused ck_rigid_u "$(cat ck_rigid_u.where), field 'anchor' or 'u': nan, 0.25 on a rigid substrate"
ck_refused ck_record_anchor_cell "recorded anchor row 0: 'cell' "
expect_in "$TMP/err" " is not a cell of frame 0"
ck_refused ck_record_anchor_x "recorded anchor row 2: 'x' "
expect_in "$TMP/err" " is below the row before's "
ck_refused ck_record_grid_x "recorded grid row 3: 'x' "
expect_in "$TMP/err" "is 6.5 from the row before in frame 0, expected the grid's spacing 5"
# the untouched ones resume
run_cc 0 resume elastic.h5.ckpt -o elastic_resumed.h5 --no-summary -q
run_cc 0 analyze elastic_resumed.h5 --what substrate
run_cc 0 resume rigid.h5.ckpt -o rigid_resumed.h5 --no-summary -q

echo "hostile_substrate: $n_cases hostile files refused by analyze, plot, merge, Python and the C API; 14 checkpoints by resume"
