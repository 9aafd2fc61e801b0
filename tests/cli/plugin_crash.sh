# SPDX-License-Identifier: GPL-3.0-or-later
# A plugin that crashes (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, a stack
# overflow) or calls exit() while the host runs its code leaves a last
# message naming the plugin's kind and name, its path, the phase (loading,
# the entry point, create, the operation and the step) and the search path.
# A crash still ends with the signal (exit status 128 + its number); an
# exit, whatever its code, with status 1. No output is published.
. "$(dirname "$0")/common.bash"

PLUGINS="$(dirname "$EXE")/tests/plugins"
[ -f "$PLUGINS/step_segv.so" ] || fail "no broken test plugins in $PLUGINS"
cd "$TMP" || fail "cannot enter $TMP"
# Under AddressSanitizer its own handlers would report the faults instead
# (and exit 1); without them the host's handler is the only one.
export ASAN_OPTIONS="handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:handle_abort=0:detect_leaks=0"
model="$SRC/models/two_cells_head_on.yaml"

# dies STATUS KIND PLUGIN MESSAGE [SETS...]: a run with the test plugin
# PLUGIN as its KIND mechanism exits STATUS, says MESSAGE about that plugin
# and names the search path, and publishes neither output.
dies() {
    local want=$1 kind=$2 plugin=$3 message=$4
    shift 4
    local sets=() s
    for s in "$@"; do sets+=(--set "mechanisms.$kind.$s"); done
    run_cc "$want" run "$model" --set "mechanisms.$kind.plugin=$PLUGINS/$plugin.so" "${sets[@]}" \
        --set run.steps=50 -o out.h5 --summary out.json
    expect_in "$TMP/err" "cellclutch: the $kind plugin '$plugin' ($PLUGINS/$plugin.so) $message"
    expect_in "$TMP/err" "cellclutch: plugin search path: $(dirname "$EXE")/plugins"
    [ ! -e out.h5 ] || fail "$plugin: out.h5 was published"
    [ ! -e out.json ] || fail "$plugin: out.json was published"
    rm -f ./*.tmp
    return 0
}

crash="crashed with SIG"
dies 139 speed_load create_segv "${crash}SEGV (invalid memory access or stack overflow) during create of sample 0; the run was abandoned"
dies 139 speed_load step_segv "${crash}SEGV (invalid memory access or stack overflow) during speed at step 3 of sample 0; the run was abandoned"
dies 139 speed_load step_segv "${crash}SEGV (invalid memory access or stack overflow) during speed at step 17 of sample 0" at_step=17
dies 135 speed_load step_fault "${crash}BUS (bus error) during speed at step 1 of sample 0" fault=1
dies 136 speed_load step_fault "${crash}FPE (arithmetic fault) during speed at step 1 of sample 0" fault=2
dies 132 speed_load step_fault "${crash}ILL (illegal instruction) during speed at step 1 of sample 0" fault=3
dies 134 speed_load step_fault "${crash}ABRT (abort) during speed at step 4 of sample 0" fault=4 at_step=4
# The boundary's equilibrium operations run inside the solver, not a stage:
# a crash there is named too (assemble runs in every solve: its call 5 is
# in step 1 of this model).
dies 139 boundary assemble_segv "${crash}SEGV (invalid memory access or stack overflow) during assemble at step"
# The handler runs on its own stack, so a stack overflow is reported too.
dies 139 speed_load step_fault "${crash}SEGV (invalid memory access or stack overflow) during speed at step 1 of sample 0" fault=5

# exit(0) is not taken for a success; the code it gave is said.
dies 1 speed_load create_exit "called exit(0) during create of sample 0; the run was abandoned"
dies 1 division step_exit "called exit(0) during rate at step 2 of sample 0; the run was abandoned"
dies 1 division step_exit "called exit(3) during rate at step 5 of sample 0" code=3 at_step=5

# Before any descriptor is read: the constructors (dlopen) and the entry point.
run_cc 1 run "$model" --set "mechanisms.speed_load.plugin=$PLUGINS/on_load/load_exit.so" --no-output
expect_in "$TMP/err" "cellclutch: the speed_load plugin '$PLUGINS/on_load/load_exit.so' called exit(0) during loading (dlopen runs its constructors); cellclutch was stopped"
expect_in "$TMP/err" "cellclutch: plugin search path: "
run_cc 139 run "$model" --set "mechanisms.speed_load.plugin=$PLUGINS/on_load/entry_segv.so" --no-output
expect_in "$TMP/err" "cellclutch: the speed_load plugin '$PLUGINS/on_load/entry_segv.so' ${crash}SEGV (invalid memory access or stack overflow) during cc_plugin_entry"

# Listing opens every file of the search path: one that dies is named.
CELLCLUTCH_PLUGIN_PATH="$PLUGINS/on_load" run_cc 139 plugins speed_load
expect_in "$TMP/err" "cellclutch: the file opened to list the speed_load plugins ($PLUGINS/on_load/entry_segv.so) ${crash}SEGV (invalid memory access or stack overflow) during cc_plugin_entry; cellclutch was stopped"
expect_in "$TMP/err" "cellclutch: plugin search path: $(dirname "$EXE")/plugins, "
expect_in "$TMP/err" ", $PLUGINS/on_load"

# Samples on several threads: the message names the sample whose thread died.
run_cc 139 run "$model" --set "mechanisms.speed_load.plugin=$PLUGINS/step_segv.so" \
    --set run.steps=50 --samples 4 --threads 2 --no-output
grep -qE "cellclutch: the speed_load plugin 'step_segv' \(.*\) ${crash}SEGV .* during speed at step 3 of sample [0-3]; the run was abandoned" \
    "$TMP/err" || { cat "$TMP/err" >&2; fail "no message naming the sample of the thread that crashed"; }

# A sound plugin: no message, status 0.
run_cc 0 run "$model" --set "mechanisms.speed_load.plugin=$PLUGINS/test_speed.so" --set run.steps=50 --no-output
if grep -q "plugin search path" "$TMP/err"; then fail "a sound run printed a plugin's last words"; fi
echo "ok"
