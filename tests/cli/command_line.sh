# SPDX-License-Identifier: GPL-3.0-or-later
# The command-line layer: every command's --help and `help COMMAND` (exit 0,
# on stdout, naming each option of its table), did-you-mean for commands and
# options, and exit 2 for every bad input, a missing input file included.
source "$(dirname "$0")/common.bash"
cd "$TMP"

commands="run check sweep resume merge plugins new-plugin plugin-check plot analyze"

# Each command's options, as its help must name them.
options_of() {
    case $1 in
    run) echo "--set --seed --samples --threads --output --no-output --summary --check-invariants --checkpoint-every --checkpoint --quiet" ;;
    check) echo "--set --list-keys --quiet" ;;
    sweep) echo "--set --seed --samples --threads --output --no-output --summary --shard --quiet" ;;
    resume) echo "--output --no-output --summary --no-summary --quiet" ;;
    merge) echo "--summary --quiet" ;;
    plugins) echo "--markdown" ;;
    new-plugin) echo "" ;;
    plugin-check) echo "--set" ;;
    plot) echo "--what --sample --output" ;;
    analyze) echo "--what --json --incomplete --transient --times --cells --v1 --t-cycle --stalled --static-speed" ;;
    esac
}

for c in $commands; do
    run_cc 0 "$c" --help
    [ -s "$TMP/err" ] && fail "$c --help wrote to stderr: $(cat "$TMP/err")"
    expect_in "$TMP/out" "usage: cellclutch $c "
    expect_in "$TMP/out" "-h, --help"
    for o in $(options_of "$c"); do
        grep -qE -- "(^|[ ,])$o( |\$)" "$TMP/out" || fail "$c --help does not name $o"
    done
    cp "$TMP/out" "$TMP/help1"
    run_cc 0 "$c" -h
    cmp -s "$TMP/out" "$TMP/help1" || fail "$c -h differs from $c --help"
    run_cc 0 help "$c"
    cmp -s "$TMP/out" "$TMP/help1" || fail "help $c differs from $c --help"
    # the global help lists the command
    "$EXE" --help | grep -q "^  $c " || fail "--help does not list $c"
done
# --help wins wherever it stands, and runs nothing
run_cc 0 run "$SRC/models/single_cell.yaml" --samples 3 --help
[ ! -e cellclutch-out ] || fail "run --help ran the model"
run_cc 0 help
expect_in "$TMP/out" "commands:"

# Did you mean: commands, options, kinds.
run_cc 2 rnu
expect_in "$TMP/err" "cellclutch: unknown command 'rnu'; did you mean 'run'?"
run_cc 2 help plto
expect_in "$TMP/err" "unknown command 'plto'; did you mean 'plot'?"
run_cc 2 run --sampels 3
expect_in "$TMP/err" "cellclutch run: unknown option '--sampels'; did you mean '--samples'?"
run_cc 2 analyze x.h5 --what speed --jsno
expect_in "$TMP/err" "cellclutch analyze: unknown option '--jsno'; did you mean '--json'?"
run_cc 2 resume x.ckpt --no-sumary
expect_in "$TMP/err" "did you mean '--no-summary'?"
run_cc 2 --hepl
expect_in "$TMP/err" "unknown option '--hepl'; did you mean '--help'?"
run_cc 2 run --zzzzzzzz
expect_in "$TMP/err" "cellclutch run: unknown option '--zzzzzzzz' (see cellclutch run --help)"
grep -q "did you mean" "$TMP/err" && fail "a suggestion for a word like no option"
run_cc 2 plugins cli
expect_in "$TMP/err" "unknown kind 'cli'; did you mean 'cil'?"
run_cc 2 run --quiet=yes
expect_in "$TMP/err" "--quiet takes no value"
run_cc 2 run --s 3
expect_in "$TMP/err" "option '--s' is ambiguous"
run_cc 2 check --set
expect_in "$TMP/err" "cellclutch check: --set needs a value (KEY=VALUE)"
# an option of another command is unknown here
run_cc 2 check "$SRC/models/single_cell.yaml" --samples 3
expect_in "$TMP/err" "cellclutch check: unknown option '--samples'"
# a long option and its value may be one word; options may follow operands
run_cc 0 check --set=run.steps=10 "$SRC/models/single_cell.yaml" -q
[ -s "$TMP/out" ] && fail "check -q printed: $(cat "$TMP/out")"
# ... whatever POSIXLY_CORRECT says
POSIXLY_CORRECT=1 run_cc 0 check "$SRC/models/single_cell.yaml" --set run.steps=10 -q
# after "--" a word starting with '-' is a file
run_cc 2 check -- -no-such.yaml
expect_in "$TMP/err" "-no-such.yaml"

# A missing input file of any kind is bad input (2).
run_cc 2 run no-such.yaml
run_cc 2 check no-such.yaml
run_cc 2 sweep no-such.yaml
run_cc 2 resume no-such.ckpt
run_cc 2 merge out.h5 no-such.h5
run_cc 2 plot no-such.h5 --what com
run_cc 2 plot no-such.csv --what scatter
run_cc 2 analyze no-such.h5 --what speed
run_cc 2 plugin-check no-such.so
[ -e out.h5 ] && fail "merge of a missing shard wrote out.h5"

# Missing operands.
run_cc 2 merge
expect_in "$TMP/err" "(see cellclutch merge --help)"
run_cc 2 new-plugin cil
expect_in "$TMP/err" "expected KIND NAME [DIR]"
echo "ok"
