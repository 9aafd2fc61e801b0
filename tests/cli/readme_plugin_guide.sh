#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's "Writing a plugin" section must work as written: run its
# ```sh blocks, in order, in a scratch folder standing in for the top of the
# repository (with `build` pointing at this build and `models` at the
# sources).
# Usage: bash readme_plugin_guide.sh PATH_TO_cellclutch SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
build=$(cd "$(dirname "$exe")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

awk '
    /^## / { in_section = ($0 == "## Writing a plugin") }
    in_section && /^```sh$/ { in_block = 1; next }
    in_section && in_block && /^```$/ { in_block = 0; print ""; next }
    in_section && in_block { print }
' "$src/README.md" >"$tmp/guide.sh"
test -s "$tmp/guide.sh" || { echo "no sh blocks under '## Writing a plugin' in README.md" >&2; exit 1; }
grep -q "new-plugin" "$tmp/guide.sh"
grep -q "plugin-check" "$tmp/guide.sh"

mkdir "$tmp/top"
ln -s "$build" "$tmp/top/build"
ln -s "$src/models" "$tmp/top/models"
(
    cd "$tmp/top"
    unset CELLCLUTCH_PLUGIN_PATH
    bash -euo pipefail "$tmp/guide.sh"
) >"$tmp/out" 2>&1 || { cat "$tmp/out"; echo "FAIL: a command of README 'Writing a plugin' failed" >&2; exit 1; }
cat "$tmp/out"
grep -q "^PASS: speed_load/my_hill (./my_hill.so): all 8 checks passed$" "$tmp/out" ||
    { echo "FAIL: plugin-check output differs from the README's" >&2; exit 1; }
grep -q "(1.0 + 4.0 \* T / self->T_s)" "$tmp/top/my_plugins/my_hill.c" ||
    { echo "FAIL: the README's edit of my_hill.c no longer matches the starting file" >&2; exit 1; }
grep -q "my_model: 1 sample" "$tmp/out" || { echo "FAIL: the model-file run did not run" >&2; exit 1; }
echo "README 'Writing a plugin' runs as written"
