"""From principal Kirchhoff stresses to the first Piola–Kirchhoff stress and its tangent.

An isotropic material gives, at principal stretches ``λ_a`` (log strains ``e_a``):

* ``τ_a`` — principal Kirchhoff stresses,
* ``θ_ab = (τ_a − τ_b)/(λ_a² − λ_b²)`` for a ≠ b — each model writes it in a form that has
  no 0/0 at ``λ_a = λ_b``,
* ``D_ab = ∂τ_a/∂e_b`` — only for the tangent.

With left/right principal directions ``n_a, N_a`` and dyads ``E_ab = n_a ⊗ N_b`` (Ogden 1984):

``P = Σ_a (τ_a/λ_a) E_aa``

``A = Σ_ab Ā_ab E_aa⊗E_bb + Σ_{a≠b} [θ_ab E_ab⊗E_ab + χ_ab E_ab⊗E_ba]``, where
``Ā_ab = (D_ab − δ_ab τ_a)/(λ_a λ_b)`` and ``χ_ab = (θ_ab λ_b² − τ_b)/(λ_a λ_b)`` (= χ_ba).

For plane strain the in-plane sums collapse to the closed form of
:class:`~seatfem.materials.kinematics.PlaneStrainKinematics`, e.g.
``P₂ = D_P F₂ + (P_s/Q − D_P) Q R(ω₂)`` with ``P_s = (P₁ + P₂)/2`` and the divided difference
``D_P = (P₁ − P₂)/(λ₁ − λ₂) = θ₁₂ + χ₁₂``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.materials.blocks import component_major_zeros


@dataclass(frozen=True)
class PrincipalResponse:
    """Principal response of an isotropic material.

    Attributes
    ----------
    tau : tuple of 3 arrays (...) (or floats), principal Kirchhoff stress τ_a in Pa
    theta : tuple of arrays (...) for the pairs of ``kinematics.PAIRS`` (only the first pair
        when a plane-strain stress is all that is asked for)
    dtau : 3×3 nested tuple of arrays (...), ``∂τ_a/∂e_b`` in Pa, or None
    """

    tau: tuple
    theta: tuple
    dtau: tuple | None = None

    def scaled(self, deviatoric: float, volumetric: float) -> PrincipalResponse:
        """Response with the deviatoric part of τ scaled by ``deviatoric`` and the mean by
        ``volumetric``: ``τ'_a = f_d (τ_a − τ_m) + f_v τ_m``, ``τ_m = (τ_1 + τ_2 + τ_3)/3``."""
        if deviatoric == volumetric == 1.0:
            return self
        if deviatoric == volumetric:
            f = deviatoric
            dtau = None if self.dtau is None else tuple(tuple(None if x is None else f * x for x in row)
                                                        for row in self.dtau)
            return PrincipalResponse(tuple(f * t for t in self.tau), tuple(f * t for t in self.theta), dtau)
        shift = volumetric - deviatoric
        mean = (self.tau[0] + self.tau[1] + self.tau[2]) * (shift / 3.0)
        tau = tuple(deviatoric * t + mean for t in self.tau)
        theta = tuple(deviatoric * t for t in self.theta)
        dtau = None
        if self.dtau is not None:
            dmean = [(self.dtau[0][b] + self.dtau[1][b] + self.dtau[2][b]) * (shift / 3.0) for b in range(3)]
            dtau = tuple(tuple(deviatoric * self.dtau[a][b] + dmean[b] for b in range(3)) for a in range(3))
        return PrincipalResponse(tau, theta, dtau)


def plane_strain_stress(kin, r: PrincipalResponse, out: np.ndarray | None = None) -> np.ndarray:
    """First Piola–Kirchhoff stress for plane-strain kinematics ``kin``; shape (..., 3, 3).

    ``out``, if given, is a (..., 3, 3) array to write P into."""
    lam1, lam2, _ = kin.lam
    tau1, tau2, tau3 = r.tau
    P1, P2 = tau1 / lam1, tau2 / lam2
    lam12 = kin.J
    DP = (r.theta[0] * (lam1 + lam2) * lam2 - tau2) / lam12
    alpha = 0.5 * (P1 + P2) / kin.Q - DP
    if out is None:
        P = component_major_zeros(np.shape(lam1), (3, 3), np.result_type(lam1))
    else:
        P = out
        P.fill(0.0)
    aE, aH = alpha * kin.E, alpha * kin.H
    P[..., 0, 0] = DP * kin.a + aE
    P[..., 0, 1] = DP * kin.b - aH
    P[..., 1, 0] = DP * kin.c + aH
    P[..., 1, 1] = DP * kin.d + aE
    P[..., 2, 2] = tau3
    return P


def general_stress(kin, r: PrincipalResponse) -> np.ndarray:
    """``P = n diag(τ_a/λ_a) Nᵀ`` for general kinematics; shape (..., 3, 3)."""
    scale = np.stack([t / l for t, l in zip(r.tau, kin.lam)], axis=-1)
    return (kin.n * scale[..., None, :]) @ np.swapaxes(kin.N, -1, -2)


def _coefficients(kin, r: PrincipalResponse):
    """Ā (3×3 nested), θ and χ (dicts by pair) of the principal tangent."""
    lam, tau, dtau = kin.lam, r.tau, r.dtau
    A_bar = [[(dtau[a][b] - (tau[a] if a == b else 0.0)) / (lam[a] * lam[b]) for b in range(3)]
             for a in range(3)]
    theta, chi = {}, {}
    for (a, b), th in zip(((0, 1), (1, 2), (0, 2)), r.theta):
        theta[a, b] = theta[b, a] = th
        chi[a, b] = chi[b, a] = (th * lam[b] * lam[b] - tau[b]) / (lam[a] * lam[b])
    return A_bar, theta, chi


def plane_strain_tangent(kin, r: PrincipalResponse) -> np.ndarray:
    """Tangent ``∂P/∂F`` for plane-strain kinematics; shape (..., 3, 3, 3, 3)."""
    Ab, theta, chi = _coefficients(kin, r)
    c1, s1, c2, s2 = kin.directions()
    shape = np.shape(kin.J)
    # in-plane dyads E_ab = n_a ⊗ N_b, components (xx, xy, yx, yy)
    E11 = 0.5 * np.stack([c1 + c2, s1 - s2, s1 + s2, c2 - c1])
    E22 = 0.5 * np.stack([c2 - c1, -s1 - s2, s2 - s1, c1 + c2])
    E12 = 0.5 * np.stack([s2 - s1, c1 + c2, c1 - c2, s1 + s2])
    E21 = 0.5 * np.stack([-s1 - s2, c1 - c2, c1 + c2, s1 - s2])
    weighted = (Ab[0][0] * E11 + Ab[0][1] * E22, Ab[1][0] * E11 + Ab[1][1] * E22,
                theta[0, 1] * E12 + chi[0, 1] * E21, chi[0, 1] * E12 + theta[0, 1] * E21)
    dyads = (E11, E22, E12, E21)
    A = np.zeros(shape + (3, 3, 3, 3))
    components = ((0, 0), (0, 1), (1, 0), (1, 1))
    for p, (i, j) in enumerate(components):          # A_pq = Σ_x E_x[p] (M E)_x[q]
        for q, (k, l) in enumerate(components):
            A[..., i, j, k, l] = (dyads[0][p] * weighted[0][q] + dyads[1][p] * weighted[1][q]
                                  + dyads[2][p] * weighted[2][q] + dyads[3][p] * weighted[3][q])
    # out-of-plane couplings
    C, S = c1 * c2 - s1 * s2, s1 * c2 + c1 * s2           # cos, sin of 2φ (left directions)
    Cr, Sr = c1 * c2 + s1 * s2, s2 * c1 - c2 * s1         # cos, sin of 2ϑ (right directions)
    t13, t23 = theta[0, 2], theta[1, 2]
    ts, td = 0.5 * (t13 + t23), 0.5 * (t13 - t23)
    nn = np.stack([ts + td * C, td * S, td * S, ts - td * C])          # Σ θ_a3 n_a⊗n_a
    NN = np.stack([ts + td * Cr, -td * Sr, -td * Sr, ts - td * Cr])    # Σ θ_a3 N_a⊗N_a
    EE = chi[0, 2] * E11 + chi[1, 2] * E22                              # Σ χ_a3 E_aa
    Ez = Ab[0][2] * E11 + Ab[1][2] * E22                                # Σ Ā_a3 E_aa
    zE = Ab[2][0] * E11 + Ab[2][1] * E22                                # Σ Ā_3b E_bb
    for p, (i, j) in enumerate(((0, 0), (0, 1), (1, 0), (1, 1))):
        A[..., i, 2, j, 2] = nn[p]
        A[..., 2, i, 2, j] = NN[p]
        A[..., i, 2, 2, j] = EE[p]
        A[..., 2, j, i, 2] = EE[p]
        A[..., i, j, 2, 2] = Ez[p]
        A[..., 2, 2, i, j] = zE[p]
    A[..., 2, 2, 2, 2] = Ab[2][2]
    return A


def general_tangent(kin, r: PrincipalResponse) -> np.ndarray:
    """Tangent ``∂P/∂F`` for general kinematics: ``A = Eᵀ M E`` over the 9 dyads; (..., 3, 3, 3, 3)."""
    Ab, theta, chi = _coefficients(kin, r)
    shape = np.shape(kin.J)
    dyads = np.einsum("...ia,...jb->...abij", kin.n, kin.N).reshape(shape + (9, 9))
    M = np.zeros(shape + (9, 9))
    for a in range(3):
        for b in range(3):
            M[..., 3 * a + a, 3 * b + b] = Ab[a][b]
            if a != b:
                M[..., 3 * a + b, 3 * a + b] = theta[a, b]
                M[..., 3 * a + b, 3 * b + a] = chi[a, b]
    A = np.swapaxes(dyads, -1, -2) @ M @ dyads
    return A.reshape(shape + (3, 3, 3, 3))


def dilatational_modulus(r: PrincipalResponse) -> np.ndarray:
    """P-wave modulus ``max_a max(D_aa, D_aa − τ_a)`` in Pa (equals K + 4G/3 at small strain).

    ``D_aa − τ_a`` is the exact 1D modulus of a wave along principal direction a relative to the
    current length; in tension ``D_aa`` is larger and is taken to stay on the safe side. The result
    is clipped at 0 (a point that has lost stability in every direction, e.g. Saint Venant–Kirchhoff
    in deep compression, carries no wave; :func:`~seatfem.materials.stability.check_strain_range`
    reports such points).
    """
    m = [np.maximum(r.dtau[a][a], r.dtau[a][a] - r.tau[a]) for a in range(3)]
    return np.maximum(np.maximum(np.maximum(m[0], m[1]), m[2]), 0.0)
