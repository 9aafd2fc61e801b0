#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A plugin author's path, end to end, against an installed cellclutch only:
# `cmake --install` to a temporary prefix; `new-plugin` for every kind; build
# each with the README's one-line command and pkg-config (and with strict
# warnings); load one by name through CELLCLUTCH_PLUGIN_PATH and by path from
# a model file; `plugin-check` passes it and fails a broken one with a clear
# message; `find_package(cellclutch)` + cellclutch_add_plugin builds one too.
# Usage: bash plugin_install.sh PATH_TO_cellclutch SOURCE_DIR   (cwd: build/tests)
set -euo pipefail
exe=$1
src=$2
build=$(cd "$(dirname "$exe")" && pwd)
test -f "$build/CMakeCache.txt" || { echo "no CMakeCache.txt beside $exe" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
work=$tmp/work
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# ---- the install ----------------------------------------------------------
cmake --install "$build" --prefix "$prefix" >/dev/null
cc_exe=$prefix/bin/cellclutch
test -x "$cc_exe" || fail "no $cc_exe"
test -f "$prefix/include/cellclutch/cellclutch.h" || fail "headers not installed"
pc=$(find "$prefix" -name cellclutch.pc)
test -n "$pc" || fail "cellclutch.pc not installed"
export PKG_CONFIG_PATH=$(dirname "$pc")
unset CELLCLUTCH_PLUGIN_PATH
plugindir=$(pkg-config --variable=plugindir cellclutch)
test -f "$plugindir/speed_load/hill.so" || fail "plugindir $plugindir has no speed_load/hill.so"
case $(pkg-config --cflags cellclutch) in
*"$prefix"*) ;;
*) fail "pkg-config --cflags does not point into $prefix" ;;
esac
# the installed executable finds the installed plugins, not the build tree's
"$cc_exe" plugins speed_load >"$tmp/list"
grep -q "hill" "$tmp/list" || fail "installed cellclutch does not list hill"
grep "from " "$tmp/list" | grep -v -q "$prefix" && fail "installed cellclutch loads plugins from outside $prefix"
grep -q "$build" "$tmp/list" && fail "installed cellclutch searches the build tree"

# ---- new-plugin for every kind, built against the install -----------------
for kind in speed_load cil division boundary substrate; do
    name=my_$kind
    "$cc_exe" new-plugin "$kind" "$name" "$work" >"$tmp/new.out"
    grep -qF "cc -shared -fPIC \$(pkg-config --cflags cellclutch) $name.c -o $name.so" "$tmp/new.out" ||
        fail "new-plugin $kind did not print the compile command"
    grep -q "CELLCLUTCH_PLUGIN_PATH" "$tmp/new.out" || fail "new-plugin did not say how to load it"
    (cd "$work" && cc -shared -fPIC $(pkg-config --cflags cellclutch) "$name.c" -o "$name.so")
    (cd "$work" && cc -std=c11 -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
        -pedantic -Werror -shared -fPIC -fvisibility=hidden -Wl,--no-undefined \
        $(pkg-config --cflags cellclutch) "$name.c" -o "strict_$name.so" -lm) ||
        fail "the $kind starting file is not warning-free"
    "$cc_exe" plugin-check "$work/$name.so" >"$tmp/check.out" || { cat "$tmp/check.out"; fail "plugin-check $name"; }
    grep -q "^PASS: $kind/$name ($work/$name.so): all" "$tmp/check.out" || fail "no PASS line for $name"
done

# new-plugin refuses to overwrite, and bad kinds and names, with exit 2
set +e
"$cc_exe" new-plugin speed_load my_speed_load "$work" 2>"$tmp/err"; rc=$?
set -e
test $rc -eq 2 && grep -q "already exists" "$tmp/err" || fail "new-plugin overwrote (rc $rc)"
set +e
"$cc_exe" new-plugin speedload x "$work" 2>"$tmp/err"; rc1=$?
"$cc_exe" new-plugin speed_load My-Law "$work" 2>>"$tmp/err"; rc2=$?
"$cc_exe" new-plugin speed_load x "$work/missing" 2>>"$tmp/err"; rc3=$?
set -e
test $rc1 -eq 2 && test $rc2 -eq 2 && test $rc3 -eq 2 || fail "bad arguments: rc $rc1 $rc2 $rc3"
grep -q "unknown kind 'speedload'" "$tmp/err" || fail "no message for a bad kind"
grep -q "'My-Law' is not a valid plugin name" "$tmp/err" || fail "no message for a bad name"

# ---- load it: by name through CELLCLUTCH_PLUGIN_PATH, by path from YAML -----
CELLCLUTCH_PLUGIN_PATH=$work "$cc_exe" check "$src/models/single_cell.yaml" \
    --set mechanisms.speed_load.plugin=my_speed_load >"$tmp/check.out"
grep -q "speed_load my_speed_load ($work/my_speed_load.so)" "$tmp/check.out" ||
    fail "CELLCLUTCH_PLUGIN_PATH did not resolve my_speed_load"
CELLCLUTCH_PLUGIN_PATH=$work "$cc_exe" run --set mechanisms.speed_load.plugin=my_speed_load \
    --set mechanisms.speed_load.scale=0.5 --set run.steps=200 --no-output --quiet \
    --summary "$tmp/by_name.json"
grep -q '"cells_final"' "$tmp/by_name.json" || fail "no summary from the run by name"

cat >"$tmp/model.yaml" <<YAML
name: my_plugin_by_path
cells: {count: 4, polarity: split}
mechanisms:
  speed_load: {plugin: $work/my_speed_load.so, scale: 0.8}
  substrate: {plugin: $work/my_substrate.so, factor: 2}
run: {steps: 200}
YAML
"$cc_exe" run "$tmp/model.yaml" --no-output --quiet --summary "$tmp/by_path.json"
grep -q '"model": "my_plugin_by_path"' "$tmp/by_path.json" || fail "no summary from the run by path"
# ablate a feature with --set on top of the user's plugin
"$cc_exe" run "$tmp/model.yaml" --set mechanisms.cil.plugin=none --no-output --quiet

# ---- plugin-check fails a broken plugin, naming plugin, path and cause ------
cat >"$work/broken_law.c" <<'C'
#include <math.h>
#include <stddef.h>

#include "cellclutch/cellclutch.h"

static void broken_law_speed(void *instance, size_t n, const double *tension, double *speed)
{
    (void)instance;
    for (size_t j = 0; j < n; ++j)
        speed[j] = tension[j] > 0 ? NAN : 1.0; /* NaN under load */
}

static const cc_speed_load_ops broken_law_ops = {.size = sizeof(cc_speed_load_ops),
                                                 .speed = broken_law_speed};
static const cc_plugin_descriptor broken_law_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "broken_law",
    .summary = "NaN under load",
    .ops = &broken_law_ops,
};
CC_PLUGIN_EXPORT(&broken_law_descriptor)
C
(cd "$work" && cc -shared -fPIC $(pkg-config --cflags cellclutch) broken_law.c -o broken_law.so)
set +e
"$cc_exe" plugin-check "$work/broken_law.so" >"$tmp/broken.out"; rc=$?
set -e
cat "$tmp/broken.out"
test $rc -eq 1 || fail "plugin-check passed a broken plugin (rc $rc)"
grep -q "^FAIL speed_load/broken_law operations: speed(T = .*) = nan" "$tmp/broken.out" ||
    fail "plugin-check did not say which output was bad"
grep -q "^FAIL: speed_load/broken_law ($work/broken_law.so): 1 of" "$tmp/broken.out" ||
    fail "plugin-check did not name the plugin and the path"

# ---- the CMake package --------------------------------------------------------
mkdir -p "$work/cmake_project"
"$cc_exe" new-plugin speed_load my_cmake_law "$work/cmake_project" >/dev/null
cat >"$work/cmake_project/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.18)
project(my_plugins C)
find_package(cellclutch 0.1 REQUIRED)
cellclutch_add_plugin(my_cmake_law speed_load my_cmake_law.c)
CMAKE
cmake -S "$work/cmake_project" -B "$work/cmake_project/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/cmake_project/build" >/dev/null
so=$work/cmake_project/build/plugins/speed_load/my_cmake_law.so
test -f "$so" || fail "cellclutch_add_plugin did not build $so"
"$cc_exe" plugin-check "$so" >/dev/null || fail "plugin-check on the CMake-built plugin"
CELLCLUTCH_PLUGIN_PATH=$work/cmake_project/build/plugins "$cc_exe" run \
    --set mechanisms.speed_load.plugin=my_cmake_law --set run.steps=100 --no-output --quiet

echo "plugin install, new-plugin, build, load and plugin-check: ok"
