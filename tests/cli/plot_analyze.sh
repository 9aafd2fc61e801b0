# SPDX-License-Identifier: GPL-3.0-or-later
# `plot` and `analyze` from the command line on a short run: default picture
# name beside the HDF5 file, -o with each format, every analysis in table
# and JSON form, and exit status 2 on bad input.
# usage: bash plot_analyze.sh PATH_TO_cellclutch SOURCE_DIR
set -eu
exe=$1
src=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/cc-plot-XXXXXX")
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$exe" run "$src/models/single_cell.yaml" --set run.steps=1500 --samples 2 -o "$dir/one.h5" --quiet
"$exe" run "$src/models/fig4bc_release.yaml" --set run.steps=2600 --set cells.count=10 \
    -o "$dir/wave.h5" --quiet

for kind in polarity half-length tension traction spring-tension com; do
    "$exe" plot "$dir/wave.h5" --what "$kind" >/dev/null || fail "plot $kind"
    [ -s "$dir/wave-$kind.png" ] || fail "no $dir/wave-$kind.png"
    head -c 4 "$dir/wave-$kind.png" | od -An -c | grep -q 'P   N   G' || fail "$kind: not PNG"
done
"$exe" plot "$dir/one.h5" --what com -o "$dir/com.svg" >/dev/null
head -c 5 "$dir/com.svg" | grep -q '<?xml' || fail "com.svg"
"$exe" plot "$dir/one.h5" --what tension --sample 1 -o "$dir/t.pdf" >/dev/null
head -c 5 "$dir/t.pdf" | grep -q '%PDF-' || fail "t.pdf"
"$exe" plot "$dir/one.h5" --what tension --sample 1 | grep -q "one-tension-s1.png" || fail "-s1 name"

"$exe" analyze "$dir/one.h5" --what speed | grep -q "v1 (um/min)" || fail "speed table"
"$exe" analyze "$dir/one.h5" --what speed --json | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["n_samples"] == 2 and d["v1"]["n"] == 2 and d["v1"]["mean"] > 0, d
assert d["t_cycle"]["mean"] > 0, d
' || fail "speed json"
for kind in com traction-profile domains tension-profile division-wave; do
    "$exe" analyze "$dir/wave.h5" --what "$kind" >/dev/null || fail "analyze $kind"
    "$exe" analyze "$dir/wave.h5" --what "$kind" --json | python3 -c 'import json,sys; json.load(sys.stdin)' \
        || fail "analyze $kind --json"
done
"$exe" analyze "$dir/wave.h5" --what release-wave --v1 8 --json | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert abs(d["release_time"] - 20.0) < 1e-9, d
assert d["speed"]["mean"] > 0 and d["better_theory"] > 0, d
' || fail "release-wave json"

for kind in traction-profile tension-profile; do
    "$exe" plot "$dir/wave.h5" --what "$kind" >/dev/null || fail "plot $kind"
    head -c 4 "$dir/wave-$kind.png" | od -An -c | grep -q 'P   N   G' || fail "$kind: not PNG"
done
printf '# title: t\n# diagonal: yes\nseries,x,y,yerr\na,1,1.1,0.1\nb,2,1.9,nan\n' >"$dir/c.csv"
for kind in scatter errorbar histogram; do
    "$exe" plot "$dir/c.csv" --what "$kind" -o "$dir/c-$kind.png" >/dev/null || fail "chart $kind"
    head -c 4 "$dir/c-$kind.png" | od -An -c | grep -q 'P   N   G' || fail "chart $kind: not PNG"
done
"$exe" plot "$dir/c.csv" --what scatter | grep -q "c.png" || fail "chart default name"

# want2 WHAT_THE_MESSAGE_SAYS COMMAND...: exit status 2 and a message on stderr
want2() {
    local says=$1
    shift
    set +e
    "$@" >/dev/null 2>"$dir/err"
    local rc=$?
    set -e
    [ $rc -eq 2 ] || fail "$*: exit $rc, want 2"
    grep -q -- "$says" "$dir/err" || fail "$*: message '$(cat "$dir/err")' lacks '$says'"
}
printf 'series,x,y\n1,2,3\n' >"$dir/bad.csv"
want2 "header 'series,x,y,yerr'" "$exe" plot "$dir/bad.csv" --what scatter
printf 'series,x,y,yerr\na,1,two,0\n' >"$dir/bad.csv"
want2 "bad.csv:2: 'two' is not a number" "$exe" plot "$dir/bad.csv" --what histogram
[ ! -e "$dir/bad.png" ] || fail "a bad chart left a picture"
want2 "draws a chart CSV file" "$exe" plot "$dir/one.h5" --what scatter
want2 "not the CSV file" "$exe" plot "$dir/c.csv" --what tension-profile
want2 "does not apply to a chart" "$exe" plot "$dir/c.csv" --what scatter --sample 1
want2 "unknown --what 'pie'" "$exe" plot "$dir/c.csv" --what pie
want2 "--v1 needs a number > 0" "$exe" analyze "$dir/wave.h5" --what release-wave --v1 -3
want2 "--t-cycle needs a number > 0" "$exe" analyze "$dir/wave.h5" --what division-wave --t-cycle 0
want2 "--transient needs a number >= 0" "$exe" analyze "$dir/one.h5" --what speed --transient -1
want2 "--v1 needs a number, got 'fast'" "$exe" analyze "$dir/wave.h5" --what release-wave --v1 fast
want2 "--cells needs a whole number" "$exe" analyze "$dir/wave.h5" --what tension-profile --cells 0

set +e
"$exe" plot "$dir/one.h5" --what velocity 2>/dev/null; [ $? -eq 2 ] || fail "unknown kind: want 2"
"$exe" plot "$dir/one.h5" --what tension -o "$dir/x.gif" 2>/dev/null; [ $? -eq 2 ] || fail "gif: want 2"
"$exe" plot "$dir/one.h5" --what tension --sample 5 2>/dev/null; [ $? -eq 2 ] || fail "sample: want 2"
"$exe" analyze "$dir/one.h5" 2>/dev/null; [ $? -eq 2 ] || fail "no --what: want 2"
"$exe" analyze "$dir/none.h5" --what speed 2>/dev/null; [ $? -eq 2 ] || fail "missing file: want 2 (bad input)"
"$exe" plot "$dir/none.h5" --what com 2>/dev/null; [ $? -eq 2 ] || fail "plot of a missing file: want 2 (bad input)"
"$exe" analyze "$dir/one.h5" --what release-wave 2>/dev/null; [ $? -eq 2 ] || fail "no release: want 2"
echo ok
