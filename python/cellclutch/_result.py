# SPDX-License-Identifier: GPL-3.0-or-later
"""Results: the samples of a run (in the library's memory) or of a file the
command line wrote (read with h5py), with the same tables either way."""
from __future__ import annotations

import ctypes
import math
from typing import Any, Callable, Iterable

import numpy as np
import pandas as pd

from . import _lib

#: The --summary keys of one sample, in the order the JSON has them.
SUMMARY_KEYS = ("sample", "steps", "time_final", "cells_initial", "cells_final", "com_initial",
                "com_final", "com_shift", "mean_speed", "protrusions", "mean_cycle_time", "flips",
                "first_flip_time", "divisions")

#: frames() columns: (column, name in the HDF5 file's cells/ group, C column).
CELL_COLUMNS = (
    ("cell", "id", _lib.CELL_ID), ("parent", "parent", _lib.CELL_PARENT),
    ("x", "x", _lib.CELL_X), ("L", "half_length", _lib.CELL_HALF_LENGTH),
    ("polarity", "polarity", _lib.CELL_POLARITY), ("tension", "tension", _lib.CELL_TENSION),
    ("traction", "traction", _lib.CELL_TRACTION),
    ("head_force", "head_force", _lib.CELL_HEAD_FORCE),
    ("attached", "attached", _lib.CELL_ATTACHED),
    ("substrate_u", "substrate_u", _lib.CELL_SUBSTRATE_U),
    ("strain_energy", "strain_energy", _lib.CELL_STRAIN_ENERGY))

#: anchors() and grid() columns: (column, name in the HDF5 file's group, its arrays() key).
ANCHOR_COLUMNS = (("x", "x", "anchor_x"), ("u", "u", "anchor_u"),
                  ("force", "force", "anchor_force"), ("cell", "cell", "anchor_cell"))
GRID_COLUMNS = (("x", "x", "grid_x"), ("u", "u", "grid_u"))

UNITS = {"time": "min", "x": "um", "L": "um", "tension": "nN", "traction": "nN",
         "head_force": "nN", "polarity": "+1 right, -1 left", "attached": "adhesions",
         "substrate_u": "um", "strain_energy": "nN um",
         "time_final": "min", "com_initial": "um", "com_final": "um", "com_shift": "um",
         "mean_speed": "um/min", "mean_cycle_time": "min", "first_flip_time": "min"}

EVENT_KINDS = ("protrusion", "flip", "division", "wall_release", "ring_closure")

_EVENT_DTYPE = np.dtype({
    "names": ["step", "time", "kind", "cell", "other"],
    "formats": [np.int64 if ctypes.sizeof(ctypes.c_long) == 8 else np.int32, np.float64,
                np.int32, np.int64 if ctypes.sizeof(ctypes.c_long) == 8 else np.int32,
                np.int64 if ctypes.sizeof(ctypes.c_long) == 8 else np.int32],
    "offsets": [_lib.Event.step.offset, _lib.Event.time.offset, _lib.Event.kind.offset,
                _lib.Event.cell.offset, _lib.Event.other.offset],
    "itemsize": ctypes.sizeof(_lib.Event)})


def summary_row(s) -> dict:
    """One sample's --summary keys from a cellclutch_sample_summary (the
    derived com_shift and mean_speed computed as the library's JSON does)."""
    shift = s.com_final - s.com_initial
    return {"sample": s.sample, "steps": s.steps, "time_final": s.time_final,
            "cells_initial": s.cells_initial, "cells_final": s.cells_final,
            "com_initial": s.com_initial, "com_final": s.com_final, "com_shift": shift,
            "mean_speed": shift / s.time_final if s.time_final > 0 else math.nan,
            "protrusions": s.protrusions, "mean_cycle_time": s.mean_cycle_time,
            "flips": s.flips, "first_flip_time": s.first_flip_time, "divisions": s.divisions}


class _Handle:
    """Owns a cellclutch_result; arrays viewing its memory keep this alive."""

    def __init__(self, h: int):
        self.h = h

    def __del__(self):
        h, self.h = self.h, None
        if h:
            _lib.lib.cellclutch_result_free(h)


class _View:
    """A read-only array interface over library memory that keeps its owner alive."""

    def __init__(self, address: int, shape: tuple, typestr: str, owner: Any, descr=None):
        self.__array_interface__ = {"data": (address, True), "shape": shape,
                                    "typestr": typestr, "version": 3}
        if descr is not None:
            self.__array_interface__["descr"] = descr
        self.owner = owner


def _view(ptr, n: int, dtype, owner) -> np.ndarray:
    """n items at ptr as a numpy array without a copy (empty when ptr is NULL)."""
    dtype = np.dtype(dtype)
    if not ptr or n == 0:
        return np.empty(0, dtype)
    address = ctypes.cast(ptr, ctypes.c_void_p).value
    descr = dtype.descr if dtype.fields else None
    return np.asarray(_View(address, (n,), dtype.str, owner, descr)).view(dtype)


class Sample:
    """One sample's records: ``arrays()`` gives its flat columns (the HDF5
    layout: per-frame step/time/cell_offset/spring_offset, per-row cell
    columns, spring tensions, events); ``rows(kind)`` the number of cell,
    spring or event rows without reading them (for a file: from the
    datasets' shapes). A run's arrays are views, kept; a file's are read on
    demand and only the last sample read is kept (``cache``), so going
    through a large file holds one sample at a time."""

    def __init__(self, point: int | None, index: int, loader: Callable[[], dict],
                 sizer: Callable[[str], int] | None = None, cache: "_OneSample | None" = None):
        self.point, self.index, self._loader, self._sizer = point, index, loader, sizer
        self._cache = cache
        self._own = None

    def arrays(self) -> dict[str, np.ndarray]:
        if self._cache is not None:
            return self._cache.get(self, self._loader)
        if self._own is None:
            self._own = self._loader()
        return self._own

    def rows(self, kind: str) -> int:
        """Rows of "cells", "springs", "events", "anchors" or "grid"."""
        if self._sizer is not None:
            return self._sizer(kind)
        a = self.arrays()
        col = {"cells": "x", "springs": "spring_tension", "events": "event_kind",
               "anchors": "anchor_x", "grid": "grid_x"}[kind]
        return 0 if a.get(col) is None else len(a[col])


class _OneSample:
    """A cache of one sample's arrays (the last one read)."""

    def __init__(self):
        self.key, self.value = None, None

    def get(self, sample: Sample, loader: Callable[[], dict]) -> dict:
        if self.key is not sample:
            self.key, self.value = None, None  # free the previous sample first
            self.value = loader()
            self.key = sample
        return self.value


def engine_arrays(handle: _Handle, i: int) -> dict[str, np.ndarray]:
    """Sample i of a run's result, every array a view of the library's memory."""
    lib, h, n = _lib.lib, handle.h, ctypes.c_size_t()
    long_t = np.int64 if ctypes.sizeof(ctypes.c_long) == 8 else np.int32
    out = {}
    p = lib.cellclutch_frame_steps(h, i, ctypes.byref(n))
    out["step"] = _view(p, n.value, long_t, handle)
    p = lib.cellclutch_frame_times(h, i, ctypes.byref(n))
    out["time"] = _view(p, n.value, np.float64, handle)
    p = lib.cellclutch_frame_cell_offsets(h, i, ctypes.byref(n))
    out["cell_offset"] = _view(p, n.value, np.uintp, handle)
    p = lib.cellclutch_frame_spring_offsets(h, i, ctypes.byref(n))
    out["spring_offset"] = _view(p, n.value, np.uintp, handle)
    for _, name, col in CELL_COLUMNS:
        if col in (_lib.CELL_ID, _lib.CELL_PARENT):
            p = lib.cellclutch_cell_longs(h, i, col, ctypes.byref(n))
            out[name] = _view(p, n.value, long_t, handle)
        elif col in (_lib.CELL_POLARITY, _lib.CELL_ATTACHED):
            p = lib.cellclutch_cell_ints(h, i, col, ctypes.byref(n))
            out[name] = _view(p, n.value, np.intc, handle)
        else:
            p = lib.cellclutch_cell_doubles(h, i, col, ctypes.byref(n))
            out[name] = _view(p, n.value, np.float64, handle)
    p = lib.cellclutch_spring_tensions(h, i, ctypes.byref(n))
    out["spring_tension"] = _view(p, n.value, np.float64, handle)
    if _lib.has_substrate_record:
        p = lib.cellclutch_frame_anchor_offsets(h, i, ctypes.byref(n))
        out["anchor_offset"] = _view(p, n.value, np.uintp, handle)
        p = lib.cellclutch_frame_grid_offsets(h, i, ctypes.byref(n))
        out["grid_offset"] = _view(p, n.value, np.uintp, handle)
        for key, col in (("anchor_x", _lib.ANCHOR_X), ("anchor_u", _lib.ANCHOR_U),
                         ("anchor_force", _lib.ANCHOR_FORCE), ("grid_x", _lib.GRID_X),
                         ("grid_u", _lib.GRID_U)):
            p = lib.cellclutch_substrate_doubles(h, i, col, ctypes.byref(n))
            out[key] = _view(p, n.value, np.float64, handle)
        p = lib.cellclutch_anchor_cells(h, i, ctypes.byref(n))
        out["anchor_cell"] = _view(p, n.value, long_t, handle)
    p = lib.cellclutch_events(h, i, ctypes.byref(n))
    ev = _view(p, n.value, _EVENT_DTYPE, handle)
    for k in _EVENT_DTYPE.names:
        out["event_" + k] = ev[k]
    return out


def _frame_index(a: dict) -> tuple[np.ndarray, np.ndarray]:
    """Per cell row: its frame's step and time."""
    off = np.asarray(a["cell_offset"], dtype=np.int64)
    counts = np.diff(off) if off.size else np.zeros(0, np.int64)
    return np.repeat(a["step"], counts), np.repeat(a["time"], counts)


class Result:
    """The samples of a run or of an output file.

    ``summary`` is a DataFrame with one row per sample (the ``--summary``
    keys; a sweep's rows also carry ``point`` and the point's swept values);
    ``frames()``, ``springs()`` and ``events()`` give long tables; ``cell()``
    one cell over time; ``arrays()`` a sample's flat arrays (views of the
    library's memory for a run); ``plot`` draws kymographs and centre-of-mass
    bands; ``attrs`` holds what ran (model, seed, ...).
    """

    def __init__(self, summary: pd.DataFrame, samples: list[Sample], attrs: dict,
                 path: str | None = None):
        self.summary = summary
        self._samples = samples
        self.attrs = attrs
        self.path = path
        for k, v in UNITS.items():
            if k in summary.columns:
                summary.attrs.setdefault("units", {})[k] = v

    # ---- what it is ----------------------------------------------------------
    @property
    def n_samples(self) -> int:
        """The samples held (over every point of a sweep)."""
        return len(self._samples)

    @property
    def interrupted(self) -> bool:
        """True when the run was stopped (Ctrl-C, SIGTERM, a callback) before the end."""
        return bool(self.attrs.get("interrupted", False))

    def __len__(self) -> int:
        return self.n_samples

    def __repr__(self) -> str:
        what = self.attrs.get("kind", "run")
        src = f" from {self.path}" if self.path else ""
        stop = ", interrupted" if self.interrupted else ""
        return (f"<cellclutch.Result {what} of {self.attrs.get('model_name', '?')!r}: "
                f"{self.n_samples} sample(s){stop}{src}>")

    def _pick(self, sample: int | None, point: int | None) -> list[tuple[int, Sample]]:
        rows = list(enumerate(self._samples))
        if point is not None:
            rows = [(r, s) for r, s in rows if s.point == point]
        if sample is not None:
            rows = [(r, s) for r, s in rows if s.index == sample]
            if not rows:
                raise IndexError(f"no sample {sample}" + (f" at point {point}" if point is not None else "")
                                 + f" (the result holds {self.n_samples})")
        return rows

    def arrays(self, sample: int = 0, point: int | None = None) -> dict[str, np.ndarray]:
        """Sample ``sample``'s flat arrays, by their HDF5 names: ``step``,
        ``time``, ``cell_offset``, ``spring_offset`` (frames + 1), the cell
        columns ``id``, ``parent``, ``x``, ``half_length``, ``polarity``,
        ``tension``, ``traction``, ``head_force``, ``attached``, ``substrate_u``,
        ``strain_energy``,
        ``spring_tension``, an elastic substrate's ``anchor_offset``,
        ``anchor_x``, ``anchor_u``, ``anchor_force``, ``anchor_cell``,
        ``grid_offset``, ``grid_x``, ``grid_u`` (empty or absent on a rigid
        one) and ``event_step``, ``event_time``, ``event_kind``,
        ``event_cell``, ``event_other``. For a run they are read-only views of
        the library's memory (no copy); they stay valid while any of them lives."""
        rows = self._pick(sample, point)
        if point is None and self.attrs.get("kind") == "sweep" and len(rows) > 1:
            raise ValueError("a sweep has this sample at several points: give point=")
        return rows[0][1].arrays()

    # ---- tables --------------------------------------------------------------
    def _long(self, sample, point, build, kind) -> pd.DataFrame:
        """A long table of every picked sample, built in place: the columns
        are allocated once at their full length and filled sample by sample,
        so memory is the table plus one sample's arrays."""
        picked = [s for _, s in self._pick(sample, point)]
        sizes = [s.rows(kind) for s in picked]
        total = sum(sizes)
        sweep = self.attrs.get("kind") == "sweep"
        cols: dict | None = None
        at = 0
        for s, n in zip(picked, sizes):
            if n == 0:
                continue
            part = build(s.arrays())
            if part is None:
                continue
            if len(picked) == 1 or n == total:  # one sample: its columns as they are
                cols = {}
                if sweep:
                    cols["point"] = np.full(n, s.point, dtype=np.int64)
                cols["sample"] = np.full(n, s.index, dtype=np.int64)
                cols.update(part)
                break
            if cols is None:
                cols = {}
                if sweep:
                    cols["point"] = np.empty(total, dtype=np.int64)
                cols["sample"] = np.empty(total, dtype=np.int64)
                for k, v in part.items():
                    cols[k] = np.empty(total, dtype=np.asarray(v).dtype)
            if sweep:
                cols["point"][at:at + n] = s.point
            cols["sample"][at:at + n] = s.index
            for k, v in part.items():
                cols[k][at:at + n] = v
            at += n
        if cols is None:
            return pd.DataFrame()
        if "kind" in cols and kind == "events":
            cols["kind"] = pd.Categorical.from_codes(np.asarray(cols["kind"], dtype=np.int64),
                                                     categories=list(EVENT_KINDS))
        return pd.DataFrame(cols, copy=False)

    def frames(self, sample: int | None = None, point: int | None = None) -> pd.DataFrame:
        """Every recorded cell of every frame: one row per (sample, frame, cell)
        with ``sample, step, time, cell, parent, x, L, polarity, tension,
        traction, head_force, attached, substrate_u, strain_energy`` (``point`` first
        for a sweep); units in
        ``.attrs["units"]``. ``sample`` (and ``point``) pick one sample."""
        def build(a):
            if "x" not in a or a["x"] is None:
                return None
            step, time = _frame_index(a)
            cols = {"step": step, "time": time}
            for col, name, _ in CELL_COLUMNS:
                cols[col] = a[name]
            return cols
        df = self._long(sample, point, build, "cells")
        df.attrs["units"] = {k: UNITS[k] for k in df.columns if k in UNITS}
        return df

    def springs(self, sample: int | None = None, point: int | None = None) -> pd.DataFrame:
        """Every inter-cellular spring of every frame: ``sample, step, time,
        spring`` (its place in the frame, left to right: spring j joins cells
        j and j + 1) and ``tension`` (nN)."""
        def build(a):
            off = np.asarray(a["spring_offset"], dtype=np.int64)
            if off.size == 0 or a["spring_tension"] is None:
                return None
            counts = np.diff(off)
            starts = np.repeat(off[:-1], counts)
            return {"step": np.repeat(a["step"], counts), "time": np.repeat(a["time"], counts),
                    "spring": np.arange(off[-1], dtype=np.int64) - starts,
                    "tension": a["spring_tension"]}
        df = self._long(sample, point, build, "springs")
        df.attrs["units"] = {"time": "min", "tension": "nN"}
        return df

    def _substrate(self, sample, point, kind, columns, units) -> pd.DataFrame:
        """A long table of an elastic substrate's record, group ``kind``."""
        def build(a):
            off = a.get(kind.rstrip("s") + "_offset")
            if off is None or len(off) == 0 or a.get(columns[0][2]) is None:
                return None
            counts = np.diff(np.asarray(off, dtype=np.int64))
            cols = {"step": np.repeat(a["step"], counts), "time": np.repeat(a["time"], counts)}
            for col, _, key in columns:
                cols[col] = a[key]
            return cols
        df = self._long(sample, point, build, kind)
        df.attrs["units"] = units
        return df

    def anchors(self, sample: int | None = None, point: int | None = None) -> pd.DataFrame:
        """An elastic substrate's anchors in every frame (empty on a rigid
        substrate): one row per attached adhesion with a placed anchor,
        sorted by anchor within a frame: ``sample, step, time, x`` (the
        anchor on the undeformed substrate, um), ``u`` (the substrate's
        displacement there, um), ``force`` (the adhesion's pull on the
        substrate, nN, + towards +x) and ``cell`` (its cell's id)."""
        return self._substrate(sample, point, "anchors", ANCHOR_COLUMNS,
                               {"time": "min", "x": "um", "u": "um", "force": "nN"})

    def grid(self, sample: int | None = None, point: int | None = None) -> pd.DataFrame:
        """An elastic substrate's displacement ``u`` (um) at the grid points
        ``x`` = k h (um) around the cluster in every frame (empty on a rigid
        substrate): ``sample, step, time, x, u``."""
        return self._substrate(sample, point, "grid", GRID_COLUMNS,
                               {"time": "min", "x": "um", "u": "um"})

    def events(self, sample: int | None = None, point: int | None = None) -> pd.DataFrame:
        """Every event: ``sample, step, time, kind`` (protrusion, flip,
        division, wall_release, ring_closure), ``cell`` (-1 for a boundary
        event) and ``other`` (a flip's new polarity, a division's daughter)."""
        def build(a):
            if a.get("event_kind") is None:
                return None
            return {"step": a["event_step"], "time": a["event_time"], "kind": a["event_kind"],
                    "cell": a["event_cell"], "other": a["event_other"]}
        df = self._long(sample, point, build, "events")
        df.attrs["units"] = {"time": "min"}
        return df

    def cell(self, cell: int, sample: int = 0, point: int | None = None) -> pd.DataFrame:
        """One cell (by id) over time: a DataFrame indexed by ``time`` (min)
        with ``step, x, L, polarity, tension, traction, head_force, attached,
        substrate_u, strain_energy``,
        so ``result.cell(10)["tension"]`` is its tension as a Series."""
        a = self.arrays(sample, point)
        if a.get("id") is None or len(a["id"]) == 0:
            raise ValueError("this result holds no cell records (output.observables, or keep_frames)")
        rows = np.flatnonzero(np.asarray(a["id"]) == cell)
        if rows.size == 0:
            raise KeyError(f"no cell {cell} in sample {sample}")
        step, time = _frame_index(a)
        data = {"step": step[rows]}
        for col, name, _ in CELL_COLUMNS:
            if col not in ("cell",):
                data[col] = np.asarray(a[name])[rows]
        df = pd.DataFrame(data, index=pd.Index(time[rows], name="time"))
        df.attrs["units"] = {k: UNITS[k] for k in df.columns if k in UNITS}
        return df

    def to_xarray(self, sample: int | None = None, point: int | None = None):
        """The frames as an xarray Dataset over (sample, step, cell) (cells
        absent from a frame are NaN), with ``time`` as a coordinate and units
        in each variable's attrs. Needs xarray (python3-xarray)."""
        import xarray as xr  # noqa: F401  (a clear ImportError when absent)
        df = self.frames(sample, point)
        keys = (["point"] if "point" in df.columns else []) + ["sample", "step", "cell"]
        times = df.groupby("step")["time"].first()
        ds = df.drop(columns=["time"]).set_index(keys).to_xarray()
        ds = ds.assign_coords(time=("step", times.reindex(ds["step"].values).to_numpy()))
        for k, v in UNITS.items():
            if k in ds:
                ds[k].attrs["units"] = v
        ds["time"].attrs["units"] = "min"
        ds.attrs.update({k: v for k, v in self.attrs.items() if isinstance(v, (str, int, float))})
        return ds

    @property
    def plot(self):
        """Plotting helpers (matplotlib): ``kymograph(quantity)``, ``com()``."""
        from ._plot import Plotter
        return Plotter(self)


def engine_result(handle: _Handle, model, sets: Iterable[str]) -> Result:
    """A Result over a cellclutch_result the library returned."""
    lib, h = _lib.lib, handle.h
    n = lib.cellclutch_result_samples(h)
    rows, samples = [], []
    s = _lib.SampleSummary()
    for i in range(n):
        if lib.cellclutch_result_summary(h, i, ctypes.byref(s)) == _lib.OK:
            rows.append(summary_row(s))
        samples.append(Sample(None, i, lambda i=i: engine_arrays(handle, i)))
    summary = pd.DataFrame(rows, columns=list(SUMMARY_KEYS))
    attrs = {"kind": "run", "model_name": model.name, "model_source": model.source,
             "model_sets": "\n".join(sets), "seed": int(lib.cellclutch_result_seed(h)),
             "dt": model.dt, "steps": model.steps,
             "interrupted": bool(lib.cellclutch_result_stopped(h)),
             "signal": int(lib.cellclutch_result_signal(h)),
             "wall_seconds": lib.cellclutch_result_wall_seconds(h),
             "steps_per_second": lib.cellclutch_result_steps_per_second(h)}
    summary.attrs.update({k: attrs[k] for k in ("model_name", "seed", "interrupted")})
    return Result(summary, samples, attrs)
