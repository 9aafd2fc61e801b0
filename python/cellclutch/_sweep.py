# SPDX-License-Identifier: GPL-3.0-or-later
"""sweep() and plugins(): the command line's sweep run in this process, and
the plugin schemas the library lists, as tidy DataFrames."""
from __future__ import annotations

import ctypes
import json
import os
import re
import sys
import tempfile
from typing import Any, Mapping, Sequence

import pandas as pd

from . import _lib
from ._model import CellclutchError, Model, ModelError, ModelLike, SetsLike, is_path, \
    model_text, set_strings
from ._run import main


class _StderrCapture:
    """The process's file descriptor 2 sent to a file for the duration (the
    library writes its messages there), the text kept in ``.text``."""

    def __enter__(self):
        sys.stderr.flush()
        self.tmp = tempfile.TemporaryFile()
        self.saved = os.dup(2)
        os.dup2(self.tmp.fileno(), 2)
        return self

    def __exit__(self, *exc):
        os.dup2(self.saved, 2)
        os.close(self.saved)
        self.tmp.seek(0)
        self.text = self.tmp.read().decode("utf-8", "replace")
        self.tmp.close()
        return False


def _flow(v: Any) -> str:
    return json.dumps(v, default=lambda x: x.tolist())


def sweep(model: ModelLike = None, product: Mapping[str, Sequence[Any]] | None = None,
          zip: Mapping[str, Sequence[Any]] | Sequence[Mapping[str, Sequence[Any]]] | None = None,
          *, set: SetsLike = None, samples: int | None = None, seed: int | None = None,
          threads: int | None = None, output: str | os.PathLike | None = None,
          plugin_path: str | None = None) -> pd.DataFrame:
    """Run a sweep as ``cellclutch sweep`` does and return one tidy table.

    ``product`` and ``zip`` are the model's ``sweep:`` block (they replace
    the model's own parts): ``product={"params.k": [0.5, 1, 2]}`` runs every
    combination of its keys' values, ``zip={"params.F_d": [...], "run.seed":
    [...]}`` advances its lists together (a list of such dicts for several
    groups). Each point runs ``samples`` samples (None: the model's
    ``run.samples``); every point uses the same seed unless ``run.seed`` is
    swept. The result has one row per (point, sample): ``point``, the swept
    keys, ``seed`` and the ``--summary`` keys of the sample (``mean_speed``,
    ``com_shift``, ``flips``, ...) and the paper's observables of ``analyze
    --what overview`` as ``observables.v1``, ``observables.t_cycle``, ...
    (``observables.static``, ``.translating``, ``.head_on`` 1 for the
    sample's outcome); ``.attrs["points"]`` holds each point's values, mean
    and SEM. With ``output`` the sweep's HDF5 file is kept
    there (read it with :func:`cellclutch.read`).

    >>> t = cellclutch.sweep("models/single_cell.yaml", product={"params.k": [0.5, 1, 2]}, samples=8)
    >>> t.groupby("params.k")["observables.v1"].agg(["mean", "sem"])
    """
    sets = set_strings(set)
    if product is not None:
        sets.append("sweep.product=" + _flow(dict(product)))
    if zip is not None:
        sets.append("sweep.zip=" + _flow(zip if isinstance(zip, (list, tuple)) else dict(zip)))
    Model(model, sets, plugin_path)  # the model and every point's values checked first
    with tempfile.TemporaryDirectory(prefix="cellclutch-sweep-") as tmp:
        if is_path(model):
            model_file, shown = os.fspath(model), None
        else:
            text, shown = model_text(model)
            model_file = os.path.join(tmp, "model.yaml")
            with open(model_file, "w") as f:
                f.write(text)
        out = os.fspath(output) if output is not None else os.path.join(tmp, "sweep.h5")
        summary = os.path.join(tmp, "sweep.json")
        args = ["sweep", model_file, "-o", out, "--summary", summary, "--quiet"]
        for s in sets:
            args += ["--set", s]
        for opt, v in (("--samples", samples), ("--seed", seed), ("--threads", threads)):
            if v is not None:
                args += [opt, str(v)]
        with _StderrCapture() as err:
            code = main(*args, plugin_path=plugin_path)
        text = err.text if shown is None else err.text.replace(model_file, shown)
        lines = [ln for ln in text.splitlines() if ln.strip()]
        if code == 130:
            raise KeyboardInterrupt("the sweep was stopped" +
                                    (f"; what it computed is in {out}" if output else ""))
        if code == 2:
            if any(re.match(r"^.*?:\d+:\d+: error: ", ln) for ln in lines):
                raise ModelError(lines)
            raise ValueError("\n".join(lines) or "cellclutch sweep refused its input")
        if code != 0:
            raise CellclutchError("\n".join(lines) or f"cellclutch sweep failed (exit {code})")
        for ln in lines:
            print(ln, file=sys.stderr)
        with open(summary) as f:
            doc = json.load(f)
    rows = []
    for row in doc["samples"]:  # the paper's observables as columns observables.v1, ...
        row = dict(row)
        for k, v in (row.pop("observables", None) or {}).items():
            row["observables." + k] = v
        rows.append(row)
    table = pd.DataFrame(rows)
    for k in table.columns:  # JSON null (undefined) -> NaN
        if table[k].dtype == object and table[k].isna().any():
            table[k] = pd.to_numeric(table[k], errors="ignore")
    table.attrs.update({"keys": doc.get("keys", []), "points": doc.get("points", []),
                        "model": doc.get("model"), "wall_seconds": doc.get("wall_seconds")})
    if output is not None:
        table.attrs["path"] = out
    return table


_PLUGIN_COLUMNS = ["kind", "plugin", "param", "type", "unit", "default", "min", "max",
                   "min_exclusive", "max_exclusive", "optional", "help", "summary", "path"]


def plugins(kind: str | None = None, *, plugin_path: str | None = None) -> pd.DataFrame:
    """Every plugin the search path finds, as ``cellclutch plugins [KIND]``
    lists them: one row per (plugin, parameter) with ``kind, plugin, param,
    type, unit, default, min, max, min_exclusive, max_exclusive, optional,
    help, summary, path`` (a plugin without parameters has one row, its
    ``param`` missing). ``.attrs["search_path"]`` is the path searched."""
    out = ctypes.c_void_p()
    msgs = ctypes.c_void_p()
    status = _lib.lib.cellclutch_plugins_json(kind.encode() if kind else None,
                                              (_lib.plugin_search(plugin_path) or "").encode() or None,
                                              ctypes.byref(out), ctypes.byref(msgs))
    lines = _lib.messages(msgs)
    if status != _lib.OK:
        raise ValueError("\n".join(lines) or "plugins could not be listed")
    doc = json.loads(_lib.take_text(out))
    rows = []
    for p in doc["plugins"]:
        base = {"kind": p["kind"], "plugin": p["name"], "summary": p["summary"], "path": p["path"]}
        for q in p["params"] or [None]:
            row = dict(base)
            if q is not None:
                row.update({"param": q["name"], "type": q["type"], "unit": q["unit"],
                            "default": q["default"], "min": q["min"], "max": q["max"],
                            "min_exclusive": q["min_exclusive"],
                            "max_exclusive": q["max_exclusive"], "optional": q["optional"],
                            "help": q["help"]})
            rows.append(row)
    df = pd.DataFrame(rows, columns=_PLUGIN_COLUMNS)
    for k in ("default", "min", "max"):
        df[k] = pd.to_numeric(df[k])
    df.attrs["search_path"] = doc.get("search_path")
    return df
