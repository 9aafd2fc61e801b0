# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: the build's command line and the repository's models.
CTest sets CELLCLUTCH_LIBRARY, CELLCLUTCH_EXE and CELLCLUTCH_SOURCE_DIR."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("CELLCLUTCH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXE = os.environ.get("CELLCLUTCH_EXE", str(SOURCE / "build" / "cellclutch"))

#: A small model as a dict: three cells, 2000 steps, every event kind but division.
SMALL = {
    "name": "small",
    "cells": {"count": 3, "polarity": [1, -1, 1]},
    "run": {"steps": 2000, "dt": 0.01, "seed": 5},
    "output": {"every": 20},
}


@pytest.fixture
def small():
    import copy
    return copy.deepcopy(SMALL)


@pytest.fixture
def models():
    return SOURCE / "models"


def cli(*args, check=True, **kw):
    """Run the build's cellclutch; returns the CompletedProcess."""
    p = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, **kw)
    if check and p.returncode != 0:
        raise AssertionError(f"cellclutch {' '.join(map(str, args))} exited {p.returncode}:\n"
                             f"{p.stderr}")
    return p


def write_model(tmp_path, model, name="model.yaml"):
    import json
    path = tmp_path / name
    path.write_text(json.dumps(model, indent=2) + "\n")
    return path
