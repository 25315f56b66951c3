"""Execute every tutorial notebook, as CI does: a failing cell (a failed check) fails the test.

The tutorials are stored as jupytext "light" scripts (``tutorials/NN_name.py``); each is
converted to a notebook in memory and run top to bottom on a fresh ``python3`` kernel with
nbclient. Quick mode (``SEATFEM_QUICK=1``) is switched on unless the caller set the variable,
so each notebook stays well under two minutes.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

jupytext = pytest.importorskip("jupytext")
nbclient = pytest.importorskip("nbclient")

TUTORIALS = Path(__file__).resolve().parents[1] / "tutorials"
NOTEBOOKS = sorted(TUTORIALS.glob("[0-9][0-9]_*.py"))
#: seconds one cell may take in quick mode before the run is declared hung
CELL_TIMEOUT = 300
#: the quick-mode budget of one whole notebook, s
NOTEBOOK_BUDGET = 120.0


def execute(path: Path):
    """Convert ``path`` to a notebook and execute it in its own folder; return the notebook."""
    notebook = jupytext.read(path)
    client = nbclient.NotebookClient(notebook, timeout=CELL_TIMEOUT, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    return notebook


def test_tutorials_are_found():
    assert len(NOTEBOOKS) >= 5, f"expected the tutorials in {TUTORIALS}, found {NOTEBOOKS}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_tutorial_runs(path: Path, monkeypatch):
    if "SEATFEM_QUICK" not in os.environ:
        monkeypatch.setenv("SEATFEM_QUICK", "1")
    start = time.perf_counter()
    notebook = execute(path)
    elapsed = time.perf_counter() - start
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    assert code, f"{path.name} has no code cells"
    assert any("assert" in cell.source or ".passed" in cell.source for cell in code[-2:]), \
        f"{path.name} must end with a checked number (an assert in its last cells)"
    if os.environ.get("SEATFEM_QUICK") == "1":
        assert elapsed < NOTEBOOK_BUDGET, f"{path.name} took {elapsed:.0f} s in quick mode"
