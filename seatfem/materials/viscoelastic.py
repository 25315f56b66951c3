"""Finite-strain Prony-series viscoelasticity on top of any isotropic hyperelastic material.

Relaxation function ``g_R(t) = 1 − Σ_i g_i (1 − exp(−t/τ_i))`` on the deviatoric Kirchhoff stress
and, with ``k_i``, ``k_R(t)`` of the same form on the pressure (Simo 1987). The instantaneous
(elastic) response τ₀ of the base material is split into its deviator and its mean, pulled back
to the reference configuration (``S₀ = F⁻¹ τ₀ F⁻ᵀ``, which makes the history immune to rigid
rotations) and fed to one Maxwell arm per term. Over an increment Δt, with ``a_i = exp(−Δt/τ_i)``
and ``γ_i = (τ_i/Δt)(1 − a_i)`` (exact for a stress that varies linearly over the increment):

``Q_i ← a_i Q_i + γ_i (g_i ΔS₀^dev + k_i ΔS₀^vol)``

``S = (1 − Σg_i) S₀^dev + (1 − Σk_i) S₀^vol + Σ_i Q_i``,   ``P = F S``.

Since ``S = f_d S₀^dev + f_v S₀^vol + S_H`` with ``f_d = 1 − Σ g_i (1 − γ_i)`` (likewise f_v) and a
history part ``S_H`` fixed during the increment, the algorithmic tangent is the tangent of the
base response with its deviator scaled by ``f_d`` and its mean by ``f_v``, plus ``δ_ik S_H,JL``.

``moduli="long-term"`` reads the base constants as long-term moduli (the instantaneous deviator
is the base deviator divided by ``1 − Σg``, the mean by ``1 − Σk``); ``"instantaneous"`` reads
them as instantaneous.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, check_range
from seatfem.materials.base import Material
from seatfem.materials.hyperelastic import Hyperelastic, kinematics, stress_from_response, tangent_from_response
from seatfem.materials.principal import PrincipalResponse, dilatational_modulus


@dataclass(frozen=True)
class ViscoelasticState:
    """History of a Prony material point.

    Attributes
    ----------
    deviatoric : (..., 3, 3) ``S₀^dev`` at the end of the last increment, Pa
    volumetric : (..., 3, 3) ``S₀^vol`` at the end of the last increment, Pa
    arms : (..., n_terms, 3, 3) Maxwell-arm stresses ``Q_i`` (reference configuration), Pa
    """

    deviatoric: np.ndarray
    volumetric: np.ndarray
    arms: np.ndarray


def _pull_back(kin, P: np.ndarray, mean) -> tuple[np.ndarray, np.ndarray]:
    """``(S₀^dev, S₀^vol)`` from the instantaneous P and mean Kirchhoff stress τ_m (...)."""
    if not kin.plane:
        Finv = np.linalg.inv(kin.F)
        S = Finv @ P
        S = 0.5 * (S + np.swapaxes(S, -1, -2))
        S_vol = mean[..., None, None] * (Finv @ np.swapaxes(Finv, -1, -2))
        return S - S_vol, S_vol
    inv_J = 1.0 / kin.J
    i00, i01, i10, i11 = kin.d * inv_J, -kin.b * inv_J, -kin.c * inv_J, kin.a * inv_J
    S = np.zeros(P.shape)
    S_vol = np.zeros(P.shape)
    S[..., 0, 0] = i00 * P[..., 0, 0] + i01 * P[..., 1, 0]
    S[..., 1, 1] = i10 * P[..., 0, 1] + i11 * P[..., 1, 1]
    S[..., 0, 1] = S[..., 1, 0] = 0.5 * (i00 * P[..., 0, 1] + i01 * P[..., 1, 1]
                                         + i10 * P[..., 0, 0] + i11 * P[..., 1, 0])
    S[..., 2, 2] = P[..., 2, 2]
    S_vol[..., 0, 0] = mean * (i00 * i00 + i01 * i01)
    S_vol[..., 1, 1] = mean * (i10 * i10 + i11 * i11)
    S_vol[..., 0, 1] = S_vol[..., 1, 0] = mean * (i00 * i10 + i01 * i11)
    S_vol[..., 2, 2] = mean
    return S - S_vol, S_vol


class Viscoelastic(Material):
    """Prony series ``(g, tau[, k])`` on a hyperelastic ``base``.

    Parameters
    ----------
    base : Hyperelastic
    g : sequence of float, deviatoric relaxation moduli ratios, g_i ≥ 0, Σg < 1
    tau : sequence of float, relaxation times τ_i > 0 in s
    k : sequence of float or None, volumetric ratios (None: the pressure does not relax)
    moduli : "long-term" or "instantaneous", how to read the base constants

    >>> from seatfem.materials.hencky import LinearElastic
    >>> m = Viscoelastic(LinearElastic(15e3, 0.3, 60.0), g=[0.3003, 0.1997], tau=[0.010014, 0.1002])
    >>> round(m.relaxation(0.0), 12), round(m.relaxation(1e3), 12)
    (1.0, 0.5)
    """

    def __init__(self, base: Hyperelastic, g, tau, k=None, moduli: str = "long-term"):
        if not isinstance(base, Hyperelastic):
            raise InputError(f"base = {base!r} is not allowed: must be a hyperelastic material")
        super().__init__(base.density)
        g = np.atleast_1d(np.asarray(g, dtype=float))
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        k = np.zeros_like(g) if k is None else np.atleast_1d(np.asarray(k, dtype=float))
        if not (len(g) == len(tau) == len(k)) or len(g) == 0:
            raise InputError(f"g, tau, k have lengths {len(g)}, {len(tau)}, {len(k)}: they must be equal and ≥ 1")
        for i in range(len(g)):
            check_range(f"g[{i}]", g[i], 0.0)
            check_range(f"k[{i}]", k[i], 0.0)
            check_range(f"tau[{i}]", tau[i], 0.0, low_open=True)
        check_range("sum(g)", g.sum(), 0.0, 1.0, high_open=True)
        check_range("sum(k)", k.sum(), 0.0, 1.0, high_open=True)
        if moduli not in ("long-term", "instantaneous"):
            raise InputError(f"moduli = {moduli!r} is not allowed: must be 'long-term' or 'instantaneous'")
        self.base, self.g, self.tau, self.k, self.moduli = base, g, tau, k, moduli
        long_term = moduli == "long-term"
        #: factors from the base response to the instantaneous one
        self.instantaneous_factors = ((1.0 / (1.0 - g.sum()), 1.0 / (1.0 - k.sum())) if long_term
                                      else (1.0, 1.0))

    @property
    def name(self) -> str:
        return f"Viscoelastic({self.base.name})"

    # --- small-strain and linear-viscoelastic facts ------------------------------------------
    @property
    def shear_modulus(self) -> float:
        return self.base.shear_modulus * self.instantaneous_factors[0]

    @property
    def bulk_modulus(self) -> float:
        return self.base.bulk_modulus * self.instantaneous_factors[1]

    def relaxation(self, t):
        """Deviatoric relaxation function ``g_R(t) = 1 − Σ g_i (1 − e^(−t/τ_i))`` (t in s)."""
        t = np.asarray(t, dtype=float)[..., None]
        return 1.0 - np.sum(self.g * (1.0 - np.exp(-t / self.tau)), axis=-1)

    def complex_modulus_ratio(self, omega):
        """``G*(ω)/G₀ = 1 − Σ g_i/(1 + iωτ_i)`` for angular frequency ω in rad/s."""
        omega = np.asarray(omega, dtype=float)[..., None]
        return 1.0 - np.sum(self.g / (1.0 + 1j * omega * self.tau), axis=-1)

    # --- the Material interface ------------------------------------------------------------
    def initial_state(self, shape):
        shape = tuple(shape)
        zeros = np.zeros(shape + (3, 3))
        return ViscoelasticState(zeros, zeros.copy(), np.zeros(shape + (len(self.g), 3, 3)))

    def _arm_factors(self, dt: float):
        """``(a_i, γ_i)`` for the increment dt (γ → 1 as dt → 0)."""
        dt = check_range("dt", dt, 0.0)
        if dt == 0.0:
            return np.ones_like(self.tau), np.ones_like(self.tau)
        x = dt / self.tau
        return np.exp(-x), -np.expm1(-x) / x

    def _update(self, F, state, dt, tangent):
        kin = kinematics(F)
        if state is None:
            state = self.initial_state(np.shape(kin.J))
        r0 = self.base.response(kin, tangent=tangent).scaled(*self.instantaneous_factors)
        mean = (r0.tau[0] + r0.tau[1] + r0.tau[2]) / 3.0
        S_dev, S_vol = _pull_back(kin, stress_from_response(kin, r0), mean)
        a, gamma = self._arm_factors(dt)
        history = np.zeros(S_dev.shape)
        arms = np.empty(state.arms.shape)
        for i in range(len(self.g)):
            drive = self.g[i] * state.deviatoric + self.k[i] * state.volumetric
            history += a[i] * state.arms[..., i, :, :] - gamma[i] * drive
            arms[..., i, :, :] = (a[i] * state.arms[..., i, :, :]
                                  + gamma[i] * (self.g[i] * (S_dev - state.deviatoric)
                                                + self.k[i] * (S_vol - state.volumetric)))
        f_dev = 1.0 - np.sum(self.g * (1.0 - gamma))
        f_vol = 1.0 - np.sum(self.k * (1.0 - gamma))
        r = r0.scaled(f_dev, f_vol)
        P = stress_from_response(kin, r) + F @ history
        return kin, r, P, history, ViscoelasticState(S_dev, S_vol, arms)

    def first_piola_kirchhoff(self, F, state=None, dt=0.0):
        _, _, P, _, new_state = self._update(F, state, dt, tangent=False)
        return P, new_state

    def stress_and_tangent(self, F, state=None, dt=0.0):
        kin, r, P, history, new_state = self._update(F, state, dt, tangent=True)
        A = tangent_from_response(kin, r)
        for i in range(3):
            A[..., i, :, i, :] += history
        return P, A, new_state

    def dilatational_modulus(self, F, state=None):
        kin = kinematics(F)
        return dilatational_modulus(self.base.response(kin, tangent=True).scaled(*self.instantaneous_factors))

    def instantaneous_response(self, kin) -> PrincipalResponse:
        """Instantaneous principal response (base response with the moduli factors applied)."""
        return self.base.response(kin).scaled(*self.instantaneous_factors)
