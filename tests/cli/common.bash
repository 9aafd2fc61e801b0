# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the CLI tests (sourced, not run): arguments, a scratch folder
# removed on exit, and assertions that stop the script with a clear message.
set -u

if [ $# -ne 2 ]; then
    echo "usage: bash $0 PATH_TO_cellclutch SOURCE_DIR" >&2
    exit 2
fi
[ -x "$1" ] || { echo "FAIL: $1 is not an executable" >&2; exit 1; }
[ -d "$2/models" ] || { echo "FAIL: $2 is not the source folder" >&2; exit 1; }
# Absolute, since the tests change folder.
EXE=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
SRC=$(cd "$2" && pwd)

TMP=$(mktemp -d "${TMPDIR:-/tmp}/cellclutch-cli.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# run_cc EXPECTED_STATUS ARGS...: run cellclutch, keep stdout in $TMP/out and
# stderr in $TMP/err, and fail unless it exits with EXPECTED_STATUS.
run_cc() {
    local want=$1
    shift
    "$EXE" "$@" >"$TMP/out" 2>"$TMP/err"
    local got=$?
    if [ "$got" -ne "$want" ]; then
        echo "--- stdout:" >&2
        cat "$TMP/out" >&2
        echo "--- stderr:" >&2
        cat "$TMP/err" >&2
        fail "cellclutch $* exited $got, expected $want"
    fi
}

# expect_in FILE TEXT: FILE contains TEXT (a fixed string).
expect_in() {
    grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$(basename "$1") lacks: $2"; }
}

# PY: a python3 with h5py and numpy, the system's when another python3
# (a virtualenv's, a pyenv's) comes first on PATH and lacks them; fails
# the test without one.
PY=
for candidate in python3 /usr/bin/python3; do
    if "$candidate" -c 'import h5py, numpy' 2>/dev/null; then
        PY=$candidate
        break
    fi
done
need_h5py() {
    [ -n "$PY" ] || fail "python3 with h5py and numpy is needed (python3-h5py, python3-numpy)"
}
