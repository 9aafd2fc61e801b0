#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The engine's output, byte for byte, against a reference recorded earlier:
# a refactoring that must not change the physics records the references
# before and compares after. Every shipped model (and the variants below)
# runs a short, fixed-seed ensemble; `compare` runs h5diff on /samples (of
# a sweep: every /points/N/samples) of each against its reference and fails
# on a difference. Attributes of /parameters may move with the parameters.
#
# Usage: tests/bench/same_samples.sh record|compare REF_DIR [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
mode=${1:?record or compare}
ref=${2:?the folder of the references}
build=${3:-$src/build}
exe=$build/cellclutch
command -v h5diff >/dev/null || { echo "same_samples: h5diff not found (apt-get install hdf5-tools)" >&2; exit 2; }
mkdir -p "$ref"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name | model | extra options (short runs that still reach each model's events)
cases=(
  "default||--set run.steps=3000"
  "exact|models/cluster50_random.yaml|--set run.steps=2000 --set run.detach_probability=exact"
  "midstep|models/cluster50_random.yaml|--set run.steps=2000 --set run.integrator=midstep"
  "single_cell|models/single_cell.yaml|--set run.steps=3000 --samples 3"
  "head_on|models/two_cells_head_on.yaml|--samples 4"
  "static_unequal|models/fig3_static_unequal.yaml|--set run.steps=3000"
  "translating|models/fig3_translating.yaml|--set run.steps=3000"
  "walls_release|models/fig4bc_release.yaml|--set run.steps=6000"
  "division_more|models/fig4_division_more.yaml|--set run.steps=4000"
  "division_reduced|models/fig4de_division_reduced.yaml|--set run.steps=4000"
  "ring|models/fig5_ring.yaml|--set run.steps=7000"
  "durotaxis_fd|models/fig6_durotaxis_fd.yaml|--set run.steps=2000 --samples 2"
  "durotaxis_k|models/fig6_durotaxis_k.yaml|--set run.steps=2000 --samples 2"
  "random|models/cluster50_random.yaml|--set run.steps=2000 --set mechanisms.cil.plugin=flip_one"
  "head_stop_only|models/cluster50_random.yaml|--set run.steps=2000 --set mechanisms.cil.plugin=head_stop_only"
  "hill|models/cluster50_random.yaml|--set run.steps=2000 --set mechanisms.speed_load.plugin=hill"
)
sweeps=(
  "sweep_durotaxis|models/durotaxis_small.yaml|--set run.steps=500 --samples 2"
)

status=0
one() {
  local kind=$1 name=$2 model=$3 opts=$4 out=$work/$2.h5
  # shellcheck disable=SC2086
  "$exe" "$kind" $model $opts --seed 7 --threads 2 -o "$out" -q >/dev/null
  if [ "$mode" = record ]; then
    cp "$out" "$ref/$name.h5"
    echo "recorded $name"
  else
    # a sweep's samples are under each point (its parameters beside them)
    local groups=/samples group differs=""
    if [ "$kind" = sweep ]; then
      groups=$(h5ls "$ref/$name.h5/points" | awk '{print "/points/" $1 "/samples"}')
    fi
    for group in $groups; do
      h5diff -q "$ref/$name.h5" "$out" "$group" "$group" >/dev/null || differs="$differs $group"
    done
    if [ -z "$differs" ]; then
      echo "same     $name"
    else
      echo "DIFFERS  $name ($differs; h5diff -r $ref/$name.h5 $out GROUP says how)"
      cp "$out" "$ref/$name.new.h5"
      status=1
    fi
  fi
}
cd "$src"
for c in "${cases[@]}"; do
  IFS='|' read -r name model opts <<<"$c"
  one run "$name" "$model" "$opts"
done
for c in "${sweeps[@]}"; do
  IFS='|' read -r name model opts <<<"$c"
  one sweep "$name" "$model" "$opts"
done
exit $status
