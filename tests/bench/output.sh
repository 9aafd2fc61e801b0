#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What recording costs: the default model (models/cluster50_random.yaml,
# one sample, one thread) run with its HDF5 output and with --no-output,
# alternated in pairs so that both see the same machine, REPEAT times
# (default 5). Reports the CPU time (user + sys) of each, the median of the
# per-pair ratios with/without, and the file's size. A recording interval
# other than the model's: EVERY=1|10|100. Not a test: it reports numbers.
# Usage: bash tests/bench/output.sh PATH_TO_cellclutch [STEPS]
set -euo pipefail
exe=${1:?path to cellclutch}
steps=${2:-40000}
repeat=${REPEAT:-5}
every=${EVERY:-}
[ -x /usr/bin/time ] || { echo "output.sh: needs /usr/bin/time (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sets=(--set "run.steps=$steps" --threads 1 --quiet)
[ -n "$every" ] && sets+=(--set "output.every=$every")

# cpu ARGS...: user + sys seconds of one run
cpu() {
    /usr/bin/time -f '%U %S' -o "$work/t" "$exe" run "${sets[@]}" "$@" >/dev/null
    awk '{ printf "%.3f", $1 + $2 }' "$work/t"
}

ratios=()
printf "%-6s %12s %12s %8s\n" pair with_s without_s ratio
for i in $(seq 1 "$repeat"); do
    if [ $((i % 2)) = 1 ]; then
        w=$(cpu -o "$work/out.h5")
        n=$(cpu --no-output)
    else
        n=$(cpu --no-output)
        w=$(cpu -o "$work/out.h5")
    fi
    r=$(awk -v w="$w" -v n="$n" 'BEGIN { printf "%.3f", w / n }')
    ratios+=("$r")
    printf "%-6s %12s %12s %8s\n" "$i" "$w" "$n" "$r"
done
median() { sort -g | awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; print m }'; }
median=$(printf '%s\n' "${ratios[@]}" | median)
size=$(stat -c %s "$work/out.h5")
echo "output: default model, $steps steps, record every ${every:-(as the model says)}: median CPU ratio with/without recording $median, file $size bytes"
