# SPDX-License-Identifier: GPL-3.0-or-later
"""An elastic substrate's anchors and grid (README "Output": anchors/,
grid/): the same tables from a run in memory and from the command line's
file, consistent with the cells (the anchors' energy 1/2 sum u F is the
cells' strain energy, frame by frame), and empty on a rigid substrate."""
import h5py
import numpy as np

import cellclutch
from conftest import cli, write_model

ELASTIC = {"substrate": {"plugin": "elastic_layer", "E_h": 200, "kappa": 0.005}}


def test_rigid_has_no_anchors_or_grid(small, tmp_path):
    r = cellclutch.run(small)
    assert r.anchors().empty and r.grid().empty
    cli("run", write_model(tmp_path, small), "-o", tmp_path / "r.h5")
    with h5py.File(tmp_path / "r.h5") as f:
        assert "anchors" not in f["samples/000000"] and "grid" not in f["samples/000000"]
        assert "anchor_offset" not in f["samples/000000/frames"]
    assert cellclutch.read(tmp_path / "r.h5").anchors().empty


def test_run_and_file_agree_and_match_the_cells(small, tmp_path):
    small["mechanisms"] = ELASTIC
    small["run"]["steps"] = 600
    small["output"]["substrate_grid_spacing"] = 2
    mem = cellclutch.run(small)
    cli("run", write_model(tmp_path, small), "-o", tmp_path / "e.h5")
    disk = cellclutch.read(tmp_path / "e.h5")
    for table in ("anchors", "grid"):
        a, b = getattr(mem, table)(), getattr(disk, table)()
        assert len(a) > 0 and list(a.columns) == list(b.columns), table
        for col in a.columns:
            np.testing.assert_array_equal(a[col].to_numpy(), b[col].to_numpy(), err_msg=col)
    g = disk.grid()
    np.testing.assert_array_equal(g["x"] / 2, np.round(g["x"] / 2))
    assert g.attrs["units"]["u"] == "um" and disk.anchors().attrs["units"]["force"] == "nN"
    energy = disk.anchors().assign(w=lambda d: 0.5 * d["u"] * d["force"]).groupby("step")["w"].sum()
    cells = disk.frames().groupby("step")["strain_energy"].sum()
    later = cells.index[cells.index > 0]
    np.testing.assert_allclose(energy.reindex(later).to_numpy(), cells[later].to_numpy(),
                               rtol=1e-12)
    ids = set(disk.frames()["cell"])
    assert set(disk.anchors()["cell"]) <= ids
    arr = disk.arrays()
    assert arr["anchor_offset"][-1] == len(arr["anchor_x"]) == len(disk.anchors())


def test_kymograph_draws_the_grid(small):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.collections import PolyCollection
    small["mechanisms"] = ELASTIC
    small["run"]["steps"] = 200
    r = cellclutch.run(small)
    ax = r.plot.kymograph("substrate_u")
    bars = [c for c in ax.collections if isinstance(c, PolyCollection)][0]
    grid = r.grid()
    assert len(bars.get_paths()) == len(grid)
    np.testing.assert_array_equal(bars.get_array(), grid["u"].to_numpy())
    assert ax.get_xlim()[0] <= grid["x"].min() and ax.get_xlim()[1] >= grid["x"].max()
    rigid = cellclutch.run({**small, "mechanisms": {}}).plot.kymograph("substrate_u")
    cells = [c for c in rigid.collections if isinstance(c, PolyCollection)][0]
    assert len(cells.get_paths()) == 3 * (200 // 20 + 1)
