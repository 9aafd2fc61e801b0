#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerate every figure and the reproduction table of models/README.md.
#
#   bash models/reproduce.sh [BUILD_DIR] [--quick]
#   REPRO_GROUPS=PART[,PART...] [REPRO_PASSES=held|midstep] bash models/reproduce.sh [BUILD_DIR] [--quick]
#
# Runs every model of the paper's claims (and the ablations), the analyses
# (`cellclutch analyze --json`) and the plots (`cellclutch plot`) into
# $REPRO_OUT (default repro-out/: h5/, json/, chart/ (CSV), fig/), then writes
# the page from the JSON: models/README.md for a full run, $REPRO_OUT/README.md
# for --quick (so that a quick run never replaces the reference page), or
# $REPRO_README when set, with
# models/reproduce_report.py (per-sample statistics from the frames:
# models/frame_stats.py).
# The sample counts and run lengths come from models/claims.json ("runs":
# [full, quick]), which also holds every row's rule; --quick takes the
# quick sizes, for a run of a few minutes (its page says so). Every run that
# feeds a row is made twice: with the paper's scheme (run.integrator=held,
# dt = 0.01) and with run.integrator=midstep (tags ending in __mid), so the
# page shows which verdicts depend on the time step. Each part of each
# pass is a job: JOBS of them (default THREADS, 2) run at once, each run
# with THREADS / JOBS samples in parallel (at least 1), so that the
# analyses and plots of one part overlap the runs of another and no more
# threads run than THREADS. BUILD_DIR defaults to build/. Needs bash,
# python3 (standard library only) and h5dump (hdf5-tools, for
# models/frame_stats.py; a python3 with h5py reads far faster).
#
# A full run (no REPRO_GROUPS) first empties $REPRO_OUT's h5/, json/, fig/
# and chart/. REPRO_GROUPS runs only the named parts (si5 headon sizes fig2
# waves division ring duro elastic_split durotaxis_elastic) into an existing
# $REPRO_OUT: it deletes nothing, writes only the files of those parts'
# runs (their h5/, json/ and fig/ files, its timings in
# json/timings.ID.tsv), leaves chart/ as it is, and rebuilds the page from
# all the JSON there. REPRO_PASSES (default held,midstep) runs only those
# passes. Every run of this script records itself (date, parts, passes,
# sizes, wall and CPU time) in json/part.ID.json (ID: "all" for a full run,
# else the parts joined by "+", then ".PASS" when one pass only); the page
# says which rows come from which record. The page alone:
#   python3 models/reproduce_report.py $REPRO_OUT models/README.md [--no-charts]
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=""
quick=0
for a in "$@"; do
    case $a in
    --quick) quick=1 ;;
    -h | --help)
        sed -n '3,/^set -euo/{/^#/p}' "$0"
        exit 0
        ;;
    *) build=$a ;;
    esac
done
build=${build:-$here/../build}
exe=$build/cellclutch
[ -x "$exe" ] || {
    echo "reproduce.sh: no cellclutch in '$build' (build first, see README.md)" >&2
    exit 2
}
out=${REPRO_OUT:-repro-out}
threads=${THREADS:-2}
jobs_max=${JOBS:-$threads}
[[ $threads =~ ^[1-9][0-9]*$ && $jobs_max =~ ^[1-9][0-9]*$ ]] || {
    echo "reproduce.sh: THREADS and JOBS must be positive integers (got '$threads', '$jobs_max')" >&2
    exit 2
}
# each job's runs share the threads: more threads than cores make the
# waiting ones spin on the cores the others compute on
run_threads=$((threads / jobs_max))
[ "$run_threads" -ge 1 ] || run_threads=1
command -v h5dump >/dev/null || {
    echo "reproduce.sh: h5dump not found (Debian package hdf5-tools)" >&2
    exit 2
}
all_parts=(si5 headon sizes fig2 waves division ring duro elastic_split durotaxis_elastic)
groups=${REPRO_GROUPS:-}
passes=${REPRO_PASSES:-held,midstep}
parts=()
for p in ${groups//,/ }; do
    case " ${all_parts[*]} " in
    *" $p "*) parts+=("$p") ;;
    *)
        echo "reproduce.sh: REPRO_GROUPS: no part '$p' (parts: ${all_parts[*]})" >&2
        exit 2
        ;;
    esac
done
[ -z "$groups" ] || [ ${#parts[@]} -gt 0 ] || {
    echo "reproduce.sh: REPRO_GROUPS names no part" >&2
    exit 2
}
for p in ${passes//,/ }; do
    case $p in
    held | midstep) ;;
    *)
        echo "reproduce.sh: REPRO_PASSES: no pass '$p' (held, midstep)" >&2
        exit 2
        ;;
    esac
done
pass_list=()
for p in held midstep; do case ",$passes," in *",$p,"*) pass_list+=("$p") ;; esac done
[ ${#pass_list[@]} -gt 0 ] || {
    echo "reproduce.sh: REPRO_PASSES names no pass" >&2
    exit 2
}
# want PART: is this part run?
want() {
    [ -z "$groups" ] && return 0
    case " ${parts[*]} " in
    *" $1 "*) return 0 ;;
    *) return 1 ;;
    esac
}
if [ -z "$groups" ]; then
    part_id=all
    rm -rf "$out/h5" "$out/json" "$out/fig" "$out/chart"
    timings=$out/json/timings.tsv
else
    part_id=$(
        IFS=+
        echo "${parts[*]}"
    )
fi
[ "${#pass_list[@]}" = 2 ] || part_id=$part_id.${pass_list[0]}
[ -z "$groups" ] || timings=$out/json/timings.$part_id.tsv
mkdir -p "$out/h5" "$out/json" "$out/fig"
start=$(date +%s)
date_start=$(date -u +%Y-%m-%dT%H:%M:%SZ)
claims=$here/claims.json
: >"$timings"
# scratch files (stderr of a run, `times`) outside $REPRO_OUT
scratch=$(mktemp -d "${TMPDIR:-/tmp}/reproduce.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

# jget FILE EXPR: a value from a JSON file (python expression on d)
jget() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"; }
# every run group's size in this mode, read once: SIZE_<group>_samples, SIZE_<group>_minutes
eval "$(python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
for g, r in d['runs'].items():
    for k in ['samples', 'minutes']:
        if k in r:
            print(f'SIZE_{g}_{k}={int(r[k][int(sys.argv[2])])}')
" "$claims" "$quick")"
# size GROUP samples|minutes: the size of a run group in this mode (claims.json)
size() {
    local v="SIZE_$1_$2"
    [ -n "${!v:-}" ] || {
        echo "reproduce.sh: no $2 for run group '$1' in $claims" >&2
        exit 2
    }
    echo "${!v}"
}
# steps GROUP: its run length in steps (dt = 0.01 min)
steps() { echo $(($(size "$1" minutes) * 100)); }
# cpu_ms: sets CPU_MS to the CPU time (user + system, ms) of every command
# this script has waited for (`times` in this shell, not in a subshell)
cpu_ms() {
    local l
    times >"$scratch/times"
    l=$(tail -1 "$scratch/times")
    CPU_MS=0
    [[ $l =~ ^([0-9]+)m([0-9]+)\.([0-9]{3})s\ ([0-9]+)m([0-9]+)\.([0-9]{3})s ]] || return 0
    local r=("${BASH_REMATCH[@]}")
    CPU_MS=$(((10#${r[1]} * 60 + 10#${r[2]}) * 1000 + 10#${r[3]} + (10#${r[4]} * 60 + 10#${r[5]}) * 1000 + 10#${r[6]}))
}

# the pass: held (the paper's) or midstep; SFX is appended to every tag
INTEG=held
SFX=""
main_pass() { [ -z "$SFX" ]; }

# run GROUP TAG MODEL [cellclutch run options]: one model into h5/TAG.h5 and
# json/TAG.summary.json; its wall time goes to $timings (json/timings*.tsv)
run() {
    local group=$1 tag=$2$SFX model=$3 t0 c0
    shift 3
    t0=$(date +%s%N)
    cpu_ms
    c0=$CPU_MS
    "$exe" run "$here/$model.yaml" -o "$out/h5/$tag.h5" --summary "$out/json/$tag.summary.json" \
        --threads "$run_threads" --quiet --set run.integrator=$INTEG "$@" 2>"$scratch/stderr" || {
        cat "$scratch/stderr" >&2
        exit 1
    }
    grep -v "sweep: block" "$scratch/stderr" >&2 || true
    # group, tag, wall seconds, CPU seconds
    cpu_ms
    printf '%s\t%s\t%s\t%s\n' "$group" "$tag" "$((($(date +%s%N) - t0) / 1000000))e-3" \
        "$((CPU_MS - c0))e-3" >>"$timings"
    echo "  $tag" >&2
}
# an TAG WHAT [analyze options]: json/TAG.WHAT.json
an() {
    local tag=$1$SFX what=$2
    shift 2
    "$exe" analyze "$out/h5/$tag.h5" --what "$what" --json "$@" >"$scratch/an.json"
    mv "$scratch/an.json" "$out/json/$tag.$what.json"
}
# The python for models/frame_stats.py: the first of python3 and Debian's
# /usr/bin/python3 that has h5py (about 90 times faster than reading through
# h5dump, the same numbers), else python3.
fs_python=python3
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null && "$p" -c 'import h5py' 2>/dev/null; then
        fs_python=$p
        break
    fi
done
# fst TAG KIND [options]: json/TAG.frames-KIND.json (models/frame_stats.py)
fst() {
    local tag=$1$SFX kind=$2
    shift 2
    "$fs_python" "$here/frame_stats.py" "$out/h5/$tag.h5" "$kind" "$@" >"$scratch/fst.json"
    mv "$scratch/fst.json" "$out/json/$tag.frames-$kind.json"
}
# fig TAG WHAT: fig/TAG-WHAT.png
fig() { main_pass || return 0; "$exe" plot "$out/h5/$1.h5" --what "$2" -o "$out/fig/$1-$2.png" >/dev/null; }

ablate_cil=(head_stop_only none)

si5() {
    echo "== SI Fig 5, single cell: v1 against k ($INTEG)" >&2
    local n k c
    n=$(size si5 samples)
    for k in 0.25 0.5 1 2 4; do
        run si5 "si5_k$k" si5_speed_vs_k --set params.k=$k --samples "$n" --set output.every=100 \
            --set run.steps="$(steps si5)"
        an "si5_k$k" speed
    done
    v1=$(jget "$out/json/si5_k1$SFX.speed.json" 'd["v1"]["mean"]')
    tc=$(jget "$out/json/si5_k1$SFX.speed.json" 'd["t_cycle"]["mean"]')
    if main_pass; then
        for c in "${ablate_cil[@]}"; do
            for k in 0.25 0.5 1 2 4; do
                run ablation "si5_k${k}_cil-$c" si5_speed_vs_k --set params.k=$k --samples "$(size ablation samples)" \
                    --set mechanisms.cil.plugin="$c" --set output.every=100
                an "si5_k${k}_cil-$c" speed
            done
        done
        run si5 single_cell single_cell --set run.steps=3000
        fig single_cell polarity
    fi
}

headon() {
    echo "== SI Figs 1-2, head-on pair ($INTEG)" >&2
    local n c s cil
    n=$(size headon samples)
    pair() { # GROUP TAG [sets]
        local group=$1 tag=$2
        shift 2
        run "$group" "$tag" two_cells_head_on --samples "$n" --set output.every=100 \
            --set run.steps="$(steps headon)" "$@"
        an "$tag" domains
    }
    pair headon headon
    pair headon headon_flip_one --set mechanisms.cil.plugin=flip_one
    if main_pass; then
        for c in "${ablate_cil[@]}"; do pair ablation "headon_cil-$c" --set mechanisms.cil.plugin="$c"; done
        for s in 0.1 10; do
            for cil in relocate flip_one; do
                pair ablation "headon_${cil}_Kp$s" --set mechanisms.cil.plugin=$cil --set mechanisms.cil.K_prime=$s
                pair ablation "headon_${cil}_Fcil$s" --set mechanisms.cil.plugin=$cil \
                    --set mechanisms.cil.F_CIL="$(python3 -c "print(1.5*$s)")"
            done
        done
        run headon headon_plot two_cells_head_on --set run.steps=500 --set output.every=1
        for w in polarity tension; do fig headon_plot $w; done
    fi
}

sizes() {
    echo "== Fig 2 / SI §2: outcome against the colony size (relocate) ($INTEG)" >&2
    local n N c s
    n=$(size size samples)
    for N in 20 50 100; do
        run size "size$N" cluster50_random --set cells.count=$N --samples "$n" --set output.every=200 \
            --set output.observables='[cells, events]' --set run.steps="$(steps size)"
        an "size$N" domains
    done
    if main_pass; then
        for c in "${ablate_cil[@]}"; do
            run ablation "size50_cil-$c" cluster50_random --samples "$(size ablation samples)" --set output.every=200 \
                --set output.observables='[cells, events]' --set mechanisms.cil.plugin="$c"
            an "size50_cil-$c" domains
        done
    fi
    echo "== SI Fig 3: final left portion against the colony size (flip_one) ($INTEG)" >&2
    n=$(size si3 samples)
    for N in 10 20 40 100; do
        run si3 "si3_n$N" si3_domains --set cells.count=$N --samples "$n" --set run.steps="$(steps si3)"
        an "si3_n$N" domains
    done
    if main_pass; then
        for s in 0.1 10; do
            run ablation "si3_n20_Kp$s" si3_domains --samples "$(size ablation samples)" \
                --set run.steps="$(steps si3)" --set mechanisms.cil.K_prime=$s
            an "si3_n20_Kp$s" domains
            run ablation "si3_n20_Fcil$s" si3_domains --samples "$(size ablation samples)" \
                --set run.steps="$(steps si3)" --set mechanisms.cil.F_CIL="$(python3 -c "print(1.5*$s)")"
            an "si3_n20_Fcil$s" domains
        done
        run ablation si3_n20_relocate si3_domains --samples "$(size ablation samples)" \
            --set run.steps="$(steps si3)" --set mechanisms.cil.plugin=relocate
        an si3_n20_relocate domains
    fi
}

fig2() {
    echo "== Fig 2: the paper's sample and two-domain profiles ($INTEG)" >&2
    local n c w st
    if main_pass; then
        run fig2 fig2 cluster50_random
        for w in polarity tension traction spring-tension half-length; do fig fig2 $w; done
        an fig2 domains
    fi
    n=$(size fig2 samples)
    st=$(steps fig2)
    profile() { # GROUP TAG STEPS [sets]
        local group=$1 tag=$2 steps=$3
        shift 3
        run "$group" "$tag" cluster50_random --set cells.polarity=split --samples "$n" --set run.steps="$steps" \
            --set output.every=20 "$@"
        an "$tag" traction-profile --cells 25
        an "$tag" tension-profile --cells 25
        an "$tag" com --times 21
    }
    profile fig2 fig2_split "$st"
    profile fig2 fig2_split_half $((st / 2))
    if main_pass; then
        for c in "${ablate_cil[@]}"; do profile ablation "fig2_split_cil-$c" "$st" --set mechanisms.cil.plugin="$c"; done
    fi

    echo "== Fig 3: unequal domains and a thin domain ($INTEG)" >&2
    n=$(size fig3 samples)
    for m in fig3_static_unequal fig3_translating; do
        run fig3 "$m" "$m" --samples "$n" --set run.steps="$(steps fig3)"
        an "$m" domains
        an "$m" tension-profile --cells 25
        if main_pass; then
            for c in "${ablate_cil[@]}"; do
                run ablation "${m}_cil-$c" "$m" --samples "$(size ablation samples)" --set mechanisms.cil.plugin="$c" \
                    --set output.every=100 --set run.steps="$(steps fig3)"
                an "${m}_cil-$c" domains
                an "${m}_cil-$c" tension-profile --cells 25
            done
        fi
    done
    for w in polarity tension traction; do
        fig fig3_static_unequal $w
        fig fig3_translating $w
    done
}

waves() {
    echo "== Fig 4(b, c, f): release wave ($INTEG)" >&2
    local n c w vf fhs l0 dx tag
    release() { # GROUP TAG [sets]
        local group=$1 tag=$2
        shift 2
        run "$group" "$tag" fig4bc_release "$@"
        an "$tag" release-wave --v1 "$v1" --t-cycle "$tc"
    }
    release release fig4bc --samples "$(size release samples)" --set run.steps="$(steps release)"
    fst fig4bc release
    for w in tension traction polarity spring-tension; do fig fig4bc $w; done
    if main_pass; then
        for c in "${ablate_cil[@]}"; do
            release ablation "fig4bc_cil-$c" --samples "$(size ablation samples)" --set mechanisms.cil.plugin="$c" \
                --set run.steps=6000
        done
        release ablation fig4bc_div-none --samples "$(size ablation samples)" --set mechanisms.division.plugin=none \
            --set run.steps=6000
        for t in fig4bc_cil-head_stop_only fig4bc_cil-none fig4bc_div-none; do fst "$t" release; done
    fi

    echo "== Fig 4(f, g): wave speeds over the SI §5 parameter sets ($INTEG)" >&2
    # v1 and T_cycle depend on v_f only (the other changed settings act on
    # cells in contact): one single-cell run per v_f
    for vf in 2.5 3 5 7 10; do
        run single_vf "single_vf$vf" single_cell --set params.v_f=$vf --samples "$(size single_vf samples)" \
            --set run.steps="$(steps single_vf)" --set output.every=100
        an "single_vf$vf" speed
    done
    sc() { jget "$out/json/single_vf$1$SFX.speed.json" "d[\"$2\"][\"mean\"]"; }
    n=$(size f4f samples)
    for vf in 5 3 7; do
        for fhs in 1.5 1 2; do
            for l0 in 10 8 12; do
                tag="f4f_vf${vf}_Fhs${fhs}_l0$l0"
                run f4f "$tag" fig4bc_release --samples "$n" --set run.steps="$(steps f4f)" --set params.v_f=$vf \
                    --set params.F_hs=$fhs --set params.l0=$l0
                an "$tag" release-wave --v1 "$(sc "$vf" v1)"
            done
        done
    done
    n=$(size f4g samples)
    for vf in 5 2.5 10; do
        for dx in 15 20 30; do
            tag="f4g_vf${vf}_dx$dx"
            run f4g "$tag" fig4de_division_reduced --samples "$n" --set run.steps="$(steps f4g)" \
                --set params.v_f=$vf --set cells.spacing=$dx --set params.l0=$((dx - 10))
            an "$tag" division-wave --t-cycle "$(sc "$vf" t_cycle)"
        done
    done
}

division() {
    echo "== Fig 4(d, e, g, h): division ($INTEG)" >&2
    local n st sfx steps c t w
    n=$(size division samples)
    st=$(steps division)
    div() { # GROUP TAG STEPS [sets]
        local group=$1 tag=$2 steps=$3
        shift 3
        run "$group" "$tag" fig4de_division_reduced --samples "$n" --set run.steps="$steps" "$@"
        an "$tag" com --times 11
        an "$tag" tension-profile --cells 25
        an "$tag" division-wave --t-cycle "$tc"
        fst "$tag" division
    }
    for steps in "$st" $((st / 2)); do
        sfx=$([ "$steps" = "$st" ] && echo "" || echo "_half")
        div division "div_reduced$sfx" "$steps"
        div division "div_normal$sfx" "$steps" --set mechanisms.division.k_div=1
        div division "div_more$sfx" "$steps" --set mechanisms.division.k_div=1 --set mechanisms.division.T_div=9
        div division "div_none$sfx" "$steps" --set mechanisms.division.plugin=none
        div division "div_above$sfx" "$steps" --set mechanisms.division.k_div=1 --set mechanisms.division.T_div=10.5
    done
    if main_pass; then
        n=$(size ablation samples)
        for c in "${ablate_cil[@]}"; do
            div ablation "div_reduced_cil-$c" "$st" --set mechanisms.cil.plugin="$c"
            div ablation "div_normal_cil-$c" "$st" --set mechanisms.division.k_div=1 --set mechanisms.cil.plugin="$c"
            div ablation "div_more_cil-$c" "$st" --set mechanisms.division.k_div=1 --set mechanisms.division.T_div=9 \
                --set mechanisms.cil.plugin="$c"
        done
        run division fig4d fig4de_division_reduced
        run division fig4e fig4_division_more
        for t in fig4d fig4e; do for w in tension traction; do fig $t $w; done; done
    fi
}

ring_section() {
    echo "== Fig 5: ring ($INTEG)" >&2
    local n c w st
    n=$(size ring samples)
    st=$(steps ring)
    ring() { # GROUP TAG STEPS [sets]
        local group=$1 tag=$2 steps=$3
        shift 3
        run "$group" "$tag" fig5_ring --samples "$n" --set run.steps="$steps" "$@"
        an "$tag" ring
        fst "$tag" ring
    }
    ring ring ring "$st"
    ring ring ring_short $((st / 2))
    if main_pass; then
        n=$(size ablation samples)
        for c in "${ablate_cil[@]}"; do ring ablation "ring_cil-$c" 15000 --set mechanisms.cil.plugin="$c"; done
        ring ablation ring_div-none 15000 --set mechanisms.division.plugin=none
        for w in polarity half-length tension spring-tension; do fig ring $w; done
    fi
}

duro_section() {
    echo "== Fig 6: durotaxis ($INTEG)" >&2
    local n g s c st
    n=$(size duro samples)
    st=$(steps duro)
    duro() { # TAG MODEL [sets]
        local tag=$1 model=$2
        shift 2
        run duro "$tag" "$model" --samples "$n" --set output.every=100 --set run.steps="$st" "$@"
        fst "$tag" com
    }
    for g in k fd; do
        for s in 0 1.5e-3 3e-3; do
            duro "duro_${g}_s$s" "fig6_durotaxis_$g" --set mechanisms.substrate.slope=$s
        done
        duro "duro_${g}_s1.5e-3_div-none" "fig6_durotaxis_$g" --set mechanisms.division.plugin=none
        fst "duro_${g}_s1.5e-3_div-none" edge
        if main_pass; then
            for c in "${ablate_cil[@]}"; do
                run ablation "duro_${g}_s1.5e-3_cil-$c" "fig6_durotaxis_$g" --samples "$(size ablation samples)" \
                    --set output.every=100 --set run.steps="$st" --set mechanisms.cil.plugin="$c"
                fst "duro_${g}_s1.5e-3_cil-$c" com
            done
        fi
        fig "duro_${g}_s1.5e-3" com
        fig "duro_${g}_s1.5e-3_div-none" com
    done
    fig duro_k_s1.5e-3 polarity
}

# elastic_points: the E_h of each point of elastic_split_cluster.yaml's sweep
# (from `cellclutch check`, so the values are the model file's)
elastic_points() {
    local m=$here/elastic_split_cluster.yaml
    "$exe" check "$m" >"$scratch/check" 2>&1 || {
        cat "$scratch/check" >&2
        exit 1
    }
    sed -n 's/^ *point [0-9]*: mechanisms\.substrate\.E_h=\([0-9.eE+-]*\) (.*$/\1/p' "$scratch/check" >"$scratch/points"
    [ -s "$scratch/points" ] || {
        echo "reproduce.sh: $m: no sweep point over mechanisms.substrate.E_h alone" >&2
        exit 2
    }
    cat "$scratch/points"
}

elastic_split_section() {
    echo "== New (not in the paper): the Fig 2 split cluster on elastic layers ($INTEG)" >&2
    local n st E tag w
    n=$(size elastic_split samples)
    st=$(steps elastic_split)
    for E in $(elastic_points); do
        tag=elastic_split_E$E
        # the rows read the cells' columns; the grid (every 5 um) is for the kymograph
        run elastic_split "$tag" elastic_split_cluster --samples "$n" --set run.steps="$st" --set output.every=50 \
            --set mechanisms.substrate.E_h="$E" --set 'output.substrate=[grid]' --set output.substrate_grid_spacing=5
        an "$tag" traction-profile --cells 25
        an "$tag" tension-profile --cells 25
        an "$tag" com --times 21
        fst "$tag" substrate
        for w in traction-profile tension-profile substrate-displacement; do fig "$tag" $w; done
    done
}

durotaxis_elastic_section() {
    echo "== New (not in the paper): durotaxis on a gradient of the layer's E_h ($INTEG)" >&2
    local n st
    n=$(size durotaxis_elastic samples)
    st=$(steps durotaxis_elastic)
    duro_el() { # TAG [sets]
        local tag=$1
        shift
        run durotaxis_elastic "$tag" durotaxis_elastic --samples "$n" --set run.steps="$st" --set output.every=100 \
            --set output.substrate=none "$@"
        an "$tag" com --times 11
        fst "$tag" substrate
        fig "$tag" com
    }
    duro_el duro_elastic
    duro_el duro_elastic_div-none --set mechanisms.division.plugin=none
}

# si5_consts: v1 and T_cycle of this pass from the si5 part's JSON when this
# run does not make them (the release and division waves need them)
si5_consts() {
    local f=$out/json/si5_k1$SFX.speed.json
    [ -f "$f" ] || {
        echo "reproduce.sh: $f is missing: run the si5 part too (REPRO_GROUPS=si5,...)" >&2
        exit 2
    }
    v1=$(jget "$f" 'd["v1"]["mean"]')
    tc=$(jget "$f" 'd["t_cycle"]["mean"]')
}

# part_job PASS PART: one part of one pass, as a background job with its
# own scratch folder and timings (json/timings*.tsv gets them in queue
# order at the end); its folder gets `done` when it finished, `failed` if not.
scratch_root=$scratch
part_job() {
    local pass=$1 part=$2
    INTEG=$pass
    SFX=$([ "$pass" = held ] && echo "" || echo "__mid")
    scratch=$scratch_root/$pass.$part
    timings=$scratch/timings.tsv
    mkdir -p "$scratch"
    : >"$timings"
    trap '[ -e "$scratch/done" ] || : >"$scratch/failed"' EXIT
    case $part in
    si5) si5 ;;
    waves | division)
        # the release and division waves need this pass's v1 and T_cycle
        if want si5; then
            while [ ! -e "$scratch_root/$pass.si5/done" ]; do
                [ ! -e "$scratch_root/$pass.si5/failed" ] || exit 1
                sleep 0.2
            done
        fi
        si5_consts
        "$part"
        ;;
    ring) ring_section ;;
    duro) duro_section ;;
    elastic_split) elastic_split_section ;;
    durotaxis_elastic) durotaxis_elastic_section ;;
    *) "$part" ;;
    esac
    : >"$scratch/done"
}
# The queue: si5 first (waves and division wait for it), then the parts
# that take longest, so that the last jobs to finish are short ones.
queue=()
for part in si5 sizes elastic_split duro durotaxis_elastic division waves fig2 ring headon; do
    want "$part" || continue
    for pass in "${pass_list[@]}"; do queue+=("$pass.$part"); done
done
running=0
failed=0
for job in "${queue[@]}"; do
    if [ "$running" -ge "$jobs_max" ]; then
        wait -n || failed=1
        running=$((running - 1))
    fi
    [ "$failed" = 0 ] || break
    part_job "${job%%.*}" "${job#*.}" &
    running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
    wait -n || failed=1
    running=$((running - 1))
done
scratch=$scratch_root
if [ "$failed" != 0 ]; then
    for j in $(jobs -p); do pkill -TERM -P "$j" 2>/dev/null || true; done
    wait || true
    echo "reproduce.sh: a part failed (its error is above)" >&2
    exit 1
fi
for job in "${queue[@]}"; do cat "$scratch/$job/timings.tsv" >>"$timings"; done

report_opts=()
SFX=""
if [ -z "$groups" ]; then
    echo "== per-cell profiles and cross-run charts" >&2
    for t in fig2_split div_none div_reduced div_more; do fig $t tension-profile; done
    fig fig2_split traction-profile
    python3 "$here/reproduce_report.py" "$out" /dev/null --charts-only
    chart() { "$exe" plot "$out/chart/$1.csv" --what "$2" -o "$out/fig/$1.png" >/dev/null; }
    chart fig4f-release-wave scatter
    chart fig4g-division-wave scatter
    chart fig4h-tension-profile errorbar
    chart si3-left-portion histogram
    chart si5-speed-vs-k errorbar
else
    # chart/ and its figures belong to the full run's parts
    report_opts=(--no-charts)
fi

end=$(date +%s)
# the CPU time of every command this script ran (user + system)
cpu_ms
# this run's record (json/part.ID.json), read by the report
python3 -c "
import json, sys
a = sys.argv
claims = json.load(open(a[1]))
q = int(a[3])
sizes = {g: {k: r[k][q] for k in ['samples', 'minutes'] if k in r} for g, r in claims['runs'].items()}
rec = dict(id=a[2], parts=a[4].split(), passes=a[5].split(), mode='quick' if q else 'full',
           date_start=a[6], date_end=a[7], seconds=int(a[8]), cpu_seconds=int(a[9]) / 1000,
           threads=int(a[10]), timings=a[11], sizes=sizes, jobs=int(a[13]))
tmp = a[12] + '.tmp'
with open(tmp, 'w') as f:
    json.dump(rec, f, indent=1)
    f.write('\\n')
import os
os.replace(tmp, a[12])
" "$claims" "$part_id" "$quick" "$([ -z "$groups" ] && echo "${all_parts[*]}" || echo "${parts[*]}")" \
    "${pass_list[*]}" "$date_start" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" $((end - start)) "$CPU_MS" "$threads" \
    "$(basename "$timings")" "$out/json/part.$part_id.json" "$jobs_max"
echo "== report" >&2
if [ "$quick" = 1 ]; then page=${REPRO_README:-$out/README.md}; else page=${REPRO_README:-$here/README.md}; fi
python3 "$here/reproduce_report.py" "$out" "$page" "${report_opts[@]}"
echo "done in $((end - start)) s: $out/, $page" >&2
