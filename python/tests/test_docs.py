# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's Python block runs as shown (from the top of the repository)."""
import os
import re

import matplotlib

from conftest import SOURCE

matplotlib.use("Agg")


def test_the_readme_python_block_runs(tmp_path, monkeypatch):
    text = (SOURCE / "README.md").read_text()
    section = text[text.index("\n## Python\n"):]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "the README's Python section has a python block"
    monkeypatch.chdir(tmp_path)
    os.symlink(SOURCE / "models", tmp_path / "models")
    scope: dict = {}
    exec(compile(blocks[0], "README.md", "exec"), scope)
    assert len(scope["t"]) == 5 * 8
    assert list(scope["s"].summary["params.k"].unique()) == [0.5, 1, 2]
    assert (tmp_path / "one.h5").exists()
