#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What recording an elastic substrate's anchors/ and grid/ costs: the split
# cluster on a medium layer (models/elastic_split_cluster.yaml, E_h = 200
# nN, kappa = 0.005 nN/um^2; one sample, one thread, its 20000 steps
# recorded every 10) run by this build with its HDF5 output, by a build
# from before the two groups (OLD, the same run and file but for them) and
# by this build with --no-output, alternated so that all three see the
# same machine, REPEAT times (default 5). Reports the CPU time (user + sys)
# of each, the medians of the per-round ratios new/old and new/none, the
# datasets' bytes of both files and what anchors/ and grid/ take of them.
# SPACING sets output.substrate_grid_spacing (default: 1 um, the default).
# Not a test: it reports numbers.
# Usage: bash tests/bench/substrate_record.sh PATH_TO_cellclutch PATH_TO_OLD_cellclutch [STEPS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:?path to cellclutch}
old=${2:?path to a cellclutch from before anchors/ and grid/}
steps=${3:-20000}
repeat=${REPEAT:-5}
[ -x /usr/bin/time ] || { echo "substrate_record.sh: needs /usr/bin/time (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sets=("$here/../../models/elastic_split_cluster.yaml" --set "run.steps=$steps" --set run.samples=1
    --threads 1 --quiet)
new_sets=("${sets[@]}")
[ -n "${SPACING:-}" ] && new_sets+=(--set "output.substrate_grid_spacing=$SPACING")

# cpu EXE ARGS...: user + sys seconds of one run
cpu() {
    local program=$1
    shift
    /usr/bin/time -f '%U %S' -o "$work/t" "$program" run "$@" >/dev/null 2>"$work/err"
    awk '{ printf "%.3f", $1 + $2 }' "$work/t"
}

# datasets FILE [GROUP]: bytes the datasets of FILE (under GROUP/ only) take
datasets() {
    h5ls -r -v "$1" | awk -v g="${2:-}" '/^\/[^ ]* +Dataset/ { keep = g == "" || index($1, g) > 0 }
        /^ *Storage:/ && keep { s += $5 } END { print s + 0 }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; print m }'; }

printf "%-6s %10s %10s %10s %9s %9s\n" round new_s old_s none_s new/old new/none
r_old=()
r_none=()
for i in $(seq 1 "$repeat"); do
    if [ $((i % 2)) = 1 ]; then
        w=$(cpu "$exe" "${new_sets[@]}" -o "$work/new.h5")
        o=$(cpu "$old" "${sets[@]}" -o "$work/old.h5")
        n=$(cpu "$exe" "${new_sets[@]}" --no-output)
    else
        n=$(cpu "$exe" "${new_sets[@]}" --no-output)
        o=$(cpu "$old" "${sets[@]}" -o "$work/old.h5")
        w=$(cpu "$exe" "${new_sets[@]}" -o "$work/new.h5")
    fi
    a=$(awk -v w="$w" -v o="$o" 'BEGIN { printf "%.3f", w / o }')
    b=$(awk -v w="$w" -v n="$n" 'BEGIN { printf "%.3f", w / n }')
    r_old+=("$a")
    r_none+=("$b")
    printf "%-6s %10s %10s %10s %9s %9s\n" "$i" "$w" "$o" "$n" "$a" "$b"
done
echo "median CPU time new/old: $(printf '%s\n' "${r_old[@]}" | median), new/none: $(printf '%s\n' "${r_none[@]}" | median)"
echo "datasets, bytes: new $(datasets "$work/new.h5") (anchors/ $(datasets "$work/new.h5" /anchors/), grid/ $(datasets "$work/new.h5" /grid/)), old $(datasets "$work/old.h5")"
