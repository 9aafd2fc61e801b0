# SPDX-License-Identifier: GPL-3.0-or-later
"""read(): any HDF5 file the command line writes (a run, an ensemble, a
sweep, a shard, a merged file, an interrupted file) as a Result, through
h5py. Only summaries and attributes are read at once; a sample's arrays are
read when first asked for, so a large file costs little memory to open."""
from __future__ import annotations

import math
import os
import warnings

import numpy as np
import pandas as pd

from ._model import CellclutchError
from ._result import SUMMARY_KEYS, Result, Sample, _OneSample
from ._substrate_check import GROUPS, check_anchor_cells, read_group

_CELL_NAMES = ("id", "parent", "x", "half_length", "polarity", "tension", "traction",
               "head_force", "attached", "substrate_u", "strain_energy")
_EVENT_NAMES = ("step", "time", "kind", "cell", "other")


def _attr(v):
    """An HDF5 attribute as a plain Python value."""
    if isinstance(v, bytes):
        return v.decode("utf-8", "replace")
    if isinstance(v, np.ndarray):
        if v.size == 1:
            return _attr(v.reshape(-1)[0])
        return [_attr(x) for x in v.tolist()]
    if isinstance(v, np.generic):
        return v.item()
    return v


def _attrs(obj) -> dict:
    return {k: _attr(v) for k, v in obj.attrs.items()}


def _load(path: str, group: str) -> dict:
    import h5py
    out: dict = {}
    with h5py.File(path, "r") as f:
        g = f[group]

        def get(name):
            return g[name][()] if name in g else None
        out["step"] = get("frames/step")
        out["time"] = get("frames/time")
        out["cell_offset"] = get("frames/cell_offset")
        out["spring_offset"] = get("frames/spring_offset")
        for n in _CELL_NAMES:
            out[n] = get("cells/" + n)
        out["spring_tension"] = get("springs/tension")
        # an elastic substrate's record, checked as the command line checks it
        where = f"{path}:{g.name}"
        n_frames = len(out["step"]) if out["step"] is not None else 0
        for group in ("anchors", "grid"):
            part = read_group(where, g, group, n_frames)
            if part is not None:
                out.update(part)
        for n in _EVENT_NAMES:
            out["event_" + n] = get("events/" + n)
        check_anchor_cells(where, out)
    empty = {"step": np.int64, "time": np.float64, "cell_offset": np.uint64,
             "spring_offset": np.uint64}
    for k, dt in empty.items():
        if out[k] is None:
            out[k] = np.empty(0, dt)
    if out["spring_tension"] is None:
        out["spring_offset"] = np.empty(0, np.uint64)
    return out


_SIZE_OF = {"cells": "cells/x", "springs": "springs/tension", "events": "events/kind",
            "anchors": "anchors/x", "grid": "grid/x"}


def _rows(path: str, group: str, kind: str) -> int:
    import h5py
    with h5py.File(path, "r") as f:
        g = f[group]
        d = g.get(_SIZE_OF[kind])
        rows = int(d.shape[0]) if isinstance(d, h5py.Dataset) and d.ndim == 1 else 0
        if kind in GROUPS and rows == 0:
            # no rows to read: checked here, since arrays() will not be asked
            n_frames = len(g["frames/step"]) if "frames/step" in g else 0
            read_group(f"{path}:{g.name}", g, kind, n_frames)
        return rows


def _summary_row(a: dict) -> dict:
    row = {k: a.get(k, math.nan) for k in SUMMARY_KEYS}
    for k in ("com_initial", "com_final", "time_final", "mean_cycle_time", "first_flip_time"):
        row[k] = float(row[k]) if row[k] is not None else math.nan
    shift = row["com_final"] - row["com_initial"]
    row["com_shift"] = shift
    row["mean_speed"] = shift / row["time_final"] if row["time_final"] > 0 else math.nan
    return row


def read(path: str | os.PathLike) -> Result:
    """Read an HDF5 file written by ``cellclutch run``, ``sweep`` or
    ``merge`` (a shard too) as a :class:`Result`.

    ``summary`` has one row per sample with the ``--summary`` keys; a sweep's
    rows start with ``point`` and the point's swept values (one column per
    swept key, e.g. ``params.k``). ``attrs`` holds the root attributes
    (``model_name``, ``model_text``, ``seed``, ``complete``...). A file of an
    interrupted run is read with a ``RuntimeWarning``; its last samples end
    early. Frames are read from the file on first use, one sample at a time.
    """
    import h5py
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"cellclutch.read: no file {path}")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise CellclutchError(f"cellclutch.read: {path} is no HDF5 file: {e}") from None
    with f:
        attrs = _attrs(f)
        if "points" in f:
            kind = "sweep"
            points = [(int(name), f["points"][name]) for name in sorted(f["points"])]
        elif "samples" in f:
            kind = "run"
            points = [(None, f)]
        else:
            raise CellclutchError(f"cellclutch.read: {path} holds neither /samples nor /points: "
                                  "not a cellclutch output")
        rows, samples, swept_keys = [], [], []
        cache = _OneSample()
        for p, g in points:
            pa = _attrs(g) if p is not None else {}
            values = {}
            if p is not None:
                for line in str(pa.get("sweep", "")).splitlines():
                    key = line.split("=", 1)[0]
                    if key:
                        values[key] = pa.get(key, line.split("=", 1)[-1])
                        if key not in swept_keys:
                            swept_keys.append(key)
            if "samples" not in g:
                continue
            for name in sorted(g["samples"]):
                sa = _attrs(g["samples"][name])
                index = int(sa.get("sample", int(name)))
                row = {"point": p} if p is not None else {}
                row.update(values)
                row.update(_summary_row(sa))
                rows.append(row)
                group = g["samples"][name].name
                samples.append(Sample(p, index, lambda group=group: _load(path, group),
                                      lambda kind, group=group: _rows(path, group, kind), cache))
    columns = (["point"] + swept_keys if kind == "sweep" else []) + list(SUMMARY_KEYS)
    summary = pd.DataFrame(rows, columns=columns)
    attrs["kind"] = kind
    attrs["interrupted"] = bool(attrs.get("interrupted", 0)) or attrs.get("complete", 1) == 0
    if attrs["interrupted"]:
        warnings.warn(f"cellclutch.read: {path} is the incomplete output of a run stopped by "
                      f"signal {attrs.get('signal', '?')}; its last samples end early",
                      RuntimeWarning, stacklevel=2)
    summary.attrs.update({"model_name": attrs.get("model_name"), "seed": attrs.get("seed"),
                          "interrupted": attrs["interrupted"]})
    return Result(summary, samples, attrs, path=path)
