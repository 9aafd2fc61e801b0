# SPDX-License-Identifier: GPL-3.0-or-later
"""The ctypes declarations of libcellclutch (include/cellclutch/engine.h).

Every foreign call made through ctypes releases the GIL for its duration, so
a run lets other Python threads go on; the progress callback takes the GIL
back only for the moment it is called (at most about ten times a second).
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
from pathlib import Path

c_long_p = ctypes.POINTER(ctypes.c_long)
c_double_p = ctypes.POINTER(ctypes.c_double)
c_int_p = ctypes.POINTER(ctypes.c_int)
c_size_p = ctypes.POINTER(ctypes.c_size_t)

OK, STOPPED, BAD_INPUT, FAILED = 0, 1, 2, 3

PROGRESS_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_long, ctypes.c_long,
                               ctypes.c_long, ctypes.c_long)


class RunRequest(ctypes.Structure):
    _fields_ = [
        ("samples", ctypes.c_long),
        ("threads", ctypes.c_int),
        ("seed", ctypes.c_ulonglong),
        ("seed_given", ctypes.c_int),
        ("check_invariants", ctypes.c_int),
        ("record_every", ctypes.c_long),
        ("keep_frames", ctypes.c_int),
        ("output_path", ctypes.c_char_p),
        ("summary_path", ctypes.c_char_p),
        ("checkpoint_every", ctypes.c_long),
        ("checkpoint_path", ctypes.c_char_p),
        ("progress_line", ctypes.c_int),
        ("progress", PROGRESS_FN),
        ("progress_user", ctypes.c_void_p),
    ]


class SampleSummary(ctypes.Structure):
    _fields_ = [
        ("sample", ctypes.c_long),
        ("steps", ctypes.c_long),
        ("time_final", ctypes.c_double),
        ("cells_initial", ctypes.c_long),
        ("cells_final", ctypes.c_long),
        ("com_initial", ctypes.c_double),
        ("com_final", ctypes.c_double),
        ("protrusions", ctypes.c_long),
        ("mean_cycle_time", ctypes.c_double),
        ("flips", ctypes.c_long),
        ("first_flip_time", ctypes.c_double),
        ("divisions", ctypes.c_long),
    ]


class Event(ctypes.Structure):
    _fields_ = [
        ("step", ctypes.c_long),
        ("time", ctypes.c_double),
        ("kind", ctypes.c_int),
        ("cell", ctypes.c_long),
        ("other", ctypes.c_long),
    ]


# cellclutch_cell_column
CELL_ID, CELL_PARENT, CELL_X, CELL_HALF_LENGTH, CELL_TENSION, CELL_TRACTION, \
    CELL_HEAD_FORCE, CELL_POLARITY, CELL_ATTACHED, CELL_SUBSTRATE_U, CELL_STRAIN_ENERGY = range(11)
# cellclutch_substrate_column (engine.h)
ANCHOR_X, ANCHOR_U, ANCHOR_FORCE, GRID_X, GRID_U = range(5)


def _candidates():
    env = os.environ.get("CELLCLUTCH_LIBRARY")
    if env:
        yield env
        return
    try:
        from . import _build_config  # written by the package's install (setup.py)
        if _build_config.LIBRARY:
            yield _build_config.LIBRARY
    except ImportError:
        pass
    here = Path(__file__).resolve().parent
    # run from the repository's python/ folder after `cmake --build build`
    yield str(here.parent.parent / "build" / "libcellclutch.so.1")
    found = ctypes.util.find_library("cellclutch")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append(f"{path}: {e}")
    raise ImportError("cellclutch: libcellclutch.so.1 not found; build it (cmake --build build) "
                      "or set CELLCLUTCH_LIBRARY to its path. Tried:\n  " + "\n  ".join(tried))


lib, library_path = _load()


def _decl(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


P = ctypes.c_void_p
cp = ctypes.c_char_p
_decl("cellclutch_version", cp)
_decl("cellclutch_api_major", ctypes.c_int)
_decl("cellclutch_status_string", cp, ctypes.c_int)
_decl("cellclutch_messages_count", ctypes.c_size_t, P)
_decl("cellclutch_message", cp, P, ctypes.c_size_t)
_decl("cellclutch_messages_free", None, P)
_decl("cellclutch_model_from_text", ctypes.c_int, cp, cp, ctypes.POINTER(cp), ctypes.c_size_t, cp,
      ctypes.POINTER(P), ctypes.POINTER(P))
_decl("cellclutch_model_from_file", ctypes.c_int, cp, ctypes.POINTER(cp), ctypes.c_size_t, cp,
      ctypes.POINTER(P), ctypes.POINTER(P))
_decl("cellclutch_default_model_text", cp)
_decl("cellclutch_model_free", None, P)
_decl("cellclutch_model_name", cp, P)
_decl("cellclutch_model_source", cp, P)
_decl("cellclutch_model_steps", ctypes.c_long, P)
_decl("cellclutch_model_dt", ctypes.c_double, P)
_decl("cellclutch_model_samples", ctypes.c_long, P)
_decl("cellclutch_model_seed", ctypes.c_ulonglong, P)
_decl("cellclutch_model_record_every", ctypes.c_long, P)
_decl("cellclutch_model_output_path", cp, P)
_decl("cellclutch_run_request_init", None, ctypes.POINTER(RunRequest))
_decl("cellclutch_run", ctypes.c_int, P, ctypes.POINTER(RunRequest), ctypes.POINTER(P),
      ctypes.POINTER(P))
_decl("cellclutch_result_free", None, P)
_decl("cellclutch_result_samples", ctypes.c_long, P)
_decl("cellclutch_result_seed", ctypes.c_ulonglong, P)
_decl("cellclutch_result_signal", ctypes.c_int, P)
_decl("cellclutch_result_stopped", ctypes.c_int, P)
_decl("cellclutch_result_wall_seconds", ctypes.c_double, P)
_decl("cellclutch_result_steps_per_second", ctypes.c_double, P)
_decl("cellclutch_result_summary", ctypes.c_int, P, ctypes.c_long, ctypes.POINTER(SampleSummary))
_decl("cellclutch_frame_steps", c_long_p, P, ctypes.c_long, c_size_p)
_decl("cellclutch_frame_times", c_double_p, P, ctypes.c_long, c_size_p)
_decl("cellclutch_frame_cell_offsets", c_size_p, P, ctypes.c_long, c_size_p)
_decl("cellclutch_frame_spring_offsets", c_size_p, P, ctypes.c_long, c_size_p)
_decl("cellclutch_cell_longs", c_long_p, P, ctypes.c_long, ctypes.c_int, c_size_p)
_decl("cellclutch_cell_doubles", c_double_p, P, ctypes.c_long, ctypes.c_int, c_size_p)
_decl("cellclutch_cell_ints", c_int_p, P, ctypes.c_long, ctypes.c_int, c_size_p)
_decl("cellclutch_spring_tensions", c_double_p, P, ctypes.c_long, c_size_p)
_decl("cellclutch_events", ctypes.POINTER(Event), P, ctypes.c_long, c_size_p)
try:
    _decl("cellclutch_frame_anchor_offsets", c_size_p, P, ctypes.c_long, c_size_p)
    _decl("cellclutch_frame_grid_offsets", c_size_p, P, ctypes.c_long, c_size_p)
    _decl("cellclutch_substrate_doubles", c_double_p, P, ctypes.c_long, ctypes.c_int, c_size_p)
    _decl("cellclutch_anchor_cells", c_long_p, P, ctypes.c_long, c_size_p)
    has_substrate_record = True
except AttributeError:  # an older library
    has_substrate_record = False
_decl("cellclutch_main", ctypes.c_int, ctypes.c_int, ctypes.POINTER(cp))
_decl("cellclutch_text_free", None, P)
_decl("cellclutch_plugins_json", ctypes.c_int, cp, cp, ctypes.POINTER(P), ctypes.POINTER(P))
try:
    _decl("cellclutch_analyze_json", ctypes.c_int, cp, cp, ctypes.POINTER(cp), ctypes.c_size_t,
          ctypes.POINTER(P), ctypes.POINTER(P))
    has_analyze = True
except AttributeError:  # an older library
    has_analyze = False


def messages(handle) -> list[str]:
    """The lines of a cellclutch_messages list, which is then freed."""
    if not handle:
        return []
    try:
        return [lib.cellclutch_message(handle, i).decode("utf-8", "replace")
                for i in range(lib.cellclutch_messages_count(handle))]
    finally:
        lib.cellclutch_messages_free(handle)


def take_text(ptr) -> str:
    """A text the library returned, decoded, then freed."""
    try:
        return ctypes.string_at(ptr).decode("utf-8", "replace")
    finally:
        lib.cellclutch_text_free(ptr)


def _build_plugin_dir() -> str | None:
    """The build tree's plugin folder, when the library is the build tree's
    (an installed library finds the installed plugins by itself)."""
    d = Path(os.path.realpath(library_path)).parent / "plugins"
    return str(d) if d.is_dir() else None


build_plugin_dir = _build_plugin_dir()


def plugin_search(extra: str | None) -> str | None:
    """The plugin_path handed to the library: the caller's folders, then the build tree's."""
    parts = [p for p in (extra, build_plugin_dir) if p]
    return ":".join(parts) or None
