"""The ``seatfem`` command line: figures, verify, and its exit codes."""

import json
import subprocess
import sys

import pytest

from seatfem.cli import main
from seatfem.figures import FIGURES


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "seatfem.cli", *args], capture_output=True, text=True)


def test_figures_writes_every_figure_and_the_index(tmp_path):
    assert main(["figures", "--quick", "--out", str(tmp_path)]) == 0
    for figure in FIGURES:
        png = tmp_path / figure.file
        assert png.stat().st_size > 10_000, figure.file
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    index = (tmp_path / "README.md").read_text()
    assert all(f"`{f.file}`" in index for f in FIGURES)
    assert "--quick" in index


def test_verify_json_is_one_list_of_passing_records():
    result = run_cli("verify", "--json")
    assert result.returncode == 0, result.stderr[-2000:]
    records = json.loads(result.stdout)
    assert len(records) > 50
    assert {"name", "computed", "reference", "error", "tolerance", "passed"} <= set(records[0])
    assert all(r["passed"] for r in records)


@pytest.mark.parametrize("args, words", [
    (["figures", "--out", "/proc/no_such_dir/x"], "--out"),
    (["nonsense"], "invalid choice"),
])
def test_bad_input_exits_2_with_one_line(args, words):
    result = run_cli(*args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], result.stderr
    assert "Traceback" not in result.stderr
