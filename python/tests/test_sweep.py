# SPDX-License-Identifier: GPL-3.0-or-later
"""sweep(): one tidy table, the command line's sweep."""
import json

import pandas as pd
import pytest

import cellclutch
from conftest import cli, write_model


def test_a_sweep_table(small, tmp_path):
    t = cellclutch.sweep(small, product={"params.k": [0.5, 1, 2]}, samples=2,
                         set={"run.steps": 500}, output=tmp_path / "s.h5")
    assert len(t) == 6
    assert list(t["params.k"]) == [0.5, 0.5, 1, 1, 2, 2]
    assert list(t["point"]) == [0, 0, 1, 1, 2, 2]
    assert {"mean_speed", "com_shift", "flips", "sample", "seed"} <= set(t.columns)
    speed = t.groupby("params.k")["mean_speed"].mean()
    assert speed.index.tolist() == [0.5, 1, 2]
    # the paper's observables, analyze's: those of `analyze --what overview` per point
    assert {"observables.v1", "observables.com_shift", "observables.head_on"} <= set(t.columns)
    for p in range(3):
        ov = cellclutch.analyze(tmp_path / "s.h5", "overview", point=p)
        assert ov["point"] == p
        got = t[t["point"] == p]["observables.com_shift"].tolist()
        assert got == ov["com_shift_per_sample"]
    every = cellclutch.analyze(tmp_path / "s.h5", "speed")
    assert every["n_points"] == 3 and [q["sweep"] for q in every["points"]] == \
        ["params.k=0.5", "params.k=1", "params.k=2"]
    # the same as the file it wrote, and as the command line's sweep
    r = cellclutch.read(tmp_path / "s.h5")
    pd.testing.assert_series_equal(r.summary["com_final"], t["com_final"], check_names=False)
    m = dict(small, sweep={"product": {"params.k": [0.5, 1, 2]}})
    m["run"] = dict(m["run"], steps=500, samples=2)
    cli("sweep", write_model(tmp_path, m), "--summary", tmp_path / "c.json", "-o",
        tmp_path / "c.h5", "--quiet")
    doc = json.loads((tmp_path / "c.json").read_text())
    assert [s["com_final"] for s in doc["samples"]] == t["com_final"].tolist()


def test_zip_groups(small):
    t = cellclutch.sweep(small, zip={"params.F_d": [0.5, 1.0], "run.seed": [3, 4]}, samples=1,
                         set={"run.steps": 300})
    assert t[["params.F_d", "run.seed"]].values.tolist() == [[0.5, 3], [1.0, 4]]
    assert t["seed"].tolist() == [3, 4]


def test_sweep_errors(small):
    with pytest.raises(cellclutch.ModelError) as e:
        cellclutch.sweep(small, product={"params.k": [1, -2]})
    assert "out of range" in str(e.value) and e.value.line is not None
    with pytest.raises(cellclutch.ModelError):
        cellclutch.sweep(small, zip={"params.k": [1, 2], "params.F_d": [1]})
