"""Homogeneous deformation modes of a hyperelastic material, vectorised over strain samples.

The nominal strain ``ε`` sets the stretch ``λ = 1 + ε`` of the loaded direction(s); the stretches of
stress-free directions follow from a zero principal Kirchhoff stress, solved by Newton's method
in the log strain with ``∂τ_a/∂e_b``:

================ ======================= ==========================
mode             prescribed              free (zero stress)
================ ======================= ==========================
``uniaxial``     λ₁ = λ                  λ₂ = λ₃ (τ₂ = 0)
``equibiaxial``  λ₁ = λ₂ = λ             λ₃ (τ₃ = 0)
``planar``       λ₁ = λ, λ₂ = 1          λ₃ (τ₃ = 0)
``volumetric``   λ₁ = λ₂ = λ₃ = λ        —
``confined``     λ₁ = λ, λ₂ = λ₃ = 1     —
================ ======================= ==========================
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError, NumericalFailure
from seatfem.materials.hyperelastic import Hyperelastic

MODES = ("uniaxial", "equibiaxial", "planar", "volumetric", "confined")


def hyperelastic_part(material) -> Hyperelastic:
    """The hyperelastic law of ``material`` (the base of a viscoelastic one)."""
    base = getattr(material, "base", material)
    if not isinstance(base, Hyperelastic):
        raise InputError(f"material = {material!r} is not allowed: must be hyperelastic or have a hyperelastic base")
    return base


def mode_stretches(material, mode: str, strain, on_failure: str = "raise") -> np.ndarray:
    """Principal stretches of a homogeneous mode.

    Parameters
    ----------
    material : Hyperelastic (or Viscoelastic: its base, i.e. the long-term response)
    mode : one of :data:`MODES`
    strain : (n,) nominal strains ε > −1 of the loaded direction
    on_failure : "raise" (NumericalFailure) or "nan" (NaN stretches) where no stress-free
        lateral stretch exists

    Returns
    -------
    lam : (n, 3) principal stretches, loaded direction first
    """
    base = hyperelastic_part(material)
    strain = np.atleast_1d(np.asarray(strain, dtype=float))
    if not (strain > -1.0).all():
        raise InputError(f"strain = {strain.min()!r} is not allowed: must be > -1")
    if mode not in MODES:
        raise InputError(f"mode = {mode!r} is not allowed: must be one of {', '.join(MODES)}")
    lam = np.ones(strain.shape + (3,))
    stretch = 1.0 + strain
    fixed = {"uniaxial": (0,), "equibiaxial": (0, 1), "planar": (0,), "volumetric": (0, 1, 2),
             "confined": (0,)}[mode]
    lam[:, list(fixed)] = stretch[:, None]
    free = {"uniaxial": (1, 2), "equibiaxial": (2,), "planar": (2,)}.get(mode, ())
    if not free:
        return lam
    nu = base.poissons_ratio                 # small-strain guess of the free log strain
    e = -{"uniaxial": nu, "planar": nu / (1.0 - nu), "equibiaxial": 2.0 * nu / (1.0 - nu)}[mode] * np.log(stretch)
    scale = base.shear_modulus
    a = free[0]

    def residual_and_slope(e):
        lam[:, list(free)] = np.exp(e)[:, None]
        tau, _, D = base.principal_tangent(lam)
        return tau[:, a], sum(D[:, a, b] for b in free), np.abs(tau).max(axis=1) + scale

    r, slope, size = residual_and_slope(e)

    def converged():      # small residual, or a Newton correction at round-off level
        return (np.abs(r) <= 1e-12 * size) | (np.abs(r) <= 1e-15 * np.abs(slope))

    for _ in range(60):
        if converged().all():
            lam[:, list(free)] = np.exp(e)[:, None]
            return lam
        step = np.clip(-r / np.where(slope > 0.0, slope, np.abs(slope) + scale), -0.5, 0.5)
        for _ in range(12):                      # backtrack where |residual| would grow
            r_new, slope_new, size_new = residual_and_slope(e + step)
            worse = np.abs(r_new) > np.abs(r)
            if not worse.any():
                break
            step = np.where(worse, 0.5 * step, step)
        e = e + step
        r, slope, size = r_new, slope_new, size_new
    failed = ~converged()
    if on_failure == "nan":
        lam[failed] = np.nan
        return lam
    raise NumericalFailure(f"{mode} mode of {base.name}: no zero-stress lateral stretch at nominal strain "
                           f"{strain[failed][0]:.6g}")


def nominal_stress(material, mode: str, strain, on_failure: str = "raise") -> np.ndarray:
    """Nominal (first Piola–Kirchhoff) stress ``P₁ = τ₁/λ₁`` of the loaded direction, (n,) Pa.

    For ``volumetric`` it is the nominal stress of each (equal) direction.
    """
    lam = mode_stretches(material, mode, strain, on_failure)
    return hyperelastic_part(material).principal_kirchhoff(lam)[:, 0] / lam[:, 0]


def cauchy_stress(material, mode: str, strain) -> np.ndarray:
    """True (Cauchy) stress ``σ₁ = τ₁/J`` of the loaded direction, (n,) Pa."""
    lam = mode_stretches(material, mode, strain)
    return hyperelastic_part(material).principal_kirchhoff(lam)[:, 0] / lam.prod(axis=1)
