#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Throughput of a Fig 6-like ensemble (models/durotaxis_small.yaml: gradient_k
# substrate, tension_threshold division) in samples per second on 1 and 2
# threads (or THREADS="1 2 4"), with and without HDF5 output, and the
# parallel efficiency rate(T) / (T rate(1)). Not a test: it reports numbers.
# Usage: bash tests/bench/ensemble.sh PATH_TO_cellclutch SOURCE_DIR [SAMPLES]
set -eu
exe=$1
src=$2
samples=${3:-32}
threads=${THREADS:-1 2}
model=$src/models/durotaxis_small.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
# best of 3 wall times for one configuration
measure() { # threads, extra options...
    local t=$1; shift
    local best=""
    for _ in 1 2 3; do
        local a b
        a=$(now)
        "$exe" run "$model" --samples "$samples" --threads "$t" -q "$@" 2>/dev/null
        b=$(now)
        best=$(awk -v x="$b" -v y="$a" -v m="$best" 'BEGIN { d = x - y; if (m == "" || d < m) m = d; print m }')
    done
    echo "$best"
}

echo "ensemble: $model, $samples samples x $(grep -m1 'steps:' "$model" | awk '{print $2}') steps, $(nproc) cores"
for out in none h5; do
    base=""
    for t in $threads; do
        if [ "$out" = none ]; then s=$(measure "$t" --no-output); else s=$(measure "$t" -o "$work/o.h5"); fi
        rate=$(awk -v n="$samples" -v s="$s" 'BEGIN { printf "%.2f", n / s }')
        [ -z "$base" ] && base=$rate
        eff=$(awk -v r="$rate" -v b="$base" -v t="$t" 'BEGIN { printf "%.0f", 100 * r / (b * t) }')
        printf "  output %-4s threads %-2s  %7.3f s  %8s samples/s  efficiency %s%%\n" "$out" "$t" "$s" "$rate" "$eff"
    done
done

# The model's sweep (3 slopes x 16 samples): threads, and MPI ranks when the
# binary has MPI (rank 0 only hands out work and writes, so R ranks give
# R-1 simulating processes).
sweep_time() { # launcher..., then options
    local a b
    a=$(now)
    "$@" -q -o "$work/s.h5" 2>/dev/null
    b=$(now)
    awk -v x="$b" -v y="$a" 'BEGIN { print x - y }'
}
n_sweep=$(( 3 * 16 ))
base=""
for t in $threads; do
    s=$(sweep_time "$exe" sweep "$model" --threads "$t")
    rate=$(awk -v n="$n_sweep" -v s="$s" 'BEGIN { printf "%.2f", n / s }')
    [ -z "$base" ] && base=$rate
    eff=$(awk -v r="$rate" -v b="$base" -v t="$t" 'BEGIN { printf "%.0f", 100 * r / (b * t) }')
    printf "  sweep threads %-2s         %7.3f s  %8s samples/s  efficiency %s%%\n" "$t" "$s" "$rate" "$eff"
done
if "$exe" --version | grep -q MPI && command -v mpirun >/dev/null; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    ranks=$(( $(nproc) + 1 ))
    s=$(sweep_time mpirun --oversubscribe -n "$ranks" "$exe" sweep "$model")
    rate=$(awk -v n="$n_sweep" -v s="$s" 'BEGIN { printf "%.2f", n / s }')
    eff=$(awk -v r="$rate" -v b="$base" -v t="$(nproc)" 'BEGIN { printf "%.0f", 100 * r / (b * t) }')
    printf "  sweep mpirun -n %-2s       %7.3f s  %8s samples/s  efficiency %s%% (vs 1 thread)\n" "$ranks" "$s" "$rate" "$eff"
fi
