"""Verification of the materials against closed-form solutions and linear viscoelastic theory.

Each function takes no argument and returns a :class:`~seatfem.verification.record.Record`.
References are written here independently of the material code: tensor forms of the Cauchy
stress (eigen-decomposition or invariants of b), finite differences of stress and energy, the
small-strain constants of the study's materials. The Prony series and the muscle's Drucker band
have modules of their own (:mod:`~seatfem.verification.prony`, :mod:`~seatfem.verification.drucker`).
"""

from __future__ import annotations

import numpy as np

from seatfem.materials import (Hyperfoam, LinearElastic, NeoHookean, Polynomial, SaintVenantKirchhoff,
                               Viscoelastic, elastic15000, elastic20000, muscle, muscle_polynomial, saf6060)
from seatfem.materials import driver
from seatfem.materials.modes import mode_stretches, nominal_stress
from seatfem.verification.record import Record

# ---------------------------------------------------------------------------------------------
# test deformations


def _rotation(angle: float, axis) -> np.ndarray:
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def sample_deformations(seed: int = 0) -> np.ndarray:
    """(n, 3, 3): random 3D and plane-strain F, F = I, pure dilatation, equal stretches."""
    rng = np.random.default_rng(seed)
    general = np.eye(3) + 0.25 * rng.standard_normal((6, 3, 3))
    general = general[np.linalg.det(general) > 0.2]
    plane = np.tile(np.eye(3), (6, 1, 1))
    plane[:, :2, :2] += 0.25 * rng.standard_normal((6, 2, 2))
    plane = plane[np.linalg.det(plane) > 0.2]
    R = _rotation(0.7, (0, 0, 1))
    special = [np.eye(3), 0.7 * np.eye(3), 1.3 * np.eye(3), np.diag([0.8, 0.8, 1.0]),
               R @ np.diag([0.6, 0.6, 1.0]), np.diag([1.2, 1.2, 0.9]), R @ np.diag([0.5, 0.5, 1.0]) @ R.T,
               _rotation(0.4, (1, 2, 3)) @ np.diag([0.7, 1.1, 1.1])]
    return np.concatenate([general, plane, np.array(special)])


def _spectral(F):
    """``(β, n, J)`` of ``b = F Fᵀ``: eigenvalues (n, 3), eigenvectors (n, 3, 3), det F (n,)."""
    beta, n = np.linalg.eigh(F @ np.swapaxes(F, -1, -2))
    return beta, n, np.linalg.det(F)


def _from_principal(values, n):
    return (n * values[..., None, :]) @ np.swapaxes(n, -1, -2)


# ---------------------------------------------------------------------------------------------
# independent Cauchy stress formulas


def _sigma_hyperfoam(m: Hyperfoam, F):
    beta, n, J = _spectral(F)
    lam = np.sqrt(beta)
    s = sum(2 * mu / a * (lam**a - J[:, None] ** (-a * b)) for mu, a, b in zip(m.mu, m.alpha, m.beta))
    return _from_principal(s / J[:, None], n)


def _sigma_hencky(m: LinearElastic, F):
    beta, n, J = _spectral(F)
    log_v = _from_principal(0.5 * np.log(beta), n)
    tr = np.trace(log_v, axis1=1, axis2=2)
    return (m.lame * tr[:, None, None] * np.eye(3) + 2 * m.G * log_v) / J[:, None, None]


def _sigma_svk(m: SaintVenantKirchhoff, F):
    E = 0.5 * (np.swapaxes(F, 1, 2) @ F - np.eye(3))
    S = m.lame * np.trace(E, axis1=1, axis2=2)[:, None, None] * np.eye(3) + 2 * m.G * E
    return F @ S @ np.swapaxes(F, 1, 2) / np.linalg.det(F)[:, None, None]


def _sigma_polynomial(m: Polynomial, F):
    J = np.linalg.det(F)
    bb = J[:, None, None] ** (-2 / 3) * (F @ np.swapaxes(F, 1, 2))
    I1 = np.trace(bb, axis1=1, axis2=2)
    bb2 = bb @ bb
    I2 = 0.5 * (I1**2 - np.trace(bb2, axis1=1, axis2=2))
    x, y = I1 - 3, I2 - 3
    W1 = m.C10 + 2 * m.C20 * x + m.C11 * y
    W2 = m.C01 + m.C11 * x + 2 * m.C02 * y
    T = (W1 + I1 * W2)[:, None, None] * bb - W2[:, None, None] * bb2
    dev = T - np.trace(T, axis1=1, axis2=2)[:, None, None] / 3 * np.eye(3)
    dU = sum(2 * i * (J - 1) ** (2 * i - 1) / D for i, D in ((1, m.D1), (2, m.D2)) if D > 0)
    return 2 / J[:, None, None] * dev + dU[:, None, None] * np.eye(3)


def _closed_form(name, material, reference):
    F = sample_deformations()
    sigma = material.cauchy_stress(F)
    ref = reference(material, F)
    scale = np.maximum(np.abs(ref).max(axis=(1, 2)), material.shear_modulus)
    error = float((np.abs(sigma - ref).max(axis=(1, 2)) / scale).max())
    return Record(f"closed_form_stress_{name}", error, 0.0, 1e-10, error=error,
                  note=f"max relative |σ − σ_ref| of {type(material).__name__} on random F, F = I, "
                       "dilatation and equal stretches; σ_ref from the tensor formula")


def closed_form_stress_hyperfoam():
    return _closed_form("hyperfoam", saf6060(prony=False), _sigma_hyperfoam)


def closed_form_stress_polynomial():
    return _closed_form("polynomial", muscle_polynomial(), _sigma_polynomial)


def closed_form_stress_neohookean():
    return _closed_form("neohookean", NeoHookean(mu=1e3, K=2e4, density=1.0), _sigma_polynomial)


def closed_form_stress_hencky():
    return _closed_form("hencky", LinearElastic(E=20e3, nu=0.3, density=60.0), _sigma_hencky)


def closed_form_stress_svk():
    return _closed_form("svk", SaintVenantKirchhoff(E=20e3, nu=0.3, density=60.0), _sigma_svk)


# ---------------------------------------------------------------------------------------------
# derivatives: tangent and energy


def _hyperelastic_models():
    return [saf6060(prony=False), Hyperfoam([5e3, -1e3], [12.0, -3.0], [0.0, 0.2], 60.0), muscle_polynomial(),
            NeoHookean(1e3, 2e4, 1.0), LinearElastic(20e3, 0.3, 60.0), SaintVenantKirchhoff(20e3, 0.3, 60.0)]


def _all_models():
    return _hyperelastic_models() + [
        saf6060(), muscle(), elastic15000(),
        Viscoelastic(LinearElastic(20e3, 0.3, 60.0), [0.3, 0.2], [0.01, 0.1], k=[0.1, 0.0])]


def _fd_tangent(material, F, state, dt, h=1e-6):
    A = np.zeros(F.shape + (3, 3))
    for k in range(3):
        for L in range(3):
            dF = np.zeros((3, 3))
            dF[k, L] = h
            plus, _ = material.first_piola_kirchhoff(F + dF, state, dt)
            minus, _ = material.first_piola_kirchhoff(F - dF, state, dt)
            A[..., k, L] = (plus - minus) / (2 * h)
    return A


def tangent_matches_finite_difference():
    """Max relative error of ``∂P/∂F`` against central differences, all models, with state and dt."""
    F = sample_deformations()
    error = 0.0
    for m in _all_models():
        state = m.initial_state(F.shape[:1])
        if state is not None:        # give the viscoelastic models some history first
            _, state = m.first_piola_kirchhoff(sample_deformations(seed=3)[: F.shape[0]], state, 0.004)
        _, A, _ = m.stress_and_tangent(F, state, 0.002)
        fd = _fd_tangent(m, F, state, 0.002)
        error = max(error, float((np.abs(A - fd).max(axis=(1, 2, 3, 4)) / np.abs(A).max(axis=(1, 2, 3, 4))).max()))
    return Record("tangent_matches_finite_difference", error, 0.0, 1e-6, error=error,
                  note="max over models and points of |A − A_fd|/max|A|; central differences, h = 1e-6")


def stress_is_energy_derivative():
    """Max relative error of P against central differences of the strain energy W(F)."""
    F = sample_deformations()
    error, h = 0.0, 1e-6
    for m in _hyperelastic_models():
        P, _ = m.first_piola_kirchhoff(F)
        fd = np.zeros_like(P)
        for k in range(3):
            for L in range(3):
                dF = np.zeros((3, 3))
                dF[k, L] = h
                fd[:, k, L] = (m.strain_energy(F + dF) - m.strain_energy(F - dF)) / (2 * h)
        scale = np.maximum(np.abs(P).max(axis=(1, 2)), m.shear_modulus)
        error = max(error, float((np.abs(P - fd).max(axis=(1, 2)) / scale).max()))
    return Record("stress_is_energy_derivative", error, 0.0, 1e-6, error=error,
                  note="P = ∂W/∂F for the hyperelastic models (β = 0 included), central differences h = 1e-6")


# ---------------------------------------------------------------------------------------------
# small-strain constants (DESIGN values of the study)

_SAF_MU, _SAF_ALPHA, _SAF_BETA = (4.81e3, 3.6e3), (19.8, 19.8), (0.0145, 0.0065)
_SAF_G = sum(_SAF_MU)
_SAF_K = sum(2 * m * (1 / 3 + b) for m, b in zip(_SAF_MU, _SAF_BETA))


def _E_nu(K, G):
    return 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))


_REFERENCE = {  # preset: (μ0, K0, E0, ν0), long-term constants as published
    "saf6060": (_SAF_G, _SAF_K) + _E_nu(_SAF_K, _SAF_G),
    "muscle": (54.3e3, 547.5e3) + _E_nu(547.5e3, 54.3e3),
    "elastic15000": (15e3 / 2.6, 15e3 / 1.2, 15e3, 0.3),
    "elastic20000": (20e3 / 2.6, 20e3 / 1.2, 20e3, 0.3),
}
_PRESETS = {"saf6060": saf6060, "muscle": muscle, "elastic15000": elastic15000, "elastic20000": elastic20000}


def measured_small_strain_constants(material) -> tuple[float, float, float, float]:
    """``(μ0, K0, E0, ν0)`` measured on ``material``: tangent at F = I for μ0 and K0, a ±1e-6
    uniaxial test with free lateral faces for E0 and ν0."""
    _, A, _ = material.stress_and_tangent(np.eye(3))
    mu0, K0 = A[0, 1, 0, 1], (A[0, 0, 0, 0] + 2 * A[0, 0, 1, 1]) / 3
    eps = 1e-6
    T = nominal_stress(material, "uniaxial", [eps, -eps])
    lam = mode_stretches(material, "uniaxial", [eps, -eps])
    E0 = (T[0] - T[1]) / (2 * eps)
    nu0 = -(lam[0, 1] - lam[1, 1]) / (2 * eps)
    return float(mu0), float(K0), float(E0), float(nu0)


def _small_strain(preset: str, which: int):
    names = ("shear_modulus", "bulk_modulus", "youngs_modulus", "poissons_ratio")
    material = _PRESETS[preset](prony=False)
    computed = measured_small_strain_constants(material)[which]
    reference = _REFERENCE[preset][which]
    tol = 1e-4 if preset == "muscle" else 1e-6   # the muscle's K0 = 547.5 kPa is quoted rounded
    return Record(f"{preset}_small_strain_{names[which]}", computed, reference, tol,
                  unit="" if which == 3 else "Pa",
                  note=f"{names[which]} of the {preset} law measured at small strain vs the study's constants")


def _make_small_strain(preset, which):
    def problem():
        return _small_strain(preset, which)
    problem.__name__ = f"{preset}_small_strain_{('mu0', 'K0', 'E0', 'nu0')[which]}"
    problem.__doc__ = f"Small-strain constant {('μ0', 'K0', 'E0', 'ν0')[which]} of {preset}."
    return problem


SMALL_STRAIN_PROBLEMS = [_make_small_strain(p, w) for p in _PRESETS for w in range(4)]


def instantaneous_shear_modulus_saf6060():
    """With long-term constants the instantaneous shear modulus is μ0/(1 − Σg)."""
    _, A, _ = saf6060().stress_and_tangent(np.eye(3), None, 0.0)
    return Record("instantaneous_shear_modulus_saf6060", A[0, 1, 0, 1], _SAF_G / (1 - 0.5), 1e-10,
                  unit="Pa", note="tangent at F = I, dt = 0 vs μ0/(1 − Σg), Σg = 0.5")


def hyperfoam_uniaxial_closed_form():
    """With equal β_i = ν/(1 − 2ν) a hyperfoam in uniaxial stress has lateral stretch λ^(−ν) and
    nominal stress ``T = Σ (2μ_i/α_i)(λ^α_i − λ^(−α_i ν))/λ`` (every term of τ₂ vanishes by itself).
    Computed with the material-point driver (Newton on P₂₂ = P₃₃ = 0 with the tangent)."""
    nu = 0.2
    foam = Hyperfoam([4.81e3, 3.6e3], [19.8, 2.0], [nu / (1 - 2 * nu)] * 2, 60.0)
    lam = np.array([0.2, 0.4, 0.7, 1.0, 1.3, 1.8])
    h = driver.uniaxial(foam, lam)
    T = sum(2 * m / a * (lam**a - lam ** (-a * nu)) / lam for m, a in zip(foam.mu, foam.alpha))
    error = max(float(np.abs(h.F[:, 1, 1] - lam ** (-nu)).max()),
                float((np.abs(h.P[:, 0, 0] - T) / np.maximum(np.abs(T), foam.shear_modulus)).max()))
    return Record("hyperfoam_uniaxial_closed_form", error, 0.0, 1e-9, error=error,
                  note="lateral stretch vs λ^(−ν) and nominal stress vs the closed form, λ = 0.2 … 1.8")


# ---------------------------------------------------------------------------------------------
# objectivity


def objectivity():
    """``σ(QF) = Q σ(F) Qᵀ`` for all models; viscoelastic ones along a history with rotating Q(t)."""
    F_steps = [sample_deformations(seed) for seed in (5, 6, 7)]
    n = min(len(F) for F in F_steps)
    error = 0.0
    for m in _all_models():
        state, rotated_state = m.initial_state((n,)), m.initial_state((n,))
        for step, F in enumerate(F_steps):
            F = F[:n]
            Q = _rotation(0.3 + 0.5 * step, (1.0, -2.0, 0.5 + step))
            P, state = m.first_piola_kirchhoff(F, state, 0.01)
            P_rot, rotated_state = m.first_piola_kirchhoff(Q @ F, rotated_state, 0.01)
            sigma = P @ np.swapaxes(F, 1, 2) / np.linalg.det(F)[:, None, None]
            sigma_rot = P_rot @ np.swapaxes(Q @ F, 1, 2) / np.linalg.det(F)[:, None, None]
            diff = np.abs(sigma_rot - Q @ sigma @ Q.T).max(axis=(1, 2))
            scale = np.maximum(np.abs(sigma).max(axis=(1, 2)), m.shear_modulus)
            error = max(error, float((diff / scale).max()))
    return Record("objectivity", error, 0.0, 1e-10, error=error,
                  note="max relative |σ(QF) − Qσ(F)Qᵀ| over models, points and a 3-step history with Q(t)")


PROBLEMS = [closed_form_stress_hyperfoam, closed_form_stress_polynomial, closed_form_stress_neohookean,
            closed_form_stress_hencky, closed_form_stress_svk, tangent_matches_finite_difference,
            stress_is_energy_derivative, hyperfoam_uniaxial_closed_form, *SMALL_STRAIN_PROBLEMS, instantaneous_shear_modulus_saf6060,
            objectivity]
