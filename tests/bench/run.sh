#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Rerun every benchmark and print the results (README "Performance",
# tests/bench/ACCURACY.md).
# Usage: tests/bench/run.sh [BUILD_DIR]   (default: build, configured Release)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
cmake --build "$build" -j"$(nproc)" --target bench_step cellclutch >/dev/null
echo "== time step against cluster size (one thread)"
"$build/tests/bench/bench_step"
echo "== accuracy against dt, and the equilibrium solvers"
"$here/accuracy.sh" "$build"
echo "== long stress cases"
"$here/stress.sh" "$build"
