#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every source file says its licence in its first lines (README "Licence and citation"):
# the C sources and headers, the shell, Python and CMake files of the
# repository. A new file without the line fails here, with its name.
# Usage: spdx.sh CELLCLUTCH SOURCE_DIR
set -uo pipefail
src=${2:?source folder}
cd "$src" || exit 2
tag='SPDX-License-Identifier: GPL-3.0-or-later'
if [ -e .git ]; then
    files=$(git ls-files '*.c' '*.h' '*.c.in' '*.sh' '*.py' '*.cmake' '*.cmake.in' 'CMakeLists.txt' '*/CMakeLists.txt' .ci/run)
else
    files=$(find . -path ./build -prune -o \( -name '*.c' -o -name '*.h' -o -name '*.sh' -o -name '*.py' -o -name '*.cmake' -o -name CMakeLists.txt \) -print)
fi
n=0 fail=0
for f in $files; do
    n=$((n + 1))
    head -n 3 "$f" | grep -F "$tag" >/dev/null || { echo "FAIL: $f has no '$tag' in its first lines" >&2; fail=1; }
done
[ "$n" -gt 100 ] || { echo "FAIL: only $n source files found (is the scan still right?)" >&2; fail=1; }
[ $fail = 0 ] && echo "spdx: ok ($n files)"
exit $fail
