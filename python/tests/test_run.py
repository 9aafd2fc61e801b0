# SPDX-License-Identifier: GPL-3.0-or-later
"""run(): summaries against the command line, frames against the HDF5 file."""
import json
import math
import os
import signal
import subprocess
import sys
import textwrap

import h5py
import numpy as np
import pandas as pd
import pytest

import cellclutch
from conftest import EXE, cli, write_model


def same(a, b):
    if b is None:
        return isinstance(a, float) and math.isnan(a)
    return a == b


def test_summary_equals_the_command_lines(small, tmp_path):
    model = write_model(tmp_path, small)
    cli("run", model, "--samples", 4, "--seed", 11, "--threads", 2, "--no-output",
        "--summary", tmp_path / "s.json")
    doc = json.loads((tmp_path / "s.json").read_text())
    r = cellclutch.run(small, samples=4, seed=11, threads=2)
    assert list(r.summary.columns) == list(doc["samples"][0].keys())
    assert len(r.summary) == 4
    for row, want in zip(r.summary.to_dict("records"), doc["samples"]):
        for k, v in want.items():
            assert same(row[k], v), (k, row[k], v)
    assert r.attrs["seed"] == doc["seed"] == 11


def test_the_default_model_against_the_command_line(tmp_path):
    cli("run", "--no-output", "--summary", tmp_path / "d.json", "--quiet")
    doc = json.loads((tmp_path / "d.json").read_text())
    r = cellclutch.run()
    for k, v in doc["samples"][0].items():
        assert same(r.summary.loc[0, k], v), k


def test_frames_round_trip_against_h5py(small, tmp_path):
    out = tmp_path / "r.h5"
    r = cellclutch.run(small, samples=2, output=out)
    with h5py.File(out, "r") as f:
        for i in range(2):
            g = f[f"samples/{i:06d}"]
            a = r.arrays(i)
            for name in ("step", "time", "cell_offset", "spring_offset"):
                np.testing.assert_array_equal(a[name], g["frames/" + name][()])
            for name in ("id", "parent", "x", "half_length", "polarity", "tension", "traction",
                         "head_force", "attached", "substrate_u", "strain_energy"):
                np.testing.assert_array_equal(a[name], g["cells/" + name][()])
            np.testing.assert_array_equal(a["spring_tension"], g["springs/tension"][()])
            for name in ("step", "time", "kind", "cell", "other"):
                np.testing.assert_array_equal(a["event_" + name], g["events/" + name][()])
    # and read() of the same file gives the same tables
    back = cellclutch.read(out)
    pd.testing.assert_frame_equal(back.frames(), r.frames(), check_dtype=False)
    pd.testing.assert_frame_equal(back.springs(), r.springs(), check_dtype=False)
    pd.testing.assert_frame_equal(back.events(), r.events(), check_dtype=False)
    pd.testing.assert_frame_equal(back.summary, r.summary, check_dtype=False)


def test_arrays_are_views_of_the_library_memory_that_outlive_the_result(small):
    r = cellclutch.run(small)
    a = r.arrays(0)
    x = a["x"]
    assert not x.flags.owndata and not x.flags.writeable
    with pytest.raises(ValueError):
        x[0] = 1.0
    first = x[:5].copy()
    del r, a
    import gc
    gc.collect()
    np.testing.assert_array_equal(x[:5], first)   # still valid: the view keeps the result


def test_frames_table(small):
    r = cellclutch.run(small, samples=2)
    f = r.frames()
    assert list(f.columns) == ["sample", "step", "time", "cell", "parent", "x", "L", "polarity",
                               "tension", "traction", "head_force", "attached", "substrate_u",
                               "strain_energy"]
    assert f.attrs["units"]["x"] == "um" and f.attrs["units"]["tension"] == "nN"
    frames_per_sample = 2000 // 20 + 1
    assert len(f) == 2 * 3 * frames_per_sample
    assert set(f["polarity"].unique()) <= {-1, 1}
    assert (f.groupby(["sample", "step"]).size() == 3).all()
    np.testing.assert_allclose(f["time"], f["step"] * 0.01)
    one = r.frames(sample=1)
    assert (one["sample"] == 1).all() and len(one) == 3 * frames_per_sample


def test_elastic_substrate_columns(small):
    # On a rigid substrate the substrate columns are 0; on an elastic layer
    # the layer is displaced and stores a positive energy in every frame but
    # the first, with the same columns as the command line's file.
    rigid = cellclutch.run(small).frames()
    assert (rigid["substrate_u"] == 0).all() and (rigid["strain_energy"] == 0).all()
    small["mechanisms"] = {"substrate": {"plugin": "elastic_layer", "E_h": 200, "kappa": 0.005}}
    f = cellclutch.run(small).frames()
    assert f.attrs["units"]["substrate_u"] == "um"
    assert f.attrs["units"]["strain_energy"] == "nN um"
    later = f[f["step"] > 0]
    assert (later.groupby("step")["strain_energy"].sum() > 0).all()
    assert later["substrate_u"].abs().max() > 1e-3


def test_cell_over_time(small):
    r = cellclutch.run(small)
    t = r.cell(1)["tension"]
    assert isinstance(t, pd.Series) and t.index.name == "time"
    f = r.frames()
    np.testing.assert_array_equal(t.to_numpy(), f[f.cell == 1]["tension"].to_numpy())
    with pytest.raises(KeyError):
        r.cell(99)


def test_springs_and_events(small):
    r = cellclutch.run(small)
    s = r.springs()
    assert (s.groupby("step").size() == 2).all()           # 3 cells in a line: 2 springs
    e = r.events()
    assert set(e["kind"].cat.categories) == set(cellclutch.EVENT_KINDS)
    assert (e["kind"] == "protrusion").sum() == r.summary.loc[0, "protrusions"]
    assert (e["kind"] == "flip").sum() == r.summary.loc[0, "flips"]


def test_threads_do_not_change_the_results(small):
    a = cellclutch.run(small, samples=3, threads=1).frames()
    b = cellclutch.run(small, samples=3, threads=2).frames()
    pd.testing.assert_frame_equal(a, b)


def test_without_frames(small):
    r = cellclutch.run(small, frames=False)
    assert r.frames().empty and len(r.summary) == 1


def test_record_every(small):
    r = cellclutch.run(small, record_every=100)
    assert list(r.arrays(0)["step"][:3]) == [0, 100, 200]


def test_to_xarray(small):
    pytest.importorskip("xarray")
    ds = cellclutch.run(small, samples=2).to_xarray()
    assert ds["tension"].dims == ("sample", "step", "cell")
    assert ds["tension"].attrs["units"] == "nN"
    f = cellclutch.run(small, samples=2).frames()
    row = f.iloc[7]
    assert ds["x"].sel(sample=row["sample"], step=row["step"], cell=row["cell"]).item() == row["x"]


def test_progress_callback_stops_the_run(small):
    calls = []

    def stop(steps, total, done, n):
        calls.append((steps, total, done, n))
        return True
    r = cellclutch.run(small, set={"run.steps": 100000}, samples=50, threads=1, progress=stop)
    assert calls and calls[0][1] == 50 * 100000 and calls[0][3] == 50
    assert r.interrupted and r.n_samples < 50
    assert len(r.summary) == r.n_samples


def test_ctrl_c_raises_keyboard_interrupt_with_the_partial_result(small):
    def ctrl_c(steps, total, done, n):
        os.kill(os.getpid(), signal.SIGINT)   # what a terminal or Jupyter's interrupt sends
        return False
    with pytest.raises(KeyboardInterrupt) as e:
        cellclutch.run(small, set={"run.steps": 100000}, samples=50, threads=1, progress=ctrl_c)
    part = e.value.result
    assert part.interrupted and part.n_samples < 50
    assert cellclutch.last_result is part
    # Python's own handler is back: a later SIGINT is a KeyboardInterrupt again
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_ctrl_c_from_outside(tmp_path, small):
    script = tmp_path / "child.py"
    script.write_text(textwrap.dedent(f"""
        import sys, cellclutch
        def tell(steps, total, done, n):
            print("running", flush=True)
        try:
            cellclutch.run({small!r}, set={{"run.steps": 200000}}, samples=64, threads=1,
                           progress=tell)
            print("finished")
        except KeyboardInterrupt as e:
            r = e.result
            print("interrupted", r.n_samples, r.interrupted, len(r.summary))
    """))
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "running"
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=120)
    last = out.strip().splitlines()[-1].split()
    assert last[0] == "interrupted", out
    n, flag, rows = int(last[1]), last[2], int(last[3])
    assert n < 64 and flag == "True" and rows == n


def test_run_releases_the_gil(small):
    import threading
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)
    t = threading.Thread(target=tick)
    t.start()
    seen = []
    try:
        before = len(ticks)
        cellclutch.run(small, set={"run.steps": 200000}, samples=4, threads=1, frames=False,
                       progress=lambda *a: seen.append(len(ticks)))
    finally:
        stop.set()
        t.join()
    # the other thread kept running Python while the run was in C (the last
    # progress call is made when the run ends)
    assert seen and seen[-1] - before >= 10


def test_output_and_summary_files_are_the_command_lines(small, tmp_path):
    model = write_model(tmp_path, small)
    cli("run", model, "--samples", 2, "-o", tmp_path / "cli.h5", "--summary", tmp_path / "cli.json")
    cellclutch.run(model, samples=2, output=tmp_path / "py.h5", summary=tmp_path / "py.json")
    a = json.loads((tmp_path / "cli.json").read_text())
    b = json.loads((tmp_path / "py.json").read_text())
    a.pop("wall_seconds"), b.pop("wall_seconds")
    assert a == b
    with h5py.File(tmp_path / "cli.h5") as f, h5py.File(tmp_path / "py.h5") as g:
        np.testing.assert_array_equal(f["samples/000001/cells/x"][()], g["samples/000001/cells/x"][()])


def test_bad_output_path(small, tmp_path):
    with pytest.raises(ValueError):
        cellclutch.run(small, output=tmp_path)      # a folder


def test_a_progress_bar_with_tqdm(small, capsys):
    pytest.importorskip("tqdm")
    r = cellclutch.run(small, samples=4, threads=2, progress=True)
    err = capsys.readouterr().err
    assert "small" in err and "samples" in err        # the bar's name and its postfix
    assert len(r.summary) == 4
    cellclutch.run(small, progress=False)
    assert capsys.readouterr().err == ""


def test_main_is_the_command_line(tmp_path, small, capfd):
    model = write_model(tmp_path, small)
    assert cellclutch.main("check", str(model)) == 0
    assert cellclutch.main("run", str(tmp_path / "missing.yaml"), "--no-output") != 0
    assert "missing.yaml" in capfd.readouterr().err
