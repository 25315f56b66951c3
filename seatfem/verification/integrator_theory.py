"""Closed-form stability and accuracy of the time integrators on an undamped oscillator.

For ``ü + ω² u = 0`` integrated with a step ``Δt`` (``Ω = ωΔt``) every scheme here is a linear
recurrence ``x^(n+1) = A(Ω) x^n``; its eigenvalues λ (the *roots*) give the numerical solution
``u^n ∝ λ^n``: the spectral radius ``ρ = max |λ|`` (``> 1`` grows, ``< 1`` damps) and, from the
principal pair ``|λ| e^(± i ω̄ Δt)``, the numerical period ``T̄ = 2π/ω̄``.

Closed forms used by the checks (Hughes, *The Finite Element Method*, ch. 9):

* central difference: ``u^(n+1) − (2 − Ω²) u^n + u^(n−1) = 0``; stable for ``Ω ≤ 2``;
  ``ω̄Δt = 2 arcsin(Ω/2)``; for ``Ω > 2`` the larger root has
  ``|λ| = ((Ω² − 2) + √((Ω² − 2)² − 4)) / 2``.
* trapezoidal rule (Newmark β = ¼, γ = ½): ``|λ| = 1``, ``ω̄Δt = 2 arctan(Ω/2)``.
* HHT-α: ``ρ_∞ = (1 + α)/(1 − α)`` as ``Ω → ∞``; any Ω through :func:`hht_amplification`.
"""

from __future__ import annotations

import math

import numpy as np


def central_difference_period_ratio(omega_dt: float) -> float:
    """``T̄/T = Ω / (2 arcsin(Ω/2))`` (< 1: the explicit scheme shortens the period), Ω ≤ 2."""
    return omega_dt / (2.0 * math.asin(omega_dt / 2.0))


def central_difference_growth(omega_dt: float) -> float:
    """Largest root magnitude of central difference; 1 for Ω ≤ 2."""
    s = omega_dt ** 2 - 2.0
    return 1.0 if omega_dt <= 2.0 else 0.5 * (s + math.sqrt(s * s - 4.0))


def trapezoidal_period_ratio(omega_dt: float) -> float:
    """``T̄/T = Ω / (2 arctan(Ω/2))`` (> 1: the average-acceleration rule lengthens the period)."""
    return omega_dt / (2.0 * math.atan(omega_dt / 2.0))


def hht_amplification(omega_dt: float, beta: float, gamma: float, alpha: float = 0.0
                      ) -> np.ndarray:
    """Amplification matrix ``(3, 3)`` of Newmark/HHT on ``(u, Δt v, Δt² a)``.

    From ``a1 + (1+α)Ω² u1 − αΩ² u0 = 0``, ``u1 = u0 + Δt v0 + Δt²((½−β) a0 + β a1)`` and
    ``v1 = v0 + Δt((1−γ) a0 + γ a1)`` written as ``L x1 = R x0``.
    """
    w2 = omega_dt ** 2
    left = np.array([[(1.0 + alpha) * w2, 0.0, 1.0], [1.0, 0.0, -beta], [0.0, 1.0, -gamma]])
    right = np.array([[alpha * w2, 0.0, 0.0], [1.0, 1.0, 0.5 - beta], [0.0, 1.0, 1.0 - gamma]])
    return np.linalg.solve(left, right)


def principal_roots(matrix: np.ndarray) -> tuple[float, float]:
    """``(ρ, ω̄Δt)``: spectral radius and the phase per step of the complex pair (0 if none)."""
    roots = np.linalg.eigvals(matrix)
    radius = float(np.abs(roots).max())
    complex_roots = roots[np.abs(roots.imag) > 1e-14]
    phase = float(np.abs(np.angle(complex_roots)).max()) if complex_roots.size else 0.0
    return radius, phase


def fitted_roots(u: np.ndarray, order: int = 2) -> np.ndarray:
    """Roots of the linear recurrence ``u^(n+1) = Σ_k p_k u^(n−k)`` fitted by least squares to a
    computed history ``u`` ``(n,)``: the *measured* roots of a run; returns ``(order,)`` complex.

    For a history that is exactly ``Re(c λ^n)`` the fit returns ``λ`` and its conjugate.
    """
    u = np.asarray(u, dtype=float)
    rows = np.stack([u[order - 1 - k:u.size - 1 - k] for k in range(order)], axis=1)
    p, *_ = np.linalg.lstsq(rows, u[order:], rcond=None)
    return np.roots(np.concatenate([[1.0], -p]))
