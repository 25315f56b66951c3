"""Quasi-static integration: inertia off, time still on.

For a slow step (a settle that is really a static problem, a creep test) the inertia term is
dropped, and each increment solves

    f_int(q^(n+1), v^(n+1)) = f_ext(q^(n+1), t_(n+1)),   v^(n+1) = (q^(n+1) − q^n) / Δt,

so that rate-dependent parts (viscoelastic relaxation over ``Δt``, dashpots) still act. The
Jacobian is ``K + C/Δt``. The acceleration is reported as zero; a dynamic step that follows
recomputes it from the equations at its first increment.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from seatfem.integrators.implicit import ImplicitIntegrator
from seatfem.integrators.solution import SolutionState


@dataclass
class QuasiStatic(ImplicitIntegrator):
    """Implicit quasi-static increments (Newton, automatic step size, no inertia)."""

    inertia: float = field(default=0.0, init=False, repr=False)

    def predictor(self, start: SolutionState, dt: float) -> np.ndarray:
        """``q^n``, or the constant-velocity extrapolation ``q^n + Δt v^n`` (``start_from``)."""
        if self.start_from == "previous":
            return start.q.copy()
        return start.q + dt * start.qdot

    def kinematics(self, start: SolutionState, q: np.ndarray, dt: float):
        v = (q - start.q) / dt
        return v, np.zeros_like(q), 1.0 / dt, 0.0
