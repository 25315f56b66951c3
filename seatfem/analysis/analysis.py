"""An analysis: steps run in sequence, each on its own integrator, handing the whole state on.

The state that passes from one step to the next is a
:class:`~seatfem.integrators.solution.SolutionState`: displacements, velocities, accelerations,
the material and contact history, the time, the increment count and the energy balance. So a
settle may run implicitly (few large increments) and the vibration that follows explicitly.

>>> import numpy as np
>>> from seatfem.integrators.newmark import Newmark
>>> from seatfem.integrators.central_difference import CentralDifference
>>> from seatfem.verification.spring_chain import SpringChain
>>> chain = SpringChain(stiffness=[100.0], point_mass=[0.0, 1.0], fixed=[0],
...                     load=lambda t: np.array([0.0, 1.0]))
>>> result = Analysis(chain, [Step("implicit", 0.5, Newmark()),
...                           Step("explicit", 0.5, CentralDifference())], quiet=True).run()
>>> [round(s.time, 6) for s in result.step_ends]
[0.5, 1.0]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from seatfem.analysis.progress import ProgressBar
from seatfem.analysis.step import Step
from seatfem.errors import InputError
from seatfem.integrators.solution import SolutionState, initial_state
from seatfem.integrators.system import MechanicalSystem

#: ``on_output(step, state)``: called at every output time of every step.
AnalysisOutput = Callable[[Step, SolutionState], None]


@dataclass
class AnalysisResult:
    """What a run returns: the final state and the state at the end of each step."""

    final: SolutionState
    step_ends: list[SolutionState] = field(default_factory=list)


class Analysis:
    """Run ``steps`` one after another on ``system``.

    Parameters
    ----------
    system : MechanicalSystem
        The model the integrators advance.
    steps : sequence of Step
        Run in order; each starts where the previous one ended.
    on_output : callable, optional
        ``on_output(step, state)`` at each step's start, at its output times and at its end.
    quiet : bool
        No progress bar.
    """

    def __init__(self, system: MechanicalSystem, steps: Sequence[Step],
                 on_output: AnalysisOutput | None = None, quiet: bool = False):
        if not steps:
            raise InputError("steps = [] is not allowed: an analysis needs at least one step")
        names = [s.name for s in steps]
        if len(set(names)) != len(names):
            raise InputError(f"step names = {names} are not allowed: must be unique")
        self.system, self.steps, self.on_output, self.quiet = system, list(steps), on_output, quiet

    @property
    def duration(self) -> float:
        """Total simulated time of all steps, s."""
        return float(sum(s.duration for s in self.steps))

    def run(self, start: SolutionState | None = None, q0: np.ndarray | None = None,
            qdot0: np.ndarray | None = None) -> AnalysisResult:
        """Run every step from ``start`` (default: rest, or ``q0``/``qdot0``, at t = 0)."""
        state = initial_state(self.system, q0, qdot0) if start is None else start
        bar = ProgressBar(self.duration, start=state.time, quiet=self.quiet)
        ends = []
        try:
            for step in self.steps:
                bar.describe(step.name)
                if step.on_start is not None:
                    state = step.on_start(self.system, state) or state
                hook = None
                if self.on_output is not None:
                    self.on_output(step, state)
                    hook = (lambda s, step=step: self.on_output(step, s))
                state = step.integrator.advance(self.system, state, state.time + step.duration,
                                                on_output=hook,
                                                output_interval=step.output_interval,
                                                on_progress=bar.update)
                ends.append(state)
        finally:
            bar.close(state.time)
        return AnalysisResult(final=state, step_ends=ends)
