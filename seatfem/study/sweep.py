"""The paper's study as a sweep: every cushion × every frequency, on any executor.

:func:`run_study` runs :func:`~seatfem.study.run.run_case` once per :class:`Case`, each into
``out_dir/<case.name>/``, on any :class:`concurrent.futures.Executor`: local processes by
default (:func:`default_executor`), a thread pool, or a Dask cluster's
``distributed.Client(address).get_executor()``, whose workers must see ``out_dir`` (a shared
file system: each case writes its own directory there). It keeps going whatever happens to one
case:

* a case whose ``summary.json`` was written with the inputs it would run with now is
  **skipped** (its summary reused; nothing is submitted);
* a case with a checkpoint of those inputs and no summary **resumes** from it;
* a case that fails (a :class:`~seatfem.errors.NumericalFailure` or any other exception) is
  recorded with its one-line error, and the others go on.

After every case that ends, ``study.json`` and ``claims.md`` are rewritten atomically
(:mod:`seatfem.study.study_files`), and one line on stderr says what happened, how many cases are
done and the ETA. The claims table compares the summaries with the paper
(:mod:`seatfem.study.claims`). With ``integrator="auto"`` the waiting cases start longest
expected first, so that the last to end is a short one (the wall time of a study on a few
workers is then close to its CPU time over the workers). The cases themselves are
:mod:`seatfem.study.cases`'.
"""

from __future__ import annotations

import time as clock
from concurrent.futures import FIRST_COMPLETED, Executor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path

from seatfem.errors import InputError, check_range
from seatfem.study.checkpoint import CHECKPOINT_NAME, load_checkpoint
from seatfem.study.cases import Case, RunSettings, study_cases
from seatfem.study.claims import ClaimCheck, check_claims
from seatfem.study.local_workers import (DEFAULT_WORKERS, default_executor, interrupt_workers,
                                         single_threaded_workers)
from seatfem.study.run import run_case
from seatfem.study.run_inputs import QUICK_CYCLES, STUDY_CYCLES
from seatfem.study.study_progress import StudyProgress
from seatfem.study.study_files import (case_rows, claim_summaries, finished_summary,
                                       open_study_dir, read_summary, write_study_files)

#: Where ``seatfem figures`` and the tutorials keep the study's runs (not under version control).
FIGURES_STUDY_DIR = Path("runs") / "study"
#: The figures' study: the paper's five frequencies (its Table 4; 30 Hz, named only in its
#: abstract, is in ``seatfem study``'s default) at the study's own 2 % target on the pressure at
#: B (held to the reference's uncertainty where that is larger; see
#: :func:`~seatfem.study.fidelity.choose_fidelity`). Each case's summary says the fidelity chosen
#: and its expected error.
FIGURES_STUDY_FREQUENCIES_HZ = (0.1, 1.0, 10.0, 20.0, 50.0)
FIGURES_ACCURACY_TARGET = 0.02
#: Added to a case's error when its worker process died: the usual cause in a script.
BROKEN_POOL_HINT = (" (the worker processes are spawned and import the calling script: a script "
                    "that runs a study must guard it with `if __name__ == \"__main__\":`)")


@dataclass
class CaseOutcome:
    """How one case ended: ``status`` is ``"finished"``, ``"skipped"`` (done before with the
    same inputs) or ``"failed"`` (then ``summary`` is None and ``error`` is one line)."""

    case: Case
    status: str
    summary: dict | None
    error: str | None
    wall_s: float
    resumed: bool = False


@dataclass
class StudyResult:
    """What :func:`run_study` returns: the directory, one outcome per case (in the order of the
    cases) and the claims checked on the summaries (in the paper's order 1..5)."""

    out_dir: Path
    outcomes: list[CaseOutcome]
    claims: list[ClaimCheck] = field(default_factory=list)

    @property
    def failed(self) -> list[CaseOutcome]:
        """The outcomes with status ``"failed"``."""
        return [o for o in self.outcomes if o.status == "failed"]


def one_line(exc: BaseException) -> str:
    """``"NumericalFailure: inverted element at t = 15.2 s, step 40"``: an error in one line."""
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def run_one_case(case: Case, settings: RunSettings, case_dir: str | Path,
                 inputs: dict) -> CaseOutcome:
    """Run ``case`` into ``case_dir`` (resuming from a checkpoint of the same ``inputs``); what
    a worker executes. Any exception becomes a ``"failed"`` outcome; Ctrl-C passes through."""
    started = clock.perf_counter()
    case_dir = Path(case_dir)
    resume = False
    if (case_dir / CHECKPOINT_NAME).exists():
        try:
            resume = load_checkpoint(case_dir, inputs) is not None
        except InputError:
            resume = False                   # other inputs or unreadable: start over
    try:
        result = run_case(**settings.run_kwargs(case), out_dir=case_dir, resume=resume)
    except Exception as exc:                 # noqa: BLE001 — one failed case must not stop others
        return CaseOutcome(case, "failed", None, one_line(exc), clock.perf_counter() - started)
    summary = read_summary(case_dir)         # as it reads back, like a skipped case's
    return CaseOutcome(case, "finished", result.summary if summary is None else summary, None,
                       clock.perf_counter() - started, result.resumed)


def longest_first(cases: list[Case], expected: dict) -> list[Case]:
    """``cases`` by decreasing ``expected[case]`` wall time when every case has one
    (:meth:`RunSettings.expected_wall_s`, known for ``"auto"``), else as given."""
    times = [expected[case] for case in cases]
    if any(e is None for e in times):
        return cases
    return [c for _, c in sorted(zip(times, cases), key=lambda pair: -pair[0])]


def run_study(out_dir, cases=None, *, quick=False, cycles=None, integrator="auto",
              mesh_size=None, accuracy_target: float = 0.02, precision: str = "float64",
              executor: Executor | None = None, workers: int | None = None,
              progress: bool = True) -> StudyResult:
    """Run the study's cases into ``out_dir`` (see the module docstring).

    Parameters
    ----------
    out_dir : str or Path
        The study's directory (created): ``study.json``, ``claims.md`` and one directory per case.
    cases : list of Case, optional
        Default :func:`study_cases` (3 cushions × 6 frequencies).
    quick : bool
        Quick runs (coarse mesh, few outputs).
    cycles : int, optional
        Cycles per case; default :data:`STUDY_CYCLES` (:data:`QUICK_CYCLES` when ``quick``).
    integrator : {"auto", "explicit", "implicit"}
    mesh_size : float, optional
        Far-field element size, m (default: each case's own).
    accuracy_target : float
        Relative error on the pressure at B that ``integrator="auto"`` aims at (0.02).
    precision : {"float64", "float32"}
        Floating-point type of the force path in the cycles of the explicit cases (the settles
        and the HHT cases run float64; float32 with ``integrator="implicit"`` is refused).
    executor : concurrent.futures.Executor, optional
        Where the cases run (left open); default :func:`default_executor` with ``workers``
        processes (shut down at the end).
    workers : int, optional
        Local processes (≥ 1, default 2); not with ``executor``.
    progress : bool
        One stderr line per case that ends.

    Returns
    -------
    StudyResult

    Raises
    ------
    InputError
        Bad input (checked for every case before any runs), or an ``out_dir`` that cannot be
        written.
    KeyboardInterrupt
        Ctrl-C: the cases running stop at their last checkpoint; a rerun goes on.
    """
    cases = study_cases() if cases is None else list(dict.fromkeys(cases))
    if not cases:
        raise InputError("cases = [] is not allowed: give at least one case")
    if executor is not None and workers is not None:
        raise InputError(f"workers = {workers!r} is not allowed with an executor: give one")
    if workers is not None:
        check_range("workers", workers, 1)
    if cycles is None:
        cycles = QUICK_CYCLES if quick else STUDY_CYCLES
    settings = RunSettings(bool(quick), cycles, integrator, mesh_size, accuracy_target, precision)
    inputs = {case: settings.inputs(case) for case in cases}     # every case checked first
    out = open_study_dir(out_dir)
    study_inputs = {"cushions": list(dict.fromkeys(c.cushion.value for c in cases)),
                    "frequencies_hz": list(dict.fromkeys(c.frequency_hz for c in cases)),
                    "quick": settings.quick, "cycles": settings.cycles,
                    "integrator": settings.integrator, "mesh_size_m": settings.mesh_size,
                    "accuracy_target": settings.accuracy_target, "precision": settings.precision}
    sweep = _Sweep(out, cases, study_inputs, StudyProgress(len(cases), progress))
    for case in cases:
        summary = finished_summary(out / case.name, inputs[case])
        if summary is not None:
            sweep.end(CaseOutcome(case, "skipped", summary, None, 0.0))
    expected = {c: settings.expected_wall_s(c) for c in cases if c not in sweep.outcomes}
    waiting = longest_first(list(expected), expected)
    sweep.write()
    own = executor is None and bool(waiting)
    window = None
    if own:
        window = DEFAULT_WORKERS if workers is None else int(workers)
        executor = default_executor(window)
    sweep.progress.start(waiting, [expected[c] for c in waiting], window)
    try:
        sweep.run(executor, waiting, settings, inputs, own, window)
    finally:
        if own:
            executor.shutdown(wait=True, cancel_futures=True)
    return sweep.result()


class _Sweep:
    """The outcomes of a study as they come in, and its files."""

    def __init__(self, out: Path, cases: list[Case], inputs: dict, progress: StudyProgress):
        self.out, self.cases, self.inputs, self.progress = out, cases, inputs, progress
        self.outcomes: dict[Case, CaseOutcome] = {}

    def end(self, outcome: CaseOutcome) -> None:
        self.outcomes[outcome.case] = outcome
        self.progress.report(outcome)

    def run(self, executor, waiting, settings, inputs, own: bool, window: int | None) -> None:
        """Submit the waiting cases, at most ``window`` at a time (None: all at once), and
        record each as it ends (files rewritten each time).

        A window as wide as our own pool keeps the pool from queueing a case that would start
        after a Ctrl-C."""
        queue, futures = list(waiting), {}

        def submit_next() -> None:
            case = queue.pop(0)
            with single_threaded_workers():
                futures[executor.submit(run_one_case, case, settings, str(self.out / case.name),
                                        inputs[case])] = case

        for _ in range(len(queue) if window is None else min(window, len(queue))):
            submit_next()
        try:
            while futures:
                done, _ = wait(futures, return_when=FIRST_COMPLETED)
                for future in done:
                    case = futures.pop(future)
                    try:
                        outcome = future.result()
                    except BrokenProcessPool as exc:   # a worker died before it could answer
                        outcome = CaseOutcome(case, "failed", None, one_line(exc) + BROKEN_POOL_HINT,
                                              0.0)
                    except Exception as exc:      # noqa: BLE001 — the executor lost the case
                        outcome = CaseOutcome(case, "failed", None, one_line(exc), 0.0)
                    self.end(outcome)
                    self.write()
                    if queue:
                        submit_next()
        except KeyboardInterrupt:
            for future in futures:
                future.cancel()
            if own:
                interrupt_workers(executor)
            self.write()
            raise

    def write(self) -> None:
        write_study_files(self.out, self.inputs, case_rows(self.cases, self.outcomes),
                          check_claims(claim_summaries(self.outcomes.values())))

    def result(self) -> StudyResult:
        return StudyResult(self.out, [self.outcomes[c] for c in self.cases if c in self.outcomes],
                           check_claims(claim_summaries(self.outcomes.values())))
