# SPDX-License-Identifier: GPL-3.0-or-later
"""Models as dicts, YAML text and paths, and their errors."""
import json

import numpy as np
import pandas as pd
import pytest

import cellclutch
from conftest import write_model


def test_dict_text_and_file_give_the_same_run(small, tmp_path):
    a = cellclutch.run(small, frames=False).summary
    b = cellclutch.run(json.dumps(small) + "\n", frames=False).summary
    c = cellclutch.run(write_model(tmp_path, small), frames=False).summary
    pd.testing.assert_frame_equal(a, b)
    pd.testing.assert_frame_equal(a, c)
    assert a.loc[0, "cells_initial"] == 3
    assert a.loc[0, "steps"] == 2000


def test_set_changes_the_model(small):
    base = cellclutch.run(small, frames=False).summary
    m = cellclutch.Model(small, set={"params.k": 2.5, "run.steps": 500})
    assert m.steps == 500
    moved = cellclutch.run(small, set={"params.k": 2.5, "run.steps": 500}, frames=False).summary
    assert moved.loc[0, "steps"] == 500
    assert moved.loc[0, "com_final"] != base.loc[0, "com_final"]
    # the list spelling is the same override
    same = cellclutch.run(small, set=["params.k=2.5", "run.steps=500"], frames=False).summary
    pd.testing.assert_frame_equal(moved, same)


def test_dict_error_has_the_line_and_column_of_its_key(small):
    small["params"] = {"k": -1}
    with pytest.raises(cellclutch.ModelError) as e:
        cellclutch.run(small)
    err = e.value
    assert err.source == "<dict>"
    text = cellclutch._model.yaml_of_dict(small).splitlines()
    assert '"k": -1' in text[err.line - 1]          # the line of the offending key
    assert text[err.line - 1][err.column - 1:].startswith("-1")
    assert "out of range" in str(err)


def test_unknown_key_in_text(small):
    with pytest.raises(cellclutch.ModelError) as e:
        cellclutch.run("name: x\nparams:\n  kk: 1\n")
    assert (e.value.source, e.value.line, e.value.column) == ("<text>", 3, 3)
    assert "did you mean 'k'" in str(e.value)


def test_file_error_names_the_file(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: bad\ncells: {count: 0}\n")
    with pytest.raises(cellclutch.ModelError) as e:
        cellclutch.Model(p)
    assert e.value.source == str(p) and e.value.line == 2


def test_bad_set_is_named_as_set(small):
    with pytest.raises(cellclutch.ModelError) as e:
        cellclutch.run(small, set={"params.nope": 1})
    assert "--set params.nope=1" in str(e.value)


def test_values_a_file_cannot_hold_are_refused(small):
    small["params"] = {"k": float("nan")}
    with pytest.raises(cellclutch.ModelError, match="params.k"):
        cellclutch.run(small)
    small["params"] = {"k": object()}
    with pytest.raises(cellclutch.ModelError, match="not a model value"):
        cellclutch.run(small)
    with pytest.raises(cellclutch.ModelError, match="not a string"):
        cellclutch.run({"params": {1: 2}})


def test_numpy_values_are_plain_numbers(small):
    small["params"] = {"k": np.float64(2.0)}
    a = cellclutch.run(small, frames=False).summary
    small["params"] = {"k": 2.0}
    b = cellclutch.run(small, frames=False).summary
    pd.testing.assert_frame_equal(a, b)


def test_missing_path_and_wrong_type():
    with pytest.raises(FileNotFoundError):
        cellclutch.run("no/such/model.yaml")
    with pytest.raises(TypeError):
        cellclutch.run(42)


def test_bad_run_arguments(small):
    for kw in ({"samples": 0}, {"threads": -1}, {"seed": -3}, {"record_every": 1.5},
               {"samples": True}):
        with pytest.raises(ValueError):
            cellclutch.run(small, **kw)


def test_default_model_is_the_embedded_one():
    m = cellclutch.Model()
    assert m.name == "cluster50_random" and m.source == "<embedded>"
    assert "cluster50_random" in cellclutch.default_model_text()
