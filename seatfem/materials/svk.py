"""Saint Venant–Kirchhoff: Hooke's law between the second Piola–Kirchhoff stress and Green strain.

``S = λ tr(E) I + 2μ E``, ``E = (C − I)/2``; principal ``E_a = (λ_a² − 1)/2``,
``τ_a = λ_a² (λ tr E + 2μ E_a)``, ``W = (λ/2)(tr E)² + μ Σ E_a²``,
``θ_ab = λ tr E + μ(λ_a² + λ_b² − 1)``.

A teaching material: in uniaxial compression its nominal stress peaks at λ = 1/√3 and then falls
back to zero as λ → 0, so a compressed element softens and can collapse. Use :class:`LinearElastic`
(Hencky) for real cushions.
"""

from __future__ import annotations

from seatfem.materials.isotropic import IsotropicElastic
from seatfem.materials.kinematics import PAIRS
from seatfem.materials.principal import PrincipalResponse


class SaintVenantKirchhoff(IsotropicElastic):
    """SVK material with Young's modulus ``E`` (Pa), Poisson's ratio ``nu``, ``density`` (kg/m³)."""

    reads_log_stretches = False          # Green strains ½(λ_a² − 1) only

    def principal_response(self, lam, log_lam, J, log_J, *, pairs=PAIRS, tangent=False):
        beta = tuple(x * x for x in lam)
        green = tuple(0.5 * (b - 1.0) for b in beta)
        volume = self.lame * (green[0] + green[1] + green[2])
        S = tuple(volume + 2.0 * self.G * g for g in green)
        tau = tuple(b * s for b, s in zip(beta, S))
        theta = tuple(volume + self.G * (beta[a] + beta[b] - 1.0) for a, b in pairs)
        dtau = None
        if tangent:
            dtau = tuple(tuple(beta[a] * self.lame * beta[b]
                               + (2.0 * beta[a] * S[a] + 2.0 * self.G * beta[a] * beta[a] if a == b else 0.0)
                               for b in range(3)) for a in range(3))
        return PrincipalResponse(tau, theta, dtau)

    def principal_energy(self, lam, log_lam, J, log_J):
        green = [0.5 * (x * x - 1.0) for x in lam]
        trace = green[0] + green[1] + green[2]
        return 0.5 * self.lame * trace * trace + self.G * sum(g * g for g in green)
