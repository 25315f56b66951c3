"""Hencky (logarithmic-strain) linear elasticity: Hooke's law between Kirchhoff stress and ln V.

``τ = λ tr(ε) I + 2G ε`` with ``ε = ln V`` (principal values ``e_a = ln λ_a``), so
``τ_a = 2G e_a + λ ln J`` and ``W = G Σ e_a² + (λ/2)(ln J)²``. It equals small-strain Hooke's law
at small strain and stays stable in deep compression, which is why the linear elastic cushions
use it. ``θ_ab = 2G (e_a − e_b)/(λ_a² − λ_b²) = 2G / (λ_b² · expm1(2Δ)/Δ)`` → ``G/λ²`` at Δ = 0.
"""

from __future__ import annotations

from seatfem.materials.isotropic import IsotropicElastic
from seatfem.materials.kinematics import PAIRS, expm1_over
from seatfem.materials.principal import PrincipalResponse


class LinearElastic(IsotropicElastic):
    """Hencky material with Young's modulus ``E`` (Pa), Poisson's ratio ``nu`` and ``density`` (kg/m³).

    >>> m = LinearElastic(E=20e3, nu=0.3, density=60.0)
    >>> round(m.shear_modulus, 3), round(m.youngs_modulus, 6)
    (7692.308, 20000.0)
    """

    def principal_response(self, lam, log_lam, J, log_J, *, pairs=PAIRS, tangent=False):
        two_g, volume = 2.0 * self.G, self.lame * log_J
        tau = tuple(two_g * e + volume for e in log_lam)
        theta = tuple(two_g / (lam[b] * lam[b] * expm1_over(log_lam[a] - log_lam[b], 2.0))
                      for a, b in pairs)
        dtau = None
        if tangent:
            dtau = tuple(tuple(two_g + self.lame if a == b else self.lame for b in range(3))
                         for a in range(3))
        return PrincipalResponse(tau, theta, dtau)

    def principal_energy(self, lam, log_lam, J, log_J):
        return self.G * sum(e * e for e in log_lam) + 0.5 * self.lame * log_J * log_J
