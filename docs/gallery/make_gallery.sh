#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The figures of the README's gallery (docs/gallery/*.png), drawn by
# `cellclutch plot` from runs made here: the 50-cell cluster of Fig 2 with
# contact inhibition of locomotion (CIL) relocate, head_stop_only and none,
# as three runs and as one sweep (cil_ablation.yaml); and the split cluster
# on the soft elastic layer of models/elastic_split_cluster.yaml, its
# substrate's displacement u(x, t) as traction force microscopy sees it.
# usage: bash docs/gallery/make_gallery.sh [BUILD_DIR [OUT_DIR]] [--quick]
#   BUILD_DIR  where the cellclutch executable is (default: build)
#   OUT_DIR    where the pictures go (default: docs/gallery)
#   --quick    2000 steps and 3 samples instead of 20000 and 8 (a test)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
quick=0
args=()
for a in "$@"; do
    if [ "$a" = --quick ]; then quick=1; else args+=("$a"); fi
done
build=${args[0]:-build}
out=${args[1]:-$here}
exe=$(cd "$build" && pwd)/cellclutch
[ -x "$exe" ] || { echo "make_gallery.sh: no cellclutch in $build" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/cc-gallery-XXXXXX")
trap 'rm -rf "$work"' EXIT
steps=20000
samples=8
if [ $quick = 1 ]; then steps=2000 samples=3; fi

# three runs of the default model, CIL changed with --set
for cil in relocate head_stop_only none; do
    "$exe" run --set mechanisms.cil.plugin=$cil --set run.steps=$steps --samples $samples \
        -o "$work/$cil.h5" --quiet 2>/dev/null
done
cd "$work"
"$exe" plot relocate.h5 head_stop_only.h5 none.h5 --what com -o "$out/cil-com.png"
"$exe" plot relocate.h5 head_stop_only.h5 none.h5 --what tension-profile \
    -o "$out/cil-tension-profile.png"
"$exe" plot relocate.h5 --what traction -o "$out/traction.png"
# the same comparison as one sweep, drawn small for a journal's column
"$exe" sweep "$here/cil_ablation.yaml" --set run.steps=$steps --samples $samples \
    -o "$work/cil.h5" --quiet 2>/dev/null
"$exe" plot cil.h5 --what speed --size 3.5x2.5in --dpi 200 --font-size 7 \
    --title "CIL ablation: centre-of-mass speed" -o "$out/cil-speed-small.png"
# the split cluster pulling on a soft layer (E_h = 20 nN, lambda = 63 um): u on a 5 um grid
"$exe" run "$here/../../models/elastic_split_cluster.yaml" --set mechanisms.substrate.E_h=20 \
    --samples 1 --set run.steps=$((steps / 2)) --set output.every=50 --set 'output.substrate=[grid]' \
    --set output.substrate_grid_spacing=5 -o "$work/layer.h5" --quiet 2>/dev/null
"$exe" plot layer.h5 --what substrate-displacement -o "$out/substrate.png"
