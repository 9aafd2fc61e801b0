# SPDX-License-Identifier: GPL-3.0-or-later
# `cellclutch plugins` lists every shipped plugin under its kind, with each
# parameter's default, unit and range from its schema.
. "$(dirname "$0")/common.bash"

run_cc 0 plugins
out="$TMP/out"
# plugin_line KIND NAME: the plugin is listed under KIND (before the next kind).
listed_under() {
    awk -v kind="$1:" -v name="$2" '
        /^[a-z_]+:$/ { current = $0; next }
        current == kind && $1 == name { found = 1 }
        END { exit found ? 0 : 1 }' "$out" || { cat "$out" >&2; fail "plugin $2 not listed under $1"; }
}
for name in linear_clutch constant; do listed_under speed_load $name; done
for name in relocate head_stop_only none; do listed_under cil $name; done
for name in tension_threshold none constant_rate; do listed_under division $name; done
for name in free walls ring; do listed_under boundary $name; done
for name in uniform gradient_k gradient_fd; do listed_under substrate $name; done

# Each plugin says which file it came from.
expect_in "$out" "/substrate/gradient_fd.so"
expect_in "$out" "/boundary/walls.so"
# Parameters with default, unit and range.
expect_in "$out" "slope          default 0.0015 nN/um^2, range any"
expect_in "$out" "k_min          default 0.2 nN/um, range > 0"
expect_in "$out" "F_min          default 0.2 nN, range > 0"
expect_in "$out" "F_0            default 0.4 nN, range > 0"
expect_in "$out" "circumference  (optional) um, range > 0"
expect_in "$out" "release_step   (optional)"
expect_in "$out" "search path: "

# One kind only.
run_cc 0 plugins substrate
expect_in "$TMP/out" "gradient_fd"
if grep -q '^boundary:' "$TMP/out"; then fail "plugins substrate listed another kind"; fi
run_cc 2 plugins nosuchkind
expect_in "$TMP/err" "unknown kind"
echo "ok"
