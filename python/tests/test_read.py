# SPDX-License-Identifier: GPL-3.0-or-later
"""read() of every kind of file the command line writes."""
import json
import math
import os
import signal

import h5py
import numpy as np
import pandas as pd
import pytest

import cellclutch
from conftest import cli, write_model

SWEEP = {"product": {"params.k": [0.5, 2]}, "zip": {"params.F_d": [0.5, 0.75, 1.0],
                                                     "run.seed": [1, 2, 3]}}


def close(a, b):
    return (b is None and math.isnan(a)) or a == b


def test_a_run(small, tmp_path):
    model = write_model(tmp_path, small)
    cli("run", model, "-o", tmp_path / "r.h5", "--summary", tmp_path / "r.json")
    r = cellclutch.read(tmp_path / "r.h5")
    doc = json.loads((tmp_path / "r.json").read_text())
    assert r.attrs["kind"] == "run" and r.attrs["model_name"] == "small"
    assert not r.interrupted
    assert list(r.summary.columns) == list(doc["samples"][0])
    for k, v in doc["samples"][0].items():
        assert close(r.summary.loc[0, k], v), k
    assert len(r.frames()) == 3 * (2000 // 20 + 1)


def test_an_ensemble(small, tmp_path):
    model = write_model(tmp_path, small)
    cli("run", model, "--samples", 5, "-o", tmp_path / "e.h5", "--summary", tmp_path / "e.json")
    r = cellclutch.read(tmp_path / "e.h5")
    doc = json.loads((tmp_path / "e.json").read_text())
    assert r.n_samples == 5 and list(r.summary["sample"]) == [0, 1, 2, 3, 4]
    for row, want in zip(r.summary.to_dict("records"), doc["samples"]):
        for k, v in want.items():
            assert close(row[k], v), k
    with h5py.File(tmp_path / "e.h5") as f:
        np.testing.assert_array_equal(r.frames(sample=3)["tension"],
                                      f["samples/000003/cells/tension"][()])


def sweep_model(small, tmp_path):
    m = dict(small, sweep=SWEEP)
    m["run"] = dict(m["run"], samples=2, steps=400)
    return write_model(tmp_path, m, "sweep.yaml")


def test_a_sweep_has_the_swept_values_as_columns(small, tmp_path):
    model = sweep_model(small, tmp_path)
    cli("sweep", model, "-o", tmp_path / "s.h5", "--summary", tmp_path / "s.json", "--quiet")
    r = cellclutch.read(tmp_path / "s.h5")
    doc = json.loads((tmp_path / "s.json").read_text())
    assert r.attrs["kind"] == "sweep"
    assert list(r.summary.columns[:4]) == ["point", "params.k", "params.F_d", "run.seed"]
    assert len(r.summary) == 2 * 3 * 2 == len(doc["samples"])
    for row, want in zip(r.summary.to_dict("records"), doc["samples"]):
        for k, v in want.items():
            if k not in ("seed", "observables"):  # the observables are analyze's, not read()'s
                assert close(row[k], v), k
    f = r.frames()
    assert {"point", "sample"} <= set(f.columns)
    assert f.groupby("point")["sample"].nunique().tolist() == [2] * 6
    with pytest.raises(ValueError, match="point="):
        r.arrays(0)
    assert r.arrays(1, point=4)["x"].size > 0


def test_shards_and_the_merged_file(small, tmp_path):
    model = sweep_model(small, tmp_path)
    cli("sweep", model, "-o", tmp_path / "full.h5", "--quiet")
    for i in range(2):
        cli("sweep", model, "--shard", f"{i}/2", "-o", tmp_path / f"sh{i}.h5", "--quiet")
    cli("merge", tmp_path / "m.h5", tmp_path / "sh0.h5", tmp_path / "sh1.h5")
    full, merged = cellclutch.read(tmp_path / "full.h5"), cellclutch.read(tmp_path / "m.h5")
    pd.testing.assert_frame_equal(full.summary, merged.summary)
    pd.testing.assert_frame_equal(full.frames(), merged.frames())
    shard = cellclutch.read(tmp_path / "sh1.h5")
    assert len(shard.summary) == 6            # items g with g mod 2 == 1 of 12
    key = ["point", "sample"]
    joined = shard.summary.merge(full.summary, on=key, suffixes=("", "_full"))
    assert (joined["com_final"] == joined["com_final_full"]).all() and len(joined) == 6


def test_an_interrupted_file_is_read_with_a_warning(small, tmp_path):
    out = tmp_path / "cut.h5"

    def ctrl_c(*_):
        os.kill(os.getpid(), signal.SIGINT)
    with pytest.raises(KeyboardInterrupt) as e:
        cellclutch.run(small, set={"run.steps": 100000}, samples=50, threads=1, output=out,
                       progress=ctrl_c)
    kept = e.value.result.n_samples
    with pytest.warns(RuntimeWarning, match="incomplete"):
        r = cellclutch.read(out)
    assert r.interrupted and r.n_samples == kept < 50
    with h5py.File(out) as f:
        assert f.attrs["complete"] == 0


def test_not_an_output(tmp_path):
    with pytest.raises(FileNotFoundError):
        cellclutch.read(tmp_path / "none.h5")
    (tmp_path / "x.h5").write_bytes(b"not hdf5")
    with pytest.raises(cellclutch.CellclutchError):
        cellclutch.read(tmp_path / "x.h5")
    with h5py.File(tmp_path / "y.h5", "w") as f:
        f.create_group("other")
    with pytest.raises(cellclutch.CellclutchError, match="not a cellclutch output"):
        cellclutch.read(tmp_path / "y.h5")


def test_only_some_observables(small, tmp_path):
    small["output"]["observables"] = ["events"]
    out = tmp_path / "ev.h5"
    r = cellclutch.run(small, output=out)
    back = cellclutch.read(out)
    assert back.frames().empty and r.frames().empty
    pd.testing.assert_frame_equal(back.events(), r.events(), check_dtype=False)
    assert len(back.events()) > 0
