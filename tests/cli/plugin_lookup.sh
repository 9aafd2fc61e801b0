# SPDX-License-Identifier: GPL-3.0-or-later
# A plugin named in a model is looked up by file name only (DIR/KIND/NAME.so,
# then DIR/NAME.so, folder by folder): a misspelt name opens no library, and
# its "did you mean" comes from the folders' file names. Only `plugins`,
# whose job is to list what the files hold, opens them.
. "$(dirname "$0")/common.bash"

PLUGINS="$(dirname "$EXE")/tests/plugins"
[ -f "$PLUGINS/constructor_marker.so" ] || fail "no test libraries in $PLUGINS"
cd "$TMP" || fail "cannot enter $TMP"

# A search-path folder of libraries whose constructors leave a marker: one
# in the kind's folder under a plugin-like name, one flat beside it.
dir="$TMP/plugin path"
mkdir -p "$dir/speed_load"
cp "$PLUGINS/constructor_marker.so" "$dir/speed_load/linear_clutch_fast.so"
cp "$PLUGINS/constructor_marker.so" "$dir/unrelated.so"
export CELLCLUTCH_PLUGIN_PATH="$dir" CC_TEST_MARKER="$TMP/marker"
model="$SRC/models/two_cells_head_on.yaml"

opened_nothing() {
    [ ! -e "$TMP/marker" ] || fail "$1 ran the constructor of a library on the search path"
}

# A typo of a shipped plugin: bad input, the name, the search path (with
# the folder added) and the near name; no library opened.
run_cc 2 run "$model" --set mechanisms.speed_load.plugin=linear_clutc --no-output
opened_nothing "a misspelt plugin name"
expect_in "$TMP/err" "unknown speed_load plugin 'linear_clutc' (did you mean 'linear_clutch'?)"
expect_in "$TMP/err" "no speed_load/linear_clutc.so or linear_clutc.so in any of the folders searched"
expect_in "$TMP/err" "$(dirname "$EXE")/plugins, "
expect_in "$TMP/err" ", $dir; add folders with CELLCLUTCH_PLUGIN_PATH"
expect_in "$TMP/err" "speed_load plugin files there: "
expect_in "$TMP/err" "linear_clutch_fast"

# A typo of the library's own file name: suggested from its name, still not opened.
run_cc 2 check "$model" --set mechanisms.speed_load.plugin=linear_clutch_fas
opened_nothing "a name near a library's file name"
expect_in "$TMP/err" "unknown speed_load plugin 'linear_clutch_fas' (did you mean 'linear_clutch_fast'?)"

# Far from every name: no suggestion, the files are listed.
run_cc 2 check "$model" --set mechanisms.cil.plugin=zzzzzzzz
opened_nothing "an unknown plugin name"
if grep -q "did you mean" "$TMP/err"; then fail "suggested a name for zzzzzzzz"; fi
expect_in "$TMP/err" "cil plugin files there: flip_one, head_stop_only, none, relocate"

# A shipped plugin by name: found in the build's folder, nothing else opened.
run_cc 0 run "$model" --set mechanisms.speed_load.plugin=linear_clutch --set run.steps=10 --no-output
opened_nothing "finding a shipped plugin"

# Listing opens the files of the kind's folders and the flat ones (it says so).
run_cc 0 plugins speed_load
[ -e "$TMP/marker" ] || fail "plugins speed_load did not open the files it lists"
echo "ok"
