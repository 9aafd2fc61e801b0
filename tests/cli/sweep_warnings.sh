#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A sweep's numerical warnings come point by point: `sweep` and `check`
# say once how many points have settings that are valid but numerically
# unsound, then name each such point with its swept values and its
# warnings; the resolved points get none. `check` lists every point, and
# refuses a sweep: block it cannot read (exit 2) instead of saying "ok".
. "$(dirname "$0")/common.bash"
cd "$TMP" || fail "cannot enter $TMP"

# At dt = 0.01 the detachment at k = 4 and 8 is not resolved (k_off dt > 1);
# at k = 0.25 and 1 it is.
cat >k.yaml <<'YAML'
name: ksweep
cells: {count: 1}
run: {steps: 200, samples: 2}
sweep:
  product:
    params.k: [0.25, 1, 4, 8]
YAML

for cmd in "check k.yaml" "sweep k.yaml --no-output --quiet"; do
    # shellcheck disable=SC2086
    run_cc 0 $cmd
    expect_in "$TMP/err" "k.yaml: warning: 2 of 4 sweep point(s) have settings that are valid but numerically unsound:"
    expect_in "$TMP/err" "  point 2 (params.k=4):"
    expect_in "$TMP/err" "  point 3 (params.k=8):"
    expect_in "$TMP/err" "detachment at the typical force k r_contr L0 = 8 nN is not resolved"
    grep -qF "point 0 (" "$TMP/err" && fail "$cmd: point 0 (k = 0.25) is resolved but was flagged"
    grep -qF "point 1 (" "$TMP/err" && fail "$cmd: point 1 (k = 1) is resolved but was flagged"
    [ "$(grep -c 'sweep point(s) have settings' "$TMP/err")" = 1 ] || fail "$cmd: the count is not said once"
done

run_cc 0 check k.yaml
expect_in "$TMP/out" "  4 sweep point(s):"
expect_in "$TMP/out" "    point 0: params.k=0.25 (2 sample(s), seed 1)"
expect_in "$TMP/out" "    point 3: params.k=8 (2 sample(s), seed 1)"

# every point resolved: no warning at all
run_cc 0 check k.yaml --set run.dt=1e-6
grep -qF "numerically unsound" "$TMP/err" && fail "dt = 1e-6 resolves every point, yet a warning was given"

printf 'name: bad\nsweep:\n  params.k: [1]\n' >bad.yaml
run_cc 2 check bad.yaml
expect_in "$TMP/err" "bad.yaml:3:3: error: unknown key 'params.k' in 'sweep'; expected product or zip"
grep -qF ": ok" "$TMP/out" && fail "check said ok for a sweep: block it cannot read"
echo "sweep_warnings: ok"
