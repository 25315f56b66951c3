"""The small protocol that every integrator advances.

An integrator never sees bodies, materials or contact; it sees a *mechanical system* with a
vector of generalised degrees of freedom ``q`` of shape ``(n_dof,)`` (nodal displacements, and
``(u_x, u_y, θ)`` of each rigid body's reference point) and asks it for the few things below.
:class:`seatfem.model.Model` implements it; the tests implement it for a mass–spring chain.

The system's history (viscoelastic internal variables, friction stick points, ...) lives in an
opaque ``state`` object. Force calls are pure functions: they return a *trial* state and never
change the one they were given, so a Newton iteration can call them again and again from the same
converged state; the integrator keeps the trial state once the increment is accepted.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import scipy.sparse as sp


@dataclass(frozen=True)
class Prescribed:
    """Dirichlet data at one instant: ``q[dofs] = u``, with its rates ``v`` and ``a``.

    Shapes: all four arrays are ``(k,)``; ``dofs`` is integer.
    """

    dofs: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray


class MechanicalSystem(Protocol):
    """What an integrator may ask of the system it advances (all arrays in SI)."""

    n_dof: int

    def initial_state(self) -> Any:
        """History variables at t = 0 (opaque to the integrator)."""

    def mass(self) -> np.ndarray:
        """Lumped (diagonal) mass, shape ``(n_dof,)`` in kg (kg·m² on rotations)."""

    def internal_force(self, q: np.ndarray, qdot: np.ndarray, dt: float, state: Any
                       ) -> tuple[np.ndarray, Any]:
        """Internal (resisting) force ``f_int(q, q̇)``, shape ``(n_dof,)``, and the trial state.

        Includes element stresses, hourglass and bulk-viscosity forces, and contact forces;
        ``dt`` is the increment over which history variables advance from ``state``.
        """

    def external_force(self, q: np.ndarray, t: float) -> np.ndarray:
        """Applied force at time ``t`` (gravity, nodal and reference-point loads), ``(n_dof,)``."""

    def tangent(self, q: np.ndarray, qdot: np.ndarray, dt: float, state: Any
                ) -> tuple[np.ndarray, sp.csr_matrix, sp.csr_matrix | None, Any]:
        """``(f_int, K, C, trial_state)`` with ``K = ∂f_int/∂q`` and ``C = ∂f_int/∂q̇`` (or None).

        ``K`` and ``C`` are sparse ``(n_dof, n_dof)`` and consistent with ``internal_force``
        (the algorithmic tangent for history-dependent parts).
        """

    def prescribed(self, t: float) -> Prescribed:
        """Dirichlet conditions at time ``t`` (fixed ones have zero values)."""

    def stable_time_step(self, q: np.ndarray, state: Any) -> float:
        """Largest stable central-difference step in s at the current configuration,
        before any safety factor (elements and contact penalty included)."""
