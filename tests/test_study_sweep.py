"""The study sweep: cases, files, skipping, resuming, failures, Ctrl-C, and a Dask cluster.

The real runs are quick cases (mesh 0.03 m, one cycle at 20 Hz); the failure and interrupt
paths use a stand-in for ``run_case`` on a thread pool.
"""

import json
import os
import shutil
import time
from concurrent.futures import Executor, ThreadPoolExecutor
from types import SimpleNamespace

import pytest

import seatfem.study.sweep as sweep
from seatfem.study import local_workers
from seatfem.errors import InputError, NumericalFailure
from seatfem.study.cushions import Cushion
from seatfem.study.study_files import finished_summary
from seatfem.study.cases import STUDY_FREQUENCIES_HZ, Case, RunSettings, study_cases
from seatfem.study.sweep import run_study

QUICK = dict(quick=True, cycles=1, integrator="explicit", mesh_size=0.03)
CASES = [Case(Cushion.SAF6060, 20.0), Case(Cushion.ELASTIC20000, 20.0)]


class RefusingExecutor(Executor):
    """An executor that fails the test if anything is submitted to it."""

    def submit(self, fn, /, *args, **kwargs):
        raise AssertionError(f"nothing should run, got {args[0].name}")


@pytest.fixture(scope="module")
def quick_study(tmp_path_factory):
    """Two quick cases on the default pool of two worker processes."""
    out = tmp_path_factory.mktemp("study")
    return run_study(out, CASES, workers=2, progress=False, **QUICK)


def test_cases_are_named_and_checked():
    cases = study_cases()
    assert len(cases) == 18 and cases[0].name == "saf6060_0.1hz"
    assert {c.frequency_hz for c in cases} == set(STUDY_FREQUENCIES_HZ)
    assert [c.name for c in study_cases(["elastic20000", "saf6060"], [20, 20.0, 50])] == [
        "elastic20000_20hz", "saf6060_20hz", "elastic20000_50hz", "saf6060_50hz"]
    for bad, words in [((["memoryfoam"], [20]), "cushion"), ((["saf6060"], [0.0]), "frequency"),
                       ((["saf6060"], [-1]), "frequency"), (([], [20]), "cases")]:
        with pytest.raises(InputError, match=words):
            study_cases(*bad)


def test_bad_settings_are_refused_before_anything_runs(tmp_path):
    with pytest.raises(InputError, match="cycles"):
        run_study(tmp_path, CASES, executor=RefusingExecutor(), **(QUICK | {"cycles": -1}))
    with pytest.raises(InputError, match="workers"):
        run_study(tmp_path, CASES, executor=RefusingExecutor(), workers=2, **QUICK)
    with pytest.raises(InputError, match="workers"):
        run_study(tmp_path, CASES, workers=0, **QUICK)
    assert not (tmp_path / "study.json").exists()


def test_a_study_writes_its_files(quick_study):
    out = quick_study.out_dir
    assert [o.status for o in quick_study.outcomes] == ["finished", "finished"]
    record = json.loads((out / "study.json").read_text())
    assert [c["status"] for c in record["cases"]] == ["finished", "finished"]
    assert record["inputs"]["cycles"] == 1 and record["inputs"]["quick"] is True
    assert [c["number"] for c in record["claims"]] == [1, 2, 3, 4, 5]
    for outcome in quick_study.outcomes:
        case_dir = out / outcome.case.name
        for name in ("summary.json", "history.csv", "fields.pvd"):
            assert (case_dir / name).exists(), name
        on_disk = json.loads((case_dir / "summary.json").read_text())
        assert on_disk["pressure_B"] == outcome.summary["pressure_B"]
        assert on_disk["pressure_B"]["amplitude_Pa"] > 0.0
    assert "| # | claim |" in (out / "claims.md").read_text()
    # claim 1 needs Elastic 15000 at 20 Hz, which this study did not run
    assert quick_study.claims[0].holds is None and "elastic15000_20hz" in quick_study.claims[0].ours


def test_a_rerun_skips_every_finished_case_and_gives_the_same_table(quick_study):
    out = quick_study.out_dir
    table = (out / "claims.md").read_text()
    again = run_study(out, CASES, executor=RefusingExecutor(), progress=False, **QUICK)
    assert [o.status for o in again.outcomes] == ["skipped", "skipped"]
    assert [o.summary for o in again.outcomes] == [o.summary for o in quick_study.outcomes]
    assert (out / "claims.md").read_text() == table
    assert again.claims == quick_study.claims


def test_other_inputs_are_not_a_finished_case(quick_study):
    case_dir = quick_study.out_dir / CASES[0].name
    assert finished_summary(case_dir, RunSettings(**QUICK).inputs(CASES[0])) is not None
    other = RunSettings(**(QUICK | {"cycles": 2})).inputs(CASES[0])
    assert finished_summary(case_dir, other) is None
    auto = RunSettings(quick=True, cycles=1, integrator="auto").inputs(CASES[0])
    assert auto["integrator_requested"] == "auto" and auto["integrator"] in ("explicit", "implicit")
    assert finished_summary(case_dir, auto) is None


def test_a_float32_study_runs_its_explicit_cycles_in_float32(quick_study, tmp_path):
    single = RunSettings(**QUICK, precision="float32")
    assert single.run_kwargs(CASES[0])["precision"] == "float32"
    assert single.inputs(CASES[0])["precision"] == "float32"
    # a float64 case is not a finished float32 one
    assert finished_summary(quick_study.out_dir / CASES[0].name, single.inputs(CASES[0])) is None
    # where auto picks HHT-alpha (0.1 Hz) the case records float64
    slow = Case(Cushion.SAF6060, 0.1)
    assert RunSettings(quick=True, cycles=1, precision="float32").inputs(slow)["integrator"] == "implicit"
    assert RunSettings(quick=True, cycles=1, precision="float32").inputs(slow)["precision"] == "float64"
    with ThreadPoolExecutor(1) as pool:
        result = run_study(tmp_path, CASES[:1], executor=pool, progress=False, precision="float32",
                           **QUICK)
    assert [o.status for o in result.outcomes] == ["finished"]
    assert result.outcomes[0].summary["inputs"]["precision"] == "float32"
    float64 = quick_study.outcomes[0].summary["pressure_B"]["amplitude_Pa"]
    float32 = result.outcomes[0].summary["pressure_B"]["amplitude_Pa"]
    assert float32 == pytest.approx(float64, rel=1e-3)     # measured: within 2e-4 (quick cases)
    assert float32 != float64


def test_float32_with_hht_is_refused_before_anything_runs(tmp_path):
    for integrator, precision in (("implicit", "float32"), ("explicit", "float16")):
        with pytest.raises(InputError, match="precision"):
            run_study(tmp_path, CASES, executor=RefusingExecutor(), precision=precision,
                      **(QUICK | {"integrator": integrator}))
    assert not (tmp_path / "study.json").exists()


def test_a_case_with_a_checkpoint_and_no_summary_resumes(quick_study, tmp_path, monkeypatch):
    shutil.copytree(quick_study.out_dir / CASES[0].name, tmp_path / CASES[0].name)
    (tmp_path / CASES[0].name / "summary.json").unlink()
    calls = []

    def spy(**kwargs):
        calls.append(kwargs["resume"])
        return real(**kwargs)

    real = sweep.run_case
    monkeypatch.setattr(sweep, "run_case", spy)
    with ThreadPoolExecutor(1) as pool:
        result = run_study(tmp_path, CASES[:1], executor=pool, progress=False, **QUICK)
    outcome = result.outcomes[0]
    assert calls == [True] and outcome.status == "finished" and outcome.resumed
    assert outcome.summary["pressure_B"] == quick_study.outcomes[0].summary["pressure_B"]


def fake_run_case(failing: str = "", interrupted: str = ""):
    """A stand-in for run_case: the case ``failing`` fails, Ctrl-C hits ``interrupted``, the
    others 'finish'."""
    def run(*, cushion, frequency_hz, out_dir, **kwargs):
        name = Case(Cushion(cushion), frequency_hz).name
        if name == failing:
            raise NumericalFailure("inverted element (det F = -0.01)", time=15.2, step=40,
                                   element=7)
        if name == interrupted:
            raise KeyboardInterrupt
        summary = {"pressure_B": {"amplitude_Pa": 100.0, "peak_to_peak_Pa": 200.0}}
        return SimpleNamespace(summary=summary, resumed=False)
    return run


def test_a_failing_case_is_reported_and_the_others_finish(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(sweep, "run_case", fake_run_case(failing="saf6060_20hz"))
    with ThreadPoolExecutor(2) as pool:
        result = run_study(tmp_path, CASES, executor=pool, **QUICK)
    assert [o.status for o in result.outcomes] == ["failed", "finished"]
    assert result.failed == result.outcomes[:1] and result.outcomes[0].summary is None
    error = result.outcomes[0].error
    assert error.startswith("NumericalFailure: inverted element") and "t = 15.2 s" in error
    assert "element 7" in error and "\n" not in error
    record = json.loads((tmp_path / "study.json").read_text())
    assert [c["status"] for c in record["cases"]] == ["failed", "finished"]
    assert record["cases"][0]["error"] == error
    first, *lines = capsys.readouterr().err.strip().splitlines()
    assert first == "seatfem study: 2 cases to run"      # an outside executor; not auto
    assert len(lines) == 2 and all(line.startswith("seatfem study: [") for line in lines)
    assert any("[2/2]" in line for line in lines)
    assert any("FAILED saf6060_20hz" in line for line in lines)
    assert any("ETA" in line for line in lines)     # after the first of two cases


def test_ctrl_c_stops_the_study_and_keeps_its_record(tmp_path, monkeypatch):
    monkeypatch.setattr(sweep, "run_case", fake_run_case(interrupted="saf6060_30hz"))
    cases = [Case(Cushion.SAF6060, 20.0), Case(Cushion.SAF6060, 30.0)]
    with ThreadPoolExecutor(1) as pool, pytest.raises(KeyboardInterrupt):
        run_study(tmp_path, cases, executor=pool, progress=False, **QUICK)
    record = json.loads((tmp_path / "study.json").read_text())
    assert {c["status"] for c in record["cases"]} <= {"finished", "pending"}


class CountingPool(ThreadPoolExecutor):
    """A thread pool that records the most futures it ever held unfinished."""

    def __init__(self, workers):
        super().__init__(workers)
        self.futures, self.most = [], 0

    def submit(self, fn, /, *args, **kwargs):
        self.futures.append(super().submit(fn, *args, **kwargs))
        self.most = max(self.most, sum(not f.done() for f in self.futures[:-1]) + 1)
        return self.futures[-1]


def test_our_own_pool_never_holds_more_cases_than_workers(tmp_path, monkeypatch):
    """A queued case would start after Ctrl-C (a process pool's queued calls cannot be
    cancelled), so the study gives its own pool one case per worker at a time."""
    pools = []
    monkeypatch.setattr(sweep, "default_executor", lambda workers: pools.append(
        CountingPool(workers)) or pools[-1])
    quick_case = fake_run_case()

    def slow_case(**kwargs):
        time.sleep(0.2)                  # long enough for the cases to overlap
        return quick_case(**kwargs)

    monkeypatch.setattr(sweep, "run_case", slow_case)
    cases = study_cases(["saf6060", "elastic20000"], [10, 20])
    result = run_study(tmp_path, cases, workers=2, progress=False, **QUICK)
    assert [o.status for o in result.outcomes] == ["finished"] * 4
    assert pools[0].most == 2


def test_on_a_local_dask_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        case = Case(Cushion.ELASTIC15000, 50.0)
        result = run_study(tmp_path, [case], executor=client.get_executor(), progress=False,
                           **QUICK)
    assert result.outcomes[0].status == "finished", result.outcomes[0].error
    assert (tmp_path / case.name / "summary.json").exists()
    assert result.outcomes[0].summary["inputs"]["cushion"] == "elastic15000"


def _thread_variables():
    return {name: os.environ.get(name) for name in local_workers.THREAD_VARIABLES}


def test_local_workers_start_with_one_blas_thread(monkeypatch):
    for name in local_workers.THREAD_VARIABLES:
        monkeypatch.delenv(name, raising=False)
    with local_workers.default_executor(1) as pool:
        with local_workers.single_threaded_workers():
            future = pool.submit(_thread_variables)
        assert set(future.result().values()) == {"1"}
    assert all(name not in os.environ for name in local_workers.THREAD_VARIABLES)


def test_a_dead_worker_fails_its_case_with_the_main_guard_hint(tmp_path, monkeypatch):
    from concurrent.futures.process import BrokenProcessPool

    real = sweep.run_one_case

    def dies_on_saf(case, *args):
        if case.cushion is Cushion.SAF6060:
            raise BrokenProcessPool("A process in the process pool was terminated abruptly")
        return real(case, *args)

    monkeypatch.setattr(sweep, "run_one_case", dies_on_saf)
    monkeypatch.setattr(sweep, "run_case", fake_run_case())
    with ThreadPoolExecutor(2) as pool:
        result = run_study(tmp_path, CASES, executor=pool, **QUICK)
    assert [o.status for o in result.outcomes] == ["failed", "finished"]
    assert "terminated abruptly" in result.outcomes[0].error
    assert 'if __name__ == "__main__":' in result.outcomes[0].error


def test_auto_cases_start_longest_expected_first_and_others_keep_their_order():
    from seatfem.study.sweep import longest_first
    cases = study_cases(frequencies=(0.1, 10.0, 50.0))
    auto = RunSettings()
    ordered = longest_first(cases, {c: auto.expected_wall_s(c) for c in cases})
    expected = [auto.expected_wall_s(c) for c in ordered]
    assert sorted(ordered, key=lambda c: c.name) == sorted(cases, key=lambda c: c.name)
    assert expected == sorted(expected, reverse=True) and expected[0] > expected[-1]
    explicit = RunSettings(integrator="explicit")
    assert longest_first(cases, {c: explicit.expected_wall_s(c) for c in cases}) == cases


def test_the_progress_lines_announce_the_expected_time_and_scale_the_eta(capsys):
    from seatfem.study.study_progress import StudyProgress
    from seatfem.study.sweep import CaseOutcome

    cases = [Case(Cushion.SAF6060, f) for f in (10.0, 20.0, 50.0)]
    progress = StudyProgress(3, show=True)
    progress.start(cases, [120.0, 60.0, 60.0], workers=2)
    finished = {"pressure_B": {"amplitude_Pa": 1.0}}
    progress.report(CaseOutcome(cases[1], "finished", finished, None, 90.0))  # 1.5x its estimate
    progress.report(CaseOutcome(cases[2], "finished", finished, None, 90.0))
    start, second, third = capsys.readouterr().err.strip().splitlines()
    assert start == ("seatfem study: 3 cases to run on 2 workers; expected about 2 min 0 s (from "
                     "the fidelity tables; cases 1 min 0 s to 2 min 0 s each, longest first)")
    # left: the 120 s case (alone on a worker, however many there are), times 1.5
    assert second.endswith("; ETA 3 min 0 s") and third.endswith("; ETA 3 min 0 s")
