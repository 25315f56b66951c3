"""Newmark's implicit family and the Hilber–Hughes–Taylor α-method.

Newmark (1959) relates the end-of-increment velocity and acceleration to the displacement,

    q^(n+1) = q^n + Δt v^n + Δt² [(½ − β) a^n + β a^(n+1)]
    v^(n+1) = v^n + Δt [(1 − γ) a^n + γ a^(n+1)]

and enforces ``M a^(n+1) + f_int^(n+1) = f_ext^(n+1)``. For a linear system it is
unconditionally stable when ``2β ≥ γ ≥ ½``, second-order accurate only for ``γ = ½``;
``γ < ½`` makes amplitudes grow. ``β = ¼, γ = ½`` (average acceleration, the trapezoidal rule)
conserves energy and lengthens the period by ``T̄/T = Ω / (2 arctan(Ω/2))``, ``Ω = ωΔt``.

HHT-α (Hilber, Hughes & Taylor 1977) weighs the forces between the old and the new state,

    M a^(n+1) + (1 + α)(f_int^(n+1) − f_ext^(n+1)) − α (f_int^n − f_ext^n) = 0,

with ``α ∈ [−1/3, 0]``, ``γ = ½ − α``, ``β = (1 − α)²/4``: unconditionally stable, second order,
and damps the high modes down to a spectral radius ``ρ_∞ = (1 + α)/(1 − α)`` as ``Ω → ∞``
while it barely touches the low ones.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from seatfem.errors import check_range
from seatfem.integrators.implicit import ImplicitIntegrator
from seatfem.integrators.solution import SolutionState


@dataclass
class Newmark(ImplicitIntegrator):
    """Implicit Newmark-β integrator with Newton iterations and automatic increments.

    Parameters
    ----------
    beta : float
        In (0, ½]; ¼ (default) is the average-acceleration rule.
    gamma : float
        In [0, 1]; ½ (default). Values below ½ are accepted, with a warning, to show the growth.
    """

    beta: float = 0.25
    gamma: float = 0.5

    def __post_init__(self):
        super().__post_init__()
        check_range("beta", self.beta, 0.0, 0.5, low_open=True)
        check_range("gamma", self.gamma, 0.0, 1.0)
        if self.gamma < 0.5:
            warnings.warn(f"gamma = {self.gamma} < 0.5: Newmark amplitudes grow (unstable)",
                          RuntimeWarning, stacklevel=3)

    def kinematics(self, start: SolutionState, q: np.ndarray, dt: float):
        beta, gamma = self.beta, self.gamma
        c_a = 1.0 / (beta * dt * dt)
        a = c_a * (q - start.q - dt * start.qdot) - ((0.5 - beta) / beta) * start.qddot
        v = start.qdot + dt * ((1.0 - gamma) * start.qddot + gamma * a)
        return v, a, gamma / (beta * dt), c_a


@dataclass
class HHT(Newmark):
    """Hilber–Hughes–Taylor α-method: Newmark with ``γ = ½ − α``, ``β = (1 − α)²/4`` and the
    forces weighed ``(1 + α)`` new, ``−α`` old.

    Parameters
    ----------
    alpha : float
        In [−1/3, 0]; 0 is the average-acceleration rule, −1/3 damps the high modes most
        (``ρ_∞ = ½``). Default −0.05.
    """

    alpha: float = -0.05

    def __post_init__(self):
        check_range("alpha", self.alpha, -1.0 / 3.0, 0.0)
        self.beta = 0.25 * (1.0 - self.alpha) ** 2
        self.gamma = 0.5 - self.alpha
        super().__post_init__()

    @property
    def force_weight(self) -> float:
        return 1.0 + self.alpha
