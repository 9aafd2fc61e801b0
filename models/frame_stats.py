#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-sample statistics from the recorded frames and events of a run, for
the rows of models/README.md that no `cellclutch analyze` kind measures.

usage: frame_stats.py OUT.h5 KIND [--t-from MIN]

KIND: release | division | ring | com | edge | substrate. Prints one JSON object: per
sample the numbers named in models/claims.json, which
models/reproduce_report.py turns into mean ± SE. Reads the HDF5 file with
`h5dump -b` (hdf5-tools) into raw little-endian arrays; python3 standard
library only; with h5py importable it reads through h5py instead, which
gives the same arrays (so the same numbers) without a process per
dataset."""
import argparse
import array
import json
import math
import os
import re
import subprocess
import sys
import tempfile

TYPES = {"H5T_IEEE_F64LE": "d", "H5T_STD_I64LE": "q", "H5T_STD_I32LE": "i", "H5T_STD_I8LE": "b"}


class H5py:
    """The reader below, through h5py: the same arrays, typecode for typecode."""

    def __init__(self, path, h5py):
        self.f = h5py.File(path, "r")
        self.samples = int(self.f.attrs["samples"])

    def read(self, sample, name):
        d = self.f[f"/samples/{sample:06d}/{name}"]
        code = TYPES[{("f", 8): "H5T_IEEE_F64LE", ("i", 8): "H5T_STD_I64LE",
                      ("i", 4): "H5T_STD_I32LE", ("i", 1): "H5T_STD_I8LE"}[(d.dtype.kind,
                                                                            d.dtype.itemsize)]]
        a = array.array(code)
        a.frombytes(d[...].astype(d.dtype.newbyteorder("=")).tobytes())
        return a

    def attr(self, group, name):
        """An attribute of a group as a float (None when absent)."""
        g = self.f.get(group)
        if g is None or name not in g.attrs:
            return None
        return float(g.attrs[name])

    def close(self):
        self.f.close()


def open_h5(path):
    """h5py's reader when h5py is there (and FRAME_STATS_READER is not
    "h5dump"), else h5dump's."""
    if os.environ.get("FRAME_STATS_READER") == "h5dump":
        return H5(path)
    try:
        import h5py
    except ImportError:
        return H5(path)
    return H5py(path, h5py)


class H5:
    def __init__(self, path):
        self.path = path
        self.tmp = tempfile.mkdtemp(prefix="frame_stats.")
        head = subprocess.run(["h5dump", "-A", "-g", "/", path], capture_output=True,
                              text=True, check=True).stdout
        m = re.search(r'ATTRIBUTE "samples" \{.*?DATA \{\s*\(0\): (\d+)', head, re.S)
        self.samples = int(m.group(1))
        self.types = {}

    def read(self, sample, name):
        ds = f"/samples/{sample:06d}/{name}"
        if name not in self.types:
            h = subprocess.run(["h5dump", "-H", "-d", ds, self.path], capture_output=True,
                               text=True, check=True).stdout
            self.types[name] = TYPES[re.search(r"DATATYPE\s+(\S+)", h).group(1)]
        out = os.path.join(self.tmp, "d.bin")
        subprocess.run(["h5dump", "-b", "LE", "-d", ds, "-o", out, self.path],
                       stdout=subprocess.DEVNULL, check=True)
        a = array.array(self.types[name])
        with open(out, "rb") as f:
            a.frombytes(f.read())
        os.remove(out)
        if sys.byteorder != "little":
            a.byteswap()
        return a

    def attr(self, group, name):
        """An attribute of a group as a float (None when absent)."""
        r = subprocess.run(["h5dump", "-a", f"{group}/{name}", self.path], capture_output=True, text=True)
        m = re.search(r"DATA \{\s*\(0\): ([^\s}]+)", r.stdout) if r.returncode == 0 else None
        if m is None:
            return None
        try:
            return float(m.group(1))
        except ValueError:
            return None

    def close(self):
        os.rmdir(self.tmp)


class Sample:
    """The frames of one sample: frame f's cells are rows off[f] … off[f+1]−1."""

    def __init__(self, h, s, fields):
        self.time = h.read(s, "frames/time")
        self.off = h.read(s, "frames/cell_offset")
        self.c = {k: h.read(s, "cells/" + k) for k in fields}
        ev = {k: h.read(s, "events/" + k) for k in ["time", "kind", "cell", "other"]}
        self.events = list(zip(ev["time"], ev["kind"], ev["cell"], ev["other"]))

    def frames(self):
        return range(len(self.time))

    def cells(self, f, k):
        return self.c[k][self.off[f]:self.off[f + 1]]

    def frame_at(self, t):
        """The last frame at or before time t."""
        lo, hi = 0, len(self.time) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if self.time[mid] <= t + 1e-9:
                lo = mid
            else:
                hi = mid - 1
        return lo


def lsq(x, y):
    """slope, its SE, correlation of y on x."""
    n = len(x)
    if n < 3:
        return math.nan, math.nan, math.nan
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((a - mx) ** 2 for a in x)
    syy = sum((b - my) ** 2 for b in y)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    if sxx <= 0:
        return math.nan, math.nan, math.nan
    b = sxy / sxx
    res = sum((yy - my - b * (xx - mx)) ** 2 for xx, yy in zip(x, y))
    se = math.sqrt(res / (n - 2) / sxx)
    r = sxy / math.sqrt(sxx * syy) if syy > 0 else math.nan
    return b, se, r


def nan_to_none(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, list):
        return [nan_to_none(x) for x in v]
    if isinstance(v, dict):
        return {k: nan_to_none(x) for k, x in v.items()}
    return v


def release(h, a):
    """After the wall release: the share of cells stopped again after the
    waves met, and the order in which the midpoint tension builds."""
    out = []
    F_hs = a.F_hs
    for s in range(h.samples):
        S = Sample(h, s, ["head_force", "tension", "id"])
        rel = [e[0] for e in S.events if e[1] == 3]
        t0 = rel[0] if rel else 0.0
        f0 = S.frame_at(t0)
        ids = list(S.cells(f0, "id"))
        n = len(ids)
        # per initial cell: activation time, then whether it is stopped again for
        # min_stop minutes after the central cells activated
        act, hist_fh, hist_t = {}, {i: [] for i in ids}, {i: [] for i in ids}
        times = []
        for f in range(f0, len(S.time)):
            t = S.time[f] - t0
            times.append(t)
            for i, fh, T in zip(S.cells(f, "id"), S.cells(f, "head_force"), S.cells(f, "tension")):
                if i in hist_fh:
                    hist_fh[i].append(fh)
                    hist_t[i].append(T)
                    if i not in act and fh > -F_hs:
                        act[i] = t
        centre = [ids[n // 2 - 1], ids[n // 2]] if n >= 2 else ids
        tc = max(act.get(i, math.inf) for i in centre)
        dt_frame = times[1] - times[0] if len(times) > 1 else 1.0
        need = max(1, int(round(a.min_stop / dt_frame)))
        restop = 0
        for i in ids:
            run = 0
            for t, fh in zip(times, hist_fh[i]):
                if t <= tc or i not in act or t <= act[i]:
                    continue
                run = run + 1 if fh <= -F_hs else 0
                if run >= need:
                    restop += 1
                    break
        # tension: first time each cell reaches T_goal, over the cells whose
        # late (last quarter) mean exceeds 1.2 T_goal
        x, y = [], []
        for k, i in enumerate(ids):
            tt = hist_t[i]
            late = tt[3 * len(tt) // 4:]
            if not late or sum(late) / len(late) < 1.2 * a.T_goal:
                continue
            hit = next((t for t, T in zip(times, tt) if T >= a.T_goal and t > 0), None)
            if hit is not None:
                x.append(abs(k - (n - 1) / 2))
                y.append(hit)
        b, se, r = lsq(x, y)
        out.append(dict(cells=n, meet_time=tc if math.isfinite(tc) else None,
                        restopped=restop / n if n else math.nan,
                        tension_slope=b, tension_slope_se=se, tension_corr=r))
    return dict(kind="release", F_hs=F_hs, min_stop=a.min_stop, T_goal=a.T_goal, samples=out)


def division(h, a):
    """The centre peak of the midpoint tension, where cells divide, and the
    interior traction, over the second half of each sample."""
    out = []
    for s in range(h.samples):
        S = Sample(h, s, ["tension", "traction", "id"])
        nf = len(S.time)
        half = S.time[-1] / 2
        peak, rms = [], []
        for f in S.frames():
            if S.time[f] < half:
                continue
            T = S.cells(f, "tension")
            n = len(T)
            if n < 12:
                continue
            c = (n - 1) / 2
            d = [abs(j - c) for j in range(n)]
            cen = [T[j] for j in range(n) if d[j] <= 1.5]
            nb = [T[j] for j in range(n) if 1.5 < d[j] <= 5.5]
            peak.append(sum(cen) / len(cen) - sum(nb) / len(nb))
            tr = S.cells(f, "traction")
            mid = [tr[j] for j in range(n) if d[j] <= n / 4]
            rms.append(sum(v * v for v in mid) / len(mid))
        pos = []
        for t, kind, cell, other in S.events:
            if kind != 2:
                continue
            f = S.frame_at(t - 1e-9)
            ids = list(S.cells(f, "id"))
            if cell in ids and len(ids) > 1:
                j = ids.index(cell)
                pos.append(abs(j - (len(ids) - 1) / 2) / ((len(ids) - 1) / 2))
        out.append(dict(peakedness=sum(peak) / len(peak) if peak else math.nan,
                        interior_rms_traction=math.sqrt(sum(rms) / len(rms)) if rms else math.nan,
                        divisions=len(pos),
                        division_position=sum(pos) / len(pos) if pos else math.nan,
                        frames=nf))
    return dict(kind="division", samples=out)


def ring(h, a):
    """After the ring closes: flip times against position along the ring, the
    zig-zag border, and divisions before closure and after the reversal."""
    out = []
    for s in range(h.samples):
        S = Sample(h, s, ["polarity", "id", "x"])
        close = [e[0] for e in S.events if e[1] == 4]
        tcl = close[0] if close else math.nan
        fcl = S.frame_at(tcl) if close else 0
        # the reversal: first frame after closure with |<p>| >= 0.9
        trev = math.nan
        for f in range(fcl, len(S.time)):
            p = S.cells(f, "polarity")
            if p and abs(sum(p) / len(p)) >= 0.9:
                trev = S.time[f]
                break
        pf = S.cells(len(S.time) - 1, "polarity")
        major = 1 if sum(pf) >= 0 else -1
        xs = list(S.cells(fcl, "x"))
        n0 = len(xs)
        spacing = (xs[-1] - xs[0]) / (n0 - 1) if n0 > 1 else math.nan
        # each cell's last flip (to the final majority) after closure: when it
        # finally turned; flips away from the majority make the border go back
        last, back = {}, 0
        for t, kind, cell, other in S.events:
            if kind != 1 or not t > tcl:
                continue
            if other != major:
                back += 1
                last.pop(cell, None)
            else:
                last[cell] = t
        turned = sorted((t, c) for c, t in last.items())
        x, y = [], []
        if turned:
            r0 = None
            for t, cell in turned:
                ids = list(S.cells(S.frame_at(t), "id"))
                if cell not in ids:
                    continue
                j, n = ids.index(cell), len(ids)
                r0 = j if r0 is None else r0
                d = (j - r0) % n
                if d > n / 2:
                    d -= n
                x.append(abs(d))
                y.append(t)
        # the border(s) move away from the first cell turned: distance on time
        b, se, r = lsq(y, x)
        # how far the turned cells lie from a straight border (cells)
        rms = math.nan
        if math.isfinite(b):
            my, mx = sum(y) / len(y), sum(x) / len(x)
            rms = math.sqrt(sum((xx - mx - b * (yy - my)) ** 2 for xx, yy in zip(x, y)) / len(x))
        before = [e for e in S.events if e[1] == 2 and tcl - a.before <= e[0] < tcl]
        after = [e for e in S.events if e[1] == 2 and math.isfinite(trev) and e[0] >= trev]
        ncl = len(S.cells(fcl, "id"))
        nend = len(pf)
        t_end = S.time[-1]
        out.append(dict(close_time=tcl, reversal_time=trev, cells_turned=len(x),
                        flips_back=back, wave_speed_cells=abs(b) if math.isfinite(b) else math.nan,
                        wave_speed_cells_se=se, wave_corr=abs(r) if math.isfinite(r) else math.nan,
                        border_rms=rms,
                        spacing=spacing,
                        div_rate_before=len(before) / (a.before * ncl) if ncl else math.nan,
                        div_rate_after=(len(after) / ((t_end - trev) * nend)
                                        if math.isfinite(trev) and t_end > trev else math.nan),
                        divisions_after=len(after)))
    return dict(kind="ring", before=a.before, samples=out)


def com(h, a):
    """Drift rate of the centre of mass in windows (least-squares slope)."""
    wins = [(0, 50), (50, 100), (100, 200), (200, 300)]
    out = []
    for s in range(h.samples):
        S = Sample(h, s, ["x"])
        c = [sum(S.cells(f, "x")) / max(1, S.off[f + 1] - S.off[f]) for f in S.frames()]
        rates = []
        for lo, hi in wins:
            pts = [(t, v) for t, v in zip(S.time, c) if lo <= t <= hi]
            b = lsq([p[0] for p in pts], [p[1] for p in pts])[0] if len(pts) >= 3 else math.nan
            rates.append(b)
        out.append(dict(rates=rates, shift=c[-1] - c[0], t_final=S.time[-1]))
    return dict(kind="com", windows=wins, samples=out)


def edge(h, a):
    """Depth of each edge's traction layer, Σ i|τ_i| / Σ |τ_i| over the
    outermost cells, second half of the run."""
    out = []
    for s in range(h.samples):
        S = Sample(h, s, ["traction"])
        half = S.time[-1] / 2
        sums = {"left": [0.0] * a.cells, "right": [0.0] * a.cells}
        nfr = 0
        for f in S.frames():
            if S.time[f] < half:
                continue
            tr = S.cells(f, "traction")
            if len(tr) < 2 * a.cells:
                continue
            nfr += 1
            for i in range(a.cells):
                sums["left"][i] += abs(tr[i])
                sums["right"][i] += abs(tr[len(tr) - 1 - i])
        dep = {}
        for side, v in sums.items():
            tot = sum(v)
            dep[side] = sum(i * x for i, x in enumerate(v)) / tot if tot > 0 else math.nan
        out.append(dict(depth_left=dep["left"], depth_right=dep["right"], frames=nfr))
    return dict(kind="edge", cells=a.cells, samples=out)


SUBSTRATE_KEYS = ["E_h", "kappa", "slope", "E_h_min"]


def fail(path, what):
    sys.stderr.write(f"frame_stats.py: {path}: {what}\n")
    sys.exit(2)


def substrate(h, a):
    """The elastic layer under the cluster over the second half of each
    sample: the mean over frames of the mean |substrate_u| over the cells
    (um), and of the layer's energy, the sum of the cells' strain_energy
    (nN um); the layer's parameters as the file records them."""
    group = "/parameters/mechanisms/substrate"
    par = {k: h.attr(group, k) for k in SUBSTRATE_KEYS}
    if par["E_h"] is None or par["kappa"] is None:
        fail(a.h5, f"{group} has no E_h or kappa: not a run on an elastic layer")
    out = []
    for s in range(h.samples):
        try:
            S = Sample(h, s, ["substrate_u", "strain_energy"])
        except (KeyError, subprocess.CalledProcessError):
            fail(a.h5, f"sample {s} has no cells/substrate_u or cells/strain_energy")
        nf = len(S.time)
        if nf == 0 or len(S.off) != nf + 1 or S.off[0] != 0 or any(
                S.off[f + 1] < S.off[f] for f in range(nf)) or S.off[-1] > min(
                len(S.c["substrate_u"]), len(S.c["strain_energy"])):
            fail(a.h5, f"sample {s}: frames/cell_offset does not match its {nf} frames and cells")
        half = S.time[-1] / 2
        us, es = [], []
        for f in S.frames():
            if S.time[f] < half or S.off[f + 1] == S.off[f]:
                continue
            u = S.cells(f, "substrate_u")
            e = S.cells(f, "strain_energy")
            if not all(math.isfinite(x) for x in u) or not all(math.isfinite(x) for x in e):
                fail(a.h5, f"sample {s}, frame {f}: substrate_u or strain_energy is not finite")
            us.append(sum(abs(x) for x in u) / len(u))
            es.append(sum(e))
        out.append(dict(mean_abs_u=sum(us) / len(us) if us else math.nan,
                        energy=sum(es) / len(es) if es else math.nan, frames=len(us),
                        t_final=S.time[-1]))
    return dict(kind="substrate", window="second half of each sample", parameters=par, samples=out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("h5")
    ap.add_argument("kind", choices=["release", "division", "ring", "com", "edge", "substrate"])
    ap.add_argument("--F-hs", type=float, default=1.5, dest="F_hs")
    ap.add_argument("--min-stop", type=float, default=3.0, dest="min_stop")
    ap.add_argument("--before", type=float, default=20.0)
    ap.add_argument("--cells", type=int, default=12)
    ap.add_argument("--T-goal", type=float, default=5.0, dest="T_goal")
    a = ap.parse_args()
    h = open_h5(a.h5)
    try:
        d = globals()[a.kind](h, a)
    finally:
        h.close()
    d["file"] = a.h5
    json.dump(nan_to_none(d), sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
