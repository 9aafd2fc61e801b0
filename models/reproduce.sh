#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerate every figure and the reproduction table of models/README.md.
#
#   bash models/reproduce.sh [BUILD_DIR] [--quick]
#
# Runs every model of the paper's claims (and the ablations), the analyses
# (`cellclutch analyze --json`) and the plots (`cellclutch plot`) into
# $REPRO_OUT (default repro-out/: h5/, json/, chart/ (CSV), fig/), then writes
# models/README.md (or $REPRO_README) from the JSON with
# models/reproduce_report.py (per-sample statistics from the frames:
# models/frame_stats.py).
# The sample counts and run lengths come from models/claims.json ("runs":
# [full, quick]), which also holds every row's rule; --quick takes the
# quick sizes, for a run of a few minutes (its page says so). Every run that
# feeds a row is made twice: with the paper's scheme (run.integrator=held,
# dt = 0.01) and with run.integrator=midstep (tags ending in __mid), so the
# page shows which verdicts depend on the time step. THREADS (default 2)
# samples run in parallel. BUILD_DIR defaults to build/. Needs bash,
# python3 (standard library only) and h5dump (hdf5-tools, for
# models/frame_stats.py; a python3 with h5py reads far faster).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=""
quick=0
for a in "$@"; do
    case $a in
    --quick) quick=1 ;;
    -h | --help)
        sed -n '3,21p' "$0"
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
command -v h5dump >/dev/null || {
    echo "reproduce.sh: h5dump not found (Debian package hdf5-tools)" >&2
    exit 2
}
rm -rf "$out/h5" "$out/json" "$out/fig" "$out/chart"
mkdir -p "$out/h5" "$out/json" "$out/fig"
start=$(date +%s)
claims=$here/claims.json
timings=$out/json/timings.tsv
: >"$timings"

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
    times >"$out/json/.times"
    l=$(tail -1 "$out/json/.times")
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
# json/TAG.summary.json; its wall time goes to json/timings.tsv
run() {
    local group=$1 tag=$2$SFX model=$3 t0 c0
    shift 3
    t0=$(date +%s%N)
    cpu_ms
    c0=$CPU_MS
    "$exe" run "$here/$model.yaml" -o "$out/h5/$tag.h5" --summary "$out/json/$tag.summary.json" \
        --threads "$threads" --quiet --set run.integrator=$INTEG "$@" 2>"$out/json/.stderr" || {
        cat "$out/json/.stderr" >&2
        exit 1
    }
    grep -v "sweep: block" "$out/json/.stderr" >&2 || true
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
    "$exe" analyze "$out/h5/$tag.h5" --what "$what" --json "$@" >"$out/json/$tag.$what.json"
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
    "$fs_python" "$here/frame_stats.py" "$out/h5/$tag.h5" "$kind" "$@" >"$out/json/$tag.frames-$kind.json"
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

for pass in held midstep; do
    INTEG=$pass
    SFX=$([ "$pass" = held ] && echo "" || echo "__mid")
    si5
    headon
    sizes
    fig2
    waves
    division
    ring_section
    duro_section
done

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

end=$(date +%s)
# the CPU time of every command this script ran (user + system)
cpu_ms
cpu=$((CPU_MS / 1000))
echo "== report" >&2
python3 "$here/reproduce_report.py" "$out" "${REPRO_README:-$here/README.md}" --seconds $((end - start)) \
    --mode "$([ "$quick" = 1 ] && echo quick || echo full)" --threads "$threads" --cpu-seconds "$cpu"
echo "done in $((end - start)) s: $out/, ${REPRO_README:-models/README.md}" >&2
