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

With ``k = g`` (every preset) each arm sees the whole ``ΔS₀``, so the state keeps S₀ and the
arms only. ``moduli="long-term"`` reads the base constants as long-term moduli (the instantaneous deviator
is the base deviator divided by ``1 − Σg``, the mean by ``1 − Σk``); ``"instantaneous"`` reads
them as instantaneous.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, check_range
from seatfem.materials import blocks
from seatfem.materials.base import Material
from seatfem.materials.blocks import blockwise, component_major_zeros, fill
from seatfem.materials.hyperelastic import Hyperelastic, kinematics, stress_from_response, tangent_from_response
from seatfem.materials.principal import dilatational_modulus
from seatfem.materials.pull_back import (PLANE_COMPONENTS, from_voigt, general_pull_back,
                                         plane_pull_back, push_forward)


@dataclass(frozen=True)
class ViscoelasticState:
    """History of a Prony material point; symmetric tensors as six components in the order
    (xx, yy, zz, xy, yz, xz) of :data:`~seatfem.materials.pull_back.VOIGT`.

    Attributes
    ----------
    instantaneous : (..., 6) ``S₀``, the pulled-back instantaneous stress at the end of the last
        increment, Pa
    volumetric : (..., 6) its volumetric part ``S₀^vol = τ_m C⁻¹``, Pa; None when ``k = g`` (then
        every arm sees the whole of S₀ and the split is not needed)
    arms : tuple of n_terms arrays (..., 6), Maxwell-arm stresses ``Q_i`` (reference
        configuration), Pa; one contiguous array per term keeps the update fast
    in_plane : True when yz and xz are exactly 0 in every tensor (a history of plane-strain
        increments), so that a plane-strain increment may update the other four alone; False
        when that is not known (the update then looks at the tensors)
    """

    instantaneous: np.ndarray
    volumetric: np.ndarray | None
    arms: tuple
    in_plane: bool = False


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
    >>> round(float(m.relaxation(0.0)), 12), round(float(m.relaxation(1e3)), 12)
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
        self._last_factors = None                # (dt, (a_i, γ_i)) of the latest increment
        self._g, self._k = [float(x) for x in g], [float(x) for x in k]
        self._sum_g, self._sum_k = float(g.sum()), float(k.sum())
        self._merged = bool(np.array_equal(g, k))
        long_term = moduli == "long-term"
        #: factors from the base response to the instantaneous one
        self.instantaneous_factors = ((1.0 / (1.0 - self._sum_g), 1.0 / (1.0 - self._sum_k)) if long_term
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
        def zeros():
            return component_major_zeros(shape, (6,))        # the layout the kernels write
        return ViscoelasticState(zeros(), None if self._merged else zeros(),
                                 tuple(zeros() for _ in self.g), in_plane=True)

    def _arm_factors(self, dt: float):
        """``(a_i, γ_i)`` for the increment dt (γ → 1 as dt → 0), as Python floats; the last
        increment's are kept, since a call evaluates them once per block of points."""
        if self._last_factors is not None and self._last_factors[0] == dt:
            return self._last_factors[1]
        dt = check_range("dt", dt, 0.0)
        if dt == 0.0:
            factors = [1.0] * len(self.g), [1.0] * len(self.g)
        else:
            x = dt / self.tau
            factors = [float(v) for v in np.exp(-x)], [float(v) for v in -np.expm1(-x) / x]
        self._last_factors = (dt, factors)
        return factors

    def _in_plane(self, state) -> bool:
        """Whether the history has no out-of-plane shear (yz, xz): then a plane-strain
        increment keeps it so, and the update runs on the first PLANE_COMPONENTS alone
        (``state.in_plane`` says so without looking)."""
        if state.in_plane:
            return True
        tails = [state.instantaneous, *state.arms] + ([] if self._merged else [state.volumetric])
        return not any(np.count_nonzero(x[..., PLANE_COMPONENTS:]) for x in tails)

    def _arms(self, S0, S_vol, state, dt, with_history=False, out=None, plane=False):
        """New arm stresses (into the arrays of ``out`` if given) and the total S; with
        ``with_history`` also the part ``S_H = Σ_i (a_i Q_i − γ_i drive_i^old)`` that the current F
        does not change.

        ``plane`` (plane-strain S0 and S_vol, whose yz and xz are zero) with an in-plane history
        updates only the first PLANE_COMPONENTS (the arms' others stay 0, and S has only those);
        the last value returned says whether it did (the new history is then in-plane).
        """
        a, gamma = self._arm_factors(dt)
        plane = plane and self._in_plane(state)
        n = PLANE_COMPONENTS if plane else 6
        arms = []
        S0n, instantaneous = S0[..., :n], state.instantaneous[..., :n]
        change = S0n - instantaneous
        S = (1.0 - self._sum_g) * S0n
        if not self._merged:
            volumetric = state.volumetric[..., :n]
            change_vol = S_vol[..., :n] - volumetric
            S += (self._sum_g - self._sum_k) * S_vol[..., :n]
        history = np.zeros(S0.shape, dtype=S0.dtype) if with_history else None
        for i, (g, k) in enumerate(zip(self._g, self._k)):
            arm = np.empty_like(S0) if out is None else out[i]      # S0's component-major layout
            if n < 6:
                arm[..., n:] = 0.0
            new = np.multiply(state.arms[i][..., :n], a[i], out=arm[..., :n])
            if with_history:
                part = history[..., :n]
                part += new
                part -= (gamma[i] * g) * instantaneous
                if not self._merged:
                    part -= (gamma[i] * (k - g)) * volumetric
            new += (gamma[i] * g) * change
            if not self._merged:
                new += (gamma[i] * (k - g)) * change_vol
            S += new
            arms.append(arm)
        return tuple(arms), S, history, gamma, plane

    def _kernel(self, F, state, dt, tangent, with_modulus=False, out=None):
        """``(P, new_state)``; with ``tangent`` ``(P, A, new_state)``; with ``with_modulus``
        ``(P, new_state, M)``, M the dilatational modulus from the same principal response."""
        kin = kinematics(F)
        if state is None:
            state = self.initial_state(np.shape(kin.J))
        factors = self.instantaneous_factors
        if with_modulus:                       # unequal factors need every ∂τ_a/∂e_b
            response = self.base.wave_response(kin, full=factors[0] != factors[1], with_stress=True)
        else:
            response = self.base.response(kin, tangent=tangent)
        r0 = response.scaled(*factors)
        out_P, out_state = (None, None) if out is None else (out[0], out[2 if tangent else 1])
        if kin.plane:
            S0, S_vol = plane_pull_back(kin, r0, not self._merged, (None, None) if out is None else
                                         (out_state.instantaneous, out_state.volumetric))
        else:
            S0, S_vol = general_pull_back(kin, stress_from_response(kin, r0), r0, not self._merged)
            if out is not None:
                out_state.instantaneous[...] = S0
                if S_vol is not None:
                    out_state.volumetric[...] = S_vol
        arms, S, history, gamma, in_plane = self._arms(
            S0, S_vol, state, dt, with_history=tangent,
            out=None if out is None else out_state.arms, plane=kin.plane)
        P = push_forward(kin, S, out_P)
        new_state = ViscoelasticState(S0, S_vol, arms, in_plane)
        if with_modulus:
            M = dilatational_modulus(r0)
            if out is not None:
                out[2][...] = M
            return P, new_state, M
        if not tangent:
            return P, new_state
        f_dev = 1.0 - float(np.sum(self.g * (1.0 - np.array(gamma))))
        f_vol = 1.0 - float(np.sum(self.k * (1.0 - np.array(gamma))))
        A = tangent_from_response(kin, r0.scaled(f_dev, f_vol))
        history = from_voigt(history)
        for i in range(3):
            A[..., i, :, i, :] += history
        if out is not None:
            out[1][...] = A
        return P, A, new_state

    def first_piola_kirchhoff(self, F, state=None, dt=0.0):
        return blockwise(self._kernel, F, state, dt, False, block=blocks.STRESS_BLOCK)

    def stress_and_tangent(self, F, state=None, dt=0.0):
        return blockwise(self._kernel, F, state, dt, True, block=blocks.TANGENT_BLOCK)

    def stress_and_modulus(self, F, state=None, dt=0.0):
        return blockwise(self._kernel, F, state, dt, False, True, block=blocks.STRESS_BLOCK)

    def _modulus_kernel(self, F, state, out=None):
        factors = self.instantaneous_factors        # unequal factors need every ∂τ_a/∂e_b
        response = self.base.wave_response(kinematics(F), full=factors[0] != factors[1]).scaled(*factors)
        results = (dilatational_modulus(response),)
        return results if out is None else fill(out, results)

    def dilatational_modulus(self, F, state=None):
        return blockwise(self._modulus_kernel, F, None, block=blocks.STRESS_BLOCK)[0]
