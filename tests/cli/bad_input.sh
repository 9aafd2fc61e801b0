# SPDX-License-Identifier: GPL-3.0-or-later
# Bad input exits 2 with a message that names FILE:LINE:COL or the option at
# fault, and a failed run leaves no output file behind.
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
printf 'params:\n  L0: 5\n  Fhs: 1\n' >bad.yaml

run_cc 2 check bad.yaml
expect_in "$TMP/err" "bad.yaml:3:3: error: unknown key 'Fhs' in 'params'; did you mean 'F_hs'?"
run_cc 2 run bad.yaml -o bad.h5 --summary bad.json
expect_in "$TMP/err" "bad.yaml:3:3: error:"
[ ! -e bad.h5 ] || fail "a run of a bad model left bad.h5"
[ ! -e bad.json ] || fail "a run of a bad model left bad.json"
[ ! -e cellclutch-out ] || fail "a run of a bad model made cellclutch-out/"

# An override at fault is named with a column inside the option.
run_cc 2 check "$SRC/models/single_cell.yaml" --set params.L0=-1
expect_in "$TMP/err" "--set params.L0=-1:1:17: error: 'L0' = -1 is out of range"
run_cc 2 check "$SRC/models/single_cell.yaml" --set params.k
expect_in "$TMP/err" "--set params.k"
run_cc 2 check "$SRC/models/single_cell.yaml" --set=params.k
expect_in "$TMP/err" "--set params.k:1:7: error: expected KEY=VALUE"

# A plugin that refuses its configuration (a cross-field rule checked by its
# create) is bad input too: check finds it, run stops before writing.
printf 'cells: {count: 3}\nmechanisms:\n  boundary: {plugin: ring, close_step: 5, circumference: 100}\nrun: {steps: 10}\n' >ring.yaml
run_cc 2 check ring.yaml
expect_in "$TMP/err" "ring.yaml: error: boundary plugin 'ring'"
expect_in "$TMP/err" "create failed"
run_cc 2 run ring.yaml -o ring.h5 --summary ring.json
expect_in "$TMP/err" "boundary plugin 'ring'"
[ ! -e ring.h5 ] || fail "a refused run left ring.h5"
[ ! -e ring.json ] || fail "a refused run left ring.json"

# A missing model file.
run_cc 2 check no-such-model.yaml
expect_in "$TMP/err" "no-such-model.yaml: error: cannot open the model file"
[ ! -e no-such-model.h5 ] || fail "a missing model left output"

# Options.
run_cc 2 run --bogus
expect_in "$TMP/err" "unknown option '--bogus'"
run_cc 2 run "$SRC/models/single_cell.yaml" --seed
expect_in "$TMP/err" "--seed needs a value"
run_cc 2 run "$SRC/models/single_cell.yaml" --samples 0
expect_in "$TMP/err" "--samples 0"
run_cc 2 run "$SRC/models/single_cell.yaml" --seed -3
run_cc 2 check a.yaml b.yaml
expect_in "$TMP/err" "more than one model file"
run_cc 2 frobnicate
expect_in "$TMP/err" "unknown command 'frobnicate'"
run_cc 2
expect_in "$TMP/err" "usage: cellclutch"
[ -z "$(ls -A "$TMP" | grep -v -e '^bad.yaml$' -e '^ring.yaml$' -e '^out$' -e '^err$')" ] ||
    fail "bad input left files: $(ls -A "$TMP")"

run_cc 0 --help
expect_in "$TMP/out" "usage: cellclutch"
expect_in "$TMP/out" "plugins [KIND]"
run_cc 0 --version
grep -Eq '^cellclutch [0-9]+\.[0-9]+\.[0-9]+ \(plugin ABI [0-9]+(, [A-Za-z]+)*\)$' "$TMP/out" ||
    fail "--version printed: $(cat "$TMP/out")"
echo "ok"
