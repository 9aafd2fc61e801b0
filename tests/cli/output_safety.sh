# SPDX-License-Identifier: GPL-3.0-or-later
# Output safety: a path that cannot be written is bad input found before the
# run starts (exit 2, the path named); a write that fails during the run
# (the file size limit, a full disk) is reported (exit 1) and leaves no file
# that looks complete, and an older file of the same name is left as it was.
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
model="$SRC/models/single_cell.yaml"
cluster="$SRC/models/cluster50_random.yaml"

no_leftovers() {
    ls -A | grep -q '\.tmp$' && fail "temporary files left: $(ls -A)"
    return 0
}

run_cc 2 run "$model" -o no-such-folder/out.h5
expect_in "$TMP/err" "cannot write the output 'no-such-folder/out.h5': folder 'no-such-folder' does not exist"
run_cc 2 run "$model" -o out.h5 --summary no-such-folder/s.json
expect_in "$TMP/err" "cannot write the summary 'no-such-folder/s.json': folder 'no-such-folder' does not exist"
[ ! -e out.h5 ] || fail "a refused run wrote out.h5"
touch plain-file
run_cc 2 run "$model" -o plain-file/out.h5
expect_in "$TMP/err" "cannot write the output 'plain-file/out.h5': 'plain-file' is not a folder"
mkdir a-folder
run_cc 2 run "$model" --no-output --summary a-folder
expect_in "$TMP/err" "cannot write the summary 'a-folder': it is a folder"
run_cc 2 sweep "$SRC/models/durotaxis_small.yaml" -o no-such-folder/sweep.h5
expect_in "$TMP/err" "cannot write the output 'no-such-folder/sweep.h5'"
if [ "$(id -u)" -ne 0 ]; then # root writes into read-only folders
    mkdir read-only && chmod 555 read-only
    run_cc 2 run "$model" -o read-only/out.h5
    expect_in "$TMP/err" "cannot write the output 'read-only/out.h5': cannot create a file in folder 'read-only'"
    chmod 755 read-only
fi
no_leftovers

# A complete older file, to check that failed runs leave it alone.
run_cc 0 run "$model" --set run.steps=100 -o keep.h5 --summary keep.json -q
cp keep.h5 keep.orig.h5
cp keep.json keep.orig.json

# The file size limit makes writes fail with EFBIG, as a full disk fails
# them with ENOSPC (cellclutch ignores SIGXFSZ, so the write returns the error).
limited() {
    local blocks=$1
    shift
    (ulimit -f "$blocks"; exec "$EXE" "$@") >"$TMP/out" 2>"$TMP/err"
}
limited 64 run "$cluster" --set run.steps=3000 -o keep.h5 -q
[ $? -eq 1 ] || fail "a failed HDF5 write did not exit 1: $(cat "$TMP/err")"
expect_in "$TMP/err" "writing 'keep.h5' failed, no output was left"
expect_in "$TMP/err" "File too large"
cmp -s keep.h5 keep.orig.h5 || fail "a failed run changed the older keep.h5"
no_leftovers
limited 1 run "$model" --set run.steps=10 --samples 30 --no-output --summary keep.json -q
[ $? -eq 1 ] || fail "a failed summary write did not exit 1: $(cat "$TMP/err")"
expect_in "$TMP/err" "cannot write summary 'keep.json': File too large"
cmp -s keep.json keep.orig.json || fail "a failed run changed the older keep.json"
no_leftovers

# The same for a sweep's output and summary.
sweep_model="$SRC/models/durotaxis_small.yaml"
limited 64 sweep "$sweep_model" -o keep.h5 -q
[ $? -eq 1 ] || fail "a failed sweep HDF5 write did not exit 1: $(cat "$TMP/err")"
expect_in "$TMP/err" "writing 'keep.h5' failed, no output was left"
expect_in "$TMP/err" "File too large"
grep -q 'HDF5-DIAG' "$TMP/err" && fail "HDF5's own error stack was printed: $(cat "$TMP/err")"
cmp -s keep.h5 keep.orig.h5 || fail "a failed sweep changed the older keep.h5"
no_leftovers
limited 1 sweep "$sweep_model" --no-output --summary keep.json -q
[ $? -eq 1 ] || fail "a failed sweep summary write did not exit 1: $(cat "$TMP/err")"
expect_in "$TMP/err" "cannot write summary 'keep.json': File too large"
cmp -s keep.json keep.orig.json || fail "a failed sweep changed the older keep.json"
no_leftovers

# And for a checkpointed run: the checkpoint is written first and fails.
echo "an older checkpoint" >keep.ckpt
cp keep.ckpt keep.orig.ckpt
limited 64 run "$cluster" --set run.steps=3000 -o keep.h5 --checkpoint-every 100 --checkpoint keep.ckpt -q
[ $? -eq 1 ] || fail "a failed checkpoint write did not exit 1: $(cat "$TMP/err")"
expect_in "$TMP/err" "cannot write checkpoint 'keep.ckpt': File too large"
cmp -s keep.ckpt keep.orig.ckpt || fail "a failed run changed the older keep.ckpt"
cmp -s keep.h5 keep.orig.h5 || fail "a failed checkpointed run changed the older keep.h5"
no_leftovers

# A full disk: a tiny tmpfs, when this runs as root and may mount one.
if [ "$(id -u)" -eq 0 ] && mkdir small && mount -t tmpfs -o size=64k tmpfs small 2>/dev/null; then
    trap 'umount "$TMP/small" 2>/dev/null; rm -rf "$TMP"' EXIT
    run_cc 1 run "$cluster" --set run.steps=3000 -o small/out.h5 -q
    expect_in "$TMP/err" "writing 'small/out.h5' failed, no output was left"
    expect_in "$TMP/err" "No space left on device"
    [ -z "$(ls -A small)" ] || fail "a full disk kept: $(ls -A small)"
    mount -o remount,ro small
    run_cc 2 run "$model" -o small/out.h5
    expect_in "$TMP/err" "cannot write the output 'small/out.h5': cannot create a file in folder 'small': Read-only file system"
    umount small
else
    echo "note: not root or cannot mount a tmpfs; the full-disk case is covered by the file size limit"
fi
echo "ok"
