"""The ``seatfem`` command line: figures, verify, and its exit codes."""

import json
import subprocess
import sys

import pytest

from seatfem.cli import main
from seatfem.figures import FIGURES


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "seatfem.cli", *args], capture_output=True, text=True)


def test_figures_writes_every_figure_and_the_index(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)                       # the study runs go to ./runs/study_quick
    assert main(["figures", "--quick", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "runs" / "study_quick" / "study.json").exists()
    names = [name for group in FIGURES for name in group.files]
    for name in names:
        data = (tmp_path / name).read_bytes()
        if name.endswith(".md"):                      # claims.md: a markdown table
            assert data.startswith(b"#") and b"|" in data, name
            continue
        assert len(data) > 10_000, name
        assert data[:8] == b"\x89PNG\r\n\x1a\n" if name.endswith(".png") else data[:6] == b"GIF89a"
    index = (tmp_path / "README.md").read_text()
    assert all(f"`{name}`" in index for name in names)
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
