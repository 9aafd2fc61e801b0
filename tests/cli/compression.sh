# SPDX-License-Identifier: GPL-3.0-or-later
# output.compression: every setting records the same values, which stock
# readers (h5py, h5dump) decode with HDF5's own filters; `none` declares no
# filters, the others shuffle + deflate. For the default model over 8000
# steps, the default setting's datasets take at most 2 % more room than
# HDF5's own shuffle + zlib level 1 (h5repack of the same file: the same
# data and chunks; from about 20000 steps on they take less, see
# tests/bench/output.sh); `fast` less than `none`. A bad setting is
# refused before the run.
. "$(dirname "$0")/common.bash"

cd "$TMP" || fail "cannot enter $TMP"
for setting in default fast none 1 9 12; do
    run_cc 0 run --set run.steps=1500 --set output.compression=$setting --seed 3 -q \
        -o "$setting.h5"
done
run_cc 2 run --set output.compression=13 --no-output
expect_in "$TMP/err" "expected a deflate level 1 to 12"
run_cc 2 run --set output.compression=quick --no-output
expect_in "$TMP/err" "'quick' is not allowed"

if command -v h5dump >/dev/null 2>&1; then
    h5dump -d /samples/000000/cells/x default.h5 >dump.txt 2>&1 ||
        fail "h5dump cannot read default.h5: $(head -5 dump.txt)"
    grep -F "DATASET \"/samples/000000/cells/x\"" dump.txt >/dev/null || fail "h5dump shows no x"
fi
if command -v h5repack >/dev/null 2>&1; then
    run_cc 0 run --set run.steps=8000 --seed 3 -q -o long.h5
    h5repack -f SHUF -f GZIP=1 long.h5 zlib.h5 || fail "h5repack failed"
fi

need_h5py
"$PY" - <<'PY' || fail "the settings' files differ or are read wrongly"
import os, sys
import h5py, numpy as np

def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name.startswith("samples/"):
                filters = (["shuffle"] if obj.shuffle else []) + \
                    ([obj.compression] if obj.compression else [])
                out[name] = (obj[()], obj.id.get_storage_size(), filters)
        f.visititems(visit)
    return out

ref = datasets("none.h5")
assert ref, "no datasets in none.h5"
sizes = {}
for setting in ["default", "fast", "1", "9", "12"]:
    got = datasets(setting + ".h5")
    assert got.keys() == ref.keys(), setting
    for name, (values, _, filters) in got.items():
        assert values.dtype == ref[name][0].dtype, (setting, name)
        assert np.array_equal(values, ref[name][0]), (setting, name)
        assert filters == ["shuffle", "gzip"], (setting, name, filters)
    sizes[setting] = sum(s for _, s, _ in got.values())
for name, (_, _, filters) in ref.items():
    assert filters == [], ("none", name, filters)
plain = sum(s for _, s, _ in ref.values())
assert sizes["fast"] < plain, (sizes, plain)
if os.path.exists("zlib.h5"):
    ours = sum(s for _, s, _ in datasets("long.h5").values())
    zlib = sum(s for _, s, _ in datasets("zlib.h5").values())
    assert ours <= 1.02 * zlib, f"default {ours} bytes, zlib {zlib}"
PY
