# SPDX-License-Identifier: GPL-3.0-or-later
# analyze --what traction-profile's theory uses the recorded run's own
# speed-load law (its plugin, made from the parameters the file records):
# tau(i) = tau(0) f(T(i))/f(0), T(i) the sum of the theory's outer |tau|.
# Checked for three laws against the formula of each, from the JSON.
source "$(dirname "$0")/common.bash"
cd "$TMP"

law() { # law PLUGIN [--set ...]: the JSON of traction-profile of a short run
    local plugin=$1
    shift
    run_cc 0 run "$SRC/models/cluster50_random.yaml" --set run.steps=400 --set cells.count=8 \
        --set "mechanisms.speed_load.plugin=$plugin" "$@" -o "$plugin.h5" --quiet
    run_cc 0 analyze "$plugin.h5" --what traction-profile --json
    cp "$TMP/out" "$plugin.json"
}
law linear_clutch --set params.T_s=3
law hill --set params.T_s=3 --set mechanisms.speed_load.c=2.5
law constant --set params.T_s=3

python3 - "$TMP" <<'PY' || fail "the theory does not follow the recorded law"
import json, math, sys
d = sys.argv[1]
T_s = 3.0
laws = {
    "linear_clutch": lambda T: 1.0 if T <= 0 else max(0.0, 1 - T / T_s),
    "hill": lambda T: 1.0 if T <= 0 else (0.0 if T >= T_s else (1 - T / T_s) / (1 + 2.5 * T / T_s)),
    "constant": lambda T: 1.0,
}
for name, f in laws.items():
    j = json.load(open(f"{d}/{name}.json"))
    for side in ("left", "right"):
        th = j[f"{side}_theory"]
        assert len(th) >= 3, (name, th)
        tau0 = th[0]
        assert tau0 is not None and tau0 != 0, (name, th)
        T = 0.0
        for i, got in enumerate(th):
            want = tau0 * f(T)
            assert got is not None and math.isclose(got, want, rel_tol=1e-9, abs_tol=1e-12), (name, side, i, got, want)
            T += math.copysign(1, tau0) * want
    print(name, "ok", j["left_theory"][:3])
PY
echo "ok"
