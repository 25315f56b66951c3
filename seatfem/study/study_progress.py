"""The study's progress lines: one line on stderr per case that ends, with an ETA."""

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


class StudyProgress:
    """One stderr line per case that ends: the count done, what happened and the ETA (from the
    wall time per case run so far in this study)."""

    def __init__(self, total: int, show: bool):
        self.total, self.show, self.done, self.ran = total, show, 0, 0
        self.started = clock.perf_counter()

    def report(self, outcome: CaseOutcome) -> None:
        self.done += 1
        self.ran += outcome.status != "skipped"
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
        left = self.total - self.done
        eta = ""
        if left and self.ran:
            eta = f"; ETA {duration_text((clock.perf_counter() - self.started) / self.ran * left)}"
        print(f"seatfem study: [{self.done}/{self.total}] {what}{eta}", file=sys.stderr,
              flush=True)
