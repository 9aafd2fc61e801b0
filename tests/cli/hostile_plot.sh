# SPDX-License-Identifier: GPL-3.0-or-later
# `plot` on hostile files: HDF5 outputs holding values that are not finite
# (edited with h5py), extreme but finite data, hostile chart CSV files, and
# outputs that are devices, FIFOs, folders or the input itself. Every case
# ends (guarded by `timeout 60`) with exit 0, or 2 and a message naming the
# file; a failed plot leaves an existing picture byte-identical and no
# temporary beside it.
# usage: bash hostile_plot.sh PATH_TO_cellclutch SOURCE_DIR
set -eu
. "$(dirname "$0")/common.bash"
exe=$EXE
src=$SRC
dir=$TMP

# run WANT_STATUS WHAT_THE_MESSAGE_SAYS COMMAND...: the status (never a
# timeout or a signal) and, when WHAT_THE_MESSAGE_SAYS is not empty, stderr
# holding it
run() {
    local want=$1 says=$2
    shift 2
    set +e
    timeout 60 "$@" >"$dir/out" 2>"$dir/err"
    local rc=$?
    set -e
    [ $rc -ne 124 ] || fail "$*: did not finish within 60 s"
    [ $rc -eq "$want" ] || fail "$*: exit $rc, want $want ($(cat "$dir/err"))"
    [ -z "$says" ] || grep -q -- "$says" "$dir/err" || fail "$*: message '$(cat "$dir/err")' lacks '$says'"
}
is_png() { head -c 4 "$1" | od -An -c | grep -q 'P   N   G' || fail "$1: not a PNG"; }
no_temporaries() {
    ! ls "$dir" | grep -q '\.tmp$' || fail "a temporary was left: $(ls "$dir")"
}

need_h5py
py=$PY

"$exe" run "$src/models/fig4bc_release.yaml" --set run.steps=300 --set cells.count=6 \
    --samples 2 -o "$dir/wave.h5" --quiet

# edit DATASET INDEX VALUE COPY: a copy of wave.h5 with one value changed
edit() {
    cp "$dir/wave.h5" "$dir/$4"
    "$py" - "$dir/$4" "$1" "$2" "$3" <<'EOF'
import sys
import h5py
with h5py.File(sys.argv[1], "r+") as f:
    d = f["samples/000000/" + sys.argv[2]]
    d[int(sys.argv[3])] = float(sys.argv[4])
EOF
}

# --- values that are not finite: refused (exit 2) naming file and dataset ---
edit cells/x 3 inf inf_x.h5
edit frames/time 0 -inf neg_time.h5
edit cells/tension 5 nan nan_tension.h5
edit cells/half_length 2 -inf inf_half.h5
for kind in polarity half-length tension traction spring-tension com; do
    run 2 "inf_x.h5" "$exe" plot "$dir/inf_x.h5" --what "$kind" -o "$dir/p.png"
    grep -Eq 'cells/x|/x\b' "$dir/err" || fail "inf_x $kind: no dataset named: $(cat "$dir/err")"
    run 2 "neg_time.h5" "$exe" plot "$dir/neg_time.h5" --what "$kind" -o "$dir/p.png"
    grep -q 'time' "$dir/err" || fail "neg_time $kind: no dataset named: $(cat "$dir/err")"
    # the centre of mass does not use the half-lengths
    [ $kind = com ] || run 2 "cells/half_length" "$exe" plot "$dir/inf_half.h5" --what "$kind" -o "$dir/p.png"
done
run 2 "cells/tension" "$exe" plot "$dir/nan_tension.h5" --what tension -o "$dir/p.png"
[ ! -e "$dir/p.png" ] || fail "a refused plot left a picture"
no_temporaries

# --- extreme but finite data: drawn ---
edit cells/x 3 1.7e308 huge_x.h5
edit cells/x 4 -1.7e308 huge_x2.h5
"$py" - "$dir/huge_x.h5" <<'EOF'
import sys
import h5py
with h5py.File(sys.argv[1], "r+") as f:
    f["samples/000000/cells/x"][4] = -1.7e308
    f["samples/000000/cells/tension"][:] = 4.9e-324
EOF
cp "$dir/wave.h5" "$dir/flat.h5"
"$py" - "$dir/flat.h5" <<'EOF'
import sys
import h5py
with h5py.File(sys.argv[1], "r+") as f:
    for k in ("000000", "000001"):
        g = f["samples/" + k]
        g["cells/x"][:] = 5e11
        g["cells/half_length"][:] = 0
        g["cells/tension"][:] = 1e17
        g["cells/traction"][:] = 0
EOF
# positions beyond what any cluster reaches (|x| > 1e12 um) are refused by
# the reader; the largest it takes are drawn
for file in huge_x huge_x2; do
    run 2 "a finite position within 1e12 um" "$exe" plot "$dir/$file.h5" --what polarity \
        -o "$dir/$file.png"
done
edit cells/x 3 9.9e11 far_x.h5
edit cells/x 4 -9.9e11 far_x2.h5
for file in far_x far_x2 flat; do
    for kind in polarity half-length tension traction spring-tension com traction-profile \
        tension-profile; do
        run 0 "" "$exe" plot "$dir/$file.h5" --what "$kind" -o "$dir/$file-$kind.png"
        is_png "$dir/$file-$kind.png"
    done
done

# --- hostile chart CSV files ---
csv() { printf "$1" >"$dir/c.csv"; }
csv 'series,x,y,yerr\na,1,1e17,nan\na,2,100000000000000016,nan\n'
for kind in scatter errorbar histogram; do
    run 0 "" "$exe" plot "$dir/c.csv" --what $kind -o "$dir/c.png"
    is_png "$dir/c.png"
done
csv 'series,x,y,yerr\na,3,3,0\na,3,3,0\n'
run 0 "" "$exe" plot "$dir/c.csv" --what histogram -o "$dir/c.png"
csv 'series,x,y,yerr\na,-1.7e308,1.7e308,1e308\nb,1.7e308,-1.7e308,NaN\nc,4.9e-324,1e-400,nan\n'
for kind in scatter errorbar histogram; do
    run 0 "" "$exe" plot "$dir/c.csv" --what $kind -o "$dir/c.png"
done
csv 'series,x,y,yerr\n"a, ""quoted""",1,2,NAN\na,"2",3,nan\r\n'
run 0 "" "$exe" plot "$dir/c.csv" --what errorbar -o "$dir/c.png"
csv 'series,x,y,yerr\na,1,2,3\0\n'
run 2 "c.csv:2: a NUL byte" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
csv 'series,x,y,yerr\n\377,1,2,3\n'
run 2 "c.csv:2: byte 1 (0xff) is not UTF-8" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
csv 'series,x,y,yerr\na,1,2\n'
run 2 "c.csv:2: expected 'series,x,y,yerr'" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
csv 'series,x,y,yerr\na,1,two,3\n'
run 2 "c.csv:2: 'two' is not a number" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
for v in inf INF -Infinity iNfInItY; do
    csv "series,x,y,yerr\na,1,$v,0\n"
    run 2 "c.csv:2: '$v' is not finite (column y" "$exe" plot "$dir/c.csv" --what errorbar -o "$dir/c.png"
done
csv 'series,x,y,yerr\na,1e400,1,0\n'
run 2 "c.csv:2: '1e400' is beyond the range of a double" "$exe" plot "$dir/c.csv" --what histogram -o "$dir/c.png"
: >"$dir/c.csv"
run 2 "c.csv: no header" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
csv 'series,x,y,yerr\n'
run 2 "c.csv: no data rows" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
"$py" -c "print('series,x,y,yerr'); print('a' * 100000 + ',1,2,3')" >"$dir/c.csv"
run 2 "c.csv:2: line longer than" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c.png"
"$py" -c "
print('series,x,y,yerr')
for i in range(1000000):
    print(f'a,{i},{i % 7},nan')" >"$dir/c.csv"
run 2 "c.csv:4098: more than 4096 points" "$exe" plot "$dir/c.csv" --what histogram -o "$dir/c.png"
"$py" -c "
import random
random.seed(7)
open('$dir/c.csv', 'wb').write(b'series,x,y,yerr\n' + bytes(random.randrange(256) for _ in range(65536)))"
run 2 "c.csv:" "$exe" plot "$dir/c.csv" --what histogram -o "$dir/c.png"

# --- a failed plot keeps the existing picture byte-identical ---
"$exe" plot "$dir/wave.h5" --what tension -o "$dir/keep.png" >/dev/null
cp "$dir/keep.png" "$dir/keep.ref"
run 2 "inf_x.h5" "$exe" plot "$dir/inf_x.h5" --what tension -o "$dir/keep.png"
cmp -s "$dir/keep.png" "$dir/keep.ref" || fail "a refused plot changed the picture"
csv 'series,x,y,yerr\na,1,inf,0\n'
run 2 "" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/keep.png"
cmp -s "$dir/keep.png" "$dir/keep.ref" || fail "a refused chart changed the picture"
for ext in png svg pdf; do
    "$exe" plot "$dir/wave.h5" --what tension -o "$dir/keep.$ext" >/dev/null
    cp "$dir/keep.$ext" "$dir/keep.ref"
    # a write that fails: the file-size limit (1 KiB) is below any picture
    set +e
    (ulimit -f 1 && timeout 60 "$exe" plot "$dir/wave.h5" --what traction -o "$dir/keep.$ext") \
        >/dev/null 2>"$dir/err"
    rc=$?
    set -e
    [ $rc -eq 1 ] || fail "write beyond the size limit ($ext): exit $rc, want 1"
    grep -q "cannot write the picture" "$dir/err" || fail "size limit ($ext): $(cat "$dir/err")"
    cmp -s "$dir/keep.$ext" "$dir/keep.ref" || fail "a failed write changed keep.$ext"
done
no_temporaries

# --- outputs that cannot be pictures: exit 2, nothing written ---
run 2 "/dev/null.: it is a character device" "$exe" plot "$dir/wave.h5" --what tension -o /dev/null
run 2 "/dev" "$exe" plot "$dir/wave.h5" --what tension -o /dev/null.png
ln -s /dev/null "$dir/null.png"
run 2 "character device" "$exe" plot "$dir/wave.h5" --what tension -o "$dir/null.png"
mkfifo "$dir/fifo.png"
run 2 "FIFO" "$exe" plot "$dir/wave.h5" --what tension -o "$dir/fifo.png"
mkdir "$dir/folder.png"
run 2 "folder" "$exe" plot "$dir/wave.h5" --what tension -o "$dir/folder.png"
run 2 "folder" "$exe" plot "$dir/wave.h5" --what tension -o "$dir/no-such/x.png"
# the input itself, by its name, another name or a link
run 2 "is the same file as the input" "$exe" plot "$dir/wave.h5" --what tension -o "$dir/wave.h5"
cp "$dir/wave.h5" "$dir/in.png"
cp "$dir/in.png" "$dir/in.ref"
run 2 "in.png" "$exe" plot "$dir/in.png" --what tension -o "$dir/in.png"
run 2 "in.png" "$exe" plot "$dir/in.png" --what tension -o "$dir/./in.png"
ln -s "$dir/in.png" "$dir/link.png"
run 2 "link.png" "$exe" plot "$dir/in.png" --what tension -o "$dir/link.png"
ln "$dir/in.png" "$dir/hard.png"
run 2 "hard.png" "$exe" plot "$dir/in.png" --what tension -o "$dir/hard.png"
cmp -s "$dir/in.png" "$dir/in.ref" || fail "the input was changed"
cp "$dir/c.csv" "$dir/c.ref"
ln -s "$dir/c.csv" "$dir/c-link.png"
printf 'series,x,y,yerr\na,1,2,3\n' >"$dir/c.csv"
cp "$dir/c.csv" "$dir/c.ref"
run 2 "c-link.png" "$exe" plot "$dir/c.csv" --what scatter -o "$dir/c-link.png"
cmp -s "$dir/c.csv" "$dir/c.ref" || fail "the chart file was changed"
# inputs that are not files: refused before anything opens them (a FIFO
# would wait for a writer)
mkfifo "$dir/in-fifo.csv" "$dir/in-fifo.h5"
run 2 "in-fifo.csv: not a regular file" "$exe" plot "$dir/in-fifo.csv" --what scatter -o "$dir/f.png"
run 2 "in-fifo.h5: not a regular file" "$exe" plot "$dir/in-fifo.h5" --what tension -o "$dir/f.png"
mkdir "$dir/in-folder.csv"
run 2 "not a regular file" "$exe" plot "$dir/in-folder.csv" --what scatter -o "$dir/f.png"
ln -s /dev/zero "$dir/zero.csv"
run 2 "zero.csv: not a regular file" "$exe" plot "$dir/zero.csv" --what histogram -o "$dir/f.png"
run 2 "cannot open" "$exe" plot "$dir/missing.csv" --what scatter -o "$dir/f.png"
printf 'not HDF5' >"$dir/text.h5"
run 2 "text.h5" "$exe" plot "$dir/text.h5" --what tension -o "$dir/f.png"
[ ! -e "$dir/f.png" ] || fail "a refused input left a picture"
no_temporaries
echo ok
