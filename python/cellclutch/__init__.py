# SPDX-License-Identifier: GPL-3.0-or-later
"""cellclutch: the 1-D molecular-clutch model of collective cell motility
(Deng, Levine, Mao & Sander 2021) from Python, over libcellclutch.

>>> import cellclutch
>>> r = cellclutch.run()                         # the paper's Fig 2 cluster
>>> r.summary                                    # one row per sample (--summary keys)
>>> r.cell(10)["tension"]                        # cell 10's tension over time
>>> r.plot.kymograph("tension")
>>> t = cellclutch.sweep("models/single_cell.yaml", product={"params.k": [0.5, 1, 2]}, samples=8)
>>> cellclutch.read("cellclutch-out/cluster50_random.h5").frames()

run, read, sweep, plugins and the analyses (speed, domains, ...) are the
command line's run, sweep, plugins and analyze, computed by the same C code.
"""
from __future__ import annotations

from . import _lib
from ._model import CellclutchError, Model, ModelError
from ._read import read
from ._result import EVENT_KINDS, SUMMARY_KEYS, UNITS, Result
from ._run import default_model_text, main, run
from ._sweep import plugins, sweep
from .analysis import (analyze, com, division_wave, domains, release_wave, ring, speed,
                       tension_profile, traction_profile)

__version__: str = _lib.lib.cellclutch_version().decode()
library_path: str = _lib.library_path

__all__ = ["run", "read", "sweep", "plugins", "Model", "Result", "ModelError", "CellclutchError",
           "analyze", "speed", "com", "traction_profile", "release_wave", "domains",
           "tension_profile", "division_wave", "ring", "default_model_text", "main",
           "SUMMARY_KEYS", "UNITS", "EVENT_KINDS", "last_result"]


def __getattr__(name: str):
    if name == "last_result":  # the Result of the last run stopped by Ctrl-C
        from . import _run
        return _run.last_result
    raise AttributeError(f"module 'cellclutch' has no attribute {name!r}")
