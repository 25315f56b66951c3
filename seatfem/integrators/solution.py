"""The whole state of a time integration at one instant, handed from one analysis step to the next.

A :class:`SolutionState` is what an integrator starts from and what it returns: generalised
displacements, velocities and accelerations, the system's history variables (material and contact
state), the time, the increment count and the energy balance. Because every integrator speaks it,
a settle can run on an implicit scheme and the vibration that follows on the explicit one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from seatfem.errors import InputError
from seatfem.integrators.energy import EnergyBalance
from seatfem.integrators.system import MechanicalSystem


@dataclass(frozen=True)
class SolutionState:
    """One instant of a run.

    Attributes
    ----------
    time : float
        Simulated time in s.
    q, qdot, qddot : np.ndarray
        Generalised displacements (m, rad), velocities and accelerations, each ``(n_dof,)``.
    system_state : Any
        The system's history variables (opaque; from ``system.internal_force``).
    increment : int
        Increments taken since the analysis began (all steps together).
    time_step : float
        The last increment in s (``nan`` before the first).
    energy : EnergyBalance
        Kinetic energy and the works done since the analysis began.
    added_mass : float
        Mass added by mass scaling in the current increment, kg (0 without scaling).
    """

    time: float
    q: np.ndarray
    qdot: np.ndarray
    qddot: np.ndarray
    system_state: Any
    increment: int = 0
    time_step: float = float("nan")
    energy: EnergyBalance = field(default_factory=EnergyBalance)
    added_mass: float = 0.0


#: Called with the state at each output time (the study layer writes histories from it).
OutputHook = Callable[[SolutionState], None]
#: Called now and then with ``(time, time_step)`` so that a progress bar can follow the run.
ProgressHook = Callable[[float, float], None]


def next_output_time(origin: float, interval: float, time: float, tolerance: float) -> float:
    """The first ``origin + k·interval`` (k ≥ 1) later than ``time + tolerance`` (s);
    ``inf`` when ``interval`` is.

    >>> next_output_time(0.0, 0.1, 0.25, 1e-12)
    0.30000000000000004
    """
    if not math.isfinite(interval):
        return math.inf
    return origin + (math.floor((time + tolerance - origin) / interval) + 1) * interval


def free_inverse_mass(mass: np.ndarray, prescribed_dofs: np.ndarray) -> np.ndarray:
    """``1/m`` on the free dofs with mass, 0 on prescribed or massless dofs; shapes ``(n_dof,)``."""
    inverse = np.zeros_like(mass, dtype=float)
    np.divide(1.0, mass, out=inverse, where=mass > 0.0)
    inverse[prescribed_dofs] = 0.0
    return inverse


def initial_state(system: MechanicalSystem, q: np.ndarray | None = None,
                  qdot: np.ndarray | None = None, time: float = 0.0) -> SolutionState:
    """The state at the start of an analysis, with the acceleration that the equations give.

    ``q̈ = M⁻¹ (f_ext(q, t) − f_int(q, q̇))`` on the free dofs, and the prescribed values on the
    prescribed ones; ``q`` and ``q̇`` default to zero, shapes ``(n_dof,)``. The prescribed dofs
    take their prescribed displacement and velocity at ``time``.
    """
    n = system.n_dof
    q = np.zeros(n) if q is None else np.array(q, dtype=float)
    qdot = np.zeros(n) if qdot is None else np.array(qdot, dtype=float)
    if q.shape != (n,) or qdot.shape != (n,):
        raise InputError(f"q, qdot shapes = {q.shape}, {qdot.shape} are not allowed: "
                         f"must be ({n},)")
    state = system.initial_state()
    bc = system.prescribed(time)
    q[bc.dofs] = bc.u
    qdot[bc.dofs] = bc.v
    mass = system.mass()
    f_int, _ = system.internal_force(q, qdot, 0.0, state)
    qddot = (system.external_force(q, time) - f_int) * free_inverse_mass(mass, bc.dofs)
    qddot[bc.dofs] = bc.a
    kinetic = 0.5 * float(qdot @ (mass * qdot))
    return SolutionState(time=float(time), q=q, qdot=qdot, qddot=qddot, system_state=state,
                         energy=EnergyBalance.start(kinetic))
