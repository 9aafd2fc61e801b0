#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What recording costs: the default model (models/cluster50_random.yaml,
# one sample, one thread) run with its HDF5 output and with --no-output,
# alternated in pairs so that both see the same machine, REPEAT times
# (default 5). Reports the CPU time (user + sys: a thread would not hide
# any; perf's task-clock when perf counts it, else /usr/bin/time) of each,
# the median of the per-pair ratios with/without and the ratio of the
# fastest run with to the fastest without (the least disturbed of each, as
# bench_step takes), and the file's size beside the size HDF5's own shuffle + zlib level 1 gives the
# same datasets (h5repack, when there). EVERY="1 10 100" measures each
# recording interval in turn (default: the model's, 10); COMPRESSION sets
# output.compression (default: the model's). CALLGRIND=1 also counts the
# instructions of one run of each under callgrind (they repeat exactly, so
# they do not depend on the machine's load). Not a test: it reports numbers.
# Usage: bash tests/bench/output.sh PATH_TO_cellclutch [STEPS]
set -euo pipefail
exe=${1:?path to cellclutch}
steps=${2:-40000}
repeat=${REPEAT:-5}
[ -x /usr/bin/time ] || { echo "output.sh: needs /usr/bin/time (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# cpu ARGS...: user + sys seconds of one run: perf's task-clock (to the
# microsecond) where perf can count it, else /usr/bin/time (to 10 ms)
if perf stat -x, -e task-clock true >/dev/null 2>&1; then
    cpu() {
        perf stat -x, -e task-clock -o "$work/t" "$exe" run "${sets[@]}" "$@" >/dev/null
        awk -F, '/task-clock/ { printf "%.4f", $1 / 1000 }' "$work/t"
    }
    clock="perf task-clock"
else
    cpu() {
        /usr/bin/time -f '%U %S' -o "$work/t" "$exe" run "${sets[@]}" "$@" >/dev/null
        awk '{ printf "%.3f", $1 + $2 }' "$work/t"
    }
    clock="/usr/bin/time"
fi

# instructions ARGS...: instructions of one run under callgrind
instructions() {
    valgrind --tool=callgrind --callgrind-out-file="$work/cg" "$exe" run "${sets[@]}" "$@" \
        >/dev/null 2>"$work/cg.err"
    awk '/Collected :/ { print $NF }' "$work/cg.err"
}

# datasets FILE: bytes the datasets of FILE take (h5ls -v: each one's allocated bytes)
datasets() {
    h5ls -r -v "$1" | awk '/^ *Storage:/ { s += $5 } END { print s + 0 }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; print m }'; }

for every in ${EVERY:-model}; do
    sets=(--set "run.steps=$steps" --threads 1 --quiet)
    [ "$every" != model ] && sets+=(--set "output.every=$every")
    [ -n "${COMPRESSION:-}" ] && sets+=(--set "output.compression=$COMPRESSION")
    label=${every/model/10 (the model\'s)}
    ratios=() withs=() withouts=()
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
        ratios+=("$r") withs+=("$w") withouts+=("$n")
        printf "%-6s %12s %12s %8s\n" "$i" "$w" "$n" "$r"
    done
    median=$(printf '%s\n' "${ratios[@]}" | median)
    fastest_w=$(printf '%s\n' "${withs[@]}" | sort -g | head -1)
    fastest_n=$(printf '%s\n' "${withouts[@]}" | sort -g | head -1)
    fastest=$(awk -v w="$fastest_w" -v n="$fastest_n" 'BEGIN { printf "%.3f", w / n }')
    size=$(stat -c %s "$work/out.h5")
    zlib=""
    if command -v h5repack >/dev/null && command -v h5ls >/dev/null; then
        h5repack -f SHUF -f GZIP=1 "$work/out.h5" "$work/zlib.h5"
        zlib=", datasets $(datasets "$work/out.h5") bytes (HDF5's shuffle + zlib level 1: $(datasets "$work/zlib.h5"))"
    fi
    echo "output: default model, $steps steps, record every $label: CPU time ($clock) with/without recording: median of the pairs' ratios $median, fastest with / fastest without $fastest ($fastest_w s / $fastest_n s), file $size bytes$zlib"
    if [ "${CALLGRIND:-0}" = 1 ]; then
        command -v valgrind >/dev/null || { echo "output.sh: CALLGRIND=1 needs valgrind" >&2; exit 2; }
        iw=$(instructions -o "$work/out.h5")
        in=$(instructions --no-output)
        echo "output: instructions with $iw, without $in: ratio $(awk -v w="$iw" -v n="$in" 'BEGIN { printf "%.3f", w / n }')"
    fi
done
