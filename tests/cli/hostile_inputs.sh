# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile command lines and model files are bad input (exit 2) with a
# message that says what was expected, found before anything runs or is
# written: integer options out of their one range (junk, negative,
# overflow), a sweep too large to hold, a model name that is not a plain
# file name, bad bytes (at FILE:LINE:COL) and a model file over the limit.
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
model="$SRC/models/single_cell.yaml"

# nothing_written: the folder holds only what the test made.
nothing_written() {
    local extra keep=(-e out -e err) f
    for f in "$@"; do keep+=(-e "$f"); done
    extra=$(ls -A | grep -v -x -F "${keep[@]}")
    [ -z "$extra" ] || fail "a refused command wrote: $extra"
}

# Integer options: one range each, one message for every way to miss it.
option() {
    local opt=$1 value=$2 range=$3
    shift 3
    run_cc 2 run "$model" --set run.steps=10 -q -o o.h5 --summary o.json "$opt" "$value" "$@"
    expect_in "$TMP/err" "cellclutch: $opt $value: expected an integer in $range"
    nothing_written
}
for v in 1e12 1000000000000 1000000001 0 -1 +1 ' 1' 1x '' 99999999999999999999999; do
    option --samples "$v" "[1, 1000000000]"
done
for v in -1 18446744073709551616 0x10 1.5 abc; do
    option --seed "$v" "[0, 18446744073709551615]"
done
for v in -1 4097 2147483648 two; do
    option --threads "$v" "[0, 4096]"
done
for v in 0 -5 1000000000000001 1e3; do
    option --checkpoint-every "$v" "[1, 1000000000000000]"
done
# the model file has the same limit for run.samples
run_cc 2 check "$model" --set run.samples=1000000001
expect_in "$TMP/err" "'samples' = 1000000001 is out of range; expected in [1, 1000000000]"
# the largest values are taken
run_cc 0 run "$model" --set run.steps=10 -q --no-output --seed 18446744073709551615 --threads 4096
for v in 4/4 -1/4 0/0 0/4x 1/1000001 x/2 /2 0/; do
    run_cc 2 sweep "$model" --set run.steps=10 -q --no-output --shard "$v"
    expect_in "$TMP/err" "--shard $v: expected I/N with 0 <= I < N <= 1000000"
done

# A sweep of 10^7 points is refused before anything is allocated for its
# points (under a 1 GB address-space limit it would otherwise fail to
# allocate, not be refused), naming the sweep block and its size.
seq_list() { echo "[$(seq -s, 1 "$1")]"; }
{
    echo "name: huge"
    echo "sweep:"
    echo "  product:"
    echo "    params.k: $(seq_list 1000)"
    echo "    params.F_d: $(seq_list 1000)"
    echo "    run.seed: $(seq_list 10)"
} >huge.yaml
limit_v=1000000 # kB; a sanitizer build cannot start under it: no limit then
(ulimit -v "$limit_v"; exec "$EXE" --version) >/dev/null 2>&1 || limit_v=unlimited
(ulimit -v "$limit_v"; exec "$EXE" sweep huge.yaml -o huge.h5) >out 2>err
status=$?
[ "$status" -eq 2 ] || fail "a sweep of 10^7 points: exit $status, expected 2: $(cat err)"
expect_in err "huge.yaml:2:1: error: 'sweep' has more than 100000 points (1000 x 1000 x 10); expected at most 100000"
run_cc 0 run huge.yaml --set run.steps=10 -q --no-output # run ignores the sweep block
expect_in "$TMP/err" "the sweep: block (0 points) is ignored by run"
# a product past 2^64
{
    echo "sweep:"
    echo "  product:"
    for k in L0 v_f r_contr T_s F_hs l0 k_cc k K F_d T_div k_div N_back N_front K_prime F_CIL k_w; do
        echo "    params.$k: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]"
    done
    echo "    run.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]"
} >overflow.yaml
run_cc 2 sweep overflow.yaml --no-output
expect_in "$TMP/err" "overflow.yaml:1:1: error: 'sweep' has more than 100000 points (16 x 16 x 16 x 16 x 16"
# few points of a long model text: the copies each point keeps
{
    echo "sweep: {product: {run.seed: $(seq_list 5000)}}"
    head -c 1000000 /dev/zero | tr '\0' '#'
    echo
} >long.yaml
run_cc 2 sweep long.yaml --no-output
expect_in "$TMP/err" "long.yaml:1:1: error: 'sweep': its 5000 points would hold about 5.1 GB"
nothing_written huge.yaml overflow.yaml long.yaml

# A model name names the default output cellclutch-out/NAME.h5: a name
# that would leave that folder is refused at the name, nothing written.
mkdir -p deep/a/b
printf 'name: ../../x\nrun: {steps: 10}\n' >deep/a/b/escape.yaml
(cd deep/a/b && "$EXE" run escape.yaml -q) >out 2>err
[ $? -eq 2 ] || fail "name: ../../x was not refused: $(cat err)"
expect_in err "escape.yaml:1:7: error: 'name' is not a plain file name: it contains '/'"
[ -z "$(find deep -name '*.h5' -o -name cellclutch-out)" ] || fail "wrote $(find deep)"
run_cc 2 sweep "$model" --set 'name=../x' --no-output
expect_in "$TMP/err" "--set name=../x:1:12: error: 'name' is not a plain file name"
run_cc 2 run "$model" --set 'name=..'
expect_in "$TMP/err" "'name' is not a plain file name: it names a folder"
run_cc 2 run "$model" --set 'name="a\u001b[2Jb"'
expect_in "$TMP/err" "it contains a control character"
[ ! -e cellclutch-out ] || fail "a refused name created cellclutch-out/"

# Bad bytes are reported where they are.
printf 'name: ok\nrun:\n  st\0eps: 10\n' >nul.yaml
run_cc 2 run nul.yaml --no-output
expect_in "$TMP/err" "nul.yaml:3:5: error: a NUL byte (at offset 18); expected YAML text"
printf 'name: caf\xc3\xa9\nrun: {steps: 10} # \xc3\x28\n' >utf8.yaml
run_cc 2 check utf8.yaml
expect_in "$TMP/err" "utf8.yaml:2:21: error: cannot read the YAML text: invalid trailing UTF-8 octet"
printf 'name: ok\x7f\n' >del.yaml
run_cc 2 check del.yaml
expect_in "$TMP/err" "del.yaml:1:9: error: cannot read the YAML text: control characters are not allowed"

# The size limit is exact: 64 MiB is read, one byte more is refused.
limit=$((64 * 1024 * 1024))
{
    echo "name: big"
    head -c $((limit - 11)) /dev/zero | tr '\0' '#'
    echo
} >big.yaml
[ "$(stat -c %s big.yaml)" -eq "$limit" ] || fail "big.yaml is not $limit bytes"
run_cc 0 check big.yaml
printf '#' >>big.yaml
run_cc 2 check big.yaml
expect_in "$TMP/err" "big.yaml:3:1: error: the model file is larger than 67108864 bytes (64 MiB)"
rm -f big.yaml
echo "ok"
