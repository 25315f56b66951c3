"""Drucker stability: where a hyperelastic law may be used.

Drucker's condition asks that a small strain increment does positive work,
``dτ : dε > 0`` for every ``dε ≠ 0`` (Kirchhoff stress τ, logarithmic strain ε). For an isotropic
material in its principal frame this splits into

* normal part: the symmetric 3×3 matrix ``D_ab = ∂τ_a/∂e_b`` is positive definite;
* shear part: ``(τ_a − τ_b)/(e_a − e_b) > 0`` for every pair, i.e. ``θ_ab > 0``.

:func:`stable_ranges` follows the uniaxial, equibiaxial and planar modes (lateral stress free) in
tension and compression, nominal strain −0.9 … +9, and returns the interval around ε = 0 where the
condition holds. :func:`check_strain_range` evaluates the same condition at the deformation
gradients of a running model and warns, naming the material and the elements, when it fails.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from seatfem.materials.hyperelastic import kinematics
from seatfem.materials.modes import hyperelastic_part, mode_stretches

#: modes examined by :func:`stable_ranges`
DRUCKER_MODES = ("uniaxial", "equibiaxial", "planar")
#: nominal strain interval examined
STRAIN_INTERVAL = (-0.9, 9.0)


class DruckerWarning(UserWarning):
    """A material point has left the Drucker-stable range of its material."""


#: margins above −ROUND_OFF·max|D| count as stable (eigenvalues carry round-off of that size)
ROUND_OFF = 1e-9


def drucker_margin(material, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(margin, scale)`` at principal stretches ``lam`` (..., 3), both (...) in Pa.

    ``margin`` is the smallest of ``eig_min(sym D)`` and the θ_ab; ``scale = max|D_ab|`` measures
    the round-off of the eigenvalues. NaN stretches (an unreachable mode state) give NaN.
    """
    _, theta, D = hyperelastic_part(material).principal_tangent(lam)
    finite = np.isfinite(D).all(axis=(-1, -2))
    D = np.where(finite[..., None, None], D, 0.0)
    normal = np.linalg.eigvalsh(0.5 * (D + np.swapaxes(D, -1, -2)))[..., 0]
    margin = np.where(finite, np.minimum(normal, theta.min(axis=-1)), np.nan)
    return margin, np.abs(D).max(axis=(-1, -2))


def is_drucker_stable(material, lam: np.ndarray) -> np.ndarray:
    """Boolean (...): Drucker's condition holds (up to round-off) at principal stretches ``lam``."""
    margin, scale = drucker_margin(material, lam)
    return margin > -ROUND_OFF * scale


@dataclass(frozen=True)
class StableRange:
    """Drucker-stable nominal strain interval of one mode.

    Attributes
    ----------
    mode : str
    lower, upper : float, nominal strain limits (the examined interval's ends if never unstable)
    lower_found, upper_found : bool, whether an instability bounds the range on that side
    """

    mode: str
    lower: float
    upper: float
    lower_found: bool
    upper_found: bool

    @property
    def stretches(self) -> tuple[float, float]:
        """``(1 + lower, 1 + upper)``."""
        return 1.0 + self.lower, 1.0 + self.upper

    def describe(self) -> str:
        low = f"{self.lower:+.4f}" if self.lower_found else f"stable down to {self.lower:+.1f}"
        high = f"{self.upper:+.4f}" if self.upper_found else f"stable up to {self.upper:+.1f}"
        return f"{self.mode}: nominal strain {low} … {high}"


def _stable(material, mode, strain):
    return is_drucker_stable(material, mode_stretches(material, mode, strain, on_failure="nan"))


def _boundary(material, mode, stable_strain, unstable_strain, tol):
    """Bisection for the stability boundary between two nominal strains."""
    a, b = stable_strain, unstable_strain
    while abs(b - a) > tol:
        m = 0.5 * (a + b)
        if _stable(material, mode, [m])[0]:
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def stable_ranges(material, samples: int = 400, tol: float = 1e-6) -> tuple[StableRange, ...]:
    """Drucker-stable nominal strain ranges for uniaxial, equibiaxial and planar modes.

    The interval −0.9 … +9 is sampled (``samples`` points each side of 0, denser near 0), the
    first unstable sample on each side is found and the boundary refined by bisection to ``tol``.
    A Viscoelastic material is judged by its base (long-term) law.
    """
    low, high = STRAIN_INTERVAL
    compression = -np.geomspace(1e-4, -low, samples)
    tension = np.geomspace(1e-4, high, samples)
    ranges = []
    for mode in DRUCKER_MODES:
        bounds = []
        for side, end in ((compression, low), (tension, high)):
            stable = _stable(material, mode, side)
            if stable.all():
                bounds.append((end, False))
                continue
            first = int(np.argmin(stable))
            inner = 0.0 if first == 0 else side[first - 1]
            bounds.append((_boundary(material, mode, inner, side[first], tol), True))
        ranges.append(StableRange(mode, bounds[0][0], bounds[1][0], bounds[0][1], bounds[1][1]))
    return tuple(ranges)


def check_strain_range(material, F: np.ndarray, where: str = "") -> np.ndarray:
    """Warn (:class:`DruckerWarning`) when points of ``F`` violate Drucker's condition.

    Parameters
    ----------
    material : Hyperelastic or Viscoelastic (judged by its base law)
    F : (n_elements, ..., 3, 3) deformation gradients
    where : str, e.g. the body name, quoted in the warning

    Returns
    -------
    unstable : (n_elements, ...) bool mask of the points that fail
    """
    kin = kinematics(F)
    lam = np.stack(np.broadcast_arrays(*kin.lam), axis=-1)
    unstable = ~is_drucker_stable(material, lam)
    if unstable.any():
        points = np.argwhere(unstable)
        elements = np.unique(points[:, 0]) if unstable.ndim else np.array([0])
        first = tuple(int(i) for i in points[0])
        shown = ", ".join(str(int(e)) for e in elements[:10]) + (" …" if len(elements) > 10 else "")
        stretches = ", ".join(f"{x:.3f}" for x in lam[first])
        warnings.warn(DruckerWarning(
            f"{material.name}{' in ' + where if where else ''}: {int(unstable.sum())} material points "
            f"outside the Drucker-stable range, in elements {shown} (first: point {first}, "
            f"principal stretches {stretches})"), stacklevel=2)
    return unstable
