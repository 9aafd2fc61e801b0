#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The elastic substrate's cost against the rigid one (README "Performance",
# "An elastic substrate"), printed as its two tables:
# - the 50-cell split cluster (`run --set cells.polarity=split --no-output
#   --threads 1`, rigid and with mechanisms.substrate.plugin=elastic_layer):
#   user CPU time of five alternating pairs of 20000 steps (the fastest of
#   each, the median and range of the pairs' ratios), and callgrind
#   instructions of 2000 steps less those of 10 (which repeat exactly), when
#   valgrind is there;
# - ns per cell-step from 10 to 10^4 cells (`--set cells.count=N`, 2e6/N
#   steps, at least 200), the fastest of three runs.
# Usage: tests/bench/elastic.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
exe=$build/cellclutch
[ -x "$exe" ] || { echo "elastic.sh: no $exe (build first)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
elastic=(--set mechanisms.substrate.plugin=elastic_layer)
split=(run --set cells.polarity=split --no-output --threads 1)

# user CPU seconds of one run
cpu() {
    /usr/bin/time -o "$work/t" -f %U "$exe" "$@" >/dev/null 2>"$work/err" ||
        { cat "$work/err" >&2; exit 1; }
    cat "$work/t"
}

# callgrind instructions of one run
instructions() {
    valgrind --tool=callgrind --callgrind-out-file="$work/cg" "$exe" "$@" >/dev/null 2>"$work/cg.err" ||
        { cat "$work/cg.err" >&2; exit 1; }
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$work/cg.err"
}

: >"$work/pairs"
for _ in 1 2 3 4 5; do
    echo "$(cpu "${split[@]}" --set run.steps=20000) $(cpu "${split[@]}" --set run.steps=20000 "${elastic[@]}")" >>"$work/pairs"
done
if command -v valgrind >/dev/null; then
    for sub in rigid elastic; do
        extra=()
        [ "$sub" = elastic ] && extra=("${elastic[@]}")
        long=$(instructions "${split[@]}" --set run.steps=2000 "${extra[@]}")
        short=$(instructions "${split[@]}" --set run.steps=10 "${extra[@]}")
        echo $(((long - short) / 1990)) >"$work/ir_$sub"
    done
else
    echo "-" >"$work/ir_rigid"
    echo "-" >"$work/ir_elastic"
fi
awk -v ir_r="$(cat "$work/ir_rigid")" -v ir_e="$(cat "$work/ir_elastic")" '
function group(x) {  # to the nearest hundred, thousands apart
    if (x == "-") return x
    x = int(x / 100 + 0.5) * 100
    return x >= 1000 ? sprintf("%d %03d", int(x / 1000), x % 1000) : sprintf("%d", x)
}
{ r[NR] = $1; e[NR] = $2; q[NR] = $2 / $1 }
END {
    n = NR; rmin = r[1]; emin = e[1]
    for (i = 2; i <= n; i++) { if (r[i] < rmin) rmin = r[i]; if (e[i] < emin) emin = e[i] }
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (q[j] < q[i]) { t = q[i]; q[i] = q[j]; q[j] = t }
    printf "| substrate | CPU time, 20000 steps | µs per step | instructions per step | ratio to rigid (time, instructions) |\n"
    printf "|---|---:|---:|---:|---:|\n"
    printf "| rigid (`uniform`) | %.2f s | %.0f | %s | 1 |\n", rmin, rmin / 20000 * 1e6, group(ir_r)
    printf "| `elastic_layer` | %.2f s | %.0f | %s | %.1f (pairs %.1f–%.1f), %s |\n", emin,
           emin / 20000 * 1e6, group(ir_e), q[int((n + 1) / 2)], q[1], q[n],
           ir_r == "-" ? "-" : sprintf("%.1f", ir_e / ir_r)
}' "$work/pairs"
echo
echo "| cells | rigid, ns per cell-step | elastic, ns per cell-step |"
echo "|---:|---:|---:|"
for n in 10 100 1000 10000; do
    steps=$((2000000 / n))
    [ "$steps" -lt 200 ] && steps=200
    row="| $n"
    for sub in rigid elastic; do
        extra=()
        [ "$sub" = elastic ] && extra=("${elastic[@]}")
        best=
        for _ in 1 2 3; do
            t=$(cpu run --set cells.count=$n --set run.steps=$steps --no-output --threads 1 "${extra[@]}")
            best=$(awk -v t="$t" -v b="$best" 'BEGIN { print (b == "" || t < b) ? t : b }')
        done
        row="$row | $(awk -v t="$best" -v n="$n" -v s="$steps" 'BEGIN { printf "%.0f", t * 1e9 / (n * s) }')"
    done
    echo "$row |"
done | sed 's/^| 1000 /| 1 000 /; s/^| 10000 /| 10 000 /'
