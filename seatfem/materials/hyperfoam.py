"""Ogden–Storåkers hyperfoam: a highly compressible elastomeric foam.

Strain energy (total, not isochoric, principal stretches λ_a, J = λ₁λ₂λ₃):

``W = Σ_i 2μ_i/α_i² [λ₁^α_i + λ₂^α_i + λ₃^α_i − 3 + (J^(−α_i β_i) − 1)/β_i]``

Principal Kirchhoff stress ``τ_a = ∂W/∂e_a = Σ_i (2μ_i/α_i)(λ_a^α_i − J^(−α_i β_i))``;
small-strain moduli ``μ0 = Σ μ_i``, ``K0 = Σ 2μ_i (1/3 + β_i)``; each β_i fixes the Poisson
ratio of its term, ``ν_i = β_i/(1 + 2β_i)``.

The divided difference that keeps the tangent finite at equal stretches,
``θ_ab = Σ_i (2μ_i/α_i) λ_b^(α_i − 2) · expm1(α_i Δ)/expm1(2Δ)``, ``Δ = e_a − e_b``,
tends to ``Σ_i μ_i λ^(α_i − 2)`` as Δ → 0.
"""

from __future__ import annotations

import math

import numpy as np

from seatfem.errors import InputError, check_range
from seatfem.materials.hyperelastic import Hyperelastic
from seatfem.materials.kinematics import PAIRS
from seatfem.materials.principal import PrincipalResponse


class Hyperfoam(Hyperelastic):
    """Hyperfoam of order N = len(mu) ≤ 6.

    Parameters
    ----------
    mu : sequence of float, Pa
    alpha : sequence of float, dimensionless; μ_i α_i > 0
    beta : sequence of float, dimensionless; β_i > −1/3
    density : float, kg/m³

    >>> foam = Hyperfoam(mu=[4.81e3, 3.6e3], alpha=[19.8, 19.8], beta=[0.0145, 0.0065], density=60.0)
    >>> round(foam.shear_modulus), round(foam.bulk_modulus)
    (8410, 5793)
    """

    def __init__(self, mu, alpha, beta, density: float):
        super().__init__(density)
        mu, alpha, beta = (np.atleast_1d(np.asarray(x, dtype=float)) for x in (mu, alpha, beta))
        if not (len(mu) == len(alpha) == len(beta)) or not 1 <= len(mu) <= 6:
            raise InputError(f"mu, alpha, beta have lengths {len(mu)}, {len(alpha)}, {len(beta)}: "
                             "they must be equal and between 1 and 6")
        for i in range(len(mu)):
            check_range(f"mu[{i}]*alpha[{i}]", float(mu[i] * alpha[i]), 0.0, low_open=True)
            check_range(f"beta[{i}]", beta[i], -1.0 / 3.0, low_open=True)
        check_range("sum(mu) (the shear modulus)", float(mu.sum()), 0.0, low_open=True)
        self.mu, self.alpha, self.beta = mu, alpha, beta
        # Python floats, not numpy scalars, so that float32 stretches stay float32
        self._terms = [(float(m), float(a), float(b)) for m, a, b in zip(mu, alpha, beta)]
        # terms that share an exponent share their λ^α: coefficients Σ 2μ_i/α_i per unique α
        self._alphas = [float(a) for a in np.unique(alpha)]
        self._alpha_coef = [float(np.sum(2.0 * mu[alpha == a] / a)) for a in self._alphas]

    @property
    def shear_modulus(self) -> float:
        return float(np.sum(self.mu))

    @property
    def bulk_modulus(self) -> float:
        return float(np.sum(2.0 * self.mu * (1.0 / 3.0 + self.beta)))

    def principal_response(self, lam, log_lam, J, log_J, *, pairs=PAIRS, tangent=False):
        # a plane-strain stress needs θ₁₂ alone, and its expm1(α Δ₁₂) = λ₁^α/λ₂^α − 1 also gives
        # λ₂^α = λ₁^α/(1 + expm1(α Δ₁₂)), one exp less per exponent (the tangent keeps exp(α e₂):
        # its zz entries cancel to ~1e-4 of their terms, and the eigen route, which may order
        # the stretches otherwise, must agree with it to round-off)
        delta = ratios = None
        if pairs == PAIRS[:1]:
            delta = np.subtract(log_lam[0], log_lam[1])
            ratios = [np.expm1(a * delta) for a in self._alphas]
        powers = [[_exp(a * e) for e in log_lam] if ratios is None else
                  _second_from_first(_exp(a * log_lam[0]), ratios[i], _exp(a * log_lam[2]))
                  for i, a in enumerate(self._alphas)]                            # λ_a^α
        volume = [(2.0 * m / a) * np.exp((-a * b) * log_J) for m, a, b in self._terms]
        pressure_like = _total(volume)
        tau = tuple(_total([c * p[k] for c, p in zip(self._alpha_coef, powers)]) - pressure_like
                    for k in range(3))
        theta = tuple(self._divided_difference(lam, log_lam, powers, a, b,
                                               (delta, ratios) if ratios is not None else None)
                      for a, b in pairs)
        dtau = None
        if tangent:
            vol = _total([v * a * b for v, (_, a, b) in zip(volume, self._terms)])
            diag = [_total([(c * al) * p[k] for c, p, al in zip(self._alpha_coef, powers, self._alphas)])
                    for k in range(3)]
            dtau = tuple(tuple(diag[a] + vol if a == b else vol for b in range(3)) for a in range(3))
        return PrincipalResponse(tau, theta, dtau)

    def _divided_difference(self, lam, log_lam, powers, a: int, b: int, known=None):
        """``θ_ab = Σ_i c_i λ_b^α_i expm1(α_i Δ) / (λ_b² expm1(2Δ))``, ``Δ = e_a − e_b`` (the
        1/Δ of both divided differences cancels); its limit ``Σ_i c_i λ^α_i α_i/2 / λ²`` where
        ``Δ = 0``. ``c_i = Σ 2μ/α`` per unique exponent; ``known`` is ``(Δ, [expm1(α_i Δ)])``
        if the caller has them."""
        delta, ratios = (np.subtract(log_lam[a], log_lam[b]), None) if known is None else known
        zero = np.equal(delta, 0.0)
        safe = np.add(delta, zero)                       # 1 where Δ = 0 (replaced below)
        squared = np.multiply(lam[b], lam[b])
        denominator = np.expm1(np.multiply(2.0, safe))
        denominator *= squared
        if ratios is None:                               # (0 where Δ = 0, replaced below)
            ratios = [np.expm1(al * delta) for al in self._alphas]
        numerator = _total([(c * p[b]) * x for c, p, x in zip(self._alpha_coef, powers, ratios)])
        theta = np.divide(numerator, denominator)
        if np.count_nonzero(zero):
            limit = _total([(0.5 * c * al) * p[b] for c, p, al in zip(self._alpha_coef, powers, self._alphas)])
            theta = np.where(zero, limit / squared, theta)
        return theta

    def principal_energy(self, lam, log_lam, J, log_J):
        W = 0.0
        for m, a, b in self._terms:
            volumetric = np.expm1(-a * b * log_J) / b if b != 0.0 else -a * log_J
            W = W + 2.0 * m / a**2 * (sum(np.exp(a * e) for e in log_lam) - 3.0 + volumetric)
        return W


def _second_from_first(first, ratio, third) -> list:
    """``[λ₁^α, λ₂^α, λ₃^α]`` from ``λ₁^α``, ``expm1(α(e₁ − e₂))`` and ``λ₃^α``."""
    return [first, first / (ratio + 1.0), third]


def _exp(x):
    """``exp(x)``: a Python float for a float (λ₃ = 1 of plane strain), so that it does not turn
    float32 arrays it meets into float64 as a numpy scalar would."""
    return math.exp(x) if isinstance(x, float) else np.exp(x)


def _total(terms: list):
    """``terms[0] + terms[1] + …`` without the extra copy of ``sum`` (which starts from 0)."""
    total = terms[0]
    for term in terms[1:]:
        total = total + term
    return total
