"""Compressible neo-Hookean material: the first-order polynomial.

``W = (μ/2)(Ī₁ − 3) + (K/2)(J − 1)²`` — that is :class:`Polynomial` with ``C10 = μ/2`` and
``D1 = 2/K``, so the formulas live in one place.
"""

from __future__ import annotations

from seatfem.errors import check_range
from seatfem.materials.polynomial import Polynomial


class NeoHookean(Polynomial):
    """Neo-Hookean material with shear modulus ``mu`` (Pa), bulk modulus ``K`` (Pa), ``density`` (kg/m³).

    >>> m = NeoHookean(mu=1e3, K=1e4, density=1.0)
    >>> m.shear_modulus, m.bulk_modulus
    (1000.0, 10000.0)
    """

    def __init__(self, mu: float, K: float, density: float):
        mu = check_range("mu", mu, 0.0, low_open=True)
        K = check_range("K", K, 0.0, low_open=True)
        super().__init__(C10=0.5 * mu, D1=2.0 / K, density=density)
