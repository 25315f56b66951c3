"""The study's progress lines on stderr: what is to run and how long it should take, then one
line per case that ends, with an ETA."""

from __future__ import annotations

import sys
import time as clock
from typing import TYPE_CHECKING

if TYPE_CHECKING:                     # the sweep imports this module; no import back at run time
    from seatfem.study.sweep import CaseOutcome


def duration_text(seconds: float) -> str:
    """``"2 min 5 s"`` or ``"4.2 s"``.

    >>> duration_text(125.0), duration_text(4.21)
    ('2 min 5 s', '4.2 s')
    """
    minutes, s = divmod(int(round(seconds)), 60)
    return f"{minutes} min {s} s" if minutes else f"{seconds:.1f} s"


def shared_time(seconds: list[float], workers: int) -> float:
    """Lower bound of the wall time of cases taking ``seconds`` each on ``workers``: their
    sum shared out, but never less than the longest.

    >>> shared_time([60.0, 30.0, 30.0], 2), shared_time([60.0, 10.0], 2)
    (60.0, 60.0)
    """
    return max(sum(seconds) / workers, max(seconds, default=0.0))


class StudyProgress:
    """One stderr line when the cases start and one per case that ends: the count done, what
    happened and the ETA.

    When every case to run has an expected time (``integrator="auto"``: the fidelity tables'
    one-core estimate), the ETA is the expected time of the cases not yet ended, shared over
    the workers and scaled by how the ended cases compared with their own estimates (two busy
    workers run slower than one alone); otherwise it is the mean wall time per case so far.
    """

    def __init__(self, total: int, show: bool):
        self.total, self.show, self.done, self.ran = total, show, 0, 0
        self.started = clock.perf_counter()
        self.expected: dict = {}              # case -> expected one-core seconds, cases to run
        self.workers = 1
        self.measured = self.estimated = 0.0  # wall and expected seconds of the cases ended

    def start(self, waiting: list, expected: list, workers: int | None) -> None:
        """Announce the ``waiting`` cases, with their ``expected`` one-core seconds (None where
        unknown) on ``workers`` (None: an outside executor)."""
        self.started = clock.perf_counter()
        self.workers = workers or 1
        if all(e is not None for e in expected):
            self.expected = dict(zip(waiting, expected))
        if not self.show or not waiting:
            return
        on = f" on {workers} workers" if workers else ""
        before = self.done
        line = f"seatfem study: {len(waiting)} cases to run{on}" + (
            f" ({before} finished before)" if before else "")
        if self.expected:
            line += (f"; expected about {duration_text(shared_time(expected, self.workers))} "
                     f"(from the fidelity tables; cases {duration_text(min(expected))} to "
                     f"{duration_text(max(expected))} each, longest first)")
        print(line, file=sys.stderr, flush=True)

    def _eta(self) -> str:
        left = self.total - self.done
        if not left or not self.ran:
            return ""
        if self.expected and self.estimated > 0.0:
            seconds = shared_time(list(self.expected.values()), self.workers) * (
                self.measured / self.estimated)
        else:
            seconds = (clock.perf_counter() - self.started) / self.ran * left
        return f"; ETA {duration_text(seconds)}"

    def report(self, outcome: CaseOutcome) -> None:
        self.done += 1
        self.ran += outcome.status != "skipped"
        expected = self.expected.pop(outcome.case, None)
        if expected is not None and outcome.status == "finished":
            self.measured += outcome.wall_s
            self.estimated += expected
        if not self.show:
            return
        name, wall = outcome.case.name, duration_text(outcome.wall_s)
        if outcome.status == "skipped":
            what = f"skipped {name} (finished before with the same inputs)"
        elif outcome.status == "failed":
            what = f"FAILED {name} after {wall}: {outcome.error}"
        else:
            amplitude = (outcome.summary or {}).get("pressure_B", {}).get("amplitude_Pa")
            b = f"B amplitude {amplitude:.4g} Pa" if amplitude is not None else "no vibration"
            what = f"{'resumed' if outcome.resumed else 'finished'} {name} in {wall}: {b}"
        print(f"seatfem study: [{self.done}/{self.total}] {what}{self._eta()}",
              file=sys.stderr, flush=True)
