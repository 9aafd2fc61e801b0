# SPDX-License-Identifier: GPL-3.0-or-later
# Provenance: --version, the HDF5 root attributes and the summary's
# "provenance" carry the same build fields (the commit is this tree's when
# built from git, else "unknown"; the library versions are the installed
# libraries'); each plugin file's recorded SHA-256 is sha256sum's of the
# .so it names; /parameters carries units; and two runs of one model still
# write byte-identical HDF5 files.
# usage: bash provenance.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
PY=/usr/bin/python3
export CELLCLUTCH_PLUGIN_PATH=
cd "$TMP"

run_cc 0 --version
cp out version.txt
head -1 version.txt | grep -q '^cellclutch [0-9]' || fail "--version's first line: $(head -1 version.txt)"
field() { sed -n "s/^$1: //p" version.txt; }
keys="build_commit build_tree_modified build_type build_compiler build_flags gsl_version hdf5_version libyaml_version libdeflate_version"
for k in $keys; do
    [ "$(grep -c "^$k: " version.txt)" -eq 1 ] || fail "--version has no single '$k:' line"
done
commit=$(field build_commit)
modified=$(field build_tree_modified)
if [ "$commit" = unknown ]; then
    [ "$modified" = unknown ] || fail "tree modified '$modified' without a commit"
else
    [[ "$commit" =~ ^[0-9a-f]{40}([0-9a-f]{24})?$ ]] || fail "build_commit '$commit' is not a commit id"
    [[ "$modified" =~ ^(yes|no)$ ]] || fail "build_tree_modified '$modified'"
    if [ -e "$SRC/.git" ] && command -v git >/dev/null; then
        git -C "$SRC" cat-file -e "$commit^{commit}" 2>/dev/null || fail "$commit is not a commit of $SRC"
    fi
fi
build_dir=$(dirname "$EXE")
if [ -f "$build_dir/CMakeCache.txt" ]; then
    want=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
    [ "$(field build_type)" = "${want:-unknown}" ] || fail "build_type $(field build_type), the cache says $want"
    cc_path=$(sed -n 's/^CMAKE_C_COMPILER:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
    cc_version=$("$cc_path" -dumpfullversion 2>/dev/null || "$cc_path" -dumpversion)
    [ "$(field build_compiler | cut -d' ' -f2)" = "$cc_version" ] ||
        fail "build_compiler $(field build_compiler) is not $cc_path's ($cc_version)"
fi
field build_flags | grep -q -- '-Wall' || fail "build_flags lack the build's -Wall: $(field build_flags)"
# the versions the libraries report are the installed ones
[ "$(field gsl_version)" = "$(pkg-config --modversion gsl)" ] || fail "gsl_version $(field gsl_version)"
[ "$(field libyaml_version)" = "$(pkg-config --modversion yaml-0.1)" ] || fail "libyaml_version $(field libyaml_version)"
[ "$(field libdeflate_version)" = "$(pkg-config --modversion libdeflate)" ] || fail "libdeflate_version $(field libdeflate_version)"
h5v=$("$PY" -c 'import h5py; print(h5py.version.hdf5_version)')
[ "$(field hdf5_version)" = "$h5v" ] || fail "hdf5_version $(field hdf5_version), h5py's HDF5 is $h5v"

# a run: the same fields, digests and units in the HDF5 file and the summary
model="$SRC/models/two_cells_head_on.yaml"
sets=(--set run.steps=300 --set mechanisms.division=tension_threshold)
run_cc 0 run "$model" "${sets[@]}" -o a.h5 --summary a.json --quiet
run_cc 0 run "$model" "${sets[@]}" -o b.h5 --quiet
cmp a.h5 b.h5 || fail "two runs of the same model wrote different HDF5 bytes"

cat >check.py <<'PYEOF'
import hashlib, json, sys, h5py
version = dict(l.split(": ", 1) for l in open("version.txt").read().splitlines()[1:])
problems = []
def sha(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()
def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)
def check_run(where, label):
    mech = where["parameters/mechanisms"]
    kinds = sorted(mech)
    if kinds != sorted(["speed_load", "cil", "division", "boundary", "substrate"]):
        problems.append(f"{label}: kinds {kinds}")
    for k in kinds:
        a = mech[k].attrs
        path = text(a["path"])
        if text(a["sha256"]) != sha(path):
            problems.append(f"{label}/{k}: sha256 {text(a['sha256'])} is not that of {path}")
    p = where["parameters"].attrs
    for name, unit in [("L0", "um"), ("v_f", "um/min"), ("T_s", "nN"), ("k_cc", "nN/um"), ("K", "1/min"), ("F_d", "nN")]:
        if text(p.get(name + ".unit", "")) != unit: problems.append(f"{label}: {name}.unit {p.get(name + '.unit')}")
    for name in ("r_contr", "N_back", "N_front"):  # dimensionless: no unit
        if name + ".unit" in p: problems.append(f"{label}: {name} has a unit")
    d = mech["division"].attrs
    if text(d.get("T_div.unit", "")) != "nN" or text(d.get("k_div.unit", "")) != "1/min":
        problems.append(f"{label}: division units {dict(d)}")
    if text(mech["cil"].attrs.get("K_prime.unit", "")) != "1/min":
        problems.append(f"{label}: cil K_prime.unit")
with h5py.File(sys.argv[1], "r") as f:
    for k, v in version.items():
        if text(f.attrs.get(k)) != v: problems.append(f"root {k}: {f.attrs.get(k)!r} vs --version {v!r}")
    check_run(f, sys.argv[1])
    summary = json.load(open(sys.argv[2]))
    prov = summary["provenance"]
    for k, v in version.items():
        if prov.get(k) != v: problems.append(f"summary {k}: {prov.get(k)!r} vs --version {v!r}")
    kinds = {}
    for p in prov["plugins"]:
        kinds[p["kind"]] = p
        if p["sha256"] != sha(p["path"]): problems.append(f"summary plugin {p}")
        if p["plugin"] != text(f["parameters/mechanisms"][p["kind"]].attrs["plugin"]):
            problems.append(f"summary plugin {p['kind']} is not the file's")
    if sorted(kinds) != sorted(f["parameters/mechanisms"]): problems.append(f"summary kinds {sorted(kinds)}")
if len(sys.argv) > 3:  # a sweep file: each point's plugins and units
    with h5py.File(sys.argv[3], "r") as f:
        for k, v in version.items():
            if text(f.attrs.get(k)) != v: problems.append(f"sweep root {k}")
        points = sorted(f["points"])
        if len(points) != 2: problems.append(f"sweep points {points}")
        for p in points: check_run(f["points"][p], "sweep point " + p)
if problems:
    print("\n".join(problems), file=sys.stderr)
    sys.exit(1)
PYEOF

# a sweep file records the same for every point
cat >sweep.yaml <<'YEOF'
cells: {count: 2, polarity: [1, -1]}
mechanisms: {division: tension_threshold}
run: {steps: 100}
sweep:
  product:
    params.k: [1, 2]
YEOF
run_cc 0 sweep sweep.yaml -o sweep.h5 --quiet --threads 1
"$PY" check.py a.h5 a.json sweep.h5 || fail "the outputs' provenance is not what --version and sha256 say"
# the summary may carry a clock, the HDF5 file does not: no attribute holds today's date
"$PY" - a.h5 <<'PYEOF' || fail "the HDF5 file holds a date"
import sys, time, h5py
today = time.strftime("%Y-%m-%d", time.gmtime())
bad = []
def visit(name, obj):
    for k, v in obj.attrs.items():
        if today in str(v): bad.append(f"{name}:{k}")
with h5py.File(sys.argv[1], "r") as f:
    visit("/", f)
    f.visititems(visit)
if bad:
    print(bad)
    sys.exit(1)
PYEOF
echo "provenance: --version, HDF5 and summary agree; digests are the files'; bytes reproducible"
