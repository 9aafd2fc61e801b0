# SPDX-License-Identifier: GPL-3.0-or-later
# CLI contract of `cellclutch sweep` and `merge`: bad sweep entries exit 2
# with FILE:LINE:COL, run warns about a sweep block, shards cover every
# sample once, bad --shard and --threads values are refused.
# Usage: bash sweep.sh PATH_TO_cellclutch SOURCE_DIR
set -u
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { # description, condition
    if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi
}

cat > bad.yaml <<'YAML'
run: {steps: 10}
sweep:
  product:
    params.kk: [1, 2]
  zip:
    params.F_d: [0.5, 0.75]
    params.k_cc: [1, 2, 3]
YAML
"$exe" sweep bad.yaml -q --no-output 2> err.txt; rc=$?
check "unequal zip exits 2" "[ $rc -eq 2 ]"
check "unequal zip names FILE:LINE:COL" "grep -q '^bad.yaml:7:18: error: zipped lists must have equal lengths' err.txt"

cat > badkey.yaml <<'YAML'
run: {steps: 10}
sweep:
  product:
    params.kk: [1, 2]
    cells.polarity: [random, sideways]
YAML
"$exe" sweep badkey.yaml -q --no-output 2> err.txt; rc=$?
check "bad key exits 2" "[ $rc -eq 2 ]"
check "bad key at its sweep entry" "grep -q \"^badkey.yaml:4:12: error: unknown key 'kk' in 'params'; did you mean 'k'?\" err.txt"
check "bad value at its list item" "grep -q \"^badkey.yaml:5:30: error: 'polarity' = 'sideways' is not allowed\" err.txt"
check "repeated errors printed once" "[ \$(grep -c \"unknown key 'kk'\" err.txt) -eq 1 ]"

cat > ok.yaml <<'YAML'
cells: {count: 4}
run: {steps: 50, samples: 3}
output: {every: 10}
sweep:
  product:
    params.k: [0.5, 1]
YAML
"$exe" run ok.yaml -q --no-output 2> err.txt; rc=$?
check "run on a sweep model succeeds" "[ $rc -eq 0 ]"
check "run warns about the sweep block" "grep -q 'warning: the sweep: block (2 points) is ignored by run' err.txt"

"$exe" sweep ok.yaml --shard 2/2 -q --no-output 2> err.txt; rc=$?
check "--shard 2/2 is refused" "[ $rc -eq 2 ] && grep -q 'expected I/N with 0 <= I < N' err.txt"
"$exe" run ok.yaml --threads x -q --no-output 2> err.txt; rc=$?
check "--threads x is refused" "[ $rc -eq 2 ]"

for i in 0 1 2 3; do "$exe" sweep ok.yaml --shard $i/4 -q -o s$i.h5 --summary s$i.json || fail=1; done
check "shard summaries cover every sample once" \
    "[ \$(cat s0.json s1.json s2.json s3.json | grep -c '\"sample\":') -eq 6 ]"
"$exe" merge m.h5 s0.h5 s1.h5 s2.h5 -q 2> err.txt; rc=$?
check "merge without shard 3 fails" "[ $rc -eq 2 ] && grep -q 'shard 3 of 4 is missing' err.txt && [ ! -e m.h5 ]"
"$exe" merge m.h5 s0.h5 s1.h5 s2.h5 s3.h5 -q; rc=$?
check "merge of all shards succeeds" "[ $rc -eq 0 ] && [ -e m.h5 ]"
exit $fail
