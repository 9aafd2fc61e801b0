# SPDX-License-Identifier: GPL-3.0-or-later
"""Installs the cellclutch package and records where libcellclutch.so.1 is:
$CELLCLUTCH_LIBRARY, else the repository's build/libcellclutch.so.1 when it
has been built there, else none (the package then finds an installed
library through the system's linker path)."""
import os
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent


def library() -> str:
    env = os.environ.get("CELLCLUTCH_LIBRARY")
    if env:
        return str(Path(env).absolute())
    built = HERE.parent / "build" / "libcellclutch.so.1"
    return str(built) if built.exists() else ""


class BuildPy(build_py):
    def run(self):
        super().run()
        target = Path(self.build_lib) / "cellclutch" / "_build_config.py"
        target.write_text("# Written by setup.py when the package was installed.\n"
                          f"LIBRARY = {library()!r}\n")


setup(cmdclass={"build_py": BuildPy})
