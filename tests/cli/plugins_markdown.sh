#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# plugins/README.md is the output of `cellclutch plugins --markdown`, committed;
# this fails when a plugin's schema changed and the page was not regenerated.
# Usage: bash plugins_markdown.sh PATH_TO_cellclutch SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
generated=$(mktemp)
trap 'rm -f "$generated"' EXIT
# only the shipped plugins: nothing from the caller's plugin path
env -u CELLCLUTCH_PLUGIN_PATH "$exe" plugins --markdown >"$generated"
if ! diff -u "$src/plugins/README.md" "$generated"; then
    echo "plugins/README.md is out of date; regenerate it from the top of the repository with" >&2
    echo "  ./build/cellclutch plugins --markdown > plugins/README.md" >&2
    exit 1
fi
grep -q '^### `hill`$' "$generated"
grep -q '^### `stiffness_step`$' "$generated"
echo "plugins/README.md matches the generated reference"
