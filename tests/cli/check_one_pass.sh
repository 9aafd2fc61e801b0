# SPDX-License-Identifier: GPL-3.0-or-later
# `cellclutch check` reports every problem it can find in one pass: a wrong
# plugin name does not hide an error of the model's keys or of their
# combination (a polarity list of the wrong length), nor the other way
# round, and every error keeps its FILE:LINE:COL.
source "$(dirname "$0")/common.bash"
cd "$TMP"

cat >both.yaml <<'YAML'
name: both
cells:
  count: 3
  polarity: [1, -1]
mechanisms:
  cil: {plugin: eq7_relocatoin}
YAML
run_cc 2 check both.yaml
expect_in "$TMP/err" "both.yaml:4:13: error: the polarity list has 2 entries but 'count' is 3"
expect_in "$TMP/err" "both.yaml:6:17: error:"
expect_in "$TMP/err" "eq7_relocatoin"
[ "$(grep -c ': error: ' "$TMP/err")" -eq 2 ] || fail "expected two errors: $(cat "$TMP/err")"

# Three kinds of problem at once: a key error, a plugin error, a --set error.
cat >three.yaml <<'YAML'
name: three
params: {L0: -1}
mechanisms:
  division: {plugin: no_such_division}
YAML
run_cc 2 check three.yaml --set run.stpes=10
expect_in "$TMP/err" "three.yaml:2:14: error:"
expect_in "$TMP/err" "three.yaml:4:22: error: unknown division plugin 'no_such_division'"
expect_in "$TMP/err" "stpes"
[ "$(grep -c ': error: ' "$TMP/err")" -eq 3 ] || fail "expected three errors: $(cat "$TMP/err")"

# run refuses the same model with the same messages, and writes nothing.
cp "$TMP/err" "$TMP/check.err"
run_cc 2 run three.yaml --set run.stpes=10 -o three.h5
cmp -s "$TMP/err" "$TMP/check.err" || fail "run and check report differently"
[ ! -e three.h5 ] || fail "a refused run wrote three.h5"
echo "ok"
