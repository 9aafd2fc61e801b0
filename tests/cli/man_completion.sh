# SPDX-License-Identifier: GPL-3.0-or-later
# The man page and the bash completion come from the tables of the command
# line: the build writes build/cellclutch.1 and build/cellclutch.bash (what
# `cellclutch --man` and `--completion` print); the page renders and names
# every command and option; the script completes commands, options, kinds,
# plugin names and --set keys.
source "$(dirname "$0")/common.bash"
cd "$TMP"
BUILD=$(dirname "$EXE")

# ---- the man page ------------------------------------------------------------
"$EXE" --man >cellclutch.1 || fail "--man failed"
[ -f "$BUILD/cellclutch.1" ] || fail "the build did not generate $BUILD/cellclutch.1"
cmp -s cellclutch.1 "$BUILD/cellclutch.1" || fail "build/cellclutch.1 is not what --man prints"
expect_in cellclutch.1 ".TH CELLCLUTCH 1"
for c in run check sweep resume merge plugins new-plugin plugin-check plot analyze; do
    grep -qxF ".SS ${c//-/\\-}" cellclutch.1 || fail "the man page has no section for $c"
done
if command -v groff >/dev/null; then
    groff -man -Tutf8 -ww -z cellclutch.1 2>groff.err || fail "groff failed on the man page"
    [ -s groff.err ] && { cat groff.err >&2; fail "groff warns about the man page"; }
fi
if command -v man >/dev/null; then
    MANWIDTH=100 man -l cellclutch.1 2>man.err | col -b >man.txt || fail "man -l failed"
    grep -q "^ *--sampels" man.txt && fail "impossible"
    grep -q -- "--samples N" man.txt || fail "the rendered page lacks run's --samples N"
    grep -q -- "--static-speed V" man.txt || fail "the rendered page lacks analyze's --static-speed"
    grep -q "EXIT STATUS" man.txt || fail "the rendered page lacks EXIT STATUS"
    grep -q -- "-\\\\-" man.txt && fail "an escape shows in the rendered page"
else
    echo "note: man is not installed; the page was checked with groff only" >&2
fi

# ---- the completion script ---------------------------------------------------
"$EXE" --completion >completion.bash || fail "--completion failed"
[ -f "$BUILD/cellclutch.bash" ] || fail "the build did not generate $BUILD/cellclutch.bash"
cmp -s completion.bash "$BUILD/cellclutch.bash" || fail "build/cellclutch.bash is not what --completion prints"
bash -n completion.bash || fail "the completion script is not valid bash"

# complete WORD...: COMPREPLY for the line "cellclutch WORD..." with the
# cursor at the end of the last word, one word a line, sorted
complete_line() {
    bash -c '
        source "$1"; shift
        COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
        _cellclutch
        printf "%s\n" "${COMPREPLY[@]}" | sort' _ "$TMP/completion.bash" "$EXE" "$@"
}
want_word() { # want_word WORD FILE: FILE has the line WORD
    grep -qxF -- "$1" "$2" || { cat "$2" >&2; fail "completion lacks '$1'"; }
}

complete_line "ru" >c.txt
want_word run c.txt
[ "$(wc -l <c.txt)" -eq 1 ] || fail "'ru' completes to more than run: $(cat c.txt)"
complete_line "" >c.txt
for c in run check sweep resume merge plugins new-plugin plugin-check plot analyze help; do
    want_word "$c" c.txt
done
grep -q "__complete" c.txt && fail "the internal command is offered"

complete_line run --sa >c.txt
want_word --samples c.txt
complete_line analyze x.h5 --st >c.txt
want_word --stalled c.txt
want_word --static-speed c.txt
complete_line analyze x.h5 --what "" >c.txt
for k in speed com traction-profile release-wave domains tension-profile division-wave ring; do
    want_word "$k" c.txt
done
complete_line plugins "" >c.txt
for k in speed_load cil division boundary substrate; do want_word "$k" c.txt; done

# --set keys: the mechanisms' keys of the default model, and its plugins' parameters
complete_line run --set mech >c.txt
want_word mechanisms.speed_load.plugin c.txt
want_word mechanisms.cil.plugin c.txt
want_word mechanisms.boundary.plugin c.txt
grep -qv "^mechanisms\." c.txt && fail "--set mech offers other keys: $(cat c.txt)"
complete_line run --set params.T >c.txt
want_word params.T_s c.txt
# the keys of the model on the line: hill's parameters once it is chosen
cat >hill.yaml <<'YAML'
name: hill
mechanisms:
  speed_load: {plugin: hill}
YAML
complete_line run hill.yaml --set mechanisms.speed_load. >c.txt
want_word mechanisms.speed_load.plugin c.txt
"$EXE" plugins speed_load | awk '/^  hill /{h=1;next} /^  [a-z]/{h=0} h && $1 !~ /^from$/ {print $1}' | head -1 >hill_param.txt
p=$(cat hill_param.txt)
[ -n "$p" ] && want_word "mechanisms.speed_load.$p" c.txt
# plugin names after mechanisms.KIND.plugin=
complete_line run --set mechanisms.cil.plugin=re >c.txt
want_word mechanisms.cil.plugin=relocate c.txt
# and with '=' split off as its own word (bash's COMP_WORDBREAKS)
complete_line run --set mechanisms.cil.plugin = no >c.txt
want_word none c.txt
echo "ok"
