#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Rewrites the checkpoint fuzzer's seeds (corpus_checkpoint/) from real
# checkpoints of this build: a run stopped by SIGINT inside its first
# sample (the default model, two cells, ten cells on an elastic layer: its
# anchors, displacements, anchors/ and grid/ records; four dividing on it)
# and one stopped after finished samples (two cells), each without its
# last 32 bytes (the digest the harness appends). Run it after a change
# of the checkpoint's format. The folder of the source tree is written over
# in the seeds (at its own length, so the checkpoint's lengths stay true).
# Usage: bash tests/fuzz/make_checkpoint_seeds.sh PATH_TO_cellclutch
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$(cd "$(dirname "${1:?path to cellclutch}")" && pwd)/$(basename "$1")
models=$here/../../models
top=$(cd "$here/../.." && pwd -P)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# seed NAME MODEL EVERY ARGS...: run MODEL with a checkpoint every EVERY
# steps, stop it with SIGINT once the checkpoint is there, keep it.
seed() {
    local name=$1 model=$2 every=$3
    shift 3
    "$exe" run "$model" "$@" --checkpoint-every "$every" -o "$name.h5" -q &
    local pid=$! tries=0
    until [ -s "$name.h5.ckpt" ]; do
        sleep 0.05
        tries=$((tries + 1))
        [ "$tries" -lt 600 ] || { kill -INT "$pid"; echo "no checkpoint of $name" >&2; exit 1; }
    done
    kill -INT "$pid" 2>/dev/null || true
    wait "$pid" || true
    [ -s "$name.h5.ckpt" ] || { echo "$name: the run finished before it was stopped" >&2; exit 1; }
    head -c "$(($(stat -c %s "$name.h5.ckpt") - 32))" "$name.h5.ckpt" >"$name.seed"
    # The source tree's folder (in the model's and the plugins' paths)
    # written over by as many x's, so that no folder of the machine that
    # made the seeds stays inside and every length field stays right.
    python3 - "$name.seed" "$top" "$here/corpus_checkpoint/$name" <<'PY'
import sys
data, top = open(sys.argv[1], "rb").read(), sys.argv[2].encode()
open(sys.argv[3], "wb").write(data.replace(top, b"/" + b"x" * (len(top) - 1)))
PY
    echo "wrote corpus_checkpoint/$name ($(stat -c %s "$here/corpus_checkpoint/$name") bytes)"
}

seed cluster50_current "$models/cluster50_random.yaml" 200 --set run.steps=100000
seed two_cells_current "$models/two_cells_head_on.yaml" 500 --set run.steps=100000
seed elastic_current "$models/cluster50_random.yaml" 100 --set cells.count=10 \
    --set run.steps=100000 --set output.every=50 --set mechanisms.substrate.plugin=elastic_layer \
    --set mechanisms.substrate.kappa=0.005 --set output.substrate_grid_spacing=5
seed elastic_division_current "$models/cluster50_random.yaml" 100 --set cells.count=4 \
    --set run.steps=100000 --set output.every=50 --set mechanisms.substrate.plugin=elastic_layer \
    --set mechanisms.substrate.kappa=0.005 --set output.substrate_grid_spacing=5 \
    --set mechanisms.division.plugin=tension_threshold --set mechanisms.division.T_div=0.01 \
    --set mechanisms.division.k_div=2
seed two_cells_finished "$models/two_cells_head_on.yaml" 300 --set run.steps=1000 --samples 100000
