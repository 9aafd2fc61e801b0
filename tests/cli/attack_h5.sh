# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile HDF5 files a colleague could hand over that the structural checks
# once let through: one object linked under two names (two samples that are
# one, a sweep point whose sample is another point's, a cycle) and links
# inside the groups merge copies whole. Each is refused with exit 2, naming
# the file and the object.
# usage: bash attack_h5.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
cd "$TMP" || exit 1
need_h5py

run_cc 0 run "$SRC/models/two_cells_head_on.yaml" --set run.steps=60 --samples 2 -o base.h5 --quiet
cat >sw.yaml <<'EOF2'
name: tiny_sweep
cells:
  count: 2
run:
  steps: 30
  samples: 2
sweep:
  product:
    params.k: [0.5, 1]
EOF2
run_cc 0 sweep sw.yaml --shard 0/2 -o s0.h5 --quiet
run_cc 0 sweep sw.yaml --shard 1/2 -o s1.h5 --quiet

# craft NAME BASE 'PYTHON using f (the copy of BASE opened r+)'
craft() {
    cp "$2" "$1.h5"
    "$PY" - "$1.h5" "$3" <<'EOF2' || fail "crafting $1"
import sys, h5py
f = h5py.File(sys.argv[1], "r+")
exec(sys.argv[2])
f.close()
EOF2
}

# refused TEXT ARGS...: cellclutch ARGS exits 2 and stderr holds TEXT.
refused() {
    local text=$1
    shift
    run_cc 2 "$@"
    expect_in "$TMP/err" "$text"
}

craft dup base.h5 'del f["samples/000001"]; f["samples/000001"] = f["samples/000000"]'
for what in speed com; do
    refused "dup.h5:/samples/000000: one object under 2 names (hard links)" analyze dup.h5 --what "$what"
done
refused "dup.h5:/samples/000000: one object under 2 names" plot dup.h5 --what com -o dup.svg
[ ! -e dup.svg ] || fail "a picture was written from a refused file"

craft cycle base.h5 'f["samples/000000/loop"] = f["samples"]'
refused "cycle.h5:/samples: one object under 2 names" analyze cycle.h5 --what speed

# Shard 1 holds sample 1 of both points; make point 1's the very group of
# point 0's: merge would have filed point 0's data under point 1.
craft s1_shared s1.h5 'del f["points/000001/samples/000001"]
f["points/000001/samples/000001"] = f["points/000000/samples/000001"]'
refused "s1_shared.h5:/points/000000/samples/000001: one object under 2 names" merge m.h5 s0.h5 s1_shared.h5
[ ! -e m.h5 ] || fail "merge published from a refused shard"
# merge copies whole sample groups: a link inside one must not reach the
# merged file.
craft s1_ext s1.h5 'del f["points/000001/samples/000001/cells/x"]
f["points/000001/samples/000001/cells/x"] = h5py.ExternalLink("/etc/passwd", "/x")'
refused "s1_ext.h5:/points/000001/samples/000001/cells/x: an external link" merge m.h5 s0.h5 s1_ext.h5
craft s1_soft s1.h5 'del f["points/000001/parameters"]
f["points/000001/parameters"] = h5py.SoftLink("/points/000000/parameters")'
refused "s1_soft.h5:/points/000001/parameters: a soft link" merge m.h5 s0.h5 s1_soft.h5
[ ! -e m.h5 ] || fail "merge published from a refused shard"

# merge copies a sample's datasets as they are: they are checked as
# analyze checks a run's first.
craft s1_nan s1.h5 'd = f["points/000001/samples/000001/cells/x"]
a = d[...]
a[0] = float("nan")
d[...] = a'
refused "s1_nan.h5:/points/000001/samples/000001/cells/x: row 0 is nan" merge m.h5 s0.h5 s1_nan.h5
[ ! -e m.h5 ] || fail "merge published from a refused shard"

# merge writes a point's attributes and parameters from the first shard:
# the others must agree (same seed and model, yet another dt or plugin
# parameter would have been dropped without a word).
craft s1_dt s1.h5 'f["points/000001"].attrs.modify("dt", 0.5)'
refused "s1_dt.h5:/points/000001: attribute 'dt' differs from that of s0.h5:/points/000001" \
    merge m.h5 s0.h5 s1_dt.h5
craft s1_key s1.h5 'f["points/000001/parameters"].attrs.modify("k", 7.0)'
refused "s1_key.h5:/points/000001/parameters: attribute 'k' differs from that of s0.h5" \
    merge m.h5 s0.h5 s1_key.h5
craft s1_more s1.h5 'f["points/000000/parameters/mechanisms/boundary"].attrs["extra"] = 1'
refused "s1_more.h5:/points/000000/parameters/mechanisms/boundary: 4 attributes where 3" \
    merge m.h5 s0.h5 s1_more.h5
[ ! -e m.h5 ] || fail "merge published from a refused shard"
run_cc 0 merge m.h5 s0.h5 s1.h5
# A merged sweep is read point by point; one shard of several is not (its
# points hold only some of their samples): say so, not "no attribute 'dt'".
run_cc 0 analyze m.h5 --what speed
expect_in "$TMP/out" "params.k=0.5"
refused "s0.h5: one shard of a sweep run in 2" analyze s0.h5 --what speed
craft m_soft m.h5 'del f["points/000001"]
f["points/000001"] = h5py.SoftLink("/points/000000")'
refused "m_soft.h5:/points/000001: a soft link" analyze m_soft.h5 --what speed
refused "m_soft.h5:/points/000001: a soft link" analyze m_soft.h5 --what speed --json
[ ! -s "$TMP/out" ] || fail "a refused point left half a document on stdout: $(cat "$TMP/out")"
refused "s0.h5: one shard of a sweep run in 2" plot s0.h5 --what com -o s0.png
run_cc 0 analyze base.h5 --what speed
echo "attack_h5: ok"
