# SPDX-License-Identifier: GPL-3.0-or-later
"""run(): a model's samples run by libcellclutch, the GIL released."""
from __future__ import annotations

import ctypes
import os
import signal
import sys
import warnings
from typing import Any, Callable

from . import _lib
from ._model import CellclutchError, Model, ModelLike, SetsLike
from ._result import Result, _Handle, engine_result

#: The Result of the last run stopped by Ctrl-C (also the exception's ``.result``).
last_result: Result | None = None


class _Progress:
    """A tqdm bar (a widget in Jupyter with ipywidgets, else text) fed by
    the library's progress callback; nothing when tqdm is absent or unwanted."""

    def __init__(self, want: Any, total_steps: int, name: str):
        self.bar = None
        self.fn = want if callable(want) else None
        if want is False or self.fn is not None:
            return
        try:
            if "ipykernel" in sys.modules and _has_widgets():
                from tqdm.notebook import tqdm
            else:
                from tqdm import tqdm
        except ImportError:
            return
        if want is None and not _interactive():
            return
        self.bar = tqdm(total=total_steps, desc=name, unit=" steps", unit_scale=True,
                        leave=False)

    @property
    def active(self) -> bool:
        return self.bar is not None or self.fn is not None

    def update(self, steps_done: int, steps_total: int, samples_done: int,
               samples_total: int) -> bool:
        """Show the progress; True asks the run to stop."""
        if self.fn is not None:
            return bool(self.fn(steps_done, steps_total, samples_done, samples_total))
        if self.bar is not None:
            self.bar.n = steps_done
            self.bar.set_postfix_str(f"{samples_done}/{samples_total} samples", refresh=False)
            self.bar.refresh()
        return False

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _has_widgets() -> bool:
    """ipywidgets, which a notebook's bar needs (else the bar is text)."""
    try:
        import ipywidgets  # noqa: F401
        return True
    except ImportError:
        return False


def _interactive() -> bool:
    """A notebook, or a terminal on stderr."""
    if "ipykernel" in sys.modules:
        return True
    try:
        return os.isatty(sys.stderr.fileno())
    except (AttributeError, OSError, ValueError):
        return False


def run(model: ModelLike = None, *, set: SetsLike = None, samples: int | None = None,
        seed: int | None = None, threads: int | None = None, output: str | os.PathLike | None = None,
        record_every: int | None = None, summary: str | os.PathLike | None = None,
        frames: bool = True, progress: bool | Callable[[int, int, int, int], Any] | None = None, check_invariants: bool = False,
        plugin_path: str | None = None) -> Result:
    """Run a model's samples and return their :class:`Result`.

    Parameters
    ----------
    model
        A model file's path, YAML text, or a dict of the same structure
        (``{"cells": {"count": 3}, "params": {"k": 2}}``); None: the built-in
        default model (``models/cluster50_random.yaml``, the paper's Fig 2).
        It is checked exactly as ``cellclutch run`` checks a file; a fault
        raises :class:`ModelError` with the line and column of the YAML
        (the dict's JSON text) where there is one.
    set
        Overrides like ``--set``: ``{"params.k": 2, "cells.count": 10}`` or
        ``["params.k=2"]``.
    samples, seed, threads, record_every
        As ``--samples``, ``--seed``, ``--threads`` (None: every core),
        ``output.every``; None: the model's.
    output, summary
        Also write the HDF5 output / the JSON summary there, byte for byte
        as ``cellclutch run -o OUTPUT --summary SUMMARY`` does.
    frames
        Keep every sample's recorded frames in memory (for ``frames()``,
        ``springs()``, ``events()`` and plots); False keeps only summaries.
    progress
        A tqdm progress bar: None shows it in Jupyter and on a terminal when
        tqdm is installed, True always (with tqdm), False never. A callable
        is called instead as ``progress(steps_done, steps_total,
        samples_done, samples_total)`` (at most about ten times a second,
        from a thread of the run); a true return value stops the run as
        Ctrl-C does, without the KeyboardInterrupt: the Result holds the
        samples finished, ``result.interrupted`` is True.
    check_invariants
        Check the state after every stage (``--check-invariants``; slower).
    plugin_path
        Folders (``:``-separated) searched for plugins before the usual
        path (README "Plugins"); the build's own plugins are always found.

    The run releases the GIL. Ctrl-C (or Jupyter's interrupt) stops every
    sample at its next step: ``KeyboardInterrupt`` is raised with the
    samples finished so far on its ``.result`` (also ``cellclutch.last_result``).

    >>> r = cellclutch.run(samples=2, seed=3)
    >>> r.summary[["sample", "com_shift", "flips"]]
    >>> r.cell(10)["tension"]          # a Series over time (min)
    """
    global last_result
    m = model if isinstance(model, Model) else Model(model, set, plugin_path)
    rq = _lib.RunRequest()
    _lib.lib.cellclutch_run_request_init(ctypes.byref(rq))
    for name, v in (("samples", samples), ("threads", threads), ("record_every", record_every)):
        if v is not None and (not isinstance(v, int) or isinstance(v, bool) or v <= 0):
            raise ValueError(f"{name} must be a positive whole number, not {v!r}")
    if seed is not None:
        if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**64:
            raise ValueError(f"seed must be a whole number from 0 to 2^64 - 1, not {seed!r}")
        rq.seed, rq.seed_given = seed, 1
    rq.samples = samples or 0
    rq.threads = threads or 0
    rq.record_every = record_every or 0
    rq.keep_frames = 1 if frames else 0
    rq.check_invariants = 1 if check_invariants else 0
    out_b = os.fsencode(output) if output is not None else None
    sum_b = os.fsencode(summary) if summary is not None else None
    rq.output_path, rq.summary_path = out_b, sum_b
    n_samples = samples or m.samples
    bar = _Progress(progress, m.steps * n_samples, m.name)
    failure: list[BaseException] = []

    def on_progress(_user, steps_done, steps_total, samples_done, samples_total):
        try:
            return 1 if bar.update(steps_done, steps_total, samples_done, samples_total) else 0
        except BaseException as e:  # never let an exception cross into C
            failure.append(e)
            return 1

    callback = _lib.PROGRESS_FN(on_progress) if bar.active else _lib.PROGRESS_FN()
    rq.progress = callback
    handle = ctypes.c_void_p()
    msgs = ctypes.c_void_p()
    try:
        status = _lib.lib.cellclutch_run(m._h, ctypes.byref(rq), ctypes.byref(handle),
                                         ctypes.byref(msgs))
    finally:
        bar.close()
    lines = _lib.messages(msgs)
    if status == _lib.BAD_INPUT:
        raise ValueError("\n".join(lines) or "the run request was refused")
    if status not in (_lib.OK, _lib.STOPPED):
        raise CellclutchError("\n".join(lines) or "the run failed")
    result = engine_result(_Handle(handle.value), m, m.sets)
    result.attrs["warnings"] = m.warnings
    if failure:
        if isinstance(failure[0], KeyboardInterrupt):  # Ctrl-C while the progress was shown
            last_result = failure[0].result = result  # type: ignore[attr-defined]
        raise failure[0]
    if status == _lib.STOPPED:
        sig = result.attrs["signal"]
        if sig == signal.SIGINT:
            last_result = result
            e = KeyboardInterrupt(f"run of {m.name} stopped after {result.n_samples} of "
                                  f"{n_samples} sample(s); they are on this exception's .result")
            e.result = result  # type: ignore[attr-defined]
            raise e
        elif sig:
            warnings.warn(f"cellclutch: the run was stopped by signal {sig} after "
                          f"{result.n_samples} of {n_samples} sample(s)", RuntimeWarning,
                          stacklevel=2)
    return result


def default_model_text() -> str:
    """The YAML of the built-in default model (``cellclutch run`` without a model)."""
    return _lib.lib.cellclutch_default_model_text().decode()


def _as_argv(args: list[str]):
    arr = (ctypes.c_char_p * (len(args) + 1))(*[os.fsencode(a) for a in args], None)
    return len(args), arr


def main(*args: str, plugin_path: str | None = None) -> int:
    """Run the ``cellclutch`` command line in this process, e.g.
    ``main("sweep", "m.yaml", "-o", "s.h5")``; returns its exit status. It
    prints to the process's stdout and stderr (in Jupyter: the kernel's
    terminal). Plugins are found as :func:`run` finds them."""
    sys.stdout.flush()
    sys.stderr.flush()
    argc, argv = _as_argv(["cellclutch", *args])
    saved = os.environ.get("CELLCLUTCH_PLUGIN_PATH")
    search = _lib.plugin_search(plugin_path)
    if search:
        os.environ["CELLCLUTCH_PLUGIN_PATH"] = search + (":" + saved if saved else "")
    try:
        return _lib.lib.cellclutch_main(argc, argv)
    finally:
        if search:
            if saved is None:
                os.environ.pop("CELLCLUTCH_PLUGIN_PATH", None)
            else:
                os.environ["CELLCLUTCH_PLUGIN_PATH"] = saved
