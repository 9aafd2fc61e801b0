# SPDX-License-Identifier: GPL-3.0-or-later
"""Plotting helpers (matplotlib): ``result.plot.kymograph(...)`` and
``result.plot.com()``, drawn from the Result's own frames."""
from __future__ import annotations

from typing import Any

import numpy as np

from ._result import UNITS, _frame_index

_SIGNED = {"tension": False, "traction": True, "head_force": True, "polarity": True,
           "substrate_u": True}
_COLUMN = {"tension": "tension", "traction": "traction", "head_force": "head_force",
           "polarity": "polarity", "L": "half_length", "half_length": "half_length",
           "attached": "attached", "substrate_u": "substrate_u",
           "strain_energy": "strain_energy"}


def _grid_bars(a: dict):
    """An elastic substrate's grid/u as bars: each point from halfway to
    its left neighbour to halfway to its right one (half a spacing at the
    ends), at its frame's time; None when the sample has no grid."""
    off = a.get("grid_offset")
    if off is None or len(off) == 0 or a.get("grid_x") is None or len(a["grid_x"]) == 0:
        return None
    off = np.asarray(off, dtype=np.int64)
    x = np.asarray(a["grid_x"], dtype=float)
    lefts, rights = [], []
    for f in range(len(off) - 1):
        g = x[off[f]:off[f + 1]]
        if g.size == 0:
            continue
        half = 0.5 * (g[1] - g[0]) if g.size > 1 else 0.5
        edges = 0.5 * (g[1:] + g[:-1])
        lefts.append(np.r_[g[0] - half, edges])
        rights.append(np.r_[edges, g[-1] + half])
    t = np.repeat(np.asarray(a["time"], dtype=float), np.diff(off))
    return np.concatenate(lefts), np.concatenate(rights), t, np.asarray(a["grid_u"], dtype=float)


class Plotter:
    """Plots of one Result."""

    def __init__(self, result):
        self.result = result

    def kymograph(self, quantity: str = "polarity", sample: int = 0, point: int | None = None,
                  ax: Any = None, cmap: str | None = None, vmax: float | None = None, **kw: Any):
        """A kymograph as ``cellclutch plot --what QUANTITY`` draws it: each
        cell a bar from x − L to x + L at its frame's time (time upwards),
        coloured by ``quantity`` (polarity, tension, traction, head_force, L,
        attached, substrate_u, strain_energy); ``substrate_u`` of an elastic
        substrate recorded on its grid is the field u(x, t) on the grid
        (grid/u), as ``--what substrate-displacement`` draws it. Signed
        quantities use a blue–white–red map centred on zero. Returns the
        matplotlib Axes."""
        import matplotlib.pyplot as plt
        from matplotlib.collections import PolyCollection
        if quantity not in _COLUMN:
            raise ValueError(f"unknown quantity {quantity!r}; expected one of {sorted(_COLUMN)}")
        a = self.result.arrays(sample, point)
        if a.get("x") is None or len(a["x"]) == 0:
            raise ValueError("this sample has no cell records to draw")
        field = _grid_bars(a) if quantity == "substrate_u" else None
        if field is not None:
            left, right, t, v = field
        else:
            _, t = _frame_index(a)
            x, L = np.asarray(a["x"]), np.asarray(a["half_length"])
            v = np.asarray(a[_COLUMN[quantity]], dtype=float)
            left, right = x - L, x + L
        times = np.asarray(a["time"])
        dt = float(np.median(np.diff(times))) if len(times) > 1 else 1.0
        verts = np.stack([np.stack([left, t], 1), np.stack([right, t], 1),
                          np.stack([right, t + dt], 1), np.stack([left, t + dt], 1)], 1)
        if ax is None:
            _, ax = plt.subplots(figsize=kw.pop("figsize", (8, 5)))
        signed = _SIGNED.get(quantity, False)
        if vmax is None:
            vmax = float(np.nanpercentile(np.abs(v), 99.5)) if v.size else 1.0
            vmax = vmax or 1.0
        cmap = cmap or ("bwr" if signed else "viridis")
        pc = PolyCollection(verts, array=v, cmap=cmap, edgecolors="none",
                            clim=(-vmax, vmax) if signed else (np.nanmin(v), max(vmax, np.nanmin(v) + 1e-12)),
                            **kw)
        ax.add_collection(pc)
        ax.set_xlim(left.min(), right.max())
        ax.set_ylim(times[0], times[-1] + dt)
        ax.set_xlabel("position (um)")
        ax.set_ylabel("time (min)")
        unit = UNITS.get(quantity, "")
        ax.figure.colorbar(pc, ax=ax, label=f"{quantity} ({unit})" if unit else quantity)
        ax.set_title(f"{self.result.attrs.get('model_name', '')}: {quantity}, sample {sample}")
        return ax

    def com(self, ax: Any = None, point: int | None = None, **kw: Any):
        """Centre-of-mass shift against time: the mean over samples with a
        ±1 SD band (``cellclutch plot --what com``). Returns the Axes."""
        import matplotlib.pyplot as plt
        shifts, times = [], None
        for _, s in self.result._pick(None, point):
            a = s.arrays()
            off = np.asarray(a["cell_offset"], dtype=np.int64)
            if off.size < 2:
                continue
            x, counts = np.asarray(a["x"]), np.diff(off)
            frame = np.repeat(np.arange(len(counts)), counts)
            c = np.bincount(frame, weights=x, minlength=len(counts)) / np.maximum(counts, 1)
            shifts.append(c - c[0])
            if times is None or len(a["time"]) < len(times):
                times = np.asarray(a["time"])
        if not shifts:
            raise ValueError("no cell records to draw")
        n = min(len(s) for s in shifts)
        m = np.stack([s[:n] for s in shifts])
        mean, sd = m.mean(0), (m.std(0, ddof=1) if len(m) > 1 else np.zeros(n))
        if ax is None:
            _, ax = plt.subplots(figsize=kw.pop("figsize", (7, 4)))
        line, = ax.plot(times[:n], mean, **kw)
        ax.fill_between(times[:n], mean - sd, mean + sd, alpha=0.3, color=line.get_color())
        ax.set_xlabel("time (min)")
        ax.set_ylabel("centre-of-mass shift (um)")
        ax.set_title(f"{self.result.attrs.get('model_name', '')}: {len(m)} sample(s), mean ± 1 SD")
        return ax

    def traction_profile(self, ax: Any = None, cells: int = 12):
        """Fig 2g from the file of this Result: the traction of the i-th cell
        from each edge (the library's traction-profile analysis), ± SE, and
        the theory dashed. Returns the Axes."""
        import matplotlib.pyplot as plt
        from .analysis import traction_profile
        df = traction_profile(self.result, cells=cells)
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4))
        i = df.index.to_numpy()
        ax.errorbar(i, -df["left"], yerr=df["left_se"], marker="o", label="left edge (−τ)")
        ax.errorbar(i, df["right"], yerr=df["right_se"], marker="s", label="right edge (+τ)")
        ax.plot(i, -df["left_theory"], "--", color="C0", label="theory, left")
        ax.plot(i, df["right_theory"], "--", color="C1", label="theory, right")
        ax.set_xlabel("cell from the edge, i")
        ax.set_ylabel("traction towards the edge (nN)")
        ax.legend()
        return ax
