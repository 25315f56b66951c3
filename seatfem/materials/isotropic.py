"""Isotropic elastic constants from Young's modulus and Poisson's ratio, shared by the
linear-elastic laws (Hencky and Saint Venant–Kirchhoff)."""

from __future__ import annotations

from seatfem.errors import check_range
from seatfem.materials.hyperelastic import Hyperelastic


def lame_constants(E: float, nu: float) -> tuple[float, float]:
    """Return ``(λ, G)`` = ``(Eν/((1 + ν)(1 − 2ν)), E/(2(1 + ν)))`` in Pa, after checking E and ν."""
    E = check_range("E", E, 0.0, low_open=True)
    nu = check_range("nu", nu, -1.0, 0.5, low_open=True, high_open=True)
    return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))


class IsotropicElastic(Hyperelastic):
    """Base of the laws given by ``E`` (Pa, > 0), ``nu`` (in (−1, 0.5)) and ``density`` (kg/m³).

    Holds the Lamé constants ``lame`` (λ) and ``G``; the small-strain shear and bulk moduli are
    ``G`` and ``λ + 2G/3``.
    """

    def __init__(self, E: float, nu: float, density: float):
        super().__init__(density)
        self.lame, self.G = lame_constants(E, nu)
        self.E, self.nu = float(E), float(nu)

    @property
    def shear_modulus(self) -> float:
        return self.G

    @property
    def bulk_modulus(self) -> float:
        return self.lame + 2.0 * self.G / 3.0
