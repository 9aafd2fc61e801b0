# SPDX-License-Identifier: GPL-3.0-or-later
# SIGINT and SIGTERM stop a run at the next step boundary: exit 130 or 143,
# the samples so far kept in the output under its final name, marked
# incomplete (complete = 0, interrupted, signal, stopped_at_step), which
# analyze refuses unless --incomplete, and the summary says "interrupted".
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
cluster="$SRC/models/cluster50_random.yaml"

# interrupt SIGNAL STATUS OUT ARGS...: start a long run, send SIGNAL once it
# is inside its step loop, and expect exit STATUS.
interrupt() {
    local sig=$1 want=$2 out=$3
    shift 3
    "$EXE" run "$cluster" --set run.steps=10000000 "$@" >"$TMP/out" 2>"$TMP/err" &
    local pid=$! i
    for i in $(seq 100); do # the temporary file exists once the run began
        ls "$out".*.tmp >/dev/null 2>&1 && break
        sleep 0.1
    done
    sleep 0.5
    kill -s "$sig" "$pid"
    wait "$pid"
    local got=$?
    [ "$got" -eq "$want" ] || { cat "$TMP/err" >&2; fail "SIG$sig: exit $got, expected $want"; }
    ls -A | grep -q '\.tmp$' && fail "SIG$sig left temporary files: $(ls -A)"
    [ -s "$out" ] || fail "SIG$sig: no $out"
    return 0
}

interrupt INT 130 int.h5 --samples 3 --threads 1 -o int.h5 --summary int.json
expect_in "$TMP/err" "stopped by SIGINT at step"
expect_in "$TMP/err" "output: int.h5 (incomplete"
expect_in int.json '"interrupted": true'
expect_in int.json '"signal": 2'
expect_in int.json '"n_samples": 1'
run_cc 2 analyze int.h5 --what speed
expect_in "$TMP/err" "int.h5: incomplete output of a run stopped by signal 2 (complete = 0"
run_cc 0 analyze int.h5 --what speed --incomplete
expect_in "$TMP/err" "warning: int.h5 is the incomplete output of a run stopped by signal 2"
expect_in "$TMP/out" "1 sample(s)"

# In parallel: every running sample stops and is kept, in order.
interrupt TERM 143 par.h5 --samples 4 --threads 2 -o par.h5 --summary par.json
expect_in "$TMP/err" "stopped by SIGTERM"
expect_in par.json '"interrupted": true'
expect_in par.json '"signal": 15'
run_cc 0 analyze par.h5 --what speed --incomplete
expect_in "$TMP/out" "2 sample(s)"

# A complete run says it was not interrupted.
run_cc 0 run "$cluster" --set run.steps=20 --no-output --summary whole.json
expect_in whole.json '"interrupted": false'
echo "ok"
