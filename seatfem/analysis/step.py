"""An analysis step: a stretch of simulated time with its own integrator and output rate."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from seatfem.errors import InputError, check_range
from seatfem.integrators.solution import SolutionState

#: ``on_start(system, state) -> state or None``: switch loads or conditions on at the start of a
#: step (the returned state, if any, replaces the one handed over by the previous step).
StepStart = Callable[[Any, SolutionState], "SolutionState | None"]


@dataclass(frozen=True)
class Step:
    """One step of an :class:`~seatfem.analysis.Analysis`.

    Parameters
    ----------
    name : str
        Label used in outputs and in the progress bar, e.g. ``"settle"``.
    duration : float
        Simulated time in s, > 0.
    integrator : object
        Anything with ``advance(system, start, end_time, on_output, output_interval,
        on_progress) -> SolutionState``: ``CentralDifference``, ``Newmark``, ``HHT``,
        ``QuasiStatic``.
    output_interval : float or None
        Simulated time between two calls of the output hook (None: only at the step's end).
    on_start : callable, optional
        Called with ``(system, state)`` when the step begins; the place to turn on the loads
        and amplitudes of this step (the model's amplitudes are functions of the analysis
        time, so loads that start later need nothing here).
    """

    name: str
    duration: float
    integrator: Any
    output_interval: float | None = None
    on_start: StepStart | None = None

    def __post_init__(self):
        check_range(f"{self.name} duration", self.duration, 0.0, low_open=True)
        if self.output_interval is not None:
            check_range(f"{self.name} output_interval", self.output_interval, 0.0,
                        low_open=True)
        if not callable(getattr(self.integrator, "advance", None)):
            raise InputError(f"{self.name} integrator = {self.integrator!r} is not allowed: "
                             "must have an advance() method")
