# SPDX-License-Identifier: GPL-3.0-or-later
# A plugin that returns NaN, a negative rate or a value outside its range at
# run time stops the run (exit 1) with the plugin's kind, name and path,
# what it returned, for which cell and at which step, and the search path;
# no output is left.
. "$(dirname "$0")/common.bash"

PLUGINS="$(dirname "$EXE")/tests/plugins"
[ -f "$PLUGINS/nan_speed.so" ] || fail "no broken test plugins in $PLUGINS"
cd "$TMP" || fail "cannot enter $TMP"

# broken_run KIND PLUGIN MODEL MESSAGE
broken_run() {
    run_cc 1 run "$SRC/models/$3.yaml" --set "mechanisms.$1.plugin=$PLUGINS/$2.so" \
        --set run.steps=3000 -o out.h5 --summary out.json
    expect_in "$TMP/err" "$1 plugin '$2' ($PLUGINS/$2.so) returned $4"
    expect_in "$TMP/err" "(plugin search path: $(dirname "$EXE")/plugins"
    [ ! -e out.h5 ] || fail "$2 left out.h5"
    [ ! -e out.json ] || fail "$2 left out.json"
    ls | grep -q '\.tmp\.' && fail "$2 left temporary files: $(ls)"
    return 0
}

broken_run speed_load nan_speed two_cells_head_on \
    "f(T) = nan for cell 0 (id 0) at step 0; expected a finite value >= 0"
broken_run cil bad_head_factor two_cells_head_on \
    "g(F_h) = 2 for cell 0 (id 0) at step 0; expected a finite value in [0, 1]"
broken_run division negative_division_rate two_cells_head_on \
    "rate = -1 for cell 0 (id 0) at step 11; expected a finite value >= 0"
broken_run cil nan_relocation two_cells_head_on \
    "relocation rate = nan for head-to-head pair 0 at step"
broken_run substrate zero_stiffness single_cell \
    "k = 0 for cell 0 (id 0) at step"

# An elastic layer that breaks its contract, found when the model is
# loaded (its first equilibrium): bad input, named, with the search path.
run_cc 2 run "$SRC/models/single_cell.yaml" \
    --set "mechanisms.substrate.plugin=$PLUGINS/layer_indefinite.so" -o out.h5
expect_in "$TMP/err" "the substrate plugin 'layer_indefinite' ($PLUGINS/layer_indefinite.so): layer_stiffness gave diag[0] = 3, off[0] = 1: expected a finite positive diagonal and finite non-positive off-diagonal (plugin search path: $(dirname "$EXE")/plugins"
[ ! -e out.h5 ] || fail "layer_indefinite left out.h5"
run_cc 2 run "$SRC/models/single_cell.yaml" \
    --set "mechanisms.substrate.plugin=$PLUGINS/layer_half.so" --no-output
expect_in "$TMP/err" "substrate plugin 'layer_half' ($PLUGINS/layer_half.so) gives one of layer_stiffness and layer_displacement but not the other"

# A create that refuses its configuration: bad input, with the search path.
run_cc 2 run "$SRC/models/single_cell.yaml" --set "mechanisms.speed_load.plugin=$PLUGINS/create_fails.so" \
    --no-output
expect_in "$TMP/err" "speed_load plugin 'create_fails' ($PLUGINS/create_fails.so): create failed: limit 1 must exceed T_s (plugin search path: $(dirname "$EXE")/plugins"
echo "ok"
