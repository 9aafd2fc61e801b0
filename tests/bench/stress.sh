#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Long numerical stress cases (the fast ones are the ctest check_stress):
# 2000 random valid parameter sets of 1000 steps and 10^6 steps of one cell
# (tests/check_stress.c), and 10^5 cells under the invariant checker, open
# and on a closed ring, for both probability forms. Each must end with a
# valid result or a clear error. Usage: tests/bench/stress.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
cmake --build "$build" -j"$(nproc)" --target check_stress cellclutch >/dev/null
cc="$build/cellclutch"
t0=$SECONDS
echo "== random parameter sets and 10^6 steps of one cell"
CC_STRESS_SETS=2000 CC_STRESS_STEPS=1000 CC_STRESS_LONG=1 "$build/tests/check_stress"
echo "   ($((SECONDS - t0)) s)"
for form in linear exact; do
    t0=$SECONDS
    echo "== 10^5 cells, 100 steps under --check-invariants, $form"
    "$cc" run --set cells.count=100000 --set run.steps=100 --set run.detach_probability=$form \
        --check-invariants --no-output --quiet
    echo "   ok ($((SECONDS - t0)) s)"
done
t0=$SECONDS
echo "== 10^5 cells on a ring closed at step 10, with division, 50 steps under --check-invariants"
"$cc" run --set cells.count=100000 --set run.steps=50 --set mechanisms.boundary.plugin=ring \
    --set mechanisms.boundary.close_step=10 --set mechanisms.division.plugin=tension_threshold \
    --check-invariants --no-output --quiet
echo "   ok ($((SECONDS - t0)) s)"
