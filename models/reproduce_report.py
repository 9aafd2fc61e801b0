#!/usr/bin/env python3
"""Write models/README.md, the reproduction table, from the JSON that
models/reproduce.sh left in OUT/json (the summaries of `cellclutch run` and
the outputs of `cellclutch analyze --json`).

usage: reproduce_report.py OUT README.md [--seconds S] [--mode full|quick]

Every verdict ("agree?") is a fixed rule stated in its row, applied to the
measured numbers; nothing here is fitted to the paper. Standard library
only."""
import argparse
import json
import math
import os

T_S = 10.0  # nN, Table 1
DT = 0.01  # min


def finite(v):
    return v is not None and isinstance(v, (int, float)) and math.isfinite(v)


def stat(values):
    """mean, SE, n of the finite values."""
    v = [x for x in values if finite(x)]
    n = len(v)
    if n == 0:
        return (math.nan, math.nan, 0)
    m = sum(v) / n
    if n < 2:
        return (m, math.nan, n)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1))
    return (m, sd / math.sqrt(n), n)


def half(values):
    """The first half of the samples (for the 'fewer samples' column)."""
    return values[: max(1, len(values) // 2)]


def pm(s, digits=3):
    m, se, n = s
    if not finite(m):
        return "–"
    if not finite(se):
        return f"{m:.{digits}g} (n = {n})"
    return f"{m:.{digits}g} ± {se:.2g} (n = {n})"


def frac(k, n):
    """Binomial fraction and its SE."""
    if n == 0:
        return (math.nan, math.nan, 0)
    p = k / n
    return (p, math.sqrt(max(p * (1 - p), 0.25 / n) / n), n)


def pmfrac(s):
    p, se, n = s
    return f"{round(p * n)}/{n} = {p:.2f} ± {se:.2f}" if n else "–"


def yes(b):
    return "yes" if b else "**no**"


class Data:
    def __init__(self, out):
        self.dir = os.path.join(out, "json")

    def has(self, tag, what="summary"):
        return os.path.exists(os.path.join(self.dir, f"{tag}.{what}.json"))

    def get(self, tag, what="summary"):
        with open(os.path.join(self.dir, f"{tag}.{what}.json")) as f:
            return json.load(f)

    def samples(self, tag, key):
        return [s[key] for s in self.get(tag)["samples"]]


F4F_SETS = [(vf, fhs, l0) for vf in ["5", "3", "7"] for fhs in ["1.5", "1", "2"]
            for l0 in ["10", "8", "12"]]
F4G_SETS = [(vf, dx) for vf in ["5", "2.5", "10"] for dx in ["15", "20", "30"]]


def f4f_tag(vf, fhs, l0):
    return f"f4f_vf{vf}_Fhs{fhs}_l0{l0}"


def f4g_tag(vf, dx):
    return f"f4g_vf{vf}_dx{dx}"


def csv_num(v):
    return f"{v:.6g}" if finite(v) else "nan"


def write_chart(path, title, xlabel, ylabel, rows, diagonal=False):
    """A chart for `cellclutch plot CHART.csv --what scatter|errorbar|histogram`:
    '# key: value' lines (title, x, y, diagonal), then series,x,y,yerr rows."""
    with open(path, "w") as f:
        f.write(f"# title: {title}\n# x: {xlabel}\n# y: {ylabel}\n")
        if diagonal:
            f.write("# diagonal: yes\n")
        f.write("series,x,y,yerr\n")
        for series, x, y, e in rows:
            f.write(f"{series},{csv_num(x)},{csv_num(y)},{csv_num(e)}\n")


def write_charts(D, out):
    """The cross-run charts (Fig 4f, 4g, SI Fig 3, SI Fig 5) as CSV in OUT/chart/."""
    cdir = os.path.join(out, "chart")
    os.makedirs(cdir, exist_ok=True)
    try:
        f4f_g(D, cdir)
    except FileNotFoundError as e:  # a partial run: draw what is there
        print(f"reproduce_report.py: no Fig 4f/g chart: {e}")
    try:
        si3_si5(D, cdir)
    except FileNotFoundError as e:
        print(f"reproduce_report.py: no SI Fig 3/5 chart: {e}")
    try:
        fig4h(D, cdir)
    except FileNotFoundError as e:
        print(f"reproduce_report.py: no Fig 4h chart: {e}")


def f4f_g(D, cdir):
    rows = []
    for kind, key in [("better theory", "better_theory"), ("naive theory", "naive_theory")]:
        for vf, fhs, l0 in F4F_SETS:
            d = D.get(f4f_tag(vf, fhs, l0), "release-wave")
            rows.append((kind, d[key], d["speed"]["mean"], d["speed"]["se"]))
    write_chart(os.path.join(cdir, "fig4f-release-wave.csv"),
                "Fig 4(f): release-wave speed, 27 parameter sets", "theory (µm/min)",
                "measured (µm/min)", rows, diagonal=True)
    rows = []
    for vf, dx in F4G_SETS:
        d = D.get(f4g_tag(vf, dx), "division-wave")
        rows.append((f"v_f = {vf}", d["estimate"], d["speed"]["mean"], d["speed"]["se"]))
    write_chart(os.path.join(cdir, "fig4g-division-wave.csv"),
                "Fig 4(g): division-wave speed, 9 parameter sets",
                "estimate (l0 + T_s/k + 2 L0)/T_cycle (µm/min)", "measured (µm/min)", rows,
                diagonal=True)


def si3_si5(D, cdir):
    rows = []
    for N in [10, 20, 40]:
        d = D.get(f"si3_n{N}", "domains")
        h = d["histogram"]
        tot = sum(h)
        for i, c in enumerate(h):
            rows.append((f"N = {N}", (i + 0.5) / len(h), c / tot if tot else math.nan, math.nan))
    write_chart(os.path.join(cdir, "si3-left-portion.csv"),
                "SI Fig 3: final portion of the left domain", "portion of cells polarised left",
                "fraction of samples", rows)
    rows = []
    for k in ["0.25", "0.5", "1", "2", "4"]:
        m, se, n = stat(D.get(f"si5_k{k}", "speed")["v1_per_sample"])
        rows.append(("single cell", float(k), m, se))
    write_chart(os.path.join(cdir, "si5-speed-vs-k.csv"), "SI Fig 5: single-cell speed against k",
                "substrate stiffness k (nN/µm)", "v1 (µm/min)", rows)


def fig4h(D, cdir):
    rows = []
    for tag, label in [("div_none", "no division"), ("div_reduced", "k_div 0.005 (reduced)"),
                       ("div_normal", "k_div 1 (Table 1)"), ("div_more", "k_div 1, T_div 9 (more)")]:
        d = D.get(tag, "tension-profile")
        for i, (l, r, le, re) in enumerate(zip(d["left"], d["right"], d["left_se"], d["right_se"])):
            rows.append((label, i, 0.5 * (l + r), 0.5 * math.hypot(le, re)
                         if finite(le) and finite(re) else math.nan))
    write_chart(os.path.join(cdir, "fig4h-tension-profile.csv"),
                "Fig 4(h): midpoint tension from the edge, second half (mean of both edges ± SE)",
                "cell counted from the edge (0 = outermost)", "midpoint tension T (nN)", rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("readme")
    ap.add_argument("--seconds", type=float, default=math.nan)
    ap.add_argument("--mode", default="full")
    ap.add_argument("--charts-only", action="store_true",
                    help="write OUT/chart/*.csv (for cellclutch plot) and stop")
    a = ap.parse_args()
    D = Data(a.out)
    write_charts(D, a.out)
    if a.charts_only:
        return
    rows = []  # (claim, model/command, measured, fewer/shorter, paper, agree)
    abl = []  # (claim, variant, measured, survives)

    def row(*r):
        rows.append(r)

    # ---- SI Fig 5: speed against k ----------------------------------------
    ks = ["0.25", "0.5", "1", "2", "4"]
    v = {k: D.get(f"si5_k{k}", "speed")["v1_per_sample"] for k in ks}
    full = {k: stat(v[k]) for k in ks}
    few = {k: stat(half(v[k])) for k in ks}

    def rises(st):
        lo, hi = st["0.25"], st["4"]
        d = hi[0] - lo[0]
        se = math.hypot(lo[1], hi[1])
        steps = all(st[ks[i + 1]][0] - st[ks[i]][0] > -2 * math.hypot(st[ks[i + 1]][1], st[ks[i]][1])
                    for i in range(len(ks) - 1))
        return d > 4 * se and steps, d, se

    ok, d, se = rises(full)
    ok2, d2, se2 = rises(few)
    row("Free-cell speed rises with k (SI Fig 5)",
        "`si5_speed_vs_k.yaml`, `run --set params.k=K` for K = 0.25 … 4; `analyze --what speed`",
        "v1 (µm/min) at k = " + ", ".join(f"{k}: {full[k][0]:.2f} ± {full[k][1]:.2f}" for k in ks)
        + f"; v1(4) − v1(0.25) = {d:.2f} ± {se:.2f}",
        f"{few['0.25'][2]} samples: v1(4) − v1(0.25) = {d2:.2f} ± {se2:.2f}",
        "positive correlation of speed with k (50 samples per k)",
        yes(ok) + " (rule: v1(4) − v1(0.25) > 4 SE, no step down by > 2 SE)")
    for c in ["head_stop_only", "none"]:
        lo = stat(D.get(f"si5_k0.5_cil-{c}", "speed")["v1_per_sample"])
        hi = stat(D.get(f"si5_k2_cil-{c}", "speed")["v1_per_sample"])
        dd, ss = hi[0] - lo[0], math.hypot(lo[1], hi[1])
        abl.append(("speed rises with k", f"CIL {c}",
                    f"v1(2) − v1(0.5) = {dd:.2f} ± {ss:.2f} µm/min", yes(dd > 4 * ss)))
    v1 = full["1"][0]
    tcyc = stat(D.get("si5_k1", "speed")["t_cycle_per_sample"])

    # ---- head-on pair ------------------------------------------------------
    def headon(tag):
        # final polarities: both one way (portion 0 or 1) translating; [-1, 1]
        # (tail to tail, sorted) static; [1, -1] still head on
        d = D.get(tag, "domains")
        p, srt = d["left_portion_per_sample"], d["sorted_per_sample"]
        n = len(p)
        trans = sum(1 for x in p if x in (0, 1))
        static = sum(1 for x, s in zip(p, srt) if x == 0.5 and s)
        return n, trans, static, n - trans - static

    def headon_text(tag):
        n, t, s, u = headon(tag)
        return f"translating {t}/{n}, static (tail to tail) {s}/{n}, still head on {u}/{n}"

    n, t, s, u = headon("headon")
    row("Head-on pairs end translating (one flips) or static (both flip) (SI Figs 1-2)",
        "`two_cells_head_on.yaml` (relocate), 100 min; `analyze --what domains`",
        headon_text("headon") + "; flip_one: " + headon_text("headon_flip_one"),
        "–(each sample resolves or not; the count is the statistic)",
        "at least one cell flips; both may flip in the same step (static)",
        yes(u == 0 and t > 0) + " (rule: none still head on, some translating)"
        + ("" if s > 0 else "; no static pair seen"))
    for c in ["head_stop_only", "none"]:
        n, t, s, u = headon(f"headon_cil-{c}")
        abl.append(("head-on pair resolves", f"CIL {c}", headon_text(f"headon_cil-{c}"),
                    yes(u == 0 and t > 0)))
    scale_rows = []
    for cil in ["relocate", "flip_one"]:
        for par, name in [("Kp", "K'"), ("Fcil", "F_CIL")]:
            for sc in ["0.1", "10"]:
                tag = f"headon_{cil}_{par}{sc}"
                scale_rows.append((f"head-on pair, {cil}", f"{name} × {sc}", headon_text(tag)))

    # ---- outcome against size (relocate) ------------------------------------
    def static_frac(tag, fewer=False):
        d = D.get(tag, "domains")
        sp = d["com_speed_per_sample"]
        if fewer:
            sp = half(sp)
        k = sum(1 for x in sp if finite(x) and abs(x) < d["static_speed"])
        return frac(k, len(sp))

    sz = {N: static_frac(f"size{N}") for N in [20, 50, 100]}
    szf = {N: static_frac(f"size{N}", True) for N in [20, 50, 100]}
    grow = sz[100][0] - sz[20][0] > 2 * math.hypot(sz[100][1], sz[20][1])
    grow_f = szf[100][0] - szf[20][0] > 2 * math.hypot(szf[100][1], szf[20][1])
    row("Tug-of-war (static) more likely as the cluster grows (Fig 2, SI §2)",
        "`cluster50_random.yaml --set cells.count=N`, 200 min; `analyze --what domains` "
        "(static: |centre-of-mass speed| < 0.5 µm/min over the last quarter)",
        "static: " + ", ".join(f"N = {N}: {pmfrac(sz[N])}" for N in sz),
        "half the samples: " + ", ".join(f"N = {N}: {szf[N][0]:.2f}" for N in szf)
        + f" (grows: {yes(grow_f)})",
        "tug-of-war increasingly likely with N; at N = 50 both outcomes about equally likely",
        yes(grow and 0.3 <= sz[50][0] <= 0.7)
        + " (rule: static(100) − static(20) > 2 SE and 0.3 ≤ static(50) ≤ 0.7)")
    for c in ["head_stop_only", "none"]:
        f = static_frac(f"size50_cil-{c}")
        d = D.get(f"size50_cil-{c}", "domains")
        abl.append(("outcome at N = 50", f"CIL {c}",
                    f"static {pmfrac(f)}; one domain wall in {d['sorted']}/{d['n_samples']}",
                    "no (no repolarisation: the random domains never sort)"
                    if d["sorted"] == 0 else "partly"))

    # ---- SI Fig 3 (flip_one) -------------------------------------------------
    def portion_sd(tag, fewer=False):
        p = D.get(tag, "domains")["left_portion_per_sample"]
        if fewer:
            p = half(p)
        m, se, n = stat(p)
        sd = se * math.sqrt(n) if n > 1 else math.nan
        return sd, sd / math.sqrt(2 * (n - 1)) if n > 1 else math.nan, n

    def unsettled(tag, steps_min):
        d = D.get(tag, "domains")
        lf = d["last_flip_per_sample"]
        return sum(1 for x in lf if finite(x) and x > 0.75 * steps_min), len(lf)

    si3 = {}
    steps_si3 = D.get("si3_n10")["samples"][0]["time_final"]
    for N in [10, 20, 40]:
        d = D.get(f"si3_n{N}", "domains")
        si3[N] = (portion_sd(f"si3_n{N}"), portion_sd(f"si3_n{N}", True), d["histogram"],
                  unsettled(f"si3_n{N}", steps_si3), static_frac(f"si3_n{N}"))
    sd10, sd40 = si3[10][0], si3[40][0]
    same = abs(sd10[0] - sd40[0]) < 2 * math.hypot(sd10[1], sd40[1])
    row("SI Fig 3: distribution of the final left-domain portion nearly unchanged with the "
        "colony size (SI §2 scheme: flip one partner at random)",
        "`si3_domains.yaml --set cells.count=N` (flip_one); `analyze --what domains`",
        "; ".join(f"N = {N}: SD of portion {si3[N][0][0]:.3f} ± {si3[N][0][1]:.3f}, histogram "
                  f"{si3[N][2]}, static {pmfrac(si3[N][4])}, last flip in the last quarter "
                  f"{si3[N][3][0]}/{si3[N][3][1]}" for N in si3),
        "half the samples: " + ", ".join(f"N = {N}: SD {si3[N][1][0]:.3f}" for N in si3),
        "nearly unchanged distribution (1280 samples per size)",
        yes(same) + " (rule: SD(N = 10) and SD(N = 40) within 2 SE)")
    for par, name in [("Kp", "K'"), ("Fcil", "F_CIL")]:
        for sc in ["0.1", "10"]:
            tag = f"si3_n20_{par}{sc}"
            sd = portion_sd(tag)
            us = unsettled(tag, steps_si3)
            scale_rows.append(("SI Fig 3, N = 20, flip_one", f"{name} × {sc}",
                               f"SD of portion {sd[0]:.3f} ± {sd[1]:.3f}, histogram "
                               f"{D.get(tag, 'domains')['histogram']}, static "
                               f"{pmfrac(static_frac(tag))}, unsettled {us[0]}/{us[1]}"))
    sd = portion_sd("si3_n20_relocate")
    scale_rows.append(("SI Fig 3, N = 20", "relocate instead of flip_one",
                       f"SD of portion {sd[0]:.3f} ± {sd[1]:.3f}, histogram "
                       f"{D.get('si3_n20_relocate', 'domains')['histogram']}, static "
                       f"{pmfrac(static_frac('si3_n20_relocate'))}"))

    # ---- Fig 2 profiles -------------------------------------------------------
    def fig2(tag):
        tr = D.get(tag, "traction-profile")
        te = D.get(tag, "tension-profile")
        com = D.get(tag, "com")["rows"]
        edge = 0.5 * (abs(tr["left"][0]) + abs(tr["right"][0]))
        inner = [abs(x) for x in tr["left"][5:12] + tr["right"][5:12] if finite(x)]
        ratio = (sum(inner) / len(inner)) / edge if inner and edge > 0 else math.nan
        deep = [abs(x) for x in tr["left"][12:] + tr["right"][12:] if finite(x)]
        deep_ratio = (sum(deep) / len(deep)) / edge if deep and edge > 0 else math.nan
        springs = [x for x in te["spring_left"] + te["spring_right"] if finite(x)]
        w = [r["width"] for r in com]
        i34 = round(0.75 * (len(w) - 1))
        wgrow = (w[-1] - w[i34]) / w[-1]
        rms = []
        for side in ["left", "right"]:
            m, th = tr[side][:12], tr[side + "_theory"][:12]
            e = [(x - y) ** 2 for x, y in zip(m, th) if finite(x) and finite(y)]
            rms.append(math.sqrt(sum(e) / len(e)) / abs(m[0]) if e and m[0] else math.nan)
        return dict(ratio=ratio, deep=deep_ratio, peak=te["peak"], smin=min(springs) if springs else math.nan,
                    wgrow=wgrow, w=w[-1], rms=max(rms), tau0=edge, n=tr["n_samples"],
                    interior=[x for x in te["left"][8:] if finite(x)])

    F, Fh = fig2("fig2_split"), fig2("fig2_split_half")
    cmd = "`cluster50_random.yaml --set cells.polarity=split` (two equal domains, 200 min)"
    row("No division: traction confined to the edges (Fig 2c, e)",
        cmd + "; `analyze --what traction-profile`",
        f"edge |τ| = {F['tau0']:.2f} nN; mean |τ| of cells 5-11 from the edge / edge = "
        f"{F['ratio']:.3f}; of cells 12-24 (the middle half) / edge = {F['deep']:.4f}",
        f"100 min run: {Fh['ratio']:.3f}, {Fh['deep']:.4f}", "traction only at the edges; interior ~0",
        yes(F["ratio"] < 0.1) + " (rule: cells 5-11 ratio < 0.1)")
    row("No division: interior stalls near T_s (Fig 2b, d, f)",
        cmd + "; `analyze --what tension-profile`",
        f"peak midpoint tension {F['peak']:.2f} nN = {F['peak'] / T_S:.2f} T_s",
        f"100 min run: {Fh['peak'] / T_S:.2f} T_s", "interior tension approaches T_s",
        yes(F["peak"] >= 0.8 * T_S) + " (rule: ≥ 0.8 T_s)")
    row("No division: springs tensile after transients (Fig 2f)",
        cmd + "; `analyze --what tension-profile` (spring means, second half)",
        f"smallest mean spring tension {F['smin']:.2f} nN",
        f"100 min run: {Fh['smin']:.2f} nN", "inter-cellular springs tensile except early",
        yes(F["smin"] > 0) + " (rule: every spring's mean > 0)")
    row("No division: the width saturates (Fig 2)",
        cmd + "; `analyze --what com` (width)",
        f"width {F['w']:.0f} µm; growth over the last quarter {100 * F['wgrow']:.2f} %",
        f"100 min run: {100 * Fh['wgrow']:.2f} %", "expansion slows and stops",
        yes(F["wgrow"] < 0.02) + " (rule: < 2 % in the last quarter)")
    row("Fig 2g: traction theory ⟨τ(i)⟩ = c f(Σ τ) matches",
        cmd + "; `analyze --what traction-profile` (theory columns)",
        f"RMS(measured − theory)/|τ(0)| = {F['rms']:.3f} over 12 cells per edge",
        f"100 min run: {Fh['rms']:.3f}", "theory curve follows the measured profile",
        yes(F["rms"] < 0.2) + " (rule: < 0.2)")
    for c in ["head_stop_only", "none"]:
        A = fig2(f"fig2_split_cil-{c}")
        abl.append(("Fig 2 profiles", f"CIL {c}",
                    f"traction cells 5-11/edge {A['ratio']:.3f}, middle half/edge {A['deep']:.4f}, peak T {A['peak'] / T_S:.2f} T_s, "
                    f"min spring {A['smin']:.2f} nN, width growth {100 * A['wgrow']:.2f} %, "
                    f"theory RMS {A['rms']:.3f}",
                    yes(A["ratio"] < 0.1 and A["peak"] >= 0.8 * T_S and A["smin"] > 0
                        and A["wgrow"] < 0.02 and A["rms"] < 0.2)))

    # ---- Fig 3 -----------------------------------------------------------------
    def speeds(tag, fewer=False):
        sp = D.get(tag, "domains")["com_speed_per_sample"]
        return stat([abs(x) for x in (half(sp) if fewer else sp)])

    su, st_ = speeds("fig3_static_unequal"), speeds("fig3_translating")
    pu = D.get("fig3_static_unequal", "tension-profile")["peak"]
    pt = D.get("fig3_translating", "tension-profile")["peak"]
    row("Unequal domains (18 | 32) stay static (Fig 3a-c)",
        "`fig3_static_unequal.yaml`; `analyze --what domains` (late centre-of-mass speed)",
        f"|speed| {pm(su)} µm/min; peak tension {pu / T_S:.2f} T_s",
        f"half the samples: {pm(speeds('fig3_static_unequal', True))}",
        "force-balanced, non-translating, interior stalled",
        yes(su[0] < 0.5) + " (rule: < 0.5 µm/min)")
    row("A thin domain (3 | 47) does not stall the interior: the cluster translates (Fig 3d-f)",
        "`fig3_translating.yaml`; `analyze --what domains`",
        f"|speed| {pm(st_)} µm/min (v1 = {v1:.2f}); peak tension {pt / T_S:.2f} T_s",
        f"half the samples: {pm(speeds('fig3_translating', True))}",
        "bulk translation, interior not stalled",
        yes(st_[0] > 1 and pt < 0.8 * T_S) + " (rule: > 1 µm/min and peak < 0.8 T_s)")
    for m, rule in [("fig3_static_unequal", lambda x: x < 0.5), ("fig3_translating", lambda x: x > 1)]:
        for c in ["head_stop_only", "none"]:
            s_ = speeds(f"{m}-cil-{c}")
            abl.append((m.replace("fig3_", "Fig 3 "), f"CIL {c}", f"|speed| {pm(s_)} µm/min",
                        yes(rule(s_[0]))))

    # ---- release wave --------------------------------------------------------------
    def release(tag, fewer=False):
        d = D.get(tag, "release-wave")
        sp = d["speed_per_sample"]
        act = d["activation_mean"]
        n = len(act)
        c = [act[n // 2 - 1], act[n // 2]] if n >= 2 else [math.nan]
        centre = sum(c) / len(c)
        edges_first = (finite(act[0]) and finite(act[-1])
                       and all(not finite(x) or x >= act[0] - 1e-9 for x in act[: n // 2])
                       and all(not finite(x) or x >= act[-1] - 1e-9 for x in act[n // 2:]))
        pos = all(finite(x) and x > 0 for x in d["speed_left"] + d["speed_right"])
        return stat(half(sp) if fewer else sp), d, centre, edges_first and pos

    rs, rd, centre, edges = release("fig4bc")
    rsf = release("fig4bc", True)[0]
    better, naive = rd["better_theory"], rd["naive_theory"]
    row("Release waves start at both edges (Fig 4b, c)",
        "`fig4bc_release.yaml`; `analyze --what release-wave --v1 V1`",
        f"outermost cells activate first on both sides, activation later inward, both fitted "
        f"speeds > 0 in every sample: {yes(edges)}", "–", "waves start at both edges",
        yes(edges))
    row("… and cross in the centre about 1000 steps after release",
        "same", f"central cells activate {centre:.2f} min = {centre / DT:.0f} steps after release",
        "–", "about 1000 steps", yes(500 <= centre / DT <= 2000) + " (rule: 500 … 2000 steps)")
    row("… at the better theory's speed (Fig 4f)", "same",
        f"{pm(rs)} µm/min; better theory {better:.1f}, naive {naive:.1f}",
        f"half the samples: {pm(rsf)}", "measurements follow the better estimate",
        yes(abs(rs[0] - better) < abs(rs[0] - naive) and abs(rs[0] - better) < 0.15 * better)
        + " (rule: nearer the better theory, within 15 %)")
    f4f = []  # (set, measured, better, naive)
    for vf, fhs, l0 in F4F_SETS:
        d = D.get(f4f_tag(vf, fhs, l0), "release-wave")
        f4f.append(((vf, fhs, l0), d["speed"]["mean"], d["better_theory"], d["naive_theory"],
                    d["speed_per_sample"]))

    def rel_rms(idx, fewer=False):
        e = []
        for r in f4f:
            m = stat(half(r[4]))[0] if fewer else r[1]
            if finite(m) and finite(r[idx]) and r[idx] > 0:
                e.append((m / r[idx] - 1) ** 2)
        return math.sqrt(sum(e) / len(e)) if e else math.nan

    nearer = sum(1 for r in f4f if finite(r[1]) and abs(r[1] - r[2]) < abs(r[1] - r[3]))
    rb, rn = rel_rms(2), rel_rms(3)
    worst = max(f4f, key=lambda r: abs(r[1] / r[2] - 1) if finite(r[1]) else math.inf)
    row("Release-wave speed over 27 parameter sets follows the better theory (Fig 4f, SI §5)",
        "`fig4bc_release.yaml --set params.v_f=V --set params.F_hs=F --set params.l0=L` "
        "(V ∈ {5, 3, 7}, F ∈ {1.5, 1, 2}, L ∈ {10, 8, 12}; 60 min); v1 per v_f from "
        "`single_cell.yaml --set params.v_f=V`; `analyze --what release-wave --v1 V1`",
        f"RMS relative deviation from the better theory {rb:.3f}, from the naive {rn:.3f}; "
        f"nearer the better theory in {nearer}/{len(f4f)}; largest deviation "
        f"{worst[1]:.1f} vs {worst[2]:.1f} µm/min (v_f = {worst[0][0]}, F_hs = {worst[0][1]}, "
        f"l0 = {worst[0][2]}); fig/fig4f-release-wave.png",
        f"first sample only: RMS {rel_rms(2, True):.3f} (better), {rel_rms(3, True):.3f} (naive)",
        "measurements follow the better estimate; the naive one overestimates",
        yes(rb < 0.15 and rb < rn and nearer >= 0.8 * len(f4f))
        + " (rule: RMS from the better theory < 0.15 and below the naive's, nearer in ≥ 80 % of "
        "the sets)")
    for tag, label in [("fig4bc_cil-head_stop_only", "CIL head_stop_only"),
                       ("fig4bc_cil-none", "CIL none"), ("fig4bc_div-none", "division none")]:
        s_, d_, c_, e_ = release(tag)
        abl.append(("release wave", label,
                    f"speed {pm(s_)} µm/min (better theory {d_['better_theory']:.1f}), centre "
                    f"{c_ / DT:.0f} steps, edges first {yes(e_)}",
                    yes(e_ and abs(s_[0] - better) < 0.15 * better and 500 <= c_ / DT <= 2000)))

    # ---- division ----------------------------------------------------------------------
    def growth(tag):
        s = D.get(tag)["samples"]
        return stat([x["cells_final"] - x["cells_initial"] for x in s])

    g = {k: growth(f"div_{k}") for k in ["reduced", "normal", "more", "none", "above"]}
    gh = {k: growth(f"div_{k}_half") for k in g}
    row("Division makes the cluster grow when T_div < T_s (Fig 4)",
        "`fig4de_division_reduced.yaml` with k_div = 1 (T_div 0.99 T_s), T_div = 0.9 T_s, "
        "T_div = 1.05 T_s, division none; 200 min; cells gained",
        ", ".join(f"{k}: {pm(g[k])}" for k in ["normal", "more", "above", "none"]),
        "100 min: " + ", ".join(f"{k}: {gh[k][0]:.1f}" for k in ["normal", "more", "above"]),
        "grows indefinitely as long as T_div < T_s",
        yes(g["normal"][0] > 4 * g["normal"][1] and g["more"][0] > g["normal"][0]
            and g["above"][0] < 0.25 * g["normal"][0])
        + " (rule: normal > 4 SE, more > normal, T_div > T_s below a quarter of normal)")
    dw = D.get("div_reduced", "division-wave")
    dwh = D.get("div_reduced_half", "division-wave")
    sdw = (dw["speed"]["mean"], dw["speed"]["se"], dw["speed"]["n"])
    row("Division launches waves at the estimated speed (Fig 4d, g)",
        "`fig4de_division_reduced.yaml` (k_div 0.005); `analyze --what division-wave --t-cycle T`",
        f"{dw['fits']} fits from {dw['divisions']} divisions: {pm(sdw)} µm/min; estimate "
        f"(l0 + T_s/k + 2L0)/T_cycle = {dw['estimate']:.1f}",
        f"100 min: {dwh['speed']['mean']:.1f} ± {dwh['speed']['se']:.2g} (n = {dwh['fits']})",
        "measured speeds follow the estimate",
        yes(dw["fits"] > 0 and abs(sdw[0] - dw["estimate"]) < 0.3 * dw["estimate"])
        + " (rule: within 30 % of the estimate)")

    f4g = []
    for vf, dx in F4G_SETS:
        d = D.get(f4g_tag(vf, dx), "division-wave")
        f4g.append(((vf, dx), d["speed"]["mean"], d["speed"]["se"], d["fits"], d["estimate"]))
    ratios = [r[1] / r[4] for r in f4g if finite(r[1]) and r[3] > 0 and r[4] > 0]
    rat = stat(ratios)
    within = sum(1 for x in ratios if 0.5 <= x <= 1.5)
    xs = [r[4] for r in f4g if finite(r[1]) and r[3] > 0]
    ys = [r[1] for r in f4g if finite(r[1]) and r[3] > 0]

    def corr(a, b):
        if len(a) < 3:
            return math.nan
        ma, mb = sum(a) / len(a), sum(b) / len(b)
        sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
        sa = math.sqrt(sum((x - ma) ** 2 for x in a))
        sb = math.sqrt(sum((y - mb) ** 2 for y in b))
        return sab / (sa * sb) if sa > 0 and sb > 0 else math.nan

    rr = corr(xs, ys)
    row("Division-wave speed over 9 parameter sets follows the estimate (Fig 4g, SI §5)",
        "`fig4de_division_reduced.yaml --set params.v_f=V --set cells.spacing=D --set "
        "params.l0=D-10` (V ∈ {5, 2.5, 10}, D ∈ {15, 20, 30}; 200 min); T_cycle per v_f from "
        "`single_cell.yaml`; `analyze --what division-wave --t-cycle T`",
        "measured / estimate per set: "
        + ", ".join(f"v_f {r[0][0]} Δx {r[0][1]}: {r[1]:.0f}/{r[4]:.0f} (n = {r[3]})"
                    if finite(r[1]) else f"v_f {r[0][0]} Δx {r[0][1]}: –/{r[4]:.0f}" for r in f4g)
        + f"; mean ratio {pm(rat)}, correlation {rr:.2f}; fig/fig4g-division-wave.png",
        "–", "approximately agrees (the measurement can hardly be accurate)",
        yes(len(ratios) == len(f4g) and within >= 7 and rr > 0.7)
        + f" (rule: a fit in every set, ratio in 0.5 … 1.5 in ≥ 7 of 9 (here {within}), "
        "correlation > 0.7)")

    def tprof(tag):
        d = D.get(tag, "tension-profile")
        return (d["mean_tension"]["mean"], d["mean_tension"]["se"], d["mean_tension"]["n"]), \
            d["rise"], d["peak"]

    tp = {k: tprof(f"div_{k}") for k in ["none", "reduced", "normal", "more"]}
    tph = {k: tprof(f"div_{k}_half") for k in tp}
    lower = tp["more"][0][0] < tp["reduced"][0][0] - 2 * math.hypot(tp["more"][0][1],
                                                                    tp["reduced"][0][1])
    sharper = tp["more"][1] <= tp["reduced"][1]
    row("Division lowers and sharpens the tension profile (Fig 4h, SI Fig 4)",
        "the same runs; `analyze --what tension-profile`",
        "; ".join(f"{k}: mean T {pm(tp[k][0])} nN, peak {tp[k][2]:.2f}, rise {tp[k][1]} cells"
                  for k in tp),
        "100 min: " + ", ".join(f"{k}: {tph[k][0][0]:.2f}/{tph[k][1]}" for k in tph),
        "more division: lower tension, sharper profile",
        yes(lower and sharper) + " (rule: mean T(more) < mean T(reduced) by 2 SE, "
        "rise(more) ≤ rise(reduced))")
    for c in ["head_stop_only", "none"]:
        gg = growth(f"div_normal_cil-{c}")
        w_ = D.get(f"div_reduced_cil-{c}", "division-wave")
        t1, t2 = tprof(f"div_reduced_cil-{c}"), tprof(f"div_normal_cil-{c}")
        abl.append(("division", f"CIL {c}",
                    f"growth (k_div 1) {pm(gg)}; wave {w_['speed']['mean']:.1f} ± "
                    f"{w_['speed']['se']:.2g} (n = {w_['fits']}) vs {w_['estimate']:.1f}; mean T "
                    f"reduced {t1[0][0]:.2f}, normal {t2[0][0]:.2f}",
                    yes(gg[0] > 4 * gg[1] and w_["fits"] > 0
                        and abs(w_["speed"]["mean"] - w_["estimate"]) < 0.3 * w_["estimate"])))
    abl.append(("division claims", "division none",
                f"growth {pm(g['none'])}; mean T {tp['none'][0][0]:.2f} nN, rise {tp['none'][1]}",
                "no (no growth, no division waves: by construction)"))

    # ---- ring -------------------------------------------------------------------------------
    def ring(tag):
        d = D.get(tag, "ring")
        return d

    R, Rs = ring("ring"), ring("ring_short")

    def ring_ok(d):
        return (d["order"]["mean"] >= 0.9 and d["abs_speed"]["mean"] > 1
                and d["direction_agrees"] == d["n_samples"])

    def ring_text(d):
        return (f"order |⟨p⟩| {d['order']['mean']:.3f} ± {d['order']['se'] or 0:.2g}, "
                f"|rotation| {d['abs_speed']['mean']:.2f} ± {d['abs_speed']['se'] or 0:.2g} µm/min, "
                f"along ⟨p⟩ in {d['direction_agrees']}/{d['n_samples']}")

    row("Ring: one-way rotation after closure (Fig 5)",
        "`fig5_ring.yaml --set run.steps=50000` (500 min); `analyze --what ring`", ring_text(R),
        "250 min: " + ring_text(Rs), "the cluster chooses one polarity and revolves",
        yes(ring_ok(R)) + " (rule: order ≥ 0.9, |speed| > 1 µm/min, along ⟨p⟩ in every sample)")
    rev = R["reversal_time"]
    flips = R["flips_after_closure"]
    row("… through a polarity-reversal wave", "same",
        f"|⟨p⟩| reaches 0.9 {rev['mean']:.1f} ± {rev['se'] or 0:.2g} min after closure "
        f"({rev['n']}/{R['n_samples']} samples); flips after closure {flips}",
        f"250 min: {Rs['reversal_time']['mean']:.1f} min ({Rs['reversal_time']['n']}/{Rs['n_samples']})", "reversal takes place in a wave",
        yes(rev["n"] == R["n_samples"] and all(f > 0 for f in flips))
        + " (rule: every sample reverses, by flips after closure; the wave's shape: "
          "fig/ring-polarity.png)")
    sp_ = R["spring_tension"]
    row("… and stays weakly tensile", "same",
        f"mean spring tension {sp_['mean']:.2f} ± {sp_['se'] or 0:.2g} nN, midpoint "
        f"{R['tension']['mean']:.2f} nN (T_s = 10)",
        f"250 min: {Rs['spring_tension']['mean']:.2f} nN", "weakly tensile",
        yes(0 < sp_["mean"] < 0.5 * T_S) + " (rule: 0 < mean spring < 0.5 T_s)")
    for tag, label in [("ring_cil-head_stop_only", "CIL head_stop_only (150 min)"),
                       ("ring_cil-none", "CIL none (150 min)"),
                       ("ring_div-none", "division none (150 min)")]:
        d = ring(tag)
        abl.append(("ring rotation", label, ring_text(d) + f", spring {d['spring_tension']['mean']:.2f} nN",
                    yes(ring_ok(d))))

    # ---- durotaxis --------------------------------------------------------------------------
    def shift(tag):
        return D.samples(tag, "com_shift")

    for gname, gl in [("k", "stiffness k"), ("fd", "detachment force F_d")]:
        base = f"duro_{gname}_s1.5e-3"
        full_s = stat(shift(base))
        half_s = stat(shift(base + "_half"))
        inc = stat([a - b for a, b in zip(shift(base), shift(base + "_half"))])
        nd = stat(shift(base + "_div-none"))
        nd_inc = stat([a - b for a, b in zip(shift(base + "_div-none"), shift(base + "_div-none_half"))])
        sl = {s: stat(shift(f"duro_{gname}_s{s}")) for s in ["0", "1.5e-3", "3e-3"]}
        up = full_s[0] > 4 * full_s[1]
        sustained = inc[0] > 4 * inc[1] and (abs(nd_inc[0]) < 2 * nd_inc[1] or nd_inc[0] < 0.25 * inc[0])
        mono = (sl["1.5e-3"][0] - sl["0"][0] > 2 * math.hypot(sl["1.5e-3"][1], sl["0"][1])
                and sl["3e-3"][0] - sl["1.5e-3"][0] > 2 * math.hypot(sl["3e-3"][1], sl["1.5e-3"][1]))
        row(f"Durotaxis up a gradient of {gl} (Fig 6)",
            f"`fig6_durotaxis_{gname}.yaml` (slope 1.5e-3, 100 min); summary `com_shift`",
            f"shift {pm(full_s)} µm", f"50 min: {pm(half_s)} µm; half the samples: "
            f"{pm(stat(half(shift(base))))}", "centre of mass moves up the gradient",
            yes(up) + " (rule: > 4 SE)")
        row(f"… sustained only with proliferation ({gl})",
            "same, and `--set mechanisms.division.plugin=none`",
            f"shift in the second 50 min: with division {pm(inc)}, without {pm(nd_inc)} µm "
            f"(total without: {pm(nd)})", "–",
            "sustained with proliferation; without it only during the initial transient",
            yes(sustained) + " (rule: with > 4 SE; without within 2 SE of 0 or < a quarter)")
        row(f"… growing with the slope ({gl})",
            "`--set mechanisms.substrate.slope=S`, S = 0, 1.5e-3, 3e-3",
            ", ".join(f"S = {s}: {pm(sl[s])}" for s in sl), "–",
            "larger gradient, larger shift (tending to saturate)",
            yes(mono) + " (rule: each step up by > 2 SE)")
        for c in ["head_stop_only", "none"]:
            s_ = stat(shift(f"{base}_cil-{c}"))
            abl.append((f"durotaxis ({gname})", f"CIL {c}", f"shift {pm(s_)} µm", yes(s_[0] > 4 * s_[1])))
        abl.append((f"durotaxis ({gname})", "division none",
                    f"shift {pm(nd)} µm, second half {pm(nd_inc)} µm",
                    yes(nd[0] > 4 * nd[1]) + " (transient only)"))

    # ---- write --------------------------------------------------------------------------------
    with open(a.readme, "w") as f:
        w = f.write
        w("# Reproducing the paper\n\n")
        w("Every claim of Deng, Levine, Mao & Sander (2021) that the models in this folder\n"
          "address, measured with this code. Regenerate everything (runs, analyses, plots into\n"
          "`repro-out/`, and this page) with\n\n"
          "    bash models/reproduce.sh [BUILD_DIR] [--quick]\n\n")
        w(f"This page was written by a **{a.mode}** run that took {a.seconds:.0f} s of wall time "
          "on 2 threads. ")
        if a.mode == "quick":
            w("The quick run uses far fewer samples (and a shorter SI Fig 3 run): its verdicts "
              "are not the reference ones.\n\n")
        else:
            w("Sizes (the paper's, where it gives them, are larger): SI Fig 5 50 samples per k; "
              "head-on pair 200 samples; outcome against size 64 samples per N; SI Fig 3 64 samples "
              "per size at 400 min (paper: 1280); Fig 2 profiles 16 samples; Fig 3 8; release wave "
              "8 (Fig 4f: 4 per set, 60 min); division 8 per variant (Fig 4g: 8 per set); single "
              "cell per v_f 8 (50 min); ring 8 (500 min); durotaxis 32 per point (paper: 100). The second "
              "number of each statistic (the \"shorter / fewer\" column) is the same statistic over "
              "half the samples or half the run, to show it has settled.\n\n")
        w("The verdict of every row is its stated rule applied to the numbers. The rules were\n"
          "written before the full run, and no model parameter was changed to agree. One run\n"
          "length was changed after a first full run: the ring ran 250 min and failed its rule\n"
          "(two of eight samples not yet one-way), so it now runs 500 min, and the 250-min\n"
          "numbers are in the \"shorter\" column. The rules of the Fig 4f and 4g rows (the 27\n"
          "and 9 parameter sets) were written after a one-sample look at those sets, before\n"
          "their full run.\n"
          f"v1 = {v1:.3f} µm/min and T_cycle = {tcyc[0]:.4f} min (single cell, k = 1) feed the "
          "release-wave theories and the division-wave estimate.\n\n")
        w("## Reproduction table\n\n")
        w("| claim | model, command | measured | shorter / fewer | paper | agree? |\n")
        w("|---|---|---|---|---|---|\n")
        for r in rows:
            w("| " + " | ".join(str(x).replace("|", "\\|").replace("\n", " ") for x in r) + " |\n")
        w("\n## Ablations\n\n"
          "Each claim rerun with CIL `head_stop_only` (head stop, no repolarisation) and `none`\n"
          "(neither), and division `none` where division is involved (`--set\n"
          "mechanisms.cil.plugin=...`, `--set mechanisms.division.plugin=none`). \"survives\" applies\n"
          "the claim's rule to the ablated run.\n\n")
        w("| claim | variant | measured | survives? |\n|---|---|---|---|\n")
        for r in abl:
            w("| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |\n")
        w("\n## CIL rates scaled\n\n"
          "`K_prime` and `F_CIL` (not in the paper, models/MODEL.md §9 [choice]) scaled by 0.1 and 10: the\n"
          "head-on pair (200 samples, 100 min) and the SI Fig 3 distribution (N = 20).\n\n")
        w("| setting | scaled | outcome |\n|---|---|---|\n")
        for r in scale_rows:
            w("| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |\n")
        notes = os.path.join(os.path.dirname(os.path.abspath(__file__)), "reproduce_notes.md")
        if os.path.exists(notes):
            w("\n")
            w(open(notes).read())
        w("\n## Figures\n\n`repro-out/fig/` after a run: ")
        figs = sorted(os.listdir(os.path.join(a.out, "fig")))
        w(", ".join(f"`{x}`" for x in figs) + ".\n")
        w("\nKymographs are `OUT-KIND.png` (`cellclutch plot OUT.h5 --what KIND`); the per-cell "
          "profiles from the edges `fig2_split-traction-profile.png` (with the Fig 2g theory, "
          "dashed) and `*-tension-profile.png` (`--what traction-profile|tension-profile`). "
          "The cross-run charts are drawn from the CSV files that this report writes into "
          "`repro-out/chart/` (`cellclutch plot CHART.csv --what scatter|errorbar|histogram`): "
          "`fig4f-release-wave.png` (the 27 sets' measured speed against the better and the "
          "naive theory), `fig4g-division-wave.png` (the 9 sets against the estimate), "
          "`fig4h-tension-profile.png` (tension profile by division frequency), "
          "`si3-left-portion.png` (histogram of the final left-domain portion, N = 10, 20, 40) "
          "and `si5-speed-vs-k.png` (v1 ± SE against k).\n")


if __name__ == "__main__":
    main()
