# SPDX-License-Identifier: GPL-3.0-or-later
# Every model shipped in models/ validates, with its plugins created.
. "$(dirname "$0")/common.bash"

n=0
for model in "$SRC"/models/*.yaml; do
    [ -e "$model" ] || fail "no models in $SRC/models"
    run_cc 0 check "$model"
    expect_in "$TMP/out" "$model: ok"
    [ ! -s "$TMP/err" ] || fail "check $model printed on stderr: $(cat "$TMP/err")"
    n=$((n + 1))
done
[ "$n" -ge 3 ] || fail "only $n models found in $SRC/models"
# The embedded default, too.
run_cc 0 check
expect_in "$TMP/out" "<embedded>: ok"
expect_in "$TMP/out" "50 cells"
echo "ok: $n models"
