# SPDX-License-Identifier: GPL-3.0-or-later
"""The analyses of ``cellclutch analyze`` (README "Plots and analysis"),
computed by the library's C code (core/analyze.c) on an output file and
returned as dicts: statistics as ``{n, mean, sd, se}``, undefined numbers as
NaN. Each function takes a path or a :class:`Result` read from a file (for a
run's result, run it with ``output=``)."""
from __future__ import annotations

import ctypes
import json
import math
import os
from typing import Any, Union

import pandas as pd

from . import _lib
from ._result import Result

Source = Union[str, os.PathLike, Result]


def _path(source: Source) -> str:
    if isinstance(source, Result):
        if not source.path:
            raise ValueError("this Result is not in a file: run it with output='FILE.h5' "
                             "(or cellclutch.read a file) to analyse it")
        return source.path
    return os.fspath(source)


def _nan(v: Any) -> Any:
    if v is None:
        return math.nan
    if isinstance(v, list):
        return [_nan(x) for x in v]
    if isinstance(v, dict):
        return {k: _nan(x) for k, x in v.items()}
    return v


def analyze(source: Source, what: str, **options: Any) -> dict:
    """``cellclutch analyze FILE --what WHAT --json`` as a dict. ``what``:
    speed, com, traction-profile, release-wave, domains, tension-profile,
    division-wave, ring, overview, substrate (``_`` for ``-`` is accepted).
    ``options``:
    transient, v1, t_cycle, stalled, static_speed, cells, times (com: rows,
    0 every frame), incomplete (True: a file of an interrupted run), point
    (of a sweep file: that point; without it a sweep file gives
    ``n_points`` and ``points``, one dict per point)."""
    if not _lib.has_analyze:
        raise RuntimeError(f"{_lib.library_path} has no cellclutch_analyze_json: rebuild it")
    path = _path(source)
    if not os.path.exists(path):
        raise FileNotFoundError(f"cellclutch: no file {path}")
    opts = [f"{k}={int(v) if isinstance(v, bool) else v}" for k, v in options.items()
            if v is not None]
    arr = (ctypes.c_char_p * max(1, len(opts)))(*[o.encode() for o in opts])
    out, msgs = ctypes.c_void_p(), ctypes.c_void_p()
    status = _lib.lib.cellclutch_analyze_json(os.fsencode(path), what.replace("_", "-").encode(),
                                              arr, len(opts), ctypes.byref(out),
                                              ctypes.byref(msgs))
    lines = _lib.messages(msgs)
    if status != _lib.OK:
        raise ValueError("\n".join(lines) or f"analysis {what} failed")
    return _nan(json.loads(_lib.take_text(out)))


def speed(source: Source, *, transient: float = 10, incomplete: bool = False) -> dict:
    """v1 (net speed after ``transient`` min, µm/min) and T_cycle (min between
    protrusions): ``v1``, ``t_cycle`` ({n, mean, sd, se}), ``v1_per_sample``,
    ``t_cycle_per_sample``."""
    return analyze(source, "speed", transient=transient, incomplete=incomplete)


def com(source: Source, *, times: int = 0, incomplete: bool = False) -> pd.DataFrame:
    """Centre-of-mass shift against time, mean and SD over samples, with the
    cluster width and cell count: a DataFrame of ``time, mean, sd, width,
    width_sd, cells`` (every recorded frame; ``times`` > 0: that many rows)."""
    d = analyze(source, "com", times=times, incomplete=incomplete)
    df = pd.DataFrame(d["rows"], columns=["time", "mean", "sd", "width", "width_sd", "cells"])
    df.attrs.update({k: v for k, v in d.items() if k != "rows"})
    df.attrs["units"] = {"time": "min", "mean": "um", "sd": "um", "width": "um", "width_sd": "um"}
    return df


def traction_profile(source: Source, *, cells: int = 12, incomplete: bool = False) -> pd.DataFrame:
    """Fig 2g: mean traction (nN) of the i-th cell from each edge over the
    second half of the runs, ± SE, with the theory c f(T(i)): a DataFrame
    indexed by ``i`` with ``left, left_se, left_theory, right, right_se,
    right_theory``."""
    d = analyze(source, "traction-profile", cells=cells, incomplete=incomplete)
    keys = ["left", "left_se", "left_theory", "right", "right_se", "right_theory"]
    df = pd.DataFrame({k: d[k] for k in keys})
    df.index.name = "i"
    df.attrs.update({k: v for k, v in d.items() if k not in keys})
    return df


def tension_profile(source: Source, *, cells: int = 12, incomplete: bool = False) -> dict:
    """Fig 4h: midpoint tension of the i-th cell (and spring) from each edge:
    ``left``, ``left_se``, ``right``, ``right_se``, ``spring_left``,
    ``spring_right``, ``mean_tension``, ``peak``, ``rise``."""
    return analyze(source, "tension-profile", cells=cells, incomplete=incomplete)


def release_wave(source: Source, *, v1: float | None = None, t_cycle: float | None = None,
                 incomplete: bool = False) -> dict:
    """The activation wave after a wall release (Fig 4b,c): ``speed``, per
    sample and per half, ``activation_mean``, and with ``v1`` (and
    ``t_cycle``) the naive and better theories and the division-wave estimate."""
    return analyze(source, "release-wave", v1=v1, t_cycle=t_cycle, incomplete=incomplete)


def domains(source: Source, *, static_speed: float = 0.5, incomplete: bool = False) -> dict:
    """Polarity domains at the last frame (SI Fig 3): ``left_portion``,
    ``sorted``, ``histogram``, ``static`` (samples whose centre of mass moves
    slower than ``static_speed``), ``com_speed_per_sample``, ``last_flip``."""
    return analyze(source, "domains", static_speed=static_speed, incomplete=incomplete)


def division_wave(source: Source, *, stalled: float = 2, t_cycle: float | None = None,
                  incomplete: bool = False) -> dict:
    """Fig 4g: activation of stalled cells after each division: ``divisions``,
    ``fits``, ``speed``, ``fit_speed``, ``estimate`` (with ``t_cycle``)."""
    return analyze(source, "division-wave", stalled=stalled, t_cycle=t_cycle,
                   incomplete=incomplete)


def ring(source: Source, *, incomplete: bool = False) -> dict:
    """Fig 5: after a ring closes: ``order``, ``speed``, ``abs_speed``,
    ``spring_tension``, ``tension``, ``reversal_time``, per sample too."""
    return analyze(source, "ring", incomplete=incomplete)
