# SPDX-License-Identifier: GPL-3.0-or-later
# `cellclutch check` warns about numerically unsound settings, with the
# number, and still exits 0 (the model is valid).
. "$(dirname "$0")/common.bash"

run_cc 0 check "$SRC/models/single_cell.yaml" --set run.dt=0.05
expect_in "$TMP/out" "single_cell.yaml: ok"
expect_in "$TMP/err" "single_cell.yaml: warning: attachment probability min(1, K dt) is not small: K dt = 0.5"
expect_in "$TMP/err" "k_off dt = K exp(f/F_d) dt = 1.9"
run_cc 0 check "$SRC/models/single_cell.yaml" --set run.dt=0.01
[ ! -s "$TMP/err" ] || fail "the paper's dt warned: $(cat "$TMP/err")"
# Soft walls: the walls plugin warns from its create, at the key's place.
run_cc 0 check "$SRC/models/fig4bc_release.yaml" --set mechanisms.boundary.k_w=0.1
expect_in "$TMP/err" "warning: boundary plugin 'walls': soft walls: a head stops only F_hs / k_w = 15 um deep"
run_cc 0 check "$SRC/models/fig4bc_release.yaml"
[ ! -s "$TMP/err" ] || fail "the paper's walls warned: $(cat "$TMP/err")"
run_cc 0 check "$SRC/models/moving_walls_compression.yaml" --set mechanisms.boundary.k_w=0.1
expect_in "$TMP/err" "warning: boundary plugin 'moving_walls': soft walls"
echo "ok"
