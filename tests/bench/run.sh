#!/usr/bin/env bash
# Rerun every benchmark and print the results (README "Performance").
# Usage: tests/bench/run.sh [BUILD_DIR]   (default: build, configured Release)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
cmake --build "$build" -j"$(nproc)" --target bench_step cellclutch >/dev/null
echo "== time step against cluster size (one thread)"
"$build/tests/bench/bench_step"
