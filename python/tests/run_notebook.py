# SPDX-License-Identifier: GPL-3.0-or-later
"""Execute a notebook top to bottom with nbclient (as CI does, so the
example cannot rot): python3 run_notebook.py NOTEBOOK.ipynb OUT_DIR.
The kernel is this interpreter's (its folder first on PATH), run in OUT_DIR;
the executed notebook is written there. Any cell's error fails."""
import os
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient


def main() -> int:
    notebook, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    os.environ["PATH"] = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")
    nb = nbformat.read(notebook, as_version=4)
    client = NotebookClient(nb, timeout=900, kernel_name="python3",
                            resources={"metadata": {"path": str(out)}})
    client.execute()
    nbformat.write(nb, out / notebook.name)
    images = sum(1 for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
                 if "image/png" in o.get("data", {}))
    print(f"executed {notebook.name}: {len(nb.cells)} cells, {images} figure(s) -> {out / notebook.name}")
    if images < 3:
        print("expected the kymographs and the traction profile as figures", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
