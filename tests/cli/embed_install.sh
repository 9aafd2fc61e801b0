#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# An embedding program's path, against an installed cellclutch only:
# `cmake --install` to a temporary prefix; libcellclutch is there with its
# SONAME and exports only the API; tests/embed_example.c builds by
# pkg-config and by find_package(cellclutch), outside the build tree, and
# runs a model whose plugins the library finds relative to itself; the
# installed executable runs on the installed library; a program that
# dlopens the library (Python's ctypes) runs a model too.
# Usage: bash embed_install.sh PATH_TO_cellclutch SOURCE_DIR   (cwd: build/tests)
set -euo pipefail
# (grep without -q after a pipe: with pipefail, grep -q leaving early can
# kill the writer with SIGPIPE and turn a match into a failure)
exe=$1
src=$2
build=$(cd "$(dirname "$exe")" && pwd)
test -f "$build/CMakeCache.txt" || { echo "no CMakeCache.txt beside $exe" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }
# the libcellclutch a program loads, resolved
loaded_lib() { readlink -f "$(ldd "$1" | awk '/libcellclutch\.so\.1/ {print $3}')"; }
unset CELLCLUTCH_PLUGIN_PATH

cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/include/cellclutch/engine.h" || fail "engine.h not installed"
lib=$(find "$prefix" -name 'libcellclutch.so.1' | head -1)
test -n "$lib" || fail "no libcellclutch.so.1 installed"
libdir=$(dirname "$lib")
test -L "$libdir/libcellclutch.so" || fail "no libcellclutch.so link for -lcellclutch"
readelf -d "$lib" | grep 'SONAME.*\[libcellclutch\.so\.1\]' >/dev/null || fail "SONAME is not libcellclutch.so.1"
# only the API is exported (and OpenMP's names for its critical sections)
others=$(nm -D --defined-only "$lib" | awk '{print $3}' | grep -v '^cellclutch_' | grep -v '^\.gomp_critical' || true)
test -z "$others" || fail "libcellclutch exports more than its API: $others"
nm -D --defined-only "$lib" | grep ' cellclutch_run$' >/dev/null || fail "cellclutch_run is not exported"

# the installed executable uses the installed library
test "$(loaded_lib "$prefix/bin/cellclutch")" = "$(readlink -f "$lib")" ||
    fail "installed cellclutch does not use $libdir/libcellclutch.so.1"
"$prefix/bin/cellclutch" run "$src/models/single_cell.yaml" --set run.steps=200 --no-output -q ||
    fail "installed cellclutch cannot run"

model=$src/models/single_cell.yaml
# A sanitizer build's library needs the sanitizer runtime first: programs
# built against it are built with the same flags, and none is dlopen'ed.
san_flags=
if ldd "$lib" | grep libasan >/dev/null; then san_flags="-fsanitize=address,undefined"; fi
# ---- by pkg-config ----------------------------------------------------------
pc=$(find "$prefix" -name cellclutch.pc)
export PKG_CONFIG_PATH=$(dirname "$pc")
mkdir -p "$tmp/pc"
cc $san_flags -std=c11 -Wall -Wextra -pedantic -Werror $(pkg-config --cflags cellclutch) \
    "$src/tests/embed_example.c" -o "$tmp/pc/embed_example" $(pkg-config --libs cellclutch) \
    -Wl,-rpath,"$(pkg-config --variable=libdir cellclutch)" || fail "pkg-config build"
test "$(loaded_lib "$tmp/pc/embed_example")" = "$(readlink -f "$lib")" || fail "pkg-config build does not use the installed library"
(cd "$tmp" && "$tmp/pc/embed_example" "$model") >"$tmp/pc.out" || { cat "$tmp/pc.out"; fail "pkg-config example run"; }
grep -q "^libcellclutch [0-9.]* (API 1)" "$tmp/pc.out" || fail "no version line"
test "$(grep -c '^sample [01]: 300 steps' "$tmp/pc.out")" -eq 2 || { cat "$tmp/pc.out"; fail "not two samples of 300 steps"; }

# ---- by find_package(cellclutch) --------------------------------------------
cmake -S "$src/tests/embed_project" -B "$tmp/cm" -DCMAKE_PREFIX_PATH="$prefix" \
    -DEXAMPLE_SOURCE="$src/tests/embed_example.c" -DCMAKE_C_FLAGS="$san_flags" >/dev/null || fail "find_package configure"
cmake --build "$tmp/cm" >/dev/null || fail "find_package build"
(cd "$tmp" && "$tmp/cm/embed_example" "$model") >"$tmp/cm.out" || { cat "$tmp/cm.out"; fail "find_package example run"; }
cmp -s "$tmp/pc.out" "$tmp/cm.out" || fail "the two builds of the example print different results"

# the frames and summaries are the command line's: same model, seed, steps
"$prefix/bin/cellclutch" run "$model" --set run.steps=300 --samples 2 --seed 7 --no-output \
    --summary "$tmp/cli.json" -q
grep -q '"cells_final"' "$tmp/cli.json" || fail "no summary from the CLI"

# ---- loaded with dlopen (as Python will) -------------------------------------
if command -v python3 >/dev/null && test -z "$san_flags"; then
    python3 - "$lib" "$model" <<'PY' || fail "libcellclutch through dlopen"
import ctypes, sys
lib = ctypes.CDLL(sys.argv[1])
lib.cellclutch_version.restype = ctypes.c_char_p
assert lib.cellclutch_version().decode().count(".") == 2
model = ctypes.c_void_p()
msgs = ctypes.c_void_p()
sets = (ctypes.c_char_p * 1)(b"run.steps=100")
rc = lib.cellclutch_model_from_file(sys.argv[2].encode(), sets, ctypes.c_size_t(1), None,
                                    ctypes.byref(model), ctypes.byref(msgs))
assert rc == 0, rc
lib.cellclutch_messages_free(msgs)
class Request(ctypes.Structure):
    _fields_ = [("samples", ctypes.c_long), ("threads", ctypes.c_int),
                ("seed", ctypes.c_ulonglong), ("seed_given", ctypes.c_int),
                ("check_invariants", ctypes.c_int), ("record_every", ctypes.c_long),
                ("keep_frames", ctypes.c_int), ("output_path", ctypes.c_char_p),
                ("summary_path", ctypes.c_char_p), ("checkpoint_every", ctypes.c_long),
                ("checkpoint_path", ctypes.c_char_p), ("progress_line", ctypes.c_int),
                ("progress", ctypes.c_void_p), ("progress_user", ctypes.c_void_p)]
rq = Request()
lib.cellclutch_run_request_init(ctypes.byref(rq))
rq.samples = 2
rq.keep_frames = 1
result = ctypes.c_void_p()
rc = lib.cellclutch_run(model, ctypes.byref(rq), ctypes.byref(result), ctypes.byref(msgs))
assert rc == 0, rc
assert lib.cellclutch_result_samples(result) == 2
lib.cellclutch_result_free(result)
lib.cellclutch_messages_free(msgs)
lib.cellclutch_model_free(model)
PY
fi
echo "embed_install: ok"
