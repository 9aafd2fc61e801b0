#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The host never names a plugin: no string literal of a C file of core/ (any room)
# is the name of a shipped plugin (plugins/KIND/NAME.c), or spells one as
# `plugin: NAME`. The one place default plugin names live is the table of
# kinds, core/engine/plugin_kinds.c, which this test skips. A few literals are the
# same words in their ordinary sense; each is listed below with its reason.
# Usage: host_names_no_plugin.sh CELLCLUTCH SOURCE_DIR
set -uo pipefail
src=${2:?source folder}
cd "$src" || exit 2

names=$(ls plugins/*/*.c | xargs -n1 basename | sed 's/\.c$//' | sort -u)
[ -n "$names" ] || { echo "FAIL: no plugins found under plugins/" >&2; exit 1; }

# FILE|LITERAL|why it is not a plugin's name
allowed=(
  'core/model/model.c|"none"|the observables value `none` (no observables)'
  'core/model/model_schema.c|"none"|the output.compression value `none` (no filters)'
  'core/cli/plugin_conformance.c|"none"|the text of an empty list of keys'
  'core/model/plugin_registry.c|"none"|the text of an empty list of plugins or folders'
  'core/analysis/observables.c|"ring"|the name of an analysis (analyze --what ring), not of a plugin'
)

fail=0
allow=$(printf '%s\n' "${allowed[@]}" | cut -d'|' -f1,2)
# FILE|LINE|LITERAL for every string literal outside comment lines
literals=$(awk '
  FNR == 1 { in_comment = 0 }
  {
    line = $0
    if (in_comment) { if (index(line, "*/")) in_comment = 0; next }
    if (line ~ /^[ \t]*(\/\*|\*|\/\/)/) { if (line ~ /^[ \t]*\/\*/ && !index(line, "*/")) in_comment = 1; next }
    while (match(line, /"([^"\\]|\\.)*"/)) {
      print FILENAME "|" FNR "|" substr(line, RSTART, RLENGTH)
      line = substr(line, RSTART + RLENGTH)
    }
  }' $(find core -name '*.[ch]' | sort | grep -v '^core/engine/plugin_kinds.c$'))
while IFS='|' read -r f line lit; do
  for n in $names; do
    if [ "$lit" = "\"$n\"" ] || [[ "$lit" =~ plugin:\ $n([^a-z0-9_]|$) ]]; then
      if ! grep -qxF "$f|$lit" <<<"$allow"; then
        echo "FAIL: $f:$line names the $n plugin in $lit; take it from the plugin (its ops or schema) or from the table of kinds (core/engine/plugin_kinds.c)" >&2
        fail=1
      fi
    fi
  done
done <<<"$literals"

# The test itself must see a violation: the table of kinds holds each
# kind's default plugin.
grep -q '"linear_clutch"' core/engine/plugin_kinds.c || { echo "FAIL: core/engine/plugin_kinds.c holds no default plugin name (is the scan still right?)" >&2; fail=1; }
[ $fail = 0 ] && echo "host_names_no_plugin: ok"
exit $fail
