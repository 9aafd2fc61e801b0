# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile HDF5 files for analyze, plot and merge, crafted with h5py from a
# real output: each is refused with exit 1 (never a signal), naming the
# file, the object inside it and what was expected; merge checks its paths
# by inode (exit 2) and every shard before it publishes anything; analyze
# reports a failed write to standard output; JSON stays valid whatever
# bytes a file's model name holds.
# usage: bash hostile_h5.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
cd "$TMP" || exit 1
need_h5py

"$EXE" run "$SRC/models/two_cells_head_on.yaml" --set run.steps=60 -o base.h5 --quiet ||
    fail "base run"
cat >sw.yaml <<'EOF'
name: tiny_sweep
cells:
  count: 2
run:
  steps: 30
  samples: 2
sweep:
  product:
    params.k: [0.5, 1]
EOF
"$EXE" sweep sw.yaml --shard 0/2 -o s0.h5 --quiet || fail "shard 0"
"$EXE" sweep sw.yaml --shard 1/2 -o s1.h5 --quiet || fail "shard 1"

# craft NAME 'PYTHON using f (the copy of BASE opened r+), np, h5py' [BASE]
craft() {
    local name=$1 code=$2 base=${3:-base.h5}
    cp "$base" "$name.h5"
    "$PY" - "$name.h5" "$code" <<'EOF' || fail "crafting $1"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+")
S = "samples/000000"
def replace(path, data=None, **kw):
    del f[path]
    f.create_dataset(path, data=data, **kw)
exec(sys.argv[2])
f.close()
EOF
}

# refused NAME EXIT TEXT ARGS...: cellclutch ARGS exits EXIT (1 or 2) and
# stderr holds TEXT.
refused() {
    local name=$1 want=$2 text=$3
    shift 3
    "$EXE" "$@" >"$TMP/out" 2>"$TMP/err"
    local got=$?
    [ "$got" -lt 128 ] || { cat "$TMP/err" >&2; fail "$name: killed by a signal ($got)"; }
    [ "$got" -eq "$want" ] || { cat "$TMP/err" >&2; fail "$name: exit $got, expected $want"; }
    grep -qF -- "$text" "$TMP/err" || { cat "$TMP/err" >&2; fail "$name: stderr lacks: $text"; }
    # under a sanitizer build an error report exits 1 too: never accept one
    ! grep -qE 'Sanitizer|runtime error' "$TMP/err" || { cat "$TMP/err" >&2; fail "$name: sanitizer report"; }
}

# analyze_refuses NAME TEXT: analyze --what speed and com both refuse NAME.h5.
analyze_refuses() {
    refused "$1 (speed)" 2 "$2" analyze "$1.h5" --what speed
    refused "$1 (com)" 2 "$2" analyze "$1.h5" --what com --json
}

"$EXE" analyze base.h5 --what speed >/dev/null || fail "the base file must analyze"
rows=$("$PY" -c 'import h5py; print(len(h5py.File("base.h5")["samples/000000/cells/id"]))')
springs=$("$PY" -c 'import h5py; print(len(h5py.File("base.h5")["samples/000000/springs/tension"]))')

# ---- root attributes: array, string, huge, NaN where one number is expected
craft arr_samples 'f.attrs["samples"] = np.arange(4096.)'
analyze_refuses arr_samples "arr_samples.h5:/: attribute 'samples' holds 4096 values where one whole number from 0 to 2147483647 was expected"
refused "arr_samples (plot)" 2 "attribute 'samples' holds 4096 values" plot arr_samples.h5 --what polarity
craft str_samples 'f.attrs["samples"] = "two"'
analyze_refuses str_samples "str_samples.h5:/: attribute 'samples' is a string where one whole number from 0 to 2147483647 was expected"
craft huge_samples 'f.attrs["samples"] = 2**61'
analyze_refuses huge_samples "huge_samples.h5:/: attribute 'samples' is 2305843009213693952 where one whole number from 0 to 2147483647 was expected"
craft neg_steps 'f.attrs["steps"] = -3'
analyze_refuses neg_steps "neg_steps.h5:/: attribute 'steps' is -3 where one whole number from 0"
craft arr_dt 'f.attrs["dt"] = np.arange(3.)'
analyze_refuses arr_dt "arr_dt.h5:/: attribute 'dt' holds 3 values where one finite number was expected"
craft nan_dt 'f.attrs["dt"] = float("nan")'
analyze_refuses nan_dt "nan_dt.h5:/: attribute 'dt' is nan where one finite number was expected"
craft zero_every 'f.attrs["record_every"] = 0'
analyze_refuses zero_every "zero_every.h5:/: attribute 'record_every' is 0 where one whole number from 1"
craft huge_cells 'f.attrs["n_cells"] = 2**61'
analyze_refuses huge_cells "huge_cells.h5:/: attribute 'n_cells' is 2305843009213693952 where one whole number from 1 to 1048576 was expected"
craft arr_complete 'f.attrs["complete"] = np.ones(2, dtype="i4")'
analyze_refuses arr_complete "arr_complete.h5:/: attribute 'complete' holds 2 values"
craft int_name 'f.attrs["model_name"] = 5'
analyze_refuses int_name "int_name.h5:/: attribute 'model_name' is an integer where one string was expected"
craft nan_param 'f["parameters"].attrs["L0"] = float("inf")'
analyze_refuses nan_param "nan_param.h5:/parameters: attribute 'L0' is inf where one finite number was expected"
craft str_param 'f["parameters"].attrs["T_s"] = "ten"'
analyze_refuses str_param "str_param.h5:/parameters: attribute 'T_s' is a string where one finite number was expected"
craft bad_rcontr 'f["parameters"].attrs["r_contr"] = 1.5'
analyze_refuses bad_rcontr "bad_rcontr.h5:/parameters: attribute 'r_contr' is 1.5 where a number in [0, 1) was expected"
craft neg_L0 'f["parameters"].attrs["L0"] = -5.0'
analyze_refuses neg_L0 "neg_L0.h5:/parameters: attribute 'L0' is -5 where a number >= 0 was expected"
craft inf_row 'f.attrs["dt"] = 1e300; f.attrs["record_every"] = 10**12'
analyze_refuses inf_row "inf_row.h5:/: attributes dt = 1e+300 and record_every = 1000000000000 give no finite time between frames"
craft int_plugin 'f["parameters/mechanisms/boundary"].attrs["plugin"] = 3'
analyze_refuses int_plugin "int_plugin.h5:/parameters/mechanisms/boundary: attribute 'plugin' is an integer where one string was expected"
craft arr_plugin 'f["parameters/mechanisms/cil"].attrs["plugin"] = np.array([b"a", b"b"])'
analyze_refuses arr_plugin "arr_plugin.h5:/parameters/mechanisms/cil: attribute 'plugin' holds 2 values where one string was expected"

# ---- strings of any size and bytes: read, truncated, valid JSON
craft long_name 'f.attrs["model_name"] = np.bytes_(b"n" * 60000)'
run_cc 0 analyze long_name.h5 --what speed --json
"$PY" -m json.tool "$TMP/out" >/dev/null || fail "long_name: invalid JSON"
expect_in "$TMP/out" "\"model\": \"nnnnnnnn"
craft bad_utf8 'f.attrs.create("model_name", b"bad\xff\xfe \xc3( \xed\xa0\x80 \xf4\x90\x80\x80 \x01 \xc3\xa9 name", dtype=h5py.string_dtype("ascii"))'
run_cc 0 analyze bad_utf8.h5 --what speed --json
"$PY" -m json.tool "$TMP/out" >"$TMP/pretty" || { cat "$TMP/out" >&2; fail "bad_utf8: invalid JSON"; }
"$PY" - "$TMP/out" <<'EOF' || fail "bad_utf8: model name not replaced as expected"
import json, sys
m = json.load(open(sys.argv[1], encoding="utf-8"))["model"]
want = "bad\ufffd\ufffd \ufffd( \ufffd\ufffd\ufffd \ufffd\ufffd\ufffd\ufffd \x01 \u00e9 name"
assert m == want, repr(m)
EOF
craft fixed_name 'f.attrs["model_name"] = np.array(b"fixed-length name", dtype="S40")'
run_cc 0 analyze fixed_name.h5 --what speed
expect_in "$TMP/out" "fixed-length name: speed"

craft esc_name 'f.attrs["model_name"] = "clear\x1b[2J\x07me"'
run_cc 0 analyze esc_name.h5 --what speed
expect_in "$TMP/out" "clear?[2J?me: speed"
! grep -q "$(printf '\033')" "$TMP/out" || fail "esc_name: an escape character reached the terminal"

# ---- datasets: huge, wrong type, wrong rank, mismatched lengths, missing
craft huge_x 'replace(S + "/cells/x", shape=(2**61,), dtype="f8", chunks=(1024,))'
analyze_refuses huge_x "huge_x.h5:/samples/000000/cells/x: claims 2305843009213693952 rows, more than a file of"
craft huge_step 'replace(S + "/frames/step", shape=(2**40,), dtype="i8", chunks=(4096,))'
analyze_refuses huge_step "huge_step.h5:/samples/000000/frames/step: claims 1099511627776 rows"
craft short_x 'x = f[S + "/cells/x"][:-1]; replace(S + "/cells/x", x)'
analyze_refuses short_x "short_x.h5:/samples/000000/cells/x: $((rows - 1)) rows where $rows were expected"
craft str_x 'replace(S + "/cells/x", np.array([b"abc"] * '"$rows"'))'
analyze_refuses str_x "str_x.h5:/samples/000000/cells/x: holds a string where floating-point numbers were expected"
craft float_id 'x = f[S + "/cells/id"][:].astype("f8"); replace(S + "/cells/id", x)'
analyze_refuses float_id "float_id.h5:/samples/000000/cells/id: holds a floating-point number where integers were expected"
craft rank2_x 'replace(S + "/cells/x", np.zeros(('"$rows"', 2)))'
analyze_refuses rank2_x "rank2_x.h5:/samples/000000/cells/x: has rank 2 where a one-dimensional dataset was expected"
craft scalar_time 'replace(S + "/frames/time", 1.0)'
analyze_refuses scalar_time "scalar_time.h5:/samples/000000/frames/time: has rank 0"
craft no_frames 'del f[S + "/frames"]'
analyze_refuses no_frames "no_frames.h5:/samples/000000/frames/step: no such dataset (expected the recorded frames)"
craft no_tension 'del f[S + "/cells/tension"]'
analyze_refuses no_tension "no_tension.h5:/samples/000000/cells/tension: missing, but the group holds the other columns"
craft no_sample 'del f[S]'
analyze_refuses no_sample "no_sample.h5:/: attribute 'samples' is 1 but /samples holds 0 groups (one per sample expected)"
craft gone_sample 'f.move(S, "samples/000007")'
analyze_refuses gone_sample "gone_sample.h5:/samples/000000: no such sample (the file holds 1)"
craft no_samples 'del f["samples"]'
analyze_refuses no_samples "no_samples.h5:/samples: no such group (expected the samples)"

# ---- data from elsewhere: external and soft links, external raw storage,
# virtual datasets (each would make the reader open a file the file names)
craft ext_link 'del f[S + "/cells/x"]; f[S + "/cells/x"] = h5py.ExternalLink("base.h5", S + "/cells/x")'
analyze_refuses ext_link "ext_link.h5:/samples/000000/cells/x: an external link where an object of this file was expected"
craft ext_group 'del f[S + "/cells"]; f[S + "/cells"] = h5py.ExternalLink("base.h5", S + "/cells")'
analyze_refuses ext_group "ext_group.h5:/samples/000000/cells: an external link where an object of this file was expected"
craft soft_sample 'f["samples/000001"] = f[S]; del f[S]; f[S] = h5py.SoftLink("/samples/000001")'
analyze_refuses soft_sample "soft_sample.h5:/samples/000000: a soft link where an object of this file was expected"
printf 'not numbers at all, but bytes of another file...........' >raw.bin
craft ext_raw 'n = len(f[S + "/cells/x"]); del f[S + "/cells/x"]; f.create_dataset(S + "/cells/x", shape=(n,), dtype="f8", external=[("raw.bin", 0, 8 * n)])'
analyze_refuses ext_raw "ext_raw.h5:/samples/000000/cells/x: stored outside the file (external or virtual) where data in this file was expected"
craft vds 'x = f[S + "/cells/x"]; n = len(x); lay = h5py.VirtualLayout(shape=(n,), dtype="f8"); lay[:] = h5py.VirtualSource("base.h5", S + "/cells/x", shape=(n,)); del f[S + "/cells/x"]; f.create_virtual_dataset(S + "/cells/x", lay)'
analyze_refuses vds "vds.h5:/samples/000000/cells/x: stored outside the file (external or virtual)"

# ---- offsets: not starting at 0, negative, decreasing, past the end
craft off_start 'f[S + "/frames/cell_offset"][0] = 3'
analyze_refuses off_start "off_start.h5:/samples/000000/frames/cell_offset: starts at 3 where 0 was expected"
craft off_neg 'f[S + "/frames/cell_offset"][1] = -5'
analyze_refuses off_neg "off_neg.h5:/samples/000000/frames/cell_offset: row 1 is -5, below row 0 (0); offsets must not decrease"
craft off_dec 'o = f[S + "/frames/cell_offset"]; o[2] = o[1] - 1'
analyze_refuses off_dec "off_dec.h5:/samples/000000/frames/cell_offset: row 2 is 1, below row 1 (2)"
craft off_end 'o = f[S + "/frames/cell_offset"]; o[-1] = o[-1] + 1000'
analyze_refuses off_end "off_end.h5:/samples/000000/frames/cell_offset: ends at $((rows + 1000)) where the $rows rows were expected"
refused "off_end (plot)" 2 "cell_offset: ends at" plot off_end.h5 --what tension
craft off_wild 'o = f[S + "/frames/cell_offset"]; o[-1] = 2**62'
analyze_refuses off_wild "off_wild.h5:/samples/000000/frames/cell_offset: ends at 4611686018427387904"
craft soff_end 'o = f[S + "/frames/spring_offset"]; o[-1] = o[-1] + 7'
analyze_refuses soff_end "soff_end.h5:/samples/000000/frames/spring_offset: ends at $((springs + 7)) where the $springs rows were expected"
craft soff_many 'o = f[S + "/frames/spring_offset"]; o[1] = 3; o[2] = max(o[2], 3)'
analyze_refuses soff_many "soff_many.h5:/samples/000000/frames/spring_offset: frame 0 has 3 springs for 2 cells"

# ---- values: frames, positions, ids, polarity, events
craft time_dec 't = f[S + "/frames/time"]; t[2] = -1.0'
analyze_refuses time_dec "time_dec.h5:/samples/000000/frames/time: row 2 is -1 where a finite time >= the previous frame's was expected"
craft time_nan 'f[S + "/frames/time"][1] = float("nan")'
analyze_refuses time_nan "time_nan.h5:/samples/000000/frames/time: row 1 is nan"
craft step_neg 'f[S + "/frames/step"][1] = -1'
analyze_refuses step_neg "step_neg.h5:/samples/000000/frames/step: row 1 is -1 where a step >= 0"
craft step_dec 'f[S + "/frames/step"][3] = 1'
analyze_refuses step_dec "step_dec.h5:/samples/000000/frames/step: row 3 is 1 where a step >= 0 and >= the previous frame's was expected"
craft x_nan 'f[S + "/cells/x"][3] = float("nan")'
analyze_refuses x_nan "x_nan.h5:/samples/000000/cells/x: row 3 is nan where a finite position within 1e12 um was expected"
craft x_inf 'f[S + "/cells/x"][0] = float("-inf")'
analyze_refuses x_inf "x_inf.h5:/samples/000000/cells/x: row 0 is -inf where a finite position within 1e12 um was expected"
craft x_huge 'f[S + "/cells/x"][2] = 1e300'
analyze_refuses x_huge "x_huge.h5:/samples/000000/cells/x: row 2 is 1e+300 where a finite position within 1e12 um was expected"
refused "x_huge (plot)" 2 "cells/x: row 2 is 1e+300" plot x_huge.h5 --what polarity
craft tension_huge 'f[S + "/cells/tension"][0] = -1e200'
analyze_refuses tension_huge "tension_huge.h5:/samples/000000/cells/tension: row 0 is -1e+200 where a finite tension within 1e100 nN was expected"
craft first_frame 'f[S + "/frames/step"][0] = 3; f[S + "/frames/time"][0] = 0.03'
analyze_refuses first_frame "first_frame.h5:/samples/000000/frames: the first frame is at step 3, time 0.03 where the initial state (step 0, time 0) was expected"
craft len_neg 'f[S + "/cells/half_length"][1] = -2.0'
analyze_refuses len_neg "len_neg.h5:/samples/000000/cells/half_length: row 1 is -2 where a finite length from 0 to 1e12 um was expected"
craft traction_inf 'f[S + "/cells/traction"][2] = float("inf")'
analyze_refuses traction_inf "traction_inf.h5:/samples/000000/cells/traction: row 2 is inf where a finite traction within 1e100 nN was expected"
craft spring_nan 'f[S + "/springs/tension"][0] = float("nan")'
analyze_refuses spring_nan "spring_nan.h5:/samples/000000/springs/tension: row 0 is nan where a finite tension within 1e100 nN was expected"
craft id_neg 'f[S + "/cells/id"][0] = -1'
analyze_refuses id_neg "id_neg.h5:/samples/000000/cells/id: row 0 is -1 where an id from 0 to"
craft id_huge 'f[S + "/cells/id"][1] = 2**61'
analyze_refuses id_huge "id_huge.h5:/samples/000000/cells/id: row 1 is 2305843009213693952 where an id from 0 to"
craft parent_bad 'f[S + "/cells/parent"][0] = -2'
analyze_refuses parent_bad "parent_bad.h5:/samples/000000/cells/parent: row 0 is -2 where -1 or an id below"
craft polarity_0 'f[S + "/cells/polarity"][1] = 0'
analyze_refuses polarity_0 "polarity_0.h5:/samples/000000/cells/polarity: row 1 is 0 where -1 or +1 was expected"
craft attached_neg 'f[S + "/cells/attached"][0] = -4'
analyze_refuses attached_neg "attached_neg.h5:/samples/000000/cells/attached: row 0 is -4 where a count >= 0 was expected"
craft ev_kind 'f[S + "/events/kind"][0] = 9'
analyze_refuses ev_kind "ev_kind.h5:/samples/000000/events/kind: row 0 is 9 where 0 to 4 was expected"
craft ev_cell 'f[S + "/events/cell"][0] = 2**61'
analyze_refuses ev_cell "ev_cell.h5:/samples/000000/events/cell: row 0 (kind 0) is 2305843009213693952 where the id of a cell was expected"
craft ev_time 'f[S + "/events/time"][0] = float("nan")'
analyze_refuses ev_time "ev_time.h5:/samples/000000/events/time: row 0 is nan where a finite time was expected"
craft ev_flip 'f[S + "/events/kind"][0] = 1; f[S + "/events/other"][0] = 0'
analyze_refuses ev_flip "ev_flip.h5:/samples/000000/events/other: row 0 (a flip) is 0 where the new polarity -1 or +1 was expected"
craft ev_division 'f[S + "/events/kind"][0] = 2; f[S + "/events/other"][0] = -7'
analyze_refuses ev_division "ev_division.h5:/samples/000000/events/other: row 0 (a division) is -7 where the daughter's id was expected"
craft ev_ring 'f[S + "/events/kind"][0] = 4'
analyze_refuses ev_ring "ev_ring.h5:/samples/000000/events/cell: row 0 (kind 4) is"

# ---- standard output that cannot be written
"$EXE" analyze base.h5 --what speed --json >/dev/full 2>"$TMP/err"
rc=$?
[ $rc -eq 1 ] || fail "analyze --json > /dev/full: exit $rc, expected 1"
expect_in "$TMP/err" "cellclutch analyze: cannot write to standard output"
"$EXE" analyze base.h5 --what com >/dev/full 2>"$TMP/err"
rc=$?
[ $rc -eq 1 ] || fail "analyze (table) > /dev/full: exit $rc, expected 1"

# ---- merge: paths by inode, shards that disagree, hostile point attributes
sum0=$(cksum <s0.h5)
refused "merge ./s0.h5 s0.h5 s1.h5" 2 "s0.h5" merge ./s0.h5 s0.h5 s1.h5
[ "$(cksum <s0.h5)" = "$sum0" ] || fail "merge overwrote its input s0.h5"
refused "merge s0.h5 s0.h5" 2 "s0.h5" merge s0.h5 s0.h5
ln -s s0.h5 link.h5
refused "merge through a link" 2 "link.h5" merge link.h5 s0.h5 s1.h5
[ "$(cksum <s0.h5)" = "$sum0" ] || fail "merge through a link overwrote s0.h5"
refused "summary over a shard" 2 "s1.h5" merge m.h5 s0.h5 s1.h5 --summary s1.h5
[ ! -e m.h5 ] || fail "merge wrote m.h5 although its paths collide"

# merge_refuses NAME TEXT: merging NAME.h5 (crafted from s1.h5) with s0.h5
# fails naming TEXT and publishes neither output nor summary.
merge_refuses() {
    rm -f m.h5 m.json
    refused "merge $1" 2 "$2" merge m.h5 s0.h5 "$1.h5" --summary m.json
    [ ! -e m.h5 ] && [ ! -e m.json ] || fail "merge $1 published a file"
}
craft m_seed 'f["points/000000"].attrs["seed"] = np.uint64(99)' s1.h5
merge_refuses m_seed "m_seed.h5:/points/000000: attribute 'seed' is 99 where 1 (as in s0.h5:/points/000000) was expected"
craft m_model 'f.attrs["model_text"] = f.attrs["model_text"] + "\n# another model"' s1.h5
merge_refuses m_model "m_model.h5: a shard of another model or other --set options than s0.h5"
craft m_sets 'f.attrs["model_sets"] = "params.k=2"' s1.h5
merge_refuses m_sets "m_sets.h5: a shard of another model or other --set options than s0.h5"
craft m_version 'f.attrs["version"] = "0.0.1"' s1.h5
merge_refuses m_version "m_version.h5: written by cellclutch 0.0.1, but s0.h5 by"
craft m_count 'f["points/000001"].attrs["samples"] = 3' s1.h5
merge_refuses m_count "m_count.h5:/points/000001: attribute 'samples' is 3 where 2 (as in s0.h5:/points/000001) was expected"
craft m_neg 'f["points/000000"].attrs["samples"] = -1' s1.h5
merge_refuses m_neg "m_neg.h5:/points/000000: attribute 'samples' is -1 where one whole number from 0 to"
craft m_arr 'f["points/000001"].attrs["samples"] = np.arange(8)' s1.h5
merge_refuses m_arr "m_arr.h5:/points/000001: attribute 'samples' holds 8 values"
craft m_keys_a 'f["points/000001"].attrs["sweep"] = "params.k=1\nparams.l0=3"' s0.h5
craft m_keys 'f["points/000001"].attrs["sweep"] = "params.k=1\nparams.l0=3"' s1.h5
rm -f m.h5 m.json
refused "merge points of different key counts" 2 "m_keys_a.h5:/points/000001: attribute 'sweep' has 2 keys where 1 (those of m_keys_a.h5:/points/000000) were expected" \
    merge m.h5 m_keys_a.h5 m_keys.h5 --summary m.json
[ ! -e m.h5 ] && [ ! -e m.json ] || fail "merge of unequal key counts published a file"
craft m_index 'f.attrs["shard_index"] = 7' s1.h5
merge_refuses m_index "m_index.h5:/: attribute 'shard_index' is 7 where one whole number from 0 to 1 was expected"
craft m_points 'f.attrs["points"] = 2**61' s1.h5
merge_refuses m_points "m_points.h5:/: attribute 'points' is 2305843009213693952 where one whole number from 1 to 2 was expected"
craft m_sample_attr 'f["points/000000/samples/000001"].attrs["steps"] = np.arange(3)' s1.h5
merge_refuses m_sample_attr "m_sample_attr.h5:/points/000000/samples/000001: attribute 'steps' holds 3 values"
craft m_text 'f.attrs["model_text"] = 12' s1.h5
merge_refuses m_text "m_text.h5:/: attribute 'model_text' is an integer where one string was expected"
craft m_extra 'f.copy("points/000000/samples/000001", "points/000000/samples/000003")' s1.h5
merge_refuses m_extra "s0.h5:/points/000000: attribute 'samples' is 2 but the shards hold 3 sample groups of this point"

craft m_soft 'P = "points/000000/samples/000001"; f["points/000000/hidden"] = f[P]; del f[P]; f[P] = h5py.SoftLink("/points/000000/hidden")' s1.h5
merge_refuses m_soft "m_soft.h5:/points/000000/samples/000001: a soft link where an object of this file was expected"
craft m_ext 'del f["points/000001"]; f["points/000001"] = h5py.ExternalLink("s0.h5", "points/000001")' s1.h5
merge_refuses m_ext "m_ext.h5:/points/000001: an external link where an object of this file was expected"
# and the good merge still works, its summary valid JSON
run_cc 0 merge m.h5 s0.h5 s1.h5 --summary m.json -q
"$PY" -m json.tool m.json >/dev/null || fail "merged summary: invalid JSON"
echo "hostile HDF5 inputs: all refused as expected"
