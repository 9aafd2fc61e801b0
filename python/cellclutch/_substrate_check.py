# SPDX-License-Identifier: GPL-3.0-or-later
"""The checks of an elastic substrate's record read from a file (anchors/
and grid/ with frames/anchor_offset and grid_offset), as the command line's
reader makes them (core/io/h5_read.c): a file is hostile until checked, and
a refusal names the file, the dataset and what was expected."""
from __future__ import annotations

import numpy as np

from ._model import CellclutchError

#: The largest |x| and |u| (um) and |force| (nN) a file may hold.
MAX_LENGTH = 1e12
MAX_FORCE = 1e100

_PLACE = (MAX_LENGTH, "a finite place within 1e12 um")
_SHIFT = (MAX_LENGTH, "a finite displacement within 1e12 um")
_FORCE = (MAX_FORCE, "a finite force within 1e100 nN")

#: group: (its offset's name, its columns as (name, kind: "f" float or "i"
#: integer, (the largest size, what was expected) or None))
GROUPS = {
    "anchors": ("anchor_offset", (("x", "f", _PLACE), ("u", "f", _SHIFT), ("force", "f", _FORCE),
                                  ("cell", "i", None))),
    "grid": ("grid_offset", (("x", "f", _PLACE), ("u", "f", _SHIFT))),
}


def _fail(where: str, name: str, what: str):
    raise CellclutchError(f"{where}/{name}: {what}")


def _hard(where: str, g, path: str) -> bool:
    """Whether `path` (under group g) is there, every step of it a hard link:
    a soft or external link is refused, so that a file cannot make the
    reader open another (as the command line's reader refuses them)."""
    import h5py
    at = g
    parts = path.split("/")
    for k, part in enumerate(parts):
        link = at.get(part, getlink=True) if isinstance(at, h5py.Group) else None
        if link is None:
            return False
        if not isinstance(link, h5py.HardLink):
            kind = "an external" if isinstance(link, h5py.ExternalLink) else "a soft"
            _fail(where, "/".join(parts[:k + 1]),
                  f"{kind} link where an object of this file was expected")
        at = at[part]
    return True


def _column(where: str, g, name: str, kind: str) -> np.ndarray:
    """Dataset `name` of group g: one-dimensional, of the number class `kind`."""
    import h5py
    d = g[name]
    if not isinstance(d, h5py.Dataset):
        _fail(where, name, "not a dataset")
    if d.ndim != 1:
        _fail(where, name, f"has rank {d.ndim} where a one-dimensional dataset was expected")
    k = d.dtype.kind
    if kind == "i" and k not in "iu":
        _fail(where, name, f"holds {d.dtype} where integers were expected")
    if kind == "f" and k != "f":
        _fail(where, name, f"holds {d.dtype} where floating-point numbers were expected")
    return d[()]


def read_group(where: str, g, group: str, n_frames: int) -> dict | None:
    """Group `group` (anchors or grid) of the sample group g as its arrays
    (the offsets and the columns by their arrays() keys), None when the
    sample has neither the group nor its offsets; CellclutchError when only
    one is there or anything is out of shape, order or range."""
    off_name, columns = GROUPS[group]
    import h5py
    off_path = "frames/" + off_name
    have_off, have_group = _hard(where, g, off_path), _hard(where, g, group)
    if not have_off and not have_group:
        return None
    if have_group and not isinstance(g[group], h5py.Group):
        _fail(where, group, "not a group")
    if not have_group:
        _fail(where, off_path, f"present without its group {group}/")
    if not have_off:
        _fail(where, off_path, f"missing, but the group {group}/ is there")
    off = _column(where, g, off_path, "i").astype(np.int64)
    out = {off_name: off}
    rows = None
    prefix = group.rstrip("s") + "_"
    for name, kind, bound in columns:
        path = f"{group}/{name}"
        if not _hard(where, g, path):
            _fail(where, path, "missing, but the group holds the other columns")
        v = _column(where, g, path, kind)
        if rows is None:
            rows = len(v)
        elif len(v) != rows:
            _fail(where, path, f"{len(v)} rows where {rows} (those of {group}/x) were expected")
        if bound is not None:
            bad = np.flatnonzero(~(np.abs(v) <= bound[0]))
            if bad.size:
                i = int(bad[0])
                _fail(where, path, f"row {i} is {v[i]} where {bound[1]} was expected")
        out[prefix + name] = v
    if len(off) != n_frames + 1:
        _fail(where, off_path, f"{len(off)} rows where {n_frames + 1} (the frames' one more) "
              "were expected")
    if off[0] != 0:
        _fail(where, off_path, f"starts at {off[0]} where 0 was expected")
    down = np.flatnonzero(np.diff(off) < 0)
    if down.size:
        f = int(down[0]) + 1
        _fail(where, off_path, f"row {f} is {off[f]}, below row {f - 1} ({off[f - 1]}); "
              "offsets must not decrease")
    if off[-1] != rows:
        _fail(where, off_path, f"ends at {off[-1]} where the {rows} rows were expected")
    x = out[prefix + "x"]
    step = np.diff(x)
    inside = np.ones(step.size, dtype=bool)
    inside[off[1:-1][(off[1:-1] > 0) & (off[1:-1] < rows)] - 1] = False  # pairs across frames
    wrong = np.flatnonzero(inside & (step <= 0 if group == "grid" else step < 0))
    if wrong.size:
        i = int(wrong[0]) + 1
        _fail(where, f"{group}/x", f"row {i} is {x[i]}, below row {i - 1} ({x[i - 1]}) of the "
              "same frame where places in increasing order were expected")
    if group == "grid" and inside.any():
        h = step[np.flatnonzero(inside)[0]]
        slack = 1e-9 * h + 1e-14 * np.maximum(np.abs(x[1:]), np.abs(x[:-1]))
        uneven = np.flatnonzero(inside & ~(np.abs(step - h) <= slack))
        if uneven.size:
            i = int(uneven[0]) + 1
            _fail(where, "grid/x", f"row {i} is {x[i]}, {step[i - 1]} from row {i - 1} where the "
                  f"grid's spacing {h} was expected (points x = k h)")
    return out


def check_anchor_cells(where: str, a: dict) -> None:
    """Every anchors/cell row the id of one of its frame's cells (cells/id
    and frames/cell_offset read and of the same frames)."""
    cell = a.get("anchor_cell")
    if cell is None or len(cell) == 0:
        return
    neg = np.flatnonzero(cell < 0)
    if neg.size:
        i = int(neg[0])
        _fail(where, "anchors/cell", f"row {i} is {cell[i]} where the id of a cell was expected")
    ids, coff, aoff = a.get("id"), a.get("cell_offset"), a["anchor_offset"]
    if ids is None or coff is None or len(coff) != len(aoff):
        return
    coff = np.asarray(coff, dtype=np.int64)
    if coff[0] != 0 or np.any(np.diff(coff) < 0) or coff[-1] != len(ids):
        return  # the cells' own offsets are not this check's
    for f in range(len(aoff) - 1):
        mine = cell[aoff[f]:aoff[f + 1]]
        out = np.flatnonzero(~np.isin(mine, ids[coff[f]:coff[f + 1]]))
        if out.size:
            i = int(aoff[f] + out[0])
            _fail(where, "anchors/cell", f"row {i} is {cell[i]}, not a cell of its frame {f}, "
                  "where one of the frame's cells was expected")
