# SPDX-License-Identifier: GPL-3.0-or-later
# valgrind memcheck finds no invalid access and no definite or indirect leak
# in a short run with output and summary, a parallel run, a checkpointed run
# stopped by SIGINT and resumed, and a run that a broken plugin stops.
# Skipped (exit 0) when valgrind is not installed or the build has a
# sanitizer.
. "$(dirname "$0")/common.bash"

if ! command -v valgrind >/dev/null 2>&1; then
    echo "skip: valgrind is not installed"
    exit 0
fi
if grep -qa -e __asan_init -e __tsan_init "$EXE"; then
    echo "skip: $EXE is built with a sanitizer, which valgrind cannot run"
    exit 0
fi
cd "$TMP" || fail "cannot enter $TMP"
VG="valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect -q"

# vg STATUS ARGS...: cellclutch under memcheck exits with STATUS (1 when
# memcheck found something).
vg() {
    local want=$1
    shift
    $VG "$EXE" "$@" >"$TMP/out" 2>"$TMP/err"
    local got=$?
    [ "$got" -eq "$want" ] || { cat "$TMP/err" >&2; fail "valgrind cellclutch $* exited $got, expected $want"; }
    grep -q '^==[0-9]*==' "$TMP/err" && { cat "$TMP/err" >&2; fail "memcheck reported: $*"; }
    return 0
}

vg 0 run --set run.steps=200 -o a.h5 --summary a.json
[ -s a.h5 ] && [ -s a.json ] || fail "no output"
vg 0 analyze a.h5 --what speed
vg 0 run "$SRC/models/fig4_division_more.yaml" --set run.steps=200 --samples 3 --threads 2 \
    -o p.h5 --summary p.json -q

# checkpointed, stopped by SIGINT once a checkpoint exists, resumed
$VG "$EXE" run "$SRC/models/two_cells_head_on.yaml" --set run.steps=60000 \
    --checkpoint-every 2000 -o c.h5 --summary c.json -q >"$TMP/out" 2>"$TMP/err" &
pid=$!
for i in $(seq 600); do
    [ -e c.h5.ckpt ] && break
    sleep 0.1
done
[ -e c.h5.ckpt ] || fail "no checkpoint after a minute under valgrind"
kill -INT "$pid"
wait "$pid"
got=$?
[ "$got" -eq 130 ] || { cat "$TMP/err" >&2; fail "interrupted run under valgrind exited $got"; }
grep -q '^==[0-9]*==' "$TMP/err" && { cat "$TMP/err" >&2; fail "memcheck reported on the interrupted run"; }
vg 0 resume c.h5.ckpt --summary c.json -q

# a plugin stops the run
vg 1 run --set run.steps=200 \
    --set "mechanisms.speed_load.plugin=$(dirname "$EXE")/tests/plugins/nan_speed.so" -o x.h5
expect_in "$TMP/err" "speed_load plugin 'nan_speed'"
echo "ok"
