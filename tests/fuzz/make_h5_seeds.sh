#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Rewrites the HDF5 fuzzer's seeds (corpus_h5/*.h5) from small real outputs
# of this build: runs of one and two samples, a wall release, a ring
# closure, divisions, an interrupted run, a sweep and a shard of one, and
# on an elastic substrate (anchors/ and grid/ with their offsets) a run
# with divisions (as written, chunked, and laid out contiguously), a run
# recording the grid only and an elastic sweep as its one shard (what
# merge reads through). The seeds old_*.h5 are files of an
# earlier layout (before cells/substrate_u and cells/strain_energy), kept
# as they are: the reader still reads them. Run it after a change of the
# output's layout. Needs h5repack (hdf5-tools) and python3 with h5py; the
# seeds' paths (model source, plugin files) are made relative.
# Usage: bash tests/fuzz/make_h5_seeds.sh PATH_TO_cellclutch
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$(cd "$(dirname "${1:?path to cellclutch}")" && pwd)/$(basename "$1")
models=$(cd "$here/../../models" && pwd)
py=/usr/bin/python3
[ -x "$py" ] || py=python3
out=$here/corpus_h5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# keep NAME [OPTION]: the file NAME.h5 of the folder into the corpus, its
# paths made relative and repacked by h5repack (which drops the space of the
# old strings) with OPTION; small NAME: laid out contiguously (the chunks'
# fill dominates a small file), so that it stays below -max_len for the
# raw-image inputs.
keep() {
    "$py" - "$1.h5" "$here/../.." <<'PY'
import os, sys, h5py
top = os.path.realpath(sys.argv[2])
def rel(v):
    s = v.decode() if isinstance(v, bytes) else str(v)
    if s.startswith(top + "/"):
        return s[len(top) + 1:]
    if s.startswith("/"):
        return s.rsplit("/", 1)[-1]
    return s
with h5py.File(sys.argv[1], "r+") as f:
    def visit(name, o):
        for k in ("path", "model_source"):
            if k in o.attrs:
                o.attrs[k] = rel(o.attrs[k])
    visit("/", f)
    f.visititems(visit)
PY
    rm -f "$out/$1.h5"
    h5repack ${2:+"$2"} "$1.h5" "$out/$1.h5"
    echo "wrote corpus_h5/$1.h5 ($(stat -c %s "$out/$1.h5") bytes)"
}
small() { keep "$1" "-lCONTI"; }

run() { "$exe" run "$@" -q 2>/dev/null; }

division=(--set mechanisms.division.plugin=tension_threshold --set mechanisms.division.T_div=0.01)
elastic=(--set mechanisms.substrate.plugin=elastic_layer --set mechanisms.substrate.E_h=200
    --set mechanisms.substrate.kappa=0.005 --set output.substrate_grid_spacing=5)

run "$models/single_cell.yaml" --set run.steps=60 --samples 2 -o run_single2.h5
small run_single2
run "$models/two_cells_head_on.yaml" --set run.steps=50 -o run_two_cells_chunked.h5
keep run_two_cells_chunked
run "$models/fig4bc_release.yaml" --set cells.count=4 --set mechanisms.boundary.release_step=20 \
    --set run.steps=80 -o rel.h5
small rel
run "$models/fig5_ring.yaml" --set cells.count=4 --set mechanisms.boundary.close_step=20 \
    --set run.steps=100 -o ring.h5
small ring
run "$models/fig4de_division_reduced.yaml" --set cells.count=3 --set mechanisms.division.k_div=100 \
    --set mechanisms.division.T_div=0.01 --set run.steps=12 -o div.h5
small div

# a run stopped by SIGINT after its initial frame: complete = 0, interrupted = 1
"$exe" run "$models/two_cells_head_on.yaml" --set run.steps=100000000 --set output.every=2000000 \
    --set 'output.observables=[cells, springs]' -o intr.h5 -q 2>/dev/null &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid" || true
small intr

cat >fz.yaml <<'EOF'
name: fz
cells: {count: 2}
run: {steps: 20, samples: 1, seed: 3}
output: {every: 5}
sweep:
  product:
    params.k: [0.5, 2]
EOF
"$exe" sweep fz.yaml --samples 2 -o sweep.h5 -q 2>/dev/null
small sweep
cat >tiny_sweep.yaml <<'EOF'
name: tiny_sweep
cells:
  count: 2
run:
  steps: 30
  samples: 1
sweep:
  product:
    params.k: [0.5, 1]
EOF
"$exe" sweep tiny_sweep.yaml --shard 0/2 -o shard0.h5 -q 2>/dev/null
small shard0

# an elastic substrate: three cells dividing, both groups, as written and contiguous
run "$models/elastic_split_cluster.yaml" --set cells.count=3 --set run.steps=30 --samples 1 \
    "${elastic[@]}" "${division[@]}" --set mechanisms.division.k_div=2 -o elastic_div.h5
keep elastic_div
cp elastic_div.h5 elastic_div_conti.h5
small elastic_div_conti
run "$models/elastic_split_cluster.yaml" --set cells.count=2 --set run.steps=20 --samples 2 \
    "${elastic[@]}" --set 'output.substrate=[grid]' -o elastic_grid_only.h5
small elastic_grid_only
cat >elastic_sweep.yaml <<'EOF'
name: elastic_sweep
cells: {count: 2, polarity: [-1, 1]}
mechanisms:
  substrate: {plugin: elastic_layer, E_h: 200, kappa: 0.005}
run: {steps: 10, samples: 1}
output: {every: 10, substrate_grid_spacing: 5}
sweep:
  product:
    mechanisms.substrate.E_h: [100, 200]
EOF
"$exe" sweep elastic_sweep.yaml --shard 0/1 -o elastic_shard0.h5 -q 2>/dev/null
small elastic_shard0
