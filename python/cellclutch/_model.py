# SPDX-License-Identifier: GPL-3.0-or-later
"""Models: a path, YAML text or a dict, loaded and checked by libcellclutch
exactly as `cellclutch run` loads a file."""
from __future__ import annotations

import ctypes
import json
import os
import re
from pathlib import Path
from typing import Any, Mapping, Sequence, Union

from . import _lib

ModelLike = Union[None, str, os.PathLike, Mapping[str, Any]]
SetsLike = Union[None, Mapping[str, Any], Sequence[str]]

_WHERE = re.compile(r"^(?P<source>.*?):(?P<line>\d+):(?P<column>\d+): (?P<level>error|warning): ")


class ModelError(ValueError):
    """A model, a --set override or a sweep the library refused.

    ``messages`` holds every line the library gave (``FILE:LINE:COL: error:
    ...`` where the fault has a place); ``source``, ``line`` and ``column``
    are those of the first error with a place (None when it has none).
    """

    def __init__(self, messages: Sequence[str]):
        self.messages = list(messages) or ["the model was refused"]
        self.source = self.line = self.column = None
        for m in self.messages:
            w = _WHERE.match(m)
            if w and w.group("level") == "error":
                self.source = w.group("source")
                self.line = int(w.group("line"))
                self.column = int(w.group("column"))
                break
        super().__init__("\n".join(self.messages))


class CellclutchError(RuntimeError):
    """A run, a sweep or a file the library could not complete (not the model's fault)."""


def yaml_of_dict(model: Mapping[str, Any]) -> str:
    """The YAML text of a model given as a dict: JSON, which is YAML's flow
    style, one key a line (so a message's line points at the key)."""
    def check(v, where):
        if isinstance(v, float) and (v != v or v in (float("inf"), float("-inf"))):
            raise ModelError([f"<dict>: error: '{where}' is {v}, which a model file cannot hold"])
        if isinstance(v, Mapping):
            for k, x in v.items():
                if not isinstance(k, str):
                    raise ModelError([f"<dict>: error: key {k!r} of '{where or '(top)'}' is not a string"])
                check(x, f"{where}.{k}" if where else k)
        elif isinstance(v, (list, tuple)):
            for i, x in enumerate(v):
                check(x, f"{where}[{i}]")
    check(model, "")
    return json.dumps(model, indent=2, default=_json_default) + "\n"


def _json_default(v):
    try:  # numpy scalars and arrays
        return v.tolist()
    except AttributeError:
        raise ModelError([f"<dict>: error: {v!r} ({type(v).__name__}) is not a model value"]) from None


def value_text(v: Any) -> str:
    """A Python value as the VALUE of a --set KEY=VALUE."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return v
    if isinstance(v, (Mapping, list, tuple)):
        return json.dumps(v, default=_json_default)
    if hasattr(v, "item"):  # numpy scalar
        v = v.item()
    return repr(v) if isinstance(v, float) else str(v)


def set_strings(sets: SetsLike) -> list[str]:
    """--set strings from a dict {"params.k": 2} or a list of "KEY=VALUE"."""
    if sets is None:
        return []
    if isinstance(sets, str):
        return [sets]
    if isinstance(sets, Mapping):
        return [f"{k}={value_text(v)}" for k, v in sets.items()]
    return [str(s) for s in sets]


def is_path(model: Any) -> bool:
    if isinstance(model, os.PathLike):
        return True
    if isinstance(model, str):
        if "\n" in model:
            return False
        return os.path.exists(model) or model.endswith((".yaml", ".yml"))
    return False


def model_text(model: ModelLike) -> tuple[str, str | None]:
    """(YAML text, source name) of anything run() takes; the text of a path is read."""
    if model is None:
        return _lib.lib.cellclutch_default_model_text().decode(), "<embedded>"
    if isinstance(model, Mapping):
        return yaml_of_dict(model), "<dict>"
    if is_path(model):
        return Path(model).read_text(), os.fspath(model)
    if isinstance(model, str):
        return model, "<text>"
    raise TypeError(f"model must be None, a path, YAML text or a dict, not {type(model).__name__}")


class Model:
    """A model loaded and checked by the library (read-only): ``model`` and
    ``set`` as :func:`cellclutch.run` takes them; a Model can be run many
    times (``cellclutch.run(m, seed=...)``) without being checked again.
    ``warnings`` holds the library's warnings (valid but numerically unsound
    settings); ``name``, ``steps``, ``dt``, ``samples``, ``seed``,
    ``record_every`` what it says."""

    def __init__(self, model: ModelLike = None, set: SetsLike = None,
                 plugin_path: str | None = None):
        strings = set_strings(set)
        arr = (ctypes.c_char_p * max(1, len(strings)))(*[s.encode() for s in strings])
        handle = ctypes.c_void_p()
        msgs = ctypes.c_void_p()
        pp = _lib.plugin_search(plugin_path)
        pp = pp.encode() if pp else None
        if is_path(model):
            path = os.fspath(model)
            if not os.path.exists(path):
                raise FileNotFoundError(f"cellclutch: no model file {path}")
            status = _lib.lib.cellclutch_model_from_file(path.encode(), arr, len(strings), pp,
                                                        ctypes.byref(handle), ctypes.byref(msgs))
        else:
            text, source = model_text(model)
            status = _lib.lib.cellclutch_model_from_text(source.encode(), text.encode(), arr,
                                                        len(strings), pp, ctypes.byref(handle),
                                                        ctypes.byref(msgs))
        lines = _lib.messages(msgs)
        if status != _lib.OK:
            raise ModelError(lines)
        self._h = handle.value
        self.warnings = lines
        self.sets = strings
        lib = _lib.lib
        self.name = lib.cellclutch_model_name(self._h).decode("utf-8", "replace")
        self.source = lib.cellclutch_model_source(self._h).decode("utf-8", "replace")
        self.steps = lib.cellclutch_model_steps(self._h)
        self.dt = lib.cellclutch_model_dt(self._h)
        self.samples = lib.cellclutch_model_samples(self._h)
        self.seed = lib.cellclutch_model_seed(self._h)
        self.record_every = lib.cellclutch_model_record_every(self._h)
        out = lib.cellclutch_model_output_path(self._h)
        self.output_path = out.decode() if out else None

    def __del__(self):
        h, self._h = getattr(self, "_h", None), None
        if h:
            _lib.lib.cellclutch_model_free(h)

    def __repr__(self) -> str:
        return (f"<cellclutch.Model {self.name!r}: {self.steps} steps of {self.dt} min, "
                f"{self.samples} sample(s), seed {self.seed}>")
