#!/usr/bin/env bash
# Regenerate every figure and the reproduction table of models/README.md.
#
#   bash models/reproduce.sh [BUILD_DIR] [--quick]
#
# Runs every model of the paper's claims (and the ablations), the analyses
# (`cellclutch analyze --json`) and the plots (`cellclutch plot`) into
# $REPRO_OUT (default repro-out/: h5/, json/, chart/ (CSV), fig/), then writes
# models/README.md (or $REPRO_README) from the JSON with
# models/reproduce_report.py.
# --quick shrinks the sample counts and a few run lengths for a run of a
# few minutes (its table says so); the full run's sizes are stated in the
# table. THREADS (default 2) samples run in parallel. BUILD_DIR defaults to
# build/. Needs bash and python3 (standard library only).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=""
quick=0
for a in "$@"; do
    case $a in
    --quick) quick=1 ;;
    -h | --help)
        sed -n '2,14p' "$0"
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
mkdir -p "$out/h5" "$out/json" "$out/fig"
start=$(date +%s)

# q FULL QUICK: the size for this mode
q() { if [ "$quick" = 1 ]; then echo "$2"; else echo "$1"; fi; }

# run TAG MODEL [cellclutch run options]: one model into h5/TAG.h5 and
# json/TAG.summary.json
run() {
    local tag=$1 model=$2
    shift 2
    "$exe" run "$here/$model.yaml" -o "$out/h5/$tag.h5" --summary "$out/json/$tag.summary.json" \
        --threads "$threads" --quiet "$@" 2> >(grep -v "sweep: block" >&2)
    echo "  $tag" >&2
}
# an TAG WHAT [analyze options]: json/TAG.WHAT.json
an() {
    local tag=$1 what=$2
    shift 2
    "$exe" analyze "$out/h5/$tag.h5" --what "$what" --json "$@" >"$out/json/$tag.$what.json"
}
# fig TAG WHAT: fig/TAG-WHAT.png
fig() { "$exe" plot "$out/h5/$1.h5" --what "$2" -o "$out/fig/$1-$2.png" >/dev/null; }
# jget FILE EXPR: a number from a JSON file (python expression on d)
jget() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"; }

ablate_cil=(head_stop_only none)

echo "== SI Fig 5, single cell: v1 against k" >&2
n=$(q 50 10)
for k in 0.25 0.5 1 2 4; do
    run "si5_k$k" si5_speed_vs_k --set params.k=$k --samples "$n" --set output.every=100
    an "si5_k$k" speed
done
v1=$(jget "$out/json/si5_k1.speed.json" 'd["v1"]["mean"]')
tc=$(jget "$out/json/si5_k1.speed.json" 'd["t_cycle"]["mean"]')
for c in "${ablate_cil[@]}"; do
    for k in 0.5 2; do
        run "si5_k${k}_cil-$c" si5_speed_vs_k --set params.k=$k --samples "$(q 20 5)" \
            --set mechanisms.cil.plugin="$c" --set output.every=100
        an "si5_k${k}_cil-$c" speed
    done
done
run single_cell single_cell --set run.steps=3000
fig single_cell polarity

echo "== SI Figs 1-2, head-on pair" >&2
n=$(q 200 40)
pair() { # TAG [sets]
    local tag=$1
    shift
    run "$tag" two_cells_head_on --samples "$n" --set output.every=100 "$@"
    an "$tag" domains
}
pair headon
pair headon_flip_one --set mechanisms.cil.plugin=flip_one
for c in "${ablate_cil[@]}"; do pair "headon_cil-$c" --set mechanisms.cil.plugin="$c"; done
for s in 0.1 10; do
    for cil in relocate flip_one; do
        pair "headon_${cil}_Kp$s" --set mechanisms.cil.plugin=$cil --set mechanisms.cil.K_prime=$s
        pair "headon_${cil}_Fcil$s" --set mechanisms.cil.plugin=$cil \
            --set mechanisms.cil.F_CIL="$(python3 -c "print(1.5*$s)")"
    done
done
run headon_plot two_cells_head_on --set run.steps=500 --set output.every=1
for w in polarity tension; do fig headon_plot $w; done

echo "== Fig 2 / SI §2: outcome against the colony size (relocate)" >&2
n=$(q 64 12)
for N in 20 50 100; do
    run "size$N" cluster50_random --set cells.count=$N --samples "$n" --set output.every=200 \
        --set output.observables='[cells, events]'
    an "size$N" domains
done
for c in "${ablate_cil[@]}"; do
    run "size50_cil-$c" cluster50_random --samples "$(q 32 8)" --set output.every=200 \
        --set output.observables='[cells, events]' --set mechanisms.cil.plugin="$c"
    an "size50_cil-$c" domains
done

echo "== SI Fig 3: final left portion against the colony size (flip_one)" >&2
n=$(q 64 16)
steps=$(q 40000 20000)
for N in 10 20 40; do
    run "si3_n$N" si3_domains --set cells.count=$N --samples "$n" --set run.steps="$steps"
    an "si3_n$N" domains
done
for s in 0.1 10; do
    run "si3_n20_Kp$s" si3_domains --samples "$(q 32 8)" --set run.steps="$steps" \
        --set mechanisms.cil.K_prime=$s
    an "si3_n20_Kp$s" domains
    run "si3_n20_Fcil$s" si3_domains --samples "$(q 32 8)" --set run.steps="$steps" \
        --set mechanisms.cil.F_CIL="$(python3 -c "print(1.5*$s)")"
    an "si3_n20_Fcil$s" domains
done
for N in 20; do
    run "si3_n${N}_relocate" si3_domains --set cells.count=$N --samples "$n" \
        --set run.steps="$steps" --set mechanisms.cil.plugin=relocate
    an "si3_n${N}_relocate" domains
done

echo "== Fig 2: the paper's sample and two-domain profiles" >&2
run fig2 cluster50_random
for w in polarity tension traction spring-tension half-length; do fig fig2 $w; done
an fig2 domains
n=$(q 16 4)
profile() { # TAG STEPS [sets]
    local tag=$1 steps=$2
    shift 2
    run "$tag" cluster50_random --set cells.polarity=split --samples "$n" --set run.steps="$steps" \
        --set output.every=20 "$@"
    an "$tag" traction-profile --cells 25
    an "$tag" tension-profile --cells 25
    an "$tag" com --times 21
}
profile fig2_split 20000
profile fig2_split_half 10000
for c in "${ablate_cil[@]}"; do profile "fig2_split_cil-$c" 20000 --set mechanisms.cil.plugin="$c"; done

echo "== Fig 3: unequal domains and a thin domain" >&2
n=$(q 8 2)
for m in fig3_static_unequal fig3_translating; do
    run "$m" "$m" --samples "$n"
    an "$m" domains
    an "$m" tension-profile --cells 25
    for c in "${ablate_cil[@]}"; do
        run "$m-cil-$c" "$m" --samples "$n" --set mechanisms.cil.plugin="$c" --set output.every=100
        an "$m-cil-$c" domains
    done
done
for w in polarity tension traction; do
    fig fig3_static_unequal $w
    fig fig3_translating $w
done

echo "== Fig 4(b, c, f): release wave" >&2
n=$(q 8 2)
release() { # TAG [sets]
    local tag=$1
    shift
    run "$tag" fig4bc_release --samples "$n" "$@"
    an "$tag" release-wave --v1 "$v1" --t-cycle "$tc"
}
release fig4bc
for w in tension traction polarity spring-tension; do fig fig4bc $w; done
for c in "${ablate_cil[@]}"; do release "fig4bc_cil-$c" --set mechanisms.cil.plugin="$c" --set run.steps=6000; done
release fig4bc_div-none --set mechanisms.division.plugin=none --set run.steps=6000

echo "== Fig 4(f, g): wave speeds over the SI §5 parameter sets" >&2
# v1 and T_cycle depend on v_f only (the other changed settings act on
# cells in contact): one single-cell run per v_f
for vf in 2.5 3 5 7 10; do
    run "single_vf$vf" single_cell --set params.v_f=$vf --samples "$(q 8 2)" --set run.steps=5000 \
        --set output.every=100
    an "single_vf$vf" speed
done
sc() { jget "$out/json/single_vf$1.speed.json" "d[\"$2\"][\"mean\"]"; }
n=$(q 4 1)
for vf in 5 3 7; do
    for fhs in 1.5 1 2; do
        for l0 in 10 8 12; do
            tag="f4f_vf${vf}_Fhs${fhs}_l0$l0"
            run "$tag" fig4bc_release --samples "$n" --set run.steps=6000 --set params.v_f=$vf \
                --set params.F_hs=$fhs --set params.l0=$l0
            an "$tag" release-wave --v1 "$(sc "$vf" v1)"
        done
    done
done
n=$(q 8 1)
for vf in 5 2.5 10; do
    for dx in 15 20 30; do
        tag="f4g_vf${vf}_dx$dx"
        run "$tag" fig4de_division_reduced --samples "$n" --set run.steps="$(q 20000 10000)" \
            --set params.v_f=$vf --set cells.spacing=$dx --set params.l0=$((dx - 10))
        an "$tag" division-wave --t-cycle "$(sc "$vf" t_cycle)"
    done
done

echo "== Fig 4(d, e, g, h): division" >&2
n=$(q 8 2)
division() { # TAG STEPS [sets]
    local tag=$1 steps=$2
    shift 2
    run "$tag" fig4de_division_reduced --samples "$n" --set run.steps="$steps" "$@"
    an "$tag" com --times 11
    an "$tag" tension-profile --cells 25
    an "$tag" division-wave --t-cycle "$tc"
}
for steps in 20000 10000; do
    sfx=$([ "$steps" = 20000 ] && echo "" || echo "_half")
    division "div_reduced$sfx" "$steps"
    division "div_normal$sfx" "$steps" --set mechanisms.division.k_div=1
    division "div_more$sfx" "$steps" --set mechanisms.division.k_div=1 --set mechanisms.division.T_div=9
    division "div_none$sfx" "$steps" --set mechanisms.division.plugin=none
    division "div_above$sfx" "$steps" --set mechanisms.division.k_div=1 --set mechanisms.division.T_div=10.5
done
for c in "${ablate_cil[@]}"; do
    division "div_reduced_cil-$c" 20000 --set mechanisms.cil.plugin="$c"
    division "div_normal_cil-$c" 20000 --set mechanisms.division.k_div=1 --set mechanisms.cil.plugin="$c"
done
run fig4d fig4de_division_reduced
run fig4e fig4_division_more
for t in fig4d fig4e; do for w in tension traction; do fig $t $w; done; done

echo "== Fig 5: ring" >&2
n=$(q 8 2)
ring() { # TAG STEPS [sets]
    local tag=$1 steps=$2
    shift 2
    run "$tag" fig5_ring --samples "$n" --set run.steps="$steps" "$@"
    an "$tag" ring
}
ring ring 50000
ring ring_short 25000
for c in "${ablate_cil[@]}"; do ring "ring_cil-$c" 15000 --set mechanisms.cil.plugin="$c"; done
ring ring_div-none 15000 --set mechanisms.division.plugin=none
for w in polarity half-length tension spring-tension; do fig ring $w; done

echo "== Fig 6: durotaxis" >&2
n=$(q 32 8)
duro() { # TAG MODEL [sets]: at 5000 and 10000 steps (the same samples, a prefix)
    local tag=$1 model=$2
    shift 2
    run "$tag" "$model" --samples "$n" --set output.every=100 "$@"
    an "$tag" com --times 11
    run "${tag}_half" "$model" --samples "$n" --set output.every=100 --set run.steps=5000 "$@"
}
for g in k fd; do
    for s in 0 1.5e-3 3e-3; do
        duro "duro_${g}_s$s" "fig6_durotaxis_$g" --set mechanisms.substrate.slope=$s
    done
    duro "duro_${g}_s1.5e-3_div-none" "fig6_durotaxis_$g" --set mechanisms.division.plugin=none
    for c in "${ablate_cil[@]}"; do
        duro "duro_${g}_s1.5e-3_cil-$c" "fig6_durotaxis_$g" --set mechanisms.cil.plugin="$c"
    done
    fig "duro_${g}_s1.5e-3" com
    fig "duro_${g}_s1.5e-3_div-none" com
done
fig duro_k_s1.5e-3 polarity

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
echo "== report" >&2
python3 "$here/reproduce_report.py" "$out" "${REPRO_README:-$here/README.md}" --seconds $((end - start)) \
    --mode "$([ "$quick" = 1 ] && echo quick || echo full)"
echo "done in $((end - start)) s: $out/, ${REPRO_README:-models/README.md}" >&2
