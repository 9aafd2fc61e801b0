#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write models/README.md, the reproduction table, from the JSON that
models/reproduce.sh left in OUT/json (the summaries of `cellclutch run` and
the outputs of `cellclutch analyze --json`).

usage: reproduce_report.py OUT README.md [--charts-only | --no-charts]

The runs behind the page (date, parts, passes, sizes, wall and CPU time) are
the records that models/reproduce.sh leaves in OUT/json/part.*.json.

Every verdict ("agree?") is the rule of models/claims.json (its text and its
numbers, "params"), fixed before the run and applied to the measured
numbers, for the paper's scheme (held, dt = 0.01) and for midstep (the
`__mid` tags). Nothing here is fitted to the paper, and no number on the page
is typed by hand. Standard library only."""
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


SI3_N = [10, 20, 40, 100]


def hist11(portions):
    """11 bins of width 0.1 centred on 0, 0.1, …, 1 (0.9 and 1.0 apart)."""
    h = [0] * 11
    for p in portions:
        if finite(p):
            h[min(10, max(0, int(math.floor(p * 10 + 0.5))))] += 1
    return h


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
    for N in SI3_N:
        h = hist11(D.get(f"si3_n{N}", "domains")["left_portion_per_sample"])
        tot = sum(h)
        for i, c in enumerate(h):
            rows.append((f"N = {N}", i / 10, c / tot if tot else math.nan, math.nan))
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


class V:
    """The data of one pass: the paper's scheme (sfx "") or midstep ("__mid")."""

    def __init__(self, D, sfx):
        self.D, self.sfx = D, sfx

    def get(self, tag, what="summary"):
        return self.D.get(tag + self.sfx, what)

    def samples(self, tag, key):
        return [s[key] for s in self.get(tag)["samples"]]

    def fr(self, tag, kind, key):
        return [s[key] for s in self.get(tag, "frames-" + kind)["samples"]]


def boot(values, fn, n, seed=1):
    """Bootstrap SE of fn over resamples of values (a fixed seed: the page is
    reproducible)."""
    import random
    rng = random.Random(seed)
    v = list(values)
    if len(v) < 2:
        return math.nan
    out = []
    for _ in range(n):
        r = [v[rng.randrange(len(v))] for _ in v]
        x = fn(r)
        if finite(x):
            out.append(x)
    if len(out) < 2:
        return math.nan
    m = sum(out) / len(out)
    return math.sqrt(sum((x - m) ** 2 for x in out) / (len(out) - 1))


def sd(v):
    v = [x for x in v if finite(x)]
    if len(v) < 2:
        return math.nan
    m = sum(v) / len(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))


def median(v):
    v = sorted(x for x in v if finite(x))
    if not v:
        return math.nan
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def f2(x, d=2):
    return f"{x:.{d}f}" if finite(x) else "–"


def hyp(*a):
    return math.sqrt(sum(x * x for x in a if finite(x)))


def corr(a, b):
    if len(a) < 3:
        return math.nan
    ma, mb = sum(a) / len(a), sum(b) / len(b)
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    sa = math.sqrt(sum((x - ma) ** 2 for x in a))
    sb = math.sqrt(sum((y - mb) ** 2 for y in b))
    return sab / (sa * sb) if sa > 0 and sb > 0 else math.nan


# ---- the rows: one function per claim id, (V, params, main) -> dict with
# m (measured), few (shorter / fewer, main pass only), short (for the dt
# column) and ok (True, False, or None: the rule cannot be applied)
ROWS = {}


def rowfn(fn):
    ROWS[fn.__name__] = fn
    return fn


@rowfn
def si5_speed_k(v, p, main):
    ks = ["0.25", "0.5", "1", "2", "4"]
    vals = {k: v.get(f"si5_k{k}", "speed")["v1_per_sample"] for k in ks}

    def rises(st):
        d = st["4"][0] - st["0.25"][0]
        se = hyp(st["4"][1], st["0.25"][1])
        steps = all(st[ks[i + 1]][0] - st[ks[i]][0] > -p["se_step"] * hyp(st[ks[i + 1]][1], st[ks[i]][1])
                    for i in range(len(ks) - 1))
        return d > p["se_up"] * se and steps, d, se
    full = {k: stat(vals[k]) for k in ks}
    ok, d, se = rises(full)
    few = {k: stat(half(vals[k])) for k in ks}
    ok2, d2, se2 = rises(few)
    return dict(m="v1 (µm/min) at k = " + ", ".join(f"{k}: {full[k][0]:.2f} ± {full[k][1]:.2f}" for k in ks)
                + f"; v1(4) − v1(0.25) = {d:.2f} ± {se:.2f}",
                few=f"{few['0.25'][2]} samples: {d2:.2f} ± {se2:.2f} ({yes(ok2)})",
                short=f"{d:.2f} ± {se:.2f}", ok=ok)


def headon_counts(v, tag):
    d = v.get(tag, "domains")
    p, srt = d["left_portion_per_sample"], d["sorted_per_sample"]
    n = len(p)
    trans = sum(1 for x in p if x in (0, 1))
    static = sum(1 for x, s in zip(p, srt) if x == 0.5 and s)
    return n, trans, static, n - trans - static


def headon_text(v, tag):
    n, t, s, u = headon_counts(v, tag)
    return (f"translating {pmfrac(frac(t, n))}, static (tail to tail) {pmfrac(frac(s, n))}, "
            f"still head on {u}/{n}")


@rowfn
def headon_outcomes(v, p, main):
    n, t, s, u = headon_counts(v, "headon")
    try:
        fo = "; flip_one (one partner by construction): " + headon_text(v, "headon_flip_one")
    except FileNotFoundError:
        fo = ""
    return dict(m="relocate: " + headon_text(v, "headon") + fo,
                few="– (a count)", short=f"static {s}/{n}", ok=u == 0 and t > 0 and s > 0)


def static_frac(v, tag, fewer=False):
    d = v.get(tag, "domains")
    sp = d["com_speed_per_sample"]
    if fewer:
        sp = half(sp)
    k = sum(1 for x in sp if finite(x) and abs(x) < d["static_speed"])
    return frac(k, len(sp))


@rowfn
def size_static_grows(v, p, main):
    sz = {N: static_frac(v, f"size{N}") for N in [20, 50, 100]}
    szf = {N: static_frac(v, f"size{N}", True) for N in [20, 50, 100]}

    def ok_(s):
        return (s[100][0] - s[20][0] > p["se"] * hyp(s[100][1], s[20][1])
                and p["lo50"] <= s[50][0] <= p["hi50"])
    return dict(m="static: " + ", ".join(f"N = {N}: {pmfrac(sz[N])}" for N in sz),
                few="half the samples: " + ", ".join(f"N = {N}: {szf[N][0]:.2f}" for N in szf)
                + f" ({yes(ok_(szf))})",
                short=", ".join(f"{sz[N][0]:.2f}" for N in sz), ok=ok_(sz))


def minor_domains(v, tag, N):
    """(smaller domain's cell count, static?) per sample."""
    d = v.get(tag, "domains")
    out = []
    for por, sp in zip(d["left_portion_per_sample"], d["com_speed_per_sample"]):
        if finite(por) and finite(sp):
            left = round(por * N)
            out.append((min(left, N - left), abs(sp) < d["static_speed"]))
    return out


def threshold(pairs):
    """The smaller-domain size that best separates static (at or above) from
    translating (below): fewest misclassified, midpoint of the best range."""
    if not pairs or all(s for _, s in pairs) or not any(s for _, s in pairs):
        return math.nan
    hi = max(m for m, _ in pairs) + 1
    errs = [(sum(1 for m, s in pairs if (m >= c) != s), c) for c in range(0, hi + 1)]
    best = min(e for e, _ in errs)
    cs = [c for e, c in errs if e == best]
    return 0.5 * (cs[0] + cs[-1])


@rowfn
def min_domain(v, p, main):
    res = {}
    for N in [20, 50, 100]:
        pr = minor_domains(v, f"size{N}", N)
        res[N] = (threshold(pr), max(p["se_floor"], boot(pr, threshold, p["boot"])), len(pr))
    ok = (all(finite(res[N][0]) and p["lo"] <= res[N][0] <= p["hi"] for N in [50, 100])
          and abs(res[100][0] - res[50][0]) < p["se"] * hyp(res[100][1], res[50][1]))
    fewres = {N: threshold(half(minor_domains(v, f"size{N}", N))) for N in [20, 50, 100]}
    return dict(m="m* (cells): " + ", ".join(f"N = {N}: {f2(res[N][0], 1)} ± {f2(res[N][1], 1)}"
                                          for N in res) + " (bootstrap SE, at least 1 cell)",
                few="half the samples: " + ", ".join(f"N = {N}: {f2(fewres[N], 1)}" for N in fewres),
                short=", ".join(f2(res[N][0], 1) for N in res), ok=ok)


@rowfn
def one_way_never_stall(v, p, main):
    n = st = 0
    parts = []
    for tag in [f"size{N}" for N in [20, 50, 100]] + [f"si3_n{N}" for N in SI3_N]:
        d = v.get(tag, "domains")
        k = s_ = 0
        for por, sp in zip(d["left_portion_per_sample"], d["com_speed_per_sample"]):
            if por in (0, 1):
                k += 1
                s_ += finite(sp) and abs(sp) < d["static_speed"]
        n += k
        st += s_
        parts.append(f"{tag}: {s_}/{k}")
    ok = None if n < p["min_samples"] else st == 0
    return dict(m=f"static among one-way samples: {st}/{n} ({', '.join(parts)})", few="– (a count)",
                short=f"{st}/{n}", ok=ok)


@rowfn
def similar_domains(v, p, main):
    d = v.get("size50", "domains")
    sh = [min(por, 1 - por) for por, sp, srt in zip(d["left_portion_per_sample"], d["com_speed_per_sample"],
                                                    d["sorted_per_sample"])
          if finite(por) and finite(sp) and abs(sp) < d["static_speed"] and srt]
    med, se = median(sh), boot(sh, median, p["boot"])
    ok = None if len(sh) < p["min_samples"] else med >= p["min_share"]
    return dict(m=f"median smaller share {f2(med)} ± {f2(se)} over {len(sh)} static sorted samples "
                f"(of {d['n_samples']})", few=f"half the samples: {f2(median(half(sh)))}",
                short=f2(med), ok=ok)


@rowfn
def si3_distribution(v, p, main):
    res = {}
    for N in SI3_N:
        por = [x for x in v.get(f"si3_n{N}", "domains")["left_portion_per_sample"] if finite(x)]
        res[N] = (sd(por), boot(por, sd, p["boot"]), hist11(por), len(por), sd(half(por)))
    ok = all(abs(res[N][0] - res[10][0]) < p["se"] * hyp(res[N][1], res[10][1]) for N in SI3_N)
    return dict(m="; ".join(f"N = {N} ({res[N][3]} samples): SD {res[N][0]:.3f} ± {res[N][1]:.3f}, "
                            f"histogram {res[N][2]}" for N in SI3_N),
                few="half the samples: " + ", ".join(f"N = {N}: SD {res[N][4]:.3f}" for N in SI3_N),
                short=", ".join(f"{res[N][0]:.3f}" for N in SI3_N), ok=ok)


def fig2_stats(v, tag):
    tr = v.get(tag, "traction-profile")
    te = v.get(tag, "tension-profile")
    com = v.get(tag, "com")["rows"]
    edge = 0.5 * (abs(tr["left"][0]) + abs(tr["right"][0]))
    inner = [abs(x) for x in tr["left"][5:12] + tr["right"][5:12] if finite(x)]
    deep = [abs(x) for x in tr["left"][12:] + tr["right"][12:] if finite(x)]
    springs = [x for x in te["spring_left"] + te["spring_right"] if finite(x)]
    w = [r["width"] for r in com]
    i34 = round(0.75 * (len(w) - 1))
    rms = []
    for side in ["left", "right"]:
        m, th = tr[side][:12], tr[side + "_theory"][:12]
        e = [(x - y) ** 2 for x, y in zip(m, th) if finite(x) and finite(y)]
        rms.append(math.sqrt(sum(e) / len(e)) / abs(m[0]) if e and m[0] else math.nan)
    return dict(ratio=sum(inner) / len(inner) / edge if inner and edge > 0 else math.nan,
                deep=sum(deep) / len(deep) / edge if deep and edge > 0 else math.nan,
                peak=te["peak"], smin=min(springs) if springs else math.nan,
                wgrow=(w[-1] - w[i34]) / w[-1], w=w[-1], rms=max(rms), tau0=edge)


@rowfn
def fig2_traction_edges(v, p, main):
    F, H = fig2_stats(v, "fig2_split"), fig2_stats(v, "fig2_split_half")
    return dict(m=f"edge |τ| {F['tau0']:.2f} nN; cells 5-11 / edge {F['ratio']:.3f}; cells 12-24 / edge "
                f"{F['deep']:.4f}", few=f"100 min: {H['ratio']:.3f}, {H['deep']:.4f}",
                short=f"{F['ratio']:.3f}", ok=F["ratio"] < p["max"])


@rowfn
def fig2_interior_stalls(v, p, main):
    F, H = fig2_stats(v, "fig2_split"), fig2_stats(v, "fig2_split_half")
    return dict(m=f"peak midpoint tension {F['peak']:.2f} nN = {F['peak'] / T_S:.2f} T_s",
                few=f"100 min: {H['peak'] / T_S:.2f} T_s", short=f"{F['peak'] / T_S:.2f}",
                ok=F["peak"] >= p["min"] * T_S)


@rowfn
def fig2_springs_tensile(v, p, main):
    F, H = fig2_stats(v, "fig2_split"), fig2_stats(v, "fig2_split_half")
    return dict(m=f"smallest mean spring tension {F['smin']:.2f} nN", few=f"100 min: {H['smin']:.2f} nN",
                short=f"{F['smin']:.2f}", ok=F["smin"] > 0)


@rowfn
def fig2_width_saturates(v, p, main):
    F, H = fig2_stats(v, "fig2_split"), fig2_stats(v, "fig2_split_half")
    return dict(m=f"width {F['w']:.0f} µm; growth over the last quarter {100 * F['wgrow']:.2f} %",
                few=f"100 min: {100 * H['wgrow']:.2f} %", short=f"{100 * F['wgrow']:.2f} %",
                ok=F["wgrow"] < p["max"])


@rowfn
def fig2g_theory(v, p, main):
    F, H = fig2_stats(v, "fig2_split"), fig2_stats(v, "fig2_split_half")
    return dict(m=f"RMS(measured − theory)/|τ(0)| = {F['rms']:.3f}", few=f"100 min: {H['rms']:.3f}",
                short=f"{F['rms']:.3f}", ok=F["rms"] < p["max"])


def speeds(v, tag, fewer=False):
    sp = v.get(tag, "domains")["com_speed_per_sample"]
    return stat([abs(x) for x in (half(sp) if fewer else sp)])


@rowfn
def fig3_unequal_static(v, p, main):
    su = speeds(v, "fig3_static_unequal")
    pu = v.get("fig3_static_unequal", "tension-profile")["peak"]
    return dict(m=f"|speed| {pm(su)} µm/min; peak tension {pu / T_S:.2f} T_s",
                few=f"half the samples: {pm(speeds(v, 'fig3_static_unequal', True))}",
                short=f"{su[0]:.3g}", ok=su[0] < p["max"])


@rowfn
def fig3_thin_translates(v, p, main):
    st_ = speeds(v, "fig3_translating")
    pt = v.get("fig3_translating", "tension-profile")["peak"]
    return dict(m=f"|speed| {pm(st_)} µm/min; peak tension {pt / T_S:.2f} T_s",
                few=f"half the samples: {pm(speeds(v, 'fig3_translating', True))}",
                short=f"{st_[0]:.2f}, {pt / T_S:.2f} T_s", ok=st_[0] > p["min_speed"] and pt < p["max_peak"] * T_S)


def release_stats(v, tag, fewer=False):
    d = v.get(tag, "release-wave")
    sp = d["speed_per_sample"]
    act = d["activation_mean"]
    n = len(act)
    c = [act[n // 2 - 1], act[n // 2]] if n >= 2 else [math.nan]
    centre = sum(c) / len(c) if all(finite(x) for x in c) else math.nan
    edges_first = (n >= 2 and finite(act[0]) and finite(act[-1])
                   and all(not finite(x) or x >= act[0] - 1e-9 for x in act[: n // 2])
                   and all(not finite(x) or x >= act[-1] - 1e-9 for x in act[n // 2:]))
    pos = all(finite(x) and x > 0 for x in d["speed_left"] + d["speed_right"])
    return stat(half(sp) if fewer else sp), d, centre, edges_first and pos


@rowfn
def release_edges(v, p, main):
    e = release_stats(v, "fig4bc")[3]
    return dict(m=f"outermost first on both sides, later inward, both speeds > 0 in every sample: {yes(e)}",
                few="–", short=yes(e), ok=e)


@rowfn
def release_cross_time(v, p, main):
    c = release_stats(v, "fig4bc")[2]
    return dict(m=f"central cells activate {f2(c)} min = {c / DT:.0f} steps after release" if finite(c)
                else "central cells never activate", few="–", short=f"{c / DT:.0f} steps" if finite(c) else "–",
                ok=finite(c) and p["lo"] <= c / DT <= p["hi"])


@rowfn
def release_speed(v, p, main):
    rs, rd, _, _ = release_stats(v, "fig4bc")
    rsf = release_stats(v, "fig4bc", True)[0]
    b, n_ = rd["better_theory"], rd["naive_theory"]
    ok = abs(rs[0] - b) < abs(rs[0] - n_) and abs(rs[0] - b) < p["tol"] * b
    return dict(m=f"{pm(rs)} µm/min; better theory {b:.1f}, naive {n_:.1f}", few=f"half the samples: {pm(rsf)}",
                short=f"{rs[0]:.1f} vs {b:.1f}", ok=ok)


@rowfn
def release_27_sets(v, p, main):
    f4f = []
    for vf, fhs, l0 in F4F_SETS:
        d = v.get(f4f_tag(vf, fhs, l0), "release-wave")
        f4f.append(((vf, fhs, l0), d["speed"]["mean"], d["better_theory"], d["naive_theory"], d["speed_per_sample"]))

    def rel_rms(idx, fewer=False):
        e = []
        for r in f4f:
            m = stat(r[4][:1])[0] if fewer else r[1]
            if finite(m) and finite(r[idx]) and r[idx] > 0:
                e.append((m / r[idx] - 1) ** 2)
        return math.sqrt(sum(e) / len(e)) if e else math.nan
    nearer = sum(1 for r in f4f if finite(r[1]) and abs(r[1] - r[2]) < abs(r[1] - r[3]))
    rb, rn = rel_rms(2), rel_rms(3)
    ok = rb < p["max_rms"] and rb < rn and nearer >= p["min_nearer"] * len(f4f)
    return dict(m=f"RMS relative deviation from the better theory {rb:.3f}, from the naive {rn:.3f}; nearer the "
                f"better in {nearer}/{len(f4f)}; fig/fig4f-release-wave.png",
                few=f"first sample only: {rel_rms(2, True):.3f}, {rel_rms(3, True):.3f}",
                short=f"{rb:.3f} vs {rn:.3f}", ok=ok)


@rowfn
def release_cross_no_echo(v, p, main):
    r = stat(v.fr("fig4bc", "release", "restopped"))
    ok = finite(r[0]) and r[0] + p["se"] * (r[1] if finite(r[1]) else 0) < p["max"]
    return dict(m=f"share of cells stopped again after the waves meet: {pm(r)}",
                few=f"half the samples: {pm(stat(half(v.fr('fig4bc', 'release', 'restopped'))))}",
                short=f"{r[0]:.3f}", ok=ok)


@rowfn
def release_tension_centre_out(v, p, main):
    sl = v.fr("fig4bc", "release", "tension_slope")
    r = stat(sl)
    cr = stat(v.fr("fig4bc", "release", "tension_corr"))
    return dict(m=f"slope of the time to 0.5 T_s on the distance from the centre {pm(r)} min/cell "
                f"(correlation {f2(cr[0])})", few=f"half the samples: {pm(stat(half(sl)))}",
                short=f"{r[0]:.2f}", ok=finite(r[0]) and r[0] > p["se"] * (r[1] if finite(r[1]) else math.inf))


def growth(v, tag):
    return stat([x["cells_final"] - x["cells_initial"] for x in v.get(tag)["samples"]])


@rowfn
def div_growth(v, p, main):
    g = {k: growth(v, f"div_{k}") for k in ["normal", "more", "above", "none"]}
    late = stat([a - b for a, b in zip([x["cells_final"] for x in v.get("div_above")["samples"]],
                                       [x["cells_final"] for x in v.get("div_above_half")["samples"]])])
    t_half = v.get("div_above")["samples"][0]["time_final"] / 2
    rate = (late[0] / t_half, late[1] / t_half if finite(late[1]) else math.nan, late[2])
    ok = (g["normal"][0] > p["se"] * g["normal"][1] and g["more"][0] > g["normal"][0]
          and abs(rate[0]) <= p["se_above"] * (rate[1] if finite(rate[1]) else 0))
    gh = {k: growth(v, f"div_{k}_half") for k in ["normal", "more", "above"]}
    return dict(m="cells gained: " + ", ".join(f"{k}: {pm(g[k])}" for k in g)
                + f"; T_div 10.5 growth after the first half {pm(rate, 2)} cells/min "
                "(the half-length run's samples are the same samples, a prefix)",
                few="half the run: " + ", ".join(f"{k}: {gh[k][0]:.1f}" for k in gh),
                short=f"normal {g['normal'][0]:.1f}, above rate {rate[0]:.3f}", ok=ok)


@rowfn
def div_no_reversal(v, p, main):
    tags = ["div_reduced", "div_normal", "div_more", "div_above"]
    fl = {t: sum(v.samples(t, "flips")) for t in tags}
    n = sum(len(v.samples(t, "flips")) for t in tags)
    bad = sum(1 for t in tags for x in v.samples(t, "flips") if x > 0)
    return dict(m="flips: " + ", ".join(f"{t[4:]}: {fl[t]}" for t in tags) + f"; samples with a flip {bad}/{n}",
                few="–", short=f"{bad}/{n}", ok=bad == 0)


@rowfn
def div_wave_speed(v, p, main):
    dw = v.get("div_reduced", "division-wave")
    dwh = v.get("div_reduced_half", "division-wave")
    s = (dw["speed"]["mean"], dw["speed"]["se"], dw["speed"]["n"])
    ok = dw["fits"] > 0 and finite(s[0]) and abs(s[0] - dw["estimate"]) < p["tol"] * dw["estimate"]
    return dict(m=f"{dw['fits']} fits from {dw['divisions']} divisions: {pm(s)} µm/min; estimate "
                f"{dw['estimate']:.1f}", few=f"100 min: {pm((dwh['speed']['mean'], dwh['speed']['se'], dwh['fits']))}",
                short=f"{s[0]:.1f} vs {dw['estimate']:.1f}" if finite(s[0]) else "–", ok=ok)


@rowfn
def div_wave_9_sets(v, p, main):
    f4g = []
    for vf, dx in F4G_SETS:
        d = v.get(f4g_tag(vf, dx), "division-wave")
        f4g.append(((vf, dx), d["speed"]["mean"], d["fits"], d["estimate"]))
    ok_sets = [r for r in f4g if finite(r[1]) and r[2] > 0 and r[3] > 0]
    ratios = [r[1] / r[3] for r in ok_sets]
    within = sum(1 for x in ratios if p["lo"] <= x <= p["hi"])
    rr = corr([r[3] for r in ok_sets], [r[1] for r in ok_sets])
    ok = len(ratios) == len(f4g) and within >= p["min_within"] and rr > p["min_corr"]
    return dict(m="measured / estimate: " + ", ".join(
        f"v_f {r[0][0]} Δx {r[0][1]}: {r[1]:.0f}/{r[3]:.0f}" if finite(r[1]) else f"v_f {r[0][0]} Δx {r[0][1]}: –"
        for r in f4g) + f"; ratio in range in {within}/9, correlation {f2(rr)}; fig/fig4g-division-wave.png",
        few="–", short=f"{within}/9, r {f2(rr)}", ok=ok)


def tprof(v, tag):
    d = v.get(tag, "tension-profile")
    return (d["mean_tension"]["mean"], d["mean_tension"]["se"], d["mean_tension"]["n"])


@rowfn
def div_lowers_tension(v, p, main):
    tp = {k: tprof(v, f"div_{k}") for k in ["none", "reduced", "normal", "more"]}
    tph = {k: tprof(v, f"div_{k}_half") for k in tp}
    ok = tp["more"][0] < tp["reduced"][0] - p["se"] * hyp(tp["more"][1], tp["reduced"][1])
    return dict(m="mean T (nN): " + ", ".join(f"{k}: {pm(tp[k])}" for k in tp),
                few="100 min: " + ", ".join(f"{k}: {tph[k][0]:.2f}" for k in tph),
                short=f"{tp['more'][0]:.2f} vs {tp['reduced'][0]:.2f}", ok=ok)


@rowfn
def div_sharpens_peak(v, p, main):
    pk = {k: stat(v.fr(f"div_{k}", "division", "peakedness")) for k in ["none", "reduced", "normal", "more"]}
    ok = (pk["more"][0] - pk["reduced"][0] > p["se"] * hyp(pk["more"][1], pk["reduced"][1])
          and pk["more"][0] > p["se"] * pk["more"][1])
    pkh = {k: stat(v.fr(f"div_{k}_half", "division", "peakedness"))[0] for k in pk}
    return dict(m="peakedness (nN, central 4 − next 4 each side): " + ", ".join(f"{k}: {pm(pk[k])}" for k in pk),
                few="100 min: " + ", ".join(f"{k}: {pkh[k]:.2f}" for k in pkh),
                short=f"{pk['more'][0]:.2f} vs {pk['reduced'][0]:.2f}", ok=ok)


@rowfn
def div_near_centre(v, p, main):
    res = {k: stat(v.fr(f"div_{k}", "division", "division_position")) for k in ["normal", "more"]}
    nd = {k: sum(v.fr(f"div_{k}", "division", "divisions")) for k in res}
    ok = all(finite(res[k][0]) and res[k][0] < 0.5 - p["se"] * (res[k][1] if finite(res[k][1]) else math.inf)
             for k in res)
    return dict(m="mean |rank − centre| / half-width at division (0.5: no bias): "
                + ", ".join(f"{k}: {pm(res[k])} ({nd[k]} divisions)" for k in res),
                few="half the samples: " + ", ".join(
                    f"{k}: {stat(half(v.fr(f'div_{k}', 'division', 'division_position')))[0]:.2f}" for k in res),
                short=", ".join(f"{res[k][0]:.2f}" for k in res), ok=ok)


@rowfn
def div_interior_traction(v, p, main):
    a = stat(v.fr("div_normal", "division", "interior_rms_traction"))
    b = stat(v.fr("div_none", "division", "interior_rms_traction"))
    ok = a[0] > p["factor"] * b[0] and a[0] - b[0] > p["se"] * hyp(a[1], b[1])
    return dict(m=f"RMS traction of the middle half: k_div 1 {pm(a)} nN, no division {pm(b)} nN",
                few="100 min: k_div 1 "
                + f"{stat(v.fr('div_normal_half', 'division', 'interior_rms_traction'))[0]:.3f}, none "
                + f"{stat(v.fr('div_none_half', 'division', 'interior_rms_traction'))[0]:.3f}",
                short=f"{a[0]:.3f} vs {b[0]:.3f}", ok=ok)


@rowfn
def div_springs_tensile(v, p, main):
    res = {}
    for k in ["reduced", "normal", "more"]:
        d = v.get(f"div_{k}", "tension-profile")
        s = [x for x in d["spring_left"] + d["spring_right"] if finite(x)]
        res[k] = min(s) if s else math.nan
    return dict(m="smallest mean spring tension (nN): " + ", ".join(f"{k}: {f2(x)}" for k, x in res.items()),
                few="–", short=", ".join(f2(x) for x in res.values()),
                ok=all(finite(x) and x > 0 for x in res.values()))


def ring_text(d):
    return (f"order {d['order']['mean']:.3f} ± {d['order']['se'] or 0:.2g}, |rotation| "
            f"{d['abs_speed']['mean']:.2f} ± {d['abs_speed']['se'] or 0:.2g} µm/min, along ⟨p⟩ in "
            f"{d['direction_agrees']}/{d['n_samples']}")


def ring_ok(d, p):
    return (d["order"]["mean"] >= p["order"] and d["abs_speed"]["mean"] > p["speed"]
            and d["direction_agrees"] == d["n_samples"])


@rowfn
def ring_one_way(v, p, main):
    R, Rs = v.get("ring", "ring"), v.get("ring_short", "ring")
    return dict(m=ring_text(R), few="250 min: " + ring_text(Rs) + f" ({yes(ring_ok(Rs, p))})",
                short=f"{R['order']['mean']:.3f}, {R['direction_agrees']}/{R['n_samples']}", ok=ring_ok(R, p))


@rowfn
def ring_reversal_wave(v, p, main):
    S = v.get("ring", "frames-ring")["samples"]
    used = [s for s in S if s["cells_turned"] >= p["min_flips"]]
    good = sum(1 for s in used if finite(s["wave_corr"]) and s["wave_corr"] >= p["min_corr"])
    spd = stat([s["wave_speed_cells"] * s["spacing"] for s in used if finite(s["wave_speed_cells"])])
    spacing = stat([s["spacing"] for s in S])[0]
    ref = spacing * p["K_prime"]
    ok = (len(used) > 0 and good == len(used) and finite(spd[0])
          and ref / p["factor"] <= spd[0] <= ref * p["factor"])
    per = ", ".join(f"{f2(s['wave_speed_cells'])} ± {f2(s['wave_speed_cells_se'])} (r {f2(s['wave_corr'])})"
                    for s in S)
    Ss = v.get("ring_short", "frames-ring")["samples"]
    return dict(m=f"per sample (cells/min): {per}; |r| ≥ {p['min_corr']} in {good}/{len(used)}; mean "
                f"{pm(spd)} µm/min against spacing × K' = {ref:.1f} µm/min",
                few="250 min: " + ", ".join(f2(s["wave_speed_cells"]) for s in Ss),
                short=f"{spd[0]:.2g} µm/min, {good}/{len(used)}", ok=ok)


@rowfn
def ring_zigzag(v, p, main):
    S = v.get("ring", "frames-ring")["samples"]
    z = sum(1 for s in S if finite(s["border_rms"]) and s["border_rms"] > p["rms"])
    ok = None if len(S) < 2 else 0 < z < len(S)
    return dict(m=f"samples with a border off straight by more than {p['rms']:g} cells (RMS): {z}/{len(S)} "
                "(RMS per sample: " + ", ".join(f2(s["border_rms"], 1) for s in S)
                + "; flips away from the majority: " + ", ".join(str(s["flips_back"]) for s in S) + ")",
                few="–", short=f"{z}/{len(S)}", ok=ok)


@rowfn
def ring_weakly_tensile(v, p, main):
    R, Rs = v.get("ring", "ring"), v.get("ring_short", "ring")
    sp_ = R["spring_tension"]
    return dict(m=f"mean spring tension {sp_['mean']:.2f} ± {sp_['se'] or 0:.2g} nN, midpoint "
                f"{R['tension']['mean']:.2f} nN", few=f"250 min: {Rs['spring_tension']['mean']:.2f} nN",
                short=f"{sp_['mean']:.2f}", ok=0 < sp_["mean"] < p["max"] * T_S)


@rowfn
def ring_divisions_stop(v, p, main):
    S = v.get("ring", "frames-ring")["samples"]
    b = stat([s["div_rate_before"] for s in S])
    a = stat([s["div_rate_after"] for s in S])
    ok = finite(a[0]) and finite(b[0]) and a[0] + p["se"] * (a[1] if finite(a[1]) else 0) < p["factor"] * b[0]
    return dict(m=f"divisions per cell per min: 20 min before closure {pm(b)}, after the reversal {pm(a)} "
                f"({sum(s['divisions_after'] for s in S)} divisions after)", few="–",
                short=f"{a[0]:.2g} vs {b[0]:.2g}", ok=ok)


def duro_rates(v, tag):
    d = v.get(tag, "frames-com")
    r = [s["rates"] for s in d["samples"]]
    return d["windows"], [stat([x[i] for x in r]) for i in range(len(d["windows"]))], [x[-1] for x in r]


def rates_text(w, st):
    return ", ".join(f"{lo}–{hi} min: {pm(s, 2)}" for (lo, hi), s in zip(w, st))


def duro_shift(v, tag):
    return v.fr(tag, "com", "shift")


for g_, gl_ in [("k", "stiffness k"), ("fd", "detachment force F_d")]:
    def make(g, gl):
        base = f"duro_{g}_s1.5e-3"

        def up(v, p, main):
            s = stat(duro_shift(v, base))
            return dict(m=f"shift at 300 min {pm(s)} µm", few=f"half the samples: {pm(stat(half(duro_shift(v, base))))}",
                        short=f"{s[0]:.1f}", ok=s[0] > p["se"] * s[1])

        def sustained(v, p, main):
            w, st, last = duro_rates(v, base)
            return dict(m="drift rate (µm/min): " + rates_text(w, st),
                        few=f"half the samples, 200–300 min: {pm(stat(half(last)), 2)}",
                        short=f"{st[-1][0]:.3f}", ok=st[-1][0] > p["se"] * st[-1][1])

        def transient(v, p, main):
            w, st, last = duro_rates(v, base + "_div-none")
            ok = abs(st[-1][0]) <= p["se"] * st[-1][1]
            m = "without division, drift rate (µm/min): " + rates_text(w, st)
            if not ok:
                m += (f"; the model keeps drifting at {st[-1][0]:.3f} ± {st[-1][1]:.2g} µm/min in 200–300 min, "
                      "where the paper says the shift is only transient")
            return dict(m=m, few=f"half the samples, 200–300 min: {pm(stat(half(last)), 2)}",
                        short=f"{st[-1][0]:.3f}", ok=ok)

        def slope(v, p, main):
            sl = {s: stat(duro_shift(v, f"duro_{g}_s{s}")) for s in ["0", "1.5e-3", "3e-3"]}
            ok = (sl["1.5e-3"][0] - sl["0"][0] > p["se"] * hyp(sl["1.5e-3"][1], sl["0"][1])
                  and sl["3e-3"][0] - sl["1.5e-3"][0] > p["se"] * hyp(sl["3e-3"][1], sl["1.5e-3"][1]))
            return dict(m=", ".join(f"S = {s}: {pm(sl[s])}" for s in sl), few="–",
                        short=", ".join(f"{sl[s][0]:.1f}" for s in sl), ok=ok)

        def saturates(v, p, main):
            sl = {s: stat(duro_shift(v, f"duro_{g}_s{s}")) for s in ["0", "1.5e-3", "3e-3"]}
            d = (sl["3e-3"][0] - sl["1.5e-3"][0]) - (sl["1.5e-3"][0] - sl["0"][0])
            se = hyp(sl["3e-3"][1], 2 * sl["1.5e-3"][1], sl["0"][1])
            return dict(m=f"second increment − first = {d:.1f} ± {se:.2g} µm", few="–", short=f"{d:.1f}",
                        ok=d < -p["se"] * se)

        def compliant(v, p, main):
            d = v.get(base + "_div-none", "frames-edge")["samples"]
            diff = stat([s["depth_left"] - s["depth_right"] for s in d
                         if finite(s["depth_left"]) and finite(s["depth_right"])])
            L = stat([s["depth_left"] for s in d])
            R = stat([s["depth_right"] for s in d])
            return dict(m=f"edge depth (cells): left {pm(L)}, right {pm(R)}; left − right {pm(diff)}",
                        few="–", short=f"{diff[0]:.2f}", ok=diff[0] > p["se"] * diff[1])
        for name, fn in [("up", up), ("sustained", sustained), ("transient", transient), ("slope", slope),
                         ("saturates", saturates), ("compliant_edge", compliant)]:
            ROWS[f"duro_{name}_{g}"] = fn
    make(g_, gl_)


class VA(V):
    """An ablated run in place of each tag: TAG + variant ("_cil-none", …);
    a shorter or half-sample companion (TAG_half, ring_short) maps to the
    ablated run itself (the ablation table shows only the statistic and the
    verdict)."""

    def __init__(self, D, variant):
        super().__init__(D, "")
        self.variant = variant

    def get(self, tag, what="summary"):
        base = tag[:-5] if tag.endswith("_half") else tag
        base = "ring" if base == "ring_short" else base
        return self.D.get(base + self.variant, what)


ABLATIONS = [("_cil-head_stop_only", "CIL head_stop_only"), ("_cil-none", "CIL none"),
             ("_div-none", "division none")]


def ablations(D, claims):
    """Every row whose runs have an ablated twin, its rule applied to it."""
    out = []
    for c in claims["claims"]:
        for sfx, label in ABLATIONS:
            try:
                r = ROWS[c["id"]](VA(D, sfx), c["params"], False)
            except (FileNotFoundError, KeyError, IndexError, TypeError, ValueError, ZeroDivisionError):
                continue
            out.append((c["claim"], label, r["short"], verdict(r["ok"])))
    return out


def scale_rows(D):
    v = V(D, "")
    out = []
    for cil in ["relocate", "flip_one"]:
        for par, name in [("Kp", "K'"), ("Fcil", "F_CIL")]:
            for sc in ["0.1", "10"]:
                out.append((f"head-on pair, {cil}", f"{name} × {sc}", headon_text(v, f"headon_{cil}_{par}{sc}")))
    for par, name in [("Kp", "K'"), ("Fcil", "F_CIL")]:
        for sc in ["0.1", "10"]:
            tag = f"si3_n20_{par}{sc}"
            por = D.get(tag, "domains")["left_portion_per_sample"]
            out.append(("SI Fig 3, N = 20, flip_one", f"{name} × {sc}", f"SD of portion {sd(por):.3f}, "
                        f"histogram {hist11(por)}, static {pmfrac(static_frac(v, tag))}"))
    por = D.get("si3_n20_relocate", "domains")["left_portion_per_sample"]
    out.append(("SI Fig 3, N = 20", "relocate instead of flip_one", f"SD of portion {sd(por):.3f}, histogram "
                f"{hist11(por)}, static {pmfrac(static_frac(v, 'si3_n20_relocate'))}"))
    return out


def verdict(ok):
    return "untested" if ok is None else yes(ok)


def estimate(out, claims, recs):
    """The full size's time from these (quick) runs' per-run timings, each
    scaled by the full/quick ratio of its group's samples and minutes: (wall
    seconds, CPU seconds) of their runs, and the same scaled to the full
    sizes. A record whose parts ran side by side (jobs > 1) has run wall
    times that overlap, so they add up to no wall time: NaN then."""
    wall = cpu = ewall = ecpu = 0.0
    for rec in recs:
        path = os.path.join(out, "json", rec["timings"])
        if not os.path.exists(path):
            continue
        for line in open(path):
            f_ = line.rstrip("\n").split("\t")
            if len(f_) < 3:
                continue
            g, ws = f_[0], float(f_[2])
            cs = float(f_[3]) if len(f_) > 3 else math.nan
            r = claims["runs"].get(g, {})
            f = 1.0
            for k in ["samples", "minutes"]:
                if k in r and r[k][1] > 0:
                    f *= r[k][0] / r[k][1]
            wall += ws
            cpu += cs
            ewall += ws * f
            ecpu += cs * f
    if any((r.get("jobs") or 1) > 1 for r in recs):
        wall = ewall = math.nan
    return wall, cpu, ewall, ecpu


# ---- the runs behind the page: json/part.ID.json, one per run of
# reproduce.sh (date, parts, passes, mode, sizes, wall and CPU time)

# run group (claims.json "runs") -> the part of reproduce.sh that makes it
PART_OF_GROUP = {"si5": "si5", "headon": "headon", "size": "sizes", "si3": "sizes", "fig2": "fig2",
                 "fig3": "fig2", "release": "waves", "f4f": "waves", "single_vf": "waves", "f4g": "waves",
                 "division": "division", "ring": "ring", "duro": "duro", "elastic_split": "elastic_split",
                 "durotaxis_elastic": "durotaxis_elastic"}
PAPER_PARTS = ["si5", "headon", "sizes", "fig2", "waves", "division", "ring", "duro"]


def utc(t):
    import datetime
    return datetime.datetime.fromtimestamp(t, datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def load_records(out, claims):
    """The run records in OUT/json, oldest first. A folder written by a full
    run of an earlier reproduce.sh has none: its runs are described from
    json/timings.tsv (the sum of its simulations' wall and CPU times, the
    file's time as the end), the mode from the si5 run's sample count."""
    d = os.path.join(out, "json")
    recs = []
    for name in sorted(os.listdir(d)):
        if name.startswith("part.") and name.endswith(".json"):
            try:
                with open(os.path.join(d, name)) as f:
                    r = json.load(f)
                for k in ["id", "parts", "passes", "mode", "date_start", "date_end", "seconds",
                          "cpu_seconds", "threads", "timings", "sizes"]:
                    r[k]
            except (OSError, ValueError, KeyError, TypeError) as e:
                raise SystemExit(f"reproduce_report.py: {os.path.join(d, name)}: not a run record ({e})")
            r["legacy"] = False
            recs.append(r)
    tpath = os.path.join(d, "timings.tsv")
    if not any(r["id"].split(".")[0] == "all" for r in recs) and os.path.exists(tpath):
        wall = cpu = 0.0
        mid = False
        for line in open(tpath):
            f_ = line.rstrip("\n").split("\t")
            if len(f_) < 3:
                continue
            wall += float(f_[2])
            cpu += float(f_[3]) if len(f_) > 3 else 0.0
            mid = mid or f_[1].endswith("__mid")
        mode = "unknown"
        try:
            n = json.load(open(os.path.join(d, "si5_k1.summary.json")))["n_samples"]
            mode = {claims["runs"]["si5"]["samples"][0]: "full", claims["runs"]["si5"]["samples"][1]: "quick"}.get(
                n, "unknown")
        except (OSError, ValueError, KeyError):
            pass
        q = 1 if mode == "quick" else 0
        recs.append(dict(id="all (no record; from json/timings.tsv)", parts=PAPER_PARTS,
                         passes=["held", "midstep"] if mid else ["held"], mode=mode, date_start=None,
                         date_end=utc(os.path.getmtime(tpath)), seconds=wall, cpu_seconds=cpu, threads=None,
                         timings="timings.tsv", legacy=True,
                         sizes={g: {k: r[k][q] for k in ["samples", "minutes"] if k in r}
                                for g, r in claims["runs"].items()
                                if PART_OF_GROUP.get(g, "") in PAPER_PARTS or g == "ablation"}))
    recs.sort(key=lambda r: r["date_end"] or "")
    return recs


def record_of(recs, groups, sfx=""):
    """The newest record that ran every part of these groups in this pass."""
    need = {PART_OF_GROUP[g] for g in groups if g in PART_OF_GROUP}
    ps = "midstep" if sfx else "held"
    best = None
    for r in recs:
        if need <= set(r["parts"]) and ps in r["passes"]:
            best = r
    return best


def recs_label(recs, groups, sfx=""):
    """The records of a row's run groups (one per group when they differ)."""
    labs = []
    for g in groups:
        lab = rec_label(record_of(recs, [g], sfx))
        if lab not in [x[1] for x in labs]:
            labs.append((g, lab))
    return labs[0][1] if len(labs) == 1 else "; ".join(f"{g}: {lab}" for g, lab in labs)


def rec_label(r):
    return "–" if r is None else f"`{r['id']}` ({r['mode']}, {(r['date_end'] or '?')[:16].replace('T', ' ')} UTC)"


def rec_sizes(r):
    groups = [g for g in r["sizes"] if PART_OF_GROUP.get(g) in r["parts"] or
              (g == "ablation" and set(PAPER_PARTS) & set(r["parts"]))]
    return "; ".join(f"{g} {r['sizes'][g]['samples']}" + (f" × {r['sizes'][g]['minutes']} min"
                                                          if "minutes" in r["sizes"][g] else "") for g in groups)


def runs_table(recs):
    out = ["| run record | parts | passes | mode | sizes (samples × minutes per run group) | started (UTC) | "
           "ended (UTC) | wall time | CPU time | threads |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in recs:
        wall = (f"{r['seconds']:.0f} s ({r['seconds'] / 60:.0f} min)" +
                (", its simulations only" if r["legacy"] else ""))
        cpu = f"{r['cpu_seconds']:.0f} s" if finite(r["cpu_seconds"]) else "–"
        cells = [f"`{r['id']}`", ", ".join(r["parts"]), ", ".join(r["passes"]), r["mode"], rec_sizes(r),
                 r["date_start"] or "not recorded", r["date_end"] or "–", wall, cpu,
                 (str(r["threads"]) + (f", {r['jobs']} parts at a time" if r.get("jobs") else ""))
                 if r["threads"] else "not recorded"]
        out.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(out) + "\n"


# ---- the new results (claims.json "new_results"): no paper claim; one
# classification rule each, written before the production run. Each kind:
# (V, params) -> dict(m=measured text, short=short text, verdict=one of the
# row's outcomes or None)

def layer_tags(D):
    """The elastic_split runs in OUT/json (E_h as the tag spells it), softest first."""
    es = []
    for name in os.listdir(D.dir):
        if name.startswith("elastic_split_E") and name.endswith(".summary.json") and "__" not in name:
            es.append(name[len("elastic_split_E"):-len(".summary.json")])
    return sorted(es, key=float)


def lam(v, tag):
    """E_h, kappa and the decay length sqrt(E_h/kappa) as the file records them."""
    par = v.get(tag, "frames-substrate")["parameters"]
    E, k = par["E_h"], par["kappa"]
    if not (finite(E) and finite(k) and E > 0 and k > 0):
        raise ValueError(f"{tag}: no E_h or kappa")
    return E, k, math.sqrt(E / k)


def both_edges(d, i):
    """|value| of cell i from each edge, their mean and the SE bound ½(SE_l + SE_r)."""
    l, r = d["left"][i], d["right"][i]
    le, re = d["left_se"][i], d["right_se"][i]
    if not all(finite(x) for x in [l, r]):
        return (math.nan, math.nan, d.get("n_samples", 0))
    se = 0.5 * (le + re) if finite(le) and finite(re) else math.nan
    return (0.5 * (abs(l) + abs(r)), se, d.get("n_samples", 0))


def quantity(v, tag, q):
    if q == "edge_traction":
        return both_edges(v.get(tag, "traction-profile"), 0)
    if q == "interior_tension":
        d = v.get(tag, "tension-profile")
        return both_edges(d, min(len(d["left"]), len(d["right"])) - 1)
    if q == "shift":
        d = v.get(tag, "com")
        last = d["rows"][-1]
        n = d["n_samples"]
        return (last["mean"], last["sd"] / math.sqrt(n) if n > 1 and finite(last["sd"]) else math.nan, n)
    if q in ("mean_abs_u", "energy"):
        return stat([s[q] for s in v.get(tag, "frames-substrate")["samples"]])
    raise KeyError(q)


UNITS = {"edge_traction": "nN", "interior_tension": "nN", "shift": "µm", "mean_abs_u": "µm", "energy": "nN·µm"}


def three_way(d, se, k, up, down, none):
    if not (finite(d) and finite(se) and se > 0):
        return None
    return up if d > k * se else down if d < -k * se else none


def mse(m, se):
    """m ± se with m to the last decimal of se's two significant digits."""
    if not finite(m):
        return "–"
    if not (finite(se) and se > 0):
        return f"{m:.4g}"
    dec = max(0, 1 - math.floor(math.log10(se)))
    return f"{m:.{dec}f} ± {se:.2g}"


def pmu(s, q):
    return f"{mse(s[0], s[1])} {UNITS[q]} (n = {s[2]})" if finite(s[0]) else "–"


def nr_elastic_vs_rigid(v, p, c):
    tag, q = f"elastic_split_E{p['E_h']}", p["quantity"]
    E, k, L = lam(v, tag)
    e, r = quantity(v, tag, q), quantity(v, "fig2_split", q)
    d, se = e[0] - r[0], hyp(e[1], r[1]) if finite(e[1]) and finite(r[1]) else math.nan
    ok = None if not (finite(d) and finite(se) and se > 0) else abs(d) > p["se"] * se
    cell = "" if q == "edge_traction" else \
        f" (cell {len(v.get(tag, 'tension-profile')['left']) - 1} from each edge)"
    return dict(m=f"E_h = {E:g} nN, kappa = {k:g} nN/µm², λ = {L:.0f} µm: elastic {pmu(e, q)}{cell}; rigid "
                f"{pmu(r, q)}; elastic − rigid = {mse(d, se)} {UNITS[q]}",
                short=f"{mse(d, se)} {UNITS[q]}", verdict=None if ok is None else c["outcomes"][0 if ok else 1])


def nr_elastic_trend(v, p, c):
    q = p["quantity"]
    rows = []
    for E in layer_tags(v.D):
        tag = f"elastic_split_E{E}"
        rows.append((lam(v, tag)[2], quantity(v, tag, q)))
    if len(rows) < 2:
        raise FileNotFoundError("fewer than two elastic_split runs")
    rows.sort(key=lambda x: x[0])
    a, b = rows[0][1], rows[-1][1]
    d, se = b[0] - a[0], hyp(a[1], b[1]) if finite(a[1]) and finite(b[1]) else math.nan
    return dict(m="; ".join(f"λ = {L:.0f} µm: {pmu(x, q)}" for L, x in rows)
                + f"; stiffest − softest = {mse(d, se)} {UNITS[q]}",
                short=f"{mse(d, se)} {UNITS[q]}", verdict=three_way(d, se, p["se"], *c["outcomes"]))


def nr_duro_drift(v, p, c):
    tag = p["tag"]
    s = quantity(v, tag, "shift")
    t = v.get(tag, "com")["rows"][-1]["time"]
    E, k, L = lam(v, tag)
    par = v.get(tag, "frames-substrate")["parameters"]
    sp = (s[0] / t, s[1] / t, s[2]) if finite(t) and t > 0 else (math.nan, math.nan, 0)
    return dict(m=f"E_h(x) = max(E_h_min, {E:g} nN + {par['slope']:g} nN/µm · x), λ(0) = {L:.0f} µm: shift at "
                f"{t:g} min {pmu(s, 'shift')}; mean speed {mse(sp[0], sp[1])} µm/min",
                short=f"{mse(s[0], s[1])} µm", verdict=three_way(s[0], s[1], p["se"], *c["outcomes"]))


def nr_duro_division(v, p, c):
    q = p["quantity"]
    a, b = quantity(v, "duro_elastic", q), quantity(v, "duro_elastic_div-none", q)
    d, se = a[0] - b[0], hyp(a[1], b[1]) if finite(a[1]) and finite(b[1]) else math.nan
    m = f"with division {pmu(a, q)}, without {pmu(b, q)}; with − without = {mse(d, se)} {UNITS[q]}"
    if q == "energy":
        ua, ub = quantity(v, "duro_elastic", "mean_abs_u"), quantity(v, "duro_elastic_div-none", "mean_abs_u")
        m = (f"mean |substrate_u|: with division {pmu(ua, 'mean_abs_u')}, without {pmu(ub, 'mean_abs_u')}; "
             "layer's energy: " + m)
    return dict(m=m, short=f"{mse(d, se)} {UNITS[q]}", verdict=three_way(d, se, p["se"], *c["outcomes"]))


NEW_KINDS = {"elastic_vs_rigid": nr_elastic_vs_rigid, "elastic_trend": nr_elastic_trend,
             "duro_drift": nr_duro_drift, "duro_division": nr_duro_division}


def new_result(D, c, sfx, recs):
    """A new row in one pass, or None when its runs are not in OUT/json or no
    run record covers them (a run stopped before its end)."""
    if any(record_of(recs, [g], sfx) is None for g in c["runs"]):
        return None
    try:
        return NEW_KINDS[c["kind"]](V(D, sfx), c["params"], c)
    except FileNotFoundError:
        return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("readme")
    ap.add_argument("--charts-only", action="store_true",
                    help="write OUT/chart/*.csv (for cellclutch plot) and stop")
    ap.add_argument("--no-charts", action="store_true",
                    help="leave OUT/chart/ as it is (a run of some parts only)")
    a = ap.parse_args()
    D = Data(a.out)
    if not a.no_charts:
        write_charts(D, a.out)
    if a.charts_only:
        return
    here = os.path.dirname(os.path.abspath(__file__))
    claims = json.load(open(os.path.join(here, "claims.json")))
    recs = load_records(a.out, claims)
    quick = [r for r in recs if r["mode"] != "full"]
    rows = []
    for c in claims["claims"]:
        fn = ROWS[c["id"]]
        r = fn(V(D, ""), c["params"], True)
        rm = fn(V(D, "__mid"), c["params"], False) if c["quantitative"] else None
        rows.append((c, r, rm))
    rwall, rcpu, est, ecpu = estimate(a.out, claims, quick)
    th = float(quick[0]["threads"] or 2) if quick else 2.0
    table_recs = {rec_label(record_of(recs, c["runs"])) for c in claims["claims"]}
    table_recs |= {rec_label(record_of(recs, c["runs"], "__mid")) for c in claims["claims"]}
    news = [(c, new_result(D, c, "", recs), new_result(D, c, "__mid", recs)) for c in claims.get("new_results", [])]
    agree = sum(1 for _, r, _ in rows if r["ok"] is True)
    fail = sum(1 for _, r, _ in rows if r["ok"] is False)
    untested = sum(1 for _, r, _ in rows if r["ok"] is None)
    dtchg = [(c, r, rm) for c, r, rm in rows if rm is not None and rm["ok"] != r["ok"]]
    changed = [(c, r) for c, r, _ in rows if c["previous"] is not None and verdict(r["ok"]).strip("*") != c["previous"]]
    v1 = D.get("si5_k1", "speed")["v1"]["mean"]
    tcyc = D.get("si5_k1", "speed")["t_cycle"]["mean"]
    tmp = a.readme + ".tmp"
    with open(tmp, "w") as f:
        w = f.write
        w("# Reproducing the paper\n\n")
        w("Every claim of Deng, Levine, Mao & Sander (2021) that the models in this folder address, measured "
          "with this code. Regenerate everything (runs, analyses, plots into `repro-out/`, and this page) with\n\n"
          "    bash models/reproduce.sh [BUILD_DIR] [--quick]\n\n"
          "(it needs `h5dump`, Debian package hdf5-tools, for `models/frame_stats.py`), or some parts of it "
          "into an existing output folder, keeping the other parts' outputs, e.g.\n\n"
          "    REPRO_GROUPS=elastic_split,durotaxis_elastic bash models/reproduce.sh [BUILD_DIR]\n\n"
          "(the parts and `REPRO_PASSES` are in the header of `models/reproduce.sh`).\n\n")
        w(f"This page is built from the JSON of {len(recs)} run(s) of `models/reproduce.sh` in one output "
          "folder (each run records itself in `json/part.ID.json`; `REPRO_GROUPS` reruns some parts into a "
          "folder and keeps the others' outputs):\n\n" + runs_table(recs) + "\n")
        w("The reproduction table's rows come from " + ", ".join(sorted(table_recs)) + "; the new results' "
          "rows name their run.\n\n")
        if quick:
            w("**Rows from a quick run** (" + ", ".join(f"`{r['id']}`" for r in quick) + ") use the quick sizes "
              "of `models/claims.json` (far fewer samples, a shorter SI Fig 3), so their verdicts are not the "
              "reference ones. ")
            w(f"Scaled by the sizes of each run group, their runs need about {ecpu / 60:.0f} min of CPU time at "
              f"full size, so at least {ecpu / th / 60:.0f} min of wall time on {th:.0f} threads"
              + (f"; at these runs' wall times (a shared machine) about {est / 60:.0f} min, plus the analyses"
                 if finite(est) else "") + ".\n\n")
        w("Every row's rule (claim, the paper's words and where they are, model and command, statistic, rule, "
          "sizes) is in `models/claims.json`, written before the run; `reproduce_report.py` applies it to the "
          "numbers. A rule changed after a run is recorded there with the date and the reason, and is shown in "
          "the row's last column. The \"shorter / fewer\" column is the same statistic over half the samples or "
          "a run of half the length. The \"midstep\" column repeats the statistic with `run.integrator=midstep` "
          "(the converged scheme, models/MODEL.md §6.9) at the same dt, against the paper's held scheme at "
          f"dt = 0.01. v1 = {v1:.3f} µm/min and T_cycle = {tcyc:.4f} min (single cell, k = 1) feed the "
          "release-wave theories and the division-wave estimate.\n\n")
        w("The closing note at the end of this page sums up the rows, the verdicts that changed and the "
          "rows where the time step changes the verdict.\n\n")
        w("## Reproduction table\n\n")
        w("| # | claim | paper (where) | model, command | statistic | measured | shorter / fewer | midstep | rule | agree? | rule changes |\n")
        w("|---|---|---|---|---|---|---|---|---|---|---|\n")
        for i, (c, r, rm) in enumerate(rows, 1):
            mid = "–" if rm is None else f"{rm['short']}: {verdict(rm['ok'])}" + (
                " (**verdict changes**)" if rm["ok"] != r["ok"] else "")
            ch = "; ".join(f"{x['date']}: {x['reason']}" for x in c["changes"]) or "–"
            cells = [str(i), c["claim"], f"\"{c['paper']['words']}\" ({c['paper']['where']})", c["model"],
                     c["statistic"], r["m"], r["few"], mid, c["rule"], verdict(r["ok"]), ch]
            w("| " + " | ".join(x.replace("|", "\\|").replace("\n", " ") for x in cells) + " |\n")
        w("\n## Where the model and the paper differ\n\n"
          "Generated from the rows above: each row that does not agree, with its measured numbers.\n\n")
        for i, (c, r, rm) in enumerate(rows, 1):
            if r["ok"] is not True:
                w(f"* Row {i}, {c['claim']}: {verdict(r['ok'])}. Measured: {r['m']}. Rule: {c['rule']}.\n")
        w("\n## New results (not in the paper)\n\n")
        nw = claims["new_results_written"]
        w("No claim of the paper is about these rows: the model on an elastic substrate (models/MODEL.md §8.1, "
          "plugin `elastic_layer`), the Fig 2 split cluster on each layer of `elastic_split_cluster.yaml`'s "
          "sweep beside the rigid Fig 2 run, and durotaxis from a gradient of the layer's E_h alone "
          "(`durotaxis_elastic.yaml`, with and without division). Each row reports its numbers (mean ± SE over "
          "samples, n) and one classification rule of `models/claims.json` (\"new_results\"), written on "
          f"{nw['date']} at {nw['time']}: {nw['note']}. The verdict is the rule's outcome, not an agreement; "
          "λ = √(E_h/kappa) is computed from the parameters each HDF5 file records. The midstep column "
          "repeats the row with `run.integrator=midstep` (against the rigid run's midstep pass where it "
          "compares).\n\n")
        w("| # | what | model, command | statistic | measured | midstep | rule | verdict | run | rule changes |\n")
        w("|---|---|---|---|---|---|---|---|---|---|\n")
        for i, (c, r, rm) in enumerate(news, 1):
            if r is None:
                meas, ver, run = "not run", "–", "–"
            else:
                meas, ver = r["m"], r["verdict"] or "untested"
                run = recs_label(recs, c["runs"])
            if rm is None:
                mid = "not run (held only)" if r is not None else "not run"
            else:
                mid = f"{rm['short']}: {rm['verdict'] or 'untested'}" + (
                    " (**verdict changes**)" if r is not None and rm["verdict"] != r["verdict"] else "")
                mid += f" ({recs_label(recs, c['runs'], '__mid')})"
            ch = "; ".join(f"{x['date']}: {x['reason']}" for x in c["changes"]) or "–"
            cells = [f"N{i}", c["what"], c["model"], c["statistic"], meas, mid, c["rule"], ver, run, ch]
            w("| " + " | ".join(x.replace("|", "\\|").replace("\n", " ") for x in cells) + " |\n")
        w("\n## Ablations\n\n"
          "Each claim rerun with CIL `head_stop_only` (head stop, no repolarisation) and `none` (neither), and "
          "division `none` where division is involved, for every row whose runs have such a twin (the same "
          "model with `--set mechanisms.cil.plugin=...` or `--set mechanisms.division.plugin=none`; sizes: the "
          "ablation group of `models/claims.json`, some at shorter run lengths, see `models/reproduce.sh`). "
          "\"survives\" applies the row's own rule to the ablated run (paper's scheme only); the measured column "
          "is the row's short statistic, as in the midstep column.\n\n")
        w("| claim | variant | statistic | survives? |\n|---|---|---|---|\n")
        for r in ablations(D, claims):
            w("| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |\n")
        w("\n## CIL rates scaled\n\n"
          "`K_prime` and `F_CIL` (not in the paper, models/MODEL.md §9 [choice]) scaled by 0.1 and 10: the "
          "head-on pair and the SI Fig 3 distribution (N = 20).\n\n")
        w("| setting | scaled | outcome |\n|---|---|---|\n")
        for r in scale_rows(D):
            w("| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |\n")
        w("\n## Figures\n\n`repro-out/fig/` after a run: ")
        figs = sorted(os.listdir(os.path.join(a.out, "fig")))
        w(", ".join(f"`{x}`" for x in figs) + ".\n")
        w("\nKymographs are `OUT-KIND.png` (`cellclutch plot OUT.h5 --what KIND`); the per-cell profiles from "
          "the edges `fig2_split-traction-profile.png` (with the Fig 2g theory, dashed) and "
          "`*-tension-profile.png`. The cross-run charts are drawn from the CSV files that this report writes "
          "into `repro-out/chart/` (`cellclutch plot CHART.csv --what scatter|errorbar|histogram`): "
          "`fig4f-release-wave.png`, `fig4g-division-wave.png`, `fig4h-tension-profile.png`, "
          "`si3-left-portion.png` (11 bins centred on 0, 0.1, …, 1; N = 10, 20, 40, 100) and "
          "`si5-speed-vs-k.png`.\n")

        w("\n## Closing note\n\n")
        w(f"{len(rows)} rows: {agree} agree, {fail} do not, {untested} untested (too few samples for the rule). "
          "Wall time of the runs behind this page: " + "; ".join(
              f"`{r['id']}` {r['seconds']:.0f} s" + (f" on {r['threads']} threads" if r["threads"] else "")
              + (f" ({r['jobs']} parts at a time)" if r.get("jobs") else "")
              + (f" ({r['cpu_seconds']:.0f} s of CPU time)" if finite(r["cpu_seconds"]) else "")
              + (" (its simulations only)" if r["legacy"] else "") for r in recs)
          + " (the machine is shared, so a wall time is an upper bound)"
          + ((f"; the quick runs' simulations themselves " + (f"{rwall:.0f} s of wall and " if finite(rwall) else "")
              + f"{rcpu:.0f} s of CPU time. "
              f"Estimated at full size: about {ecpu / 60:.0f} min of CPU time, at least {ecpu / th / 60:.0f} min "
              f"of wall time on {th:.0f} threads"
              + (f" (about {est / 60:.0f} min at these runs' wall times)" if finite(est) else ""))
             if quick else "") + ".\n\n")
        done = [(i, c, r, rm) for i, (c, r, rm) in enumerate(news, 1) if r is not None]
        if news:
            w(f"New results (not in the paper, no claim to agree with; section \"New results\" above): "
              f"{len(done)} of {len(news)} rows measured"
              + ("" if all(rm is not None for _, _, _, rm in done) else
                 ", some in the held pass only (no midstep run: their midstep column says so)") + ":\n\n")
            for i, c, r, rm in done:
                w(f"* N{i}, {c['what']}: {r['verdict'] or 'untested'} ({r['short']})"
                  + (f"; midstep: {rm['verdict'] or 'untested'} ({rm['short']})" if rm is not None else "")
                  + (" — **the verdict changes with the time-step scheme**"
                     if rm is not None and rm["verdict"] != r["verdict"] else "") + ".\n")
            for i, (c, r, rm) in enumerate(news, 1):
                if r is None:
                    w(f"* N{i}, {c['what']}: not run.\n")
            w("\n")
        if changed:
            w("Verdicts that differ from the page before these rules (and why; the reason is the rule change "
              "recorded in `models/claims.json`, or none when the rule is the old one):\n\n")
            for c, r in changed:
                why = "; ".join(x["reason"] for x in c["changes"] if x["date"] == claims["written"])
                why = why or ("the same rule, this run's data" + (" (a quick run: far fewer samples)"
                                                                   if quick else ""))
                w(f"* {c['claim']}: was {c['previous']}, now {verdict(r['ok'])}: {why}.\n")
            w("\n")
        else:
            w("No verdict differs from the page before these rules.\n\n")
        if dtchg:
            w("Rows whose verdict changes with the time-step scheme (held → midstep)"
              + (" — in a quick run, with its few samples, a change can be sampling noise as much as a time-step "
                 "effect" if quick else "") + ":\n\n")
            for c, r, rm in dtchg:
                w(f"* {c['claim']}: {verdict(r['ok'])} → {verdict(rm['ok'])} ({r['short']} → {rm['short']}).\n")
            w("\n")
        else:
            w("No verdict changes between the held and the midstep scheme.\n\n")
    os.replace(tmp, a.readme)


if __name__ == "__main__":
    main()
