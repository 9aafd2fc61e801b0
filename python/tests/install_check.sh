#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's Python install, in a fresh venv beside a copy of the package:
#   /usr/bin/python3 -m venv --system-site-packages .venv
#   .venv/bin/pip install --no-build-isolation --no-index ./python
# then `import cellclutch` in the venv's python finds the build's library
# with no environment variable, runs the default model and reads a file.
# usage: install_check.sh PYTHON SOURCE_DIR LIBRARY WORK_DIR
set -euo pipefail
py=$1 src=$2 lib=$3 work=$4
rm -rf "$work"
mkdir -p "$work/repo/build"
# the layout of a repository after `cmake --build build`: python/ and build/libcellclutch.so.1
cp -r "$src/python" "$work/repo/python"
rm -rf "$work/repo/python/build" "$work/repo/python/"*.egg-info
ln -s "$lib" "$work/repo/build/libcellclutch.so.1"
ln -s "$(dirname "$lib")/plugins" "$work/repo/build/plugins"
cd "$work/repo"
"$py" -m venv --system-site-packages .venv
env -u CELLCLUTCH_LIBRARY -u PYTHONPATH .venv/bin/pip install --no-build-isolation --no-index ./python
cd "$work"
env -u CELLCLUTCH_LIBRARY -u PYTHONPATH repo/.venv/bin/python - <<'PY'
import cellclutch
assert cellclutch.library_path.endswith("repo/build/libcellclutch.so.1"), cellclutch.library_path
r = cellclutch.run(set={"run.steps": 2000}, output="out.h5")
assert len(r.summary) == 1 and r.summary.loc[0, "steps"] == 2000
t = r.cell(10)["tension"]
assert len(t) == 2000 // 10 + 1
back = cellclutch.read("out.h5")
assert back.summary.equals(r.summary), (back.summary, r.summary)
print("installed:", cellclutch.__version__, cellclutch.library_path)
PY
