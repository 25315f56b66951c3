"""``seatfem study``: exit codes 0, 2, 3 and 130, the per-failure lines, the claims table, and
``--scheduler`` (with and without dask.distributed).

The cases run through a stand-in for ``run_case`` on threads, so these tests stay fast; the
real runs are in ``tests/test_study_sweep.py``.
"""

import json
import sys
from concurrent.futures import ThreadPoolExecutor
from types import SimpleNamespace

import pytest

import seatfem.study.sweep as sweep
from seatfem.cli import main
from seatfem.errors import InputError, NumericalFailure

ARGS = ["--quick", "--cycles", "1", "--integrator", "explicit", "--mesh-size", "0.03",
        "--cushions", "saf6060", "elastic20000", "--frequencies", "20"]


@pytest.fixture
def on_threads(monkeypatch):
    """Cases run on threads through a stand-in run_case that fails for the names put in the
    returned set (and raises KeyboardInterrupt for 'interrupt')."""
    failing = set()

    def run(*, cushion, frequency_hz, **kwargs):
        name = f"{cushion.value}_{frequency_hz:g}hz"
        if "interrupt" in failing:
            raise KeyboardInterrupt
        if name in failing:
            raise NumericalFailure("inverted element", time=15.1, step=12, element=3)
        return SimpleNamespace(summary={"pressure_B": {"amplitude_Pa": 50.0}}, resumed=False)

    monkeypatch.setattr(sweep, "run_case", run)
    monkeypatch.setattr(sweep, "default_executor", lambda workers=2: ThreadPoolExecutor(workers))
    return failing


def one_error_line(err: str, words: str):
    lines = err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], err
    assert "Traceback" not in err


def test_a_study_prints_the_claims_table(tmp_path, on_threads, capsys):
    assert main(["study", *ARGS, "--quiet", "--out", str(tmp_path)]) == 0
    captured = capsys.readouterr()
    assert "| # | claim |" in captured.out and "2 finished, 0 skipped, 0 failed" in captured.out
    assert captured.err == ""
    record = json.loads((tmp_path / "study.json").read_text())
    assert [c["status"] for c in record["cases"]] == ["finished", "finished"]


def test_precision_reaches_the_cases(tmp_path, on_threads, monkeypatch):
    seen = []
    stand_in = sweep.run_case
    monkeypatch.setattr(sweep, "run_case", lambda **kwargs: seen.append(kwargs["precision"])
                        or stand_in(**kwargs))
    assert main(["study", *ARGS, "--quiet", "--precision", "float32", "--out", str(tmp_path)]) == 0
    assert seen == ["float32", "float32"]
    assert json.loads((tmp_path / "study.json").read_text())["inputs"]["precision"] == "float32"


def test_a_failed_case_exits_3_after_the_others(tmp_path, on_threads, capsys):
    on_threads.add("saf6060_20hz")
    assert main(["study", *ARGS, "--quiet", "--workers", "2", "--out", str(tmp_path)]) == 3
    captured = capsys.readouterr()
    one_error_line(captured.err, "case saf6060_20hz failed: NumericalFailure: inverted element")
    assert "t = 15.1 s" in captured.err and "element 3" in captured.err
    assert "1 finished, 0 skipped, 1 failed" in captured.out


def test_ctrl_c_exits_130_and_says_how_to_go_on(tmp_path, on_threads, capsys):
    on_threads.add("interrupt")
    assert main(["study", *ARGS, "--quiet", "--out", str(tmp_path)]) == 130
    one_error_line(capsys.readouterr().err, "run the same command again to go on")


@pytest.mark.parametrize("args, words", [
    (["--cushions", "memoryfoam"], "cushion = 'memoryfoam'"),
    (["--frequencies", "0"], "frequency_hz = 0.0"),
    (["--frequencies", "-5"], "frequency_hz = -5.0"),
    (["--workers", "0"], "--workers = 0"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "not allowed with argument"),
    (["--cycles", "-1"], "cycles = -1"),
    (["--integrator", "rk4"], "--integrator"),
    (["--precision", "float16"], "--precision"),
    (["--integrator", "implicit", "--precision", "float32"], "precision = 'float32'"),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_bad_input_exits_2_with_one_line(tmp_path, capsys, args, words):
    assert exit_code(["study", *args, "--out", str(tmp_path)]) == 2
    one_error_line(capsys.readouterr().err, words)


def exit_code(argv) -> int:
    """``main(argv)``, or the code argparse exits with."""
    try:
        return main(argv)
    except SystemExit as exc:
        return exc.code


def test_an_unwritable_out_exits_2(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    assert main(["study", *ARGS, "--out", str(blocker / "study")]) == 2
    one_error_line(capsys.readouterr().err, "out_dir")


def test_scheduler_without_dask_says_how_to_install(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "distributed", None)     # import distributed fails
    assert main(["study", *ARGS, "--scheduler", "tcp://127.0.0.1:1", "--out", str(tmp_path)]) == 2
    one_error_line(capsys.readouterr().err, "pip install seatfem[dask]")


def test_scheduler_runs_the_cases_on_the_cluster(tmp_path, on_threads, capsys):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        code = main(["study", *ARGS, "--quiet", "--scheduler", cluster.scheduler_address,
                     "--out", str(tmp_path)])
    assert code == 0, capsys.readouterr().err
    assert "2 finished" in capsys.readouterr().out


def test_an_unreachable_scheduler_is_an_input_error():
    pytest.importorskip("distributed")
    from seatfem.cli.study import dask_executor
    with pytest.raises(InputError, match="no Dask scheduler answered") as info:
        with dask_executor("tcp://127.0.0.1:9", timeout_s=1.0):
            pass
    assert "\n" not in str(info.value)
