"""Fit hyperfoam and polynomial constants to test data with scipy's least squares.

Data are pairs ``(nominal_strain (n,), nominal_stress (n,) Pa)`` for uniaxial and (optionally)
planar tests, and ``(J (n,), pressure (n,) Pa)`` for a volumetric test. Model curves come from
:mod:`seatfem.materials.modes` (stress-free lateral directions). The residual of each point is
relative to the largest stress of its test, so small and large stresses both count. Every fit
ends with the Drucker check of :mod:`seatfem.materials.stability`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from seatfem.errors import InputError
from seatfem.materials.hyperfoam import Hyperfoam
from seatfem.materials.modes import mode_stretches, nominal_stress
from seatfem.materials.polynomial import Polynomial
from seatfem.materials.stability import StableRange, stable_ranges


@dataclass(frozen=True)
class FitResult:
    """Outcome of a fit.

    Attributes
    ----------
    material : the fitted material
    rms_relative_error : float, root mean square of the relative residuals
    stability : Drucker-stable ranges of the fitted material
    """

    material: object
    rms_relative_error: float
    stability: tuple[StableRange, ...]


def _pressure(material, J) -> np.ndarray:
    stretch = np.cbrt(np.asarray(J, dtype=float))
    lam = mode_stretches(material, "volumetric", stretch - 1.0, "nan")
    return -material.principal_kirchhoff(lam)[:, 0] / lam.prod(axis=1)


def _residuals(make, uniaxial, planar, volumetric):
    tests = [(mode, data) for mode, data in (("uniaxial", uniaxial), ("planar", planar),
                                             ("volumetric", volumetric)) if data is not None]
    for mode, (x, y) in tests:
        if np.shape(x) != np.shape(y) or np.ndim(x) != 1:
            raise InputError(f"{mode} data of shapes {np.shape(x)}, {np.shape(y)} is not allowed: "
                             "must be two 1D arrays of equal length")

    def residuals(p):
        try:
            material = make(p)
        except InputError:
            return np.full(sum(len(x) for _, (x, _) in tests), 1e3)
        parts = []
        for mode, (x, y) in tests:
            y = np.asarray(y, dtype=float)
            model = _pressure(material, x) if mode == "volumetric" else nominal_stress(material, mode, x, "nan")
            parts.append((model - y) / np.abs(y).max())
        r = np.concatenate(parts)
        return np.where(np.isfinite(r), np.clip(r, -1e6, 1e6), 1e3)   # keep the cost finite far away

    return residuals


def _finish(make, result) -> FitResult:
    material = make(result.x)
    rms = float(np.sqrt(np.mean(result.fun**2)))
    return FitResult(material, rms, stable_ranges(material))


def fit_hyperfoam(uniaxial, order: int = 2, planar=None, volumetric=None, poisson: float = 0.0,
                  density: float = 60.0, alpha0=None) -> FitResult:
    """Fit ``mu_i, alpha_i`` of a hyperfoam of ``order`` N; all β_i = ν/(1 − 2ν) from ``poisson``
    unless volumetric data are given, in which case a common β is fitted too.

    Without ``alpha0`` (initial exponents) a few starting sets are tried and the best fit kept.

    ``mu_i = sign(alpha_i) exp(p_i)`` keeps every μ_i α_i positive during the search.
    """
    if not 1 <= order <= 6:
        raise InputError(f"order = {order!r} is not allowed: must be between 1 and 6")
    beta0 = poisson / (1.0 - 2.0 * poisson)
    fit_beta = volumetric is not None
    scale = np.abs(np.asarray(uniaxial[1], dtype=float)).max()
    if alpha0 is None:        # a few starts: exponents of one sign, and of alternating signs
        signs = (-1.0) ** np.arange(order)
        starts = [sign * np.linspace(*ends, order) for sign in (np.ones(order), signs, -signs)
                  for ends in ((2.0, 10.0), (10.0, 2.0), (20.0, 2.0), (5.0, 2.0))]
    else:
        starts = [np.asarray(alpha0, dtype=float)]

    def make(p):
        alpha = p[order:2 * order]
        beta = np.full(order, p[-1] if fit_beta else beta0)
        return Hyperfoam(np.sign(alpha) * np.exp(np.clip(p[:order], -60.0, 60.0)), alpha, beta, density)

    residuals = _residuals(make, uniaxial, planar, volumetric)
    best = None
    for alpha in starts:
        p0 = np.concatenate([np.full(order, np.log(scale / order)), alpha, [beta0] if fit_beta else []])
        with np.errstate(over="ignore", invalid="ignore"):   # trial α far from the data overflow λ^α
            result = least_squares(residuals, p0, x_scale="jac")
        if best is None or result.cost < best.cost:
            best = result
    return _finish(make, best)


def fit_polynomial(uniaxial, order: int = 2, planar=None, volumetric=None, D1: float = 0.0,
                   density: float = 1000.0) -> FitResult:
    """Fit the C_ij of a polynomial of ``order`` 1 (C10, C01) or 2 (+ C20, C11, C02).

    ``D1`` is kept unless volumetric data are given, in which case it is fitted as well
    (through ``log D1`` so that it stays positive).
    """
    if order not in (1, 2):
        raise InputError(f"order = {order!r} is not allowed: must be 1 or 2")
    names = ("C10", "C01", "C20", "C11", "C02")[: 2 if order == 1 else 5]
    fit_d = volumetric is not None
    scale = np.abs(np.asarray(uniaxial[1], dtype=float)).max()

    def make(p):
        constants = dict(zip(names, p[: len(names)] * scale))
        return Polynomial(**constants, D1=np.exp(p[-1]) if fit_d else D1, density=density)

    log_d1 = [np.log(D1 if D1 > 0 else 1.0 / scale)] if fit_d else []
    p0 = np.concatenate([[1.0, 0.1], np.zeros(len(names) - 2), log_d1])
    result = least_squares(_residuals(make, uniaxial, planar, volumetric), p0, x_scale="jac")
    return _finish(make, result)
