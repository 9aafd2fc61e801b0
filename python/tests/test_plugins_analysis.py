# SPDX-License-Identifier: GPL-3.0-or-later
"""plugins(), the analyses (the library's C code) and the plots."""
import json
import math

import matplotlib
import numpy as np
import pytest

import cellclutch
from conftest import cli, write_model

matplotlib.use("Agg")


def test_plugins_with_their_schemas():
    p = cellclutch.plugins()
    assert set(p["kind"]) == {"speed_load", "cil", "division", "boundary", "substrate"}
    row = p[(p.plugin == "relocate") & (p.param == "K_prime")].iloc[0]
    assert row["kind"] == "cil" and row["type"] == "real" and row["default"] == 1
    assert row["unit"] == "1/min" and row["path"].endswith("relocate.so")
    none = p[(p.kind == "division") & (p.plugin == "none")]
    assert len(none) == 1 and none["param"].isna().all()     # no parameters of its own
    only = cellclutch.plugins("substrate")
    assert set(only["kind"]) == {"substrate"} and "gradient_k" in set(only["plugin"])
    with pytest.raises(ValueError, match="unknown plugin kind"):
        cellclutch.plugins("nope")


def same(a, b):
    if isinstance(b, dict):
        return all(same(a[k], v) for k, v in b.items())
    if isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if b is None:
        return isinstance(a, float) and math.isnan(a)
    return a == b


@pytest.fixture
def ensemble(small, tmp_path):
    small["cells"] = {"count": 8, "polarity": "random"}
    path = write_model(tmp_path, small)
    out = tmp_path / "e.h5"
    cli("run", path, "--samples", 3, "-o", out, "--quiet")
    return out


@pytest.mark.parametrize("what,fn,kw,opts", [
    ("speed", cellclutch.speed, {"transient": 2}, ["--transient", "2"]),
    ("domains", cellclutch.domains, {}, []),
    ("tension-profile", cellclutch.tension_profile, {"cells": 3}, ["--cells", "3"]),
    ("release-wave", cellclutch.release_wave, {"v1": 7.9}, ["--v1", "7.9"]),
])
def test_analyses_are_the_command_lines(ensemble, what, fn, kw, opts):
    p = cli("analyze", ensemble, "--what", what, "--json", *opts, check=False)
    if p.returncode != 0:   # the command refuses it: so must the function
        with pytest.raises(ValueError):
            fn(ensemble, **kw)
        return
    want = json.loads(p.stdout)
    got = fn(ensemble, **kw)
    want.pop("file"), got.pop("file")
    assert same(got, want)


def test_traction_profile_and_com(ensemble):
    want = json.loads(cli("analyze", ensemble, "--what", "traction-profile", "--json",
                          "--cells", "4").stdout)
    df = cellclutch.traction_profile(ensemble, cells=4)
    assert len(df) == len(want["left"])
    np.testing.assert_array_equal(df["left"].fillna(-1e300), [(-1e300 if v is None else v)
                                                             for v in want["left"]])
    com = cellclutch.com(ensemble)
    assert len(com) == 2000 // 20 + 1 and com.loc[0, "mean"] == 0
    rows = json.loads(cli("analyze", ensemble, "--what", "com", "--json").stdout)["rows"]
    assert cellclutch.com(ensemble, times=11)["mean"].tolist() == [r["mean"] for r in rows]


def test_analysis_errors(ensemble, tmp_path, small):
    with pytest.raises(ValueError, match="unknown analysis"):
        cellclutch.analyze(ensemble, "nope")
    with pytest.raises(ValueError, match="needs a number > 0"):
        cellclutch.release_wave(ensemble, v1=-1)
    with pytest.raises(FileNotFoundError):
        cellclutch.speed(tmp_path / "none.h5")
    (tmp_path / "bad.h5").write_bytes(b"junk")
    with pytest.raises(ValueError):
        cellclutch.speed(tmp_path / "bad.h5")
    with pytest.raises(ValueError, match="output="):
        cellclutch.speed(cellclutch.run(small))


def test_result_in_a_file_can_be_analysed(small, tmp_path):
    r = cellclutch.run(small, samples=2, output=tmp_path / "o.h5")
    r2 = cellclutch.read(tmp_path / "o.h5")
    assert cellclutch.speed(r2)["n_samples"] == 2


def test_kymograph_draws_every_cell_of_every_frame(small):
    from matplotlib.collections import PolyCollection
    r = cellclutch.run(small)
    ax = r.plot.kymograph("tension")
    polys = [c for c in ax.collections if isinstance(c, PolyCollection)]
    assert len(polys) == 1 and len(polys[0].get_paths()) == len(r.frames())
    np.testing.assert_array_equal(polys[0].get_array(), r.frames()["tension"])
    assert ax.get_xlabel() == "position (um)"
    with pytest.raises(ValueError):
        r.plot.kymograph("colour")


def test_com_band(small):
    r = cellclutch.run(small, samples=3)
    ax = r.plot.com()
    line = ax.get_lines()[0]
    f = r.frames()
    c = f.groupby(["sample", "step"])["x"].mean().unstack(0)
    shift = (c - c.iloc[0]).mean(axis=1)
    np.testing.assert_allclose(line.get_ydata(), shift.to_numpy(), atol=1e-9)


def test_public_functions_are_documented():
    for name in ("run", "read", "sweep", "plugins", "speed", "domains", "release_wave",
                 "traction_profile", "com", "analyze"):
        f = getattr(cellclutch, name)
        assert f.__doc__ and len(f.__doc__) > 80, name
        assert "return" in f.__annotations__, name
    import pydoc
    text = pydoc.render_doc(cellclutch.run, renderer=pydoc.plaintext)
    assert "samples" in text and "KeyboardInterrupt" in text and "ModelError" in text
