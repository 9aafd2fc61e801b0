#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Error against dt for every scheme (both probability forms, both
# integrators), and GSL's minimisers against
# the exact equilibrium solve (tests/bench/ACCURACY.md). One thread each;
# about 4 min and 10 s on a quiet 2-core machine.
# Usage: tests/bench/accuracy.sh [BUILD_DIR] [SCALE]   (SCALE: sample counts, default 2)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
scale=${2:-2}
cmake --build "$build" -j"$(nproc)" --target accuracy multimin >/dev/null
echo "== error against dt (plot: $build/accuracy.png)"
"$build/tests/bench/accuracy" "$scale" "$build/accuracy.png"
echo "== equilibrium: GSL minimisers against the exact solve"
"$build/tests/bench/multimin" 8
