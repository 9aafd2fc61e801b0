# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile output targets: every output of every command (run's -o,
# --summary, --checkpoint; sweep's -o and --summary; new-plugin's file) is
# written only to a regular file or a new name. A device, a FIFO, a socket,
# a link to one, a dangling link, anything under /dev and a folder are bad
# input (exit 2, the path and the reason named), refused before anything
# runs, and nothing is created, removed or changed. Two outputs of one
# command, or an output and the model file, that are one file (by the same
# name, ./, dir/.., a hard or a symbolic link) are refused the same way.
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
mkdir work outside
cd work || fail "cannot enter work"
model="$SRC/models/single_cell.yaml"
quick=(--set run.steps=10 -q)

# The state of the work and outside folders: every entry with its type,
# link target, size, inode and content checksum (folders by name only, as
# a refused check may create and remove a temporary in them).
snapshot() {
    (
        cd "$TMP" || exit 1
        find work outside -printf '%p %y %l %s %i\n' | sort
        find work outside -type f -exec md5sum {} + | sort
    )
}

# refused STATUS MESSAGE ARGS...: cellclutch ARGS exits STATUS with MESSAGE
# on stderr, and neither folder (nor /dev/null) changed.
refused() {
    local want=$1 message=$2
    shift 2
    local before
    before=$(snapshot)
    run_cc "$want" "$@"
    expect_in "$TMP/err" "$message"
    [ "$(snapshot)" = "$before" ] || fail "cellclutch $* changed files: $(diff <(echo "$before") <(snapshot))"
    [ -c /dev/null ] || fail "cellclutch $* replaced /dev/null"
    [ ! -e "$shm" ] || fail "cellclutch $* created $shm"
}

mkfifo fifo
python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' sock ||
    fail "cannot make a socket"
ln -s /dev/null to-null
ln -s nowhere dangling
mkdir folder
shm=/dev/shm/cellclutch-hostile-$$.out

# Each class of target, for each output of run and sweep.
check_classes() {
    local what=$1
    shift # the options before the path
    refused 2 "cannot write the $what '/dev/null': it is a character device" "$@" /dev/null
    refused 2 "cannot write the $what 'fifo': it is a FIFO" "$@" fifo
    refused 2 "cannot write the $what 'sock': it is a socket" "$@" sock
    refused 2 "cannot write the $what 'to-null': it is a character device" "$@" to-null
    refused 2 "cannot write the $what 'dangling': a symbolic link to nothing" "$@" dangling
    refused 2 "cannot write the $what '$shm': it is under /dev" "$@" "$shm"
    refused 2 "cannot write the $what 'folder': it is a folder" "$@" folder
    refused 2 "cannot write the $what 'folder/..': it names a folder" "$@" folder/..
}
check_classes output run "$model" "${quick[@]}" -o
check_classes summary run "$model" "${quick[@]}" --no-output --summary
check_classes checkpoint run "$model" "${quick[@]}" --no-output --checkpoint-every 5 --checkpoint
check_classes output sweep "$model" "${quick[@]}" -o
check_classes summary sweep "$model" "${quick[@]}" --no-output --summary
refused 2 "cannot write the output '$TMP/work/../../../../../../../dev/null': it is a character device" run "$model" "${quick[@]}" -o "$TMP/work/../../../../../../../dev/null"
# a name near NAME_MAX is written (its temporary's name is shortened);
# one over it is refused before the run
long=$(printf 'n%.0s' $(seq 252)).h5
run_cc 0 run "$model" "${quick[@]}" -o "$long"
[ -s "$long" ] || fail "no output under a 255-byte name"
rm "$long"
refused 2 "cannot write the summary '$long.json': File name too long" run "$model" "${quick[@]}" -o "$long" --summary "$long.json"
[ ! -e "$long" ] || fail "a refused run wrote $long"
[ -L dangling ] && [ "$(readlink dangling)" = nowhere ] || fail "the dangling link was changed"
[ ! -e nowhere ] || fail "a write followed the dangling link"

# new-plugin: its folder under /dev, or a planted name.
refused 2 "cannot write the plugin file '/dev/cc_hostile.c': it is under /dev" new-plugin cil cc_hostile /dev
refused 2 "cannot write the plugin file '/dev/shm/cc_hostile.c': it is under /dev" new-plugin cil cc_hostile /dev/shm
ln -s /dev/null cc_null.c
refused 2 "cannot write the plugin file './cc_null.c': it is a character device" new-plugin cil cc_null .
mkfifo cc_fifo.c
refused 2 "cannot write the plugin file './cc_fifo.c': it is a FIFO" new-plugin cil cc_fifo .
ln -s ../outside/planted.c cc_planted.c
refused 2 "cannot write the plugin file './cc_planted.c': a symbolic link to nothing" new-plugin cil cc_planted .
echo 'int mine;' >cc_mine.c
refused 2 "cc_mine.c already exists; not overwriting it" new-plugin cil cc_mine .
run_cc 0 new-plugin cil cc_fresh .
expect_in cc_fresh.c "cc_fresh"

# A symbolic link to a regular file elsewhere is written through; the link
# is kept, and no temporary is left on either side.
echo old >../outside/result.h5
echo old >../outside/result.json
ln -s ../outside/result.h5 via-link.h5
ln -s ../outside/result.json via-link.json
run_cc 0 run "$model" "${quick[@]}" -o via-link.h5 --summary via-link.json
[ -L via-link.h5 ] && [ "$(readlink via-link.h5)" = ../outside/result.h5 ] || fail "the output link was replaced"
[ -L via-link.json ] || fail "the summary link was replaced"
[ "$(head -c 4 ../outside/result.h5 | od -An -c | tr -d ' ')" = "211HDF" ] || fail "the link's target is not the HDF5 output"
expect_in ../outside/result.json '"cellclutch_version"'
[ "$(ls -A ../outside)" = "$(printf 'result.h5\nresult.json')" ] || fail "outside holds: $(ls -A ../outside)"
ls -A | grep -q '\.tmp$' && fail "temporary files left: $(ls -A)"

# A replaced file keeps its permissions: a private result stays private.
echo private >private.h5
chmod 600 private.h5
run_cc 0 run "$model" "${quick[@]}" -o private.h5
[ "$(stat -c %a private.h5)" = 600 ] || fail "private.h5 became mode $(stat -c %a private.h5)"

# Links planted at the names temporaries once had (OUT.tmp.PID, with the
# next few hundred process ids) redirect nothing: temporaries now have
# unpredictable names created with O_EXCL.
mkdir planted
echo victim >../outside/victim
cp ../outside/victim ../outside/victim.orig
first=$(sh -c 'echo $$')
for pid in $(seq "$first" $((first + 300))) ""; do
    ln -s ../../outside/victim "planted/out.h5.tmp${pid:+.$pid}"
    ln -s ../../outside/victim "planted/s.json.tmp${pid:+.$pid}"
done
ln -s ../../outside/victim planted/out.h5.XXXXXX.tmp
links=$(ls -A planted | wc -l)
run_cc 0 run "$model" "${quick[@]}" -o planted/out.h5 --summary planted/s.json
run_cc 0 sweep "$model" "${quick[@]}" -o planted/sweep.h5
cmp -s ../outside/victim ../outside/victim.orig || fail "a planted link redirected a write"
[ "$(find planted -type l | wc -l)" -eq "$links" ] || fail "planted links were removed or added"
[ "$(find planted -type f | sort | tr '\n' ' ')" = "planted/out.h5 planted/s.json planted/sweep.h5 " ] ||
    fail "planted holds: $(find planted -type f)"

# Colliding paths: one file written twice, or the model file overwritten.
cp "$model" m.yaml
echo older >x.h5
mkdir sub
ln x.h5 hard.h5
ln -s x.h5 soft.h5
ln m.yaml m-hard.yaml
ln -s m.yaml m-soft.yaml
same="is the same file as"
refused 2 "the output 'x.h5' $same the checkpoint 'x.h5'" run m.yaml "${quick[@]}" -o x.h5 --checkpoint-every 5 --checkpoint x.h5
refused 2 "the summary 'x.h5' $same the checkpoint 'x.h5'" run m.yaml "${quick[@]}" --no-output --summary x.h5 --checkpoint-every 5 --checkpoint x.h5
refused 2 "the output 'm.yaml' $same the model file 'm.yaml'" run m.yaml "${quick[@]}" -o m.yaml
refused 2 "the output './m.yaml' $same the model file 'm.yaml'" run m.yaml "${quick[@]}" -o ./m.yaml
refused 2 "the summary 'm-hard.yaml' $same the model file 'm.yaml'" run m.yaml "${quick[@]}" --no-output --summary m-hard.yaml
refused 2 "the checkpoint 'm-soft.yaml' $same the model file 'm.yaml'" run m.yaml "${quick[@]}" --no-output --checkpoint-every 5 --checkpoint m-soft.yaml
refused 2 "the output 'x.h5' $same the summary 'x.h5'" run m.yaml "${quick[@]}" -o x.h5 --summary x.h5
refused 2 "the output 'x.h5' $same the summary './x.h5'" run m.yaml "${quick[@]}" -o x.h5 --summary ./x.h5
refused 2 "the output 'x.h5' $same the summary 'sub/../x.h5'" run m.yaml "${quick[@]}" -o x.h5 --summary sub/../x.h5
refused 2 "the output 'x.h5' $same the summary 'hard.h5'" run m.yaml "${quick[@]}" -o x.h5 --summary hard.h5
refused 2 "the output 'soft.h5' $same the summary 'x.h5'" run m.yaml "${quick[@]}" -o soft.h5 --summary x.h5
refused 2 "the output 'new.h5' $same the summary 'sub/../new.h5'" run m.yaml "${quick[@]}" -o new.h5 --summary sub/../new.h5
# a model naming itself as its output.path
printf 'name: self\nrun: {steps: 10}\noutput: {path: self.yaml}\n' >self.yaml
refused 2 "the output 'self.yaml' $same the model file 'self.yaml'" run self.yaml -q
# the default checkpoint path (OUT.h5.ckpt) counts too
refused 2 "the summary 'new.h5.ckpt' $same the checkpoint 'new.h5.ckpt'" run m.yaml "${quick[@]}" -o new.h5 --summary new.h5.ckpt --checkpoint-every 5
refused 2 "the output 'm.yaml' $same the model file 'm.yaml'" sweep m.yaml "${quick[@]}" -o m.yaml
refused 2 "the summary 'sub/../m-hard.yaml' $same the model file 'm.yaml'" sweep m.yaml "${quick[@]}" --no-output --summary sub/../m-hard.yaml
refused 2 "the output 'x.h5' $same the summary './x.h5'" sweep m.yaml "${quick[@]}" -o x.h5 --summary ./x.h5
refused 2 "the output 'soft.h5' $same the summary 'hard.h5'" sweep m.yaml "${quick[@]}" -o soft.h5 --summary hard.h5
# a plugin file loaded by the run is an input too
so=$("$EXE" check "$model" | sed -n 's/^  division *none (\(.*\.so\))$/\1/p')
if [ -n "$so" ]; then
    cp "$so" cc-none.so
    plugin=(--set mechanisms.division.plugin=./cc-none.so)
    refused 2 "the output 'cc-none.so' $same the plugin file './cc-none.so'" run m.yaml "${quick[@]}" "${plugin[@]}" -o cc-none.so
    refused 2 "the summary 'sub/../cc-none.so' $same the plugin file './cc-none.so'" sweep m.yaml "${quick[@]}" "${plugin[@]}" --no-output --summary sub/../cc-none.so
    cmp -s cc-none.so "$so" || fail "the plugin file was changed"
else
    echo "note: the plugins are built in; no plugin file to protect"
fi
cmp -s m.yaml "$model" || fail "the model file was changed"
[ "$(cat x.h5)" = older ] || fail "x.h5 was changed"
echo "ok"
