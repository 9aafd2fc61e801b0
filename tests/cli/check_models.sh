# SPDX-License-Identifier: GPL-3.0-or-later
# Every model shipped in models/ validates, with its plugins created.
. "$(dirname "$0")/common.bash"

n=0
for model in "$SRC"/models/*.yaml; do
    [ -e "$model" ] || fail "no models in $SRC/models"
    run_cc 0 check "$model"
    expect_in "$TMP/out" "$model: ok"
    if [ "$(basename "$model")" = si5_speed_vs_k.yaml ]; then
        # Its points at the paper's dt for k = 2 and 4 are unresolved on
        # purpose (beside the same k at a dt that resolves them): those
        # warnings and no other.
        expect_in "$TMP/err" "warning: 2 of 10 sweep point(s) have settings that are valid but numerically unsound"
        grep -v -e "sweep point(s) have settings" -e "^  point [34] (params.k=[24], run.dt=0.01," \
            -e "warning: detachment at the typical force k r_contr L0 = [24] nN is not resolved" \
            "$TMP/err" >"$TMP/rest"
        [ ! -s "$TMP/rest" ] || fail "check $model printed on stderr: $(cat "$TMP/rest")"
    else
        [ ! -s "$TMP/err" ] || fail "check $model printed on stderr: $(cat "$TMP/err")"
    fi
    n=$((n + 1))
done
[ "$n" -ge 3 ] || fail "only $n models found in $SRC/models"
# The embedded default, too.
run_cc 0 check
expect_in "$TMP/out" "<embedded>: ok"
expect_in "$TMP/out" "50 cells"
echo "ok: $n models"
