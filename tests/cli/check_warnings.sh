# `cellclutch check` warns about numerically unsound settings, with the
# number, and still exits 0 (the model is valid).
. "$(dirname "$0")/common.bash"

run_cc 0 check "$SRC/models/single_cell.yaml" --set run.dt=0.05
expect_in "$TMP/out" "single_cell.yaml: ok"
expect_in "$TMP/err" "single_cell.yaml: warning: attachment probability min(1, K dt) is not small: K dt = 0.5"
expect_in "$TMP/err" "k_off dt = K exp(f/F_d) dt = 1.9"
run_cc 0 check "$SRC/models/single_cell.yaml" --set run.dt=0.01
[ ! -s "$TMP/err" ] || fail "the paper's dt warned: $(cat "$TMP/err")"
echo "ok"
