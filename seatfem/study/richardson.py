"""Richardson extrapolation over three refinements, with the observed order and the GCI.

A quantity computed with a discretisation of size ``h`` behaves, once ``h`` is small enough
(the *asymptotic range*), as

.. math::  \\varphi(h) = \\varphi_0 + C\\,h^p .

Three values ``φ1, φ2, φ3`` at sizes ``h1 < h2 < h3`` (fine to coarse) fix the three unknowns.
With ``ε21 = φ2 − φ1`` and ``ε32 = φ3 − φ2``, the order ``p`` solves

.. math::  \\frac{\\varepsilon_{32}}{\\varepsilon_{21}}
           = \\frac{h_3^p - h_2^p}{h_2^p - h_1^p},

whose right side grows monotonically with ``p`` (any refinement ratios; for a constant ratio
``r`` it is ``r^p``). Then ``φ0 = φ1 − ε21 h1^p / (h2^p − h1^p)`` and the *grid convergence
index* of the fine value (Roache; Celik et al. 2008, J. Fluids Eng. 130, 078001) is

.. math::  \\mathrm{GCI} = F_s \\frac{|\\varepsilon_{21}/\\varphi_1|}{(h_2/h_1)^p - 1},
           \\quad F_s = 1.25 .

When the differences change sign (oscillatory), do not shrink fast enough for a positive
order (``p ≤ 0``), or give an order outside a credible band (default 0.5 ≤ p ≤ 4: a lower order
extrapolates far beyond the data, a higher one is three nearly equal values read as
convergence; either says the sizes are not yet in the asymptotic range), there is no
extrapolation: the finest value is kept and its uncertainty is the fine pair's difference
with the same safety factor,
``F_s |ε21/φ1|``; the relative spread of all three values is kept beside it (``spread``), as
the coarsest value of a non-asymptotic sequence may be far off.

>>> r = richardson((0.01, 0.02, 0.04), (1.0 + 0.01**2, 1.0 + 0.02**2, 1.0 + 0.04**2))
>>> round(r.order, 6), round(r.extrapolated, 9), r.behaviour
(2.0, 1.0, 'monotone')
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.optimize import brentq

from seatfem.errors import InputError

#: Safety factor of the GCI for three-grid studies.
SAFETY_FACTOR = 1.25
#: Orders searched for, |p| ≤ this.
MAX_ORDER = 20.0
#: Observed orders trusted for an extrapolation.
CREDIBLE_ORDERS = (0.5, 4.0)


@dataclass(frozen=True)
class Richardson:
    """The result of :func:`richardson`.

    Attributes
    ----------
    sizes, values : tuple of 3 floats
        Fine to coarse.
    order : float
        Observed order ``p`` (NaN when oscillatory, a pair is equal or no order is found).
    extrapolated : float
        ``φ0`` (the finest value when there is no extrapolation).
    uncertainty : float
        Relative uncertainty of ``extrapolated``: the GCI of the fine value, or
        ``F_s |ε21/φ1|`` when there is no extrapolation.
    behaviour : {"monotone", "oscillatory", "a pair equal", "order beyond the search range",
                 "not converging", "not asymptotic", "constant"}
        ``"monotone"`` only when extrapolated.
    spread : float
        ``max |φ_i − φ1| / |φ1|``.
    """

    sizes: tuple[float, float, float]
    values: tuple[float, float, float]
    order: float
    extrapolated: float
    uncertainty: float
    behaviour: str
    spread: float = 0.0

    def relative_error(self, value: float) -> float:
        """``|value − φ0| / |φ0|``."""
        return abs(value - self.extrapolated) / abs(self.extrapolated)

    def as_dict(self) -> dict:
        return {"sizes": list(self.sizes), "values": list(self.values), "order": self.order,
                "extrapolated": self.extrapolated, "uncertainty": self.uncertainty,
                "behaviour": self.behaviour, "spread": self.spread}


def _ratio(p: float, h1: float, h2: float, h3: float) -> float:
    """``(h3^p − h2^p)/(h2^p − h1^p)``; its limit ``ln(h3/h2)/ln(h2/h1)`` at p = 0."""
    if abs(p) < 1e-12:
        return math.log(h3 / h2) / math.log(h2 / h1)
    return (h3 ** p - h2 ** p) / (h2 ** p - h1 ** p)


def observed_order(sizes, values) -> float:
    """The ``p`` of the module docstring for ``ε32/ε21 > 0`` (may be ≤ 0), else NaN."""
    (h1, h2, h3), (f1, f2, f3) = sizes, values
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0.0 or e32 == 0.0 or e32 / e21 <= 0.0:
        return math.nan
    target = math.log(e32 / e21)
    g = lambda p: math.log(_ratio(p, h1, h2, h3)) - target  # noqa: E731
    if g(-MAX_ORDER) > 0.0 or g(MAX_ORDER) < 0.0:
        return math.nan
    return float(brentq(g, -MAX_ORDER, MAX_ORDER, xtol=1e-12))


def richardson(sizes, values, safety: float = SAFETY_FACTOR,
               orders: tuple[float, float] = CREDIBLE_ORDERS) -> Richardson:
    """Extrapolate three values to ``h → 0`` (see the module docstring).

    Parameters
    ----------
    sizes : sequence of 3 floats
        Discretisation sizes (any order; they are sorted fine to coarse with their values).
    values : sequence of 3 floats
        The quantity at those sizes (the finest non-zero).
    safety : float
        ``F_s`` of the GCI.
    orders : (float, float)
        Observed orders trusted for an extrapolation (outside: ``"not asymptotic"``).

    Returns
    -------
    Richardson
    """
    if len(sizes) != 3:
        raise InputError(f"sizes = {list(sizes)!r} is not allowed: must be three sizes")
    if len(values) != 3 or not all(math.isfinite(float(v)) for v in values):
        raise InputError(f"values = {list(values)!r} is not allowed: must be three finite "
                         "values, one per size")
    pairs = sorted(zip((float(h) for h in sizes), (float(v) for v in values)))
    (h1, h2, h3), (f1, f2, f3) = zip(*pairs)
    if not 0.0 < h1 < h2 < h3:
        raise InputError(f"sizes = {list(sizes)!r} is not allowed: must be three distinct "
                         "sizes > 0")
    if f1 == 0.0:
        raise InputError("values = ... is not allowed: the finest value must be non-zero")
    sizes, values = (h1, h2, h3), (f1, f2, f3)
    spread = max(abs(f - f1) for f in values) / abs(f1)
    if f1 == f2 == f3:
        return Richardson(sizes, values, math.nan, f1, 0.0, "constant")
    e21 = f2 - f1
    p = observed_order(sizes, values)
    if math.isnan(p) or not orders[0] <= p <= orders[1]:
        e32 = f3 - f2
        if not math.isnan(p):
            behaviour = "not converging" if p <= 0.0 else "not asymptotic"
        elif e21 == 0.0 or e32 == 0.0:
            behaviour = "a pair equal"            # no order from ε32/ε21
        elif e32 / e21 < 0.0:
            behaviour = "oscillatory"
        else:
            behaviour = "order beyond the search range"
        return Richardson(sizes, values, p, f1, safety * abs(e21 / f1), behaviour, spread)
    extrapolated = f1 - e21 * h1 ** p / (h2 ** p - h1 ** p)
    gci = safety * abs(e21 / f1) / ((h2 / h1) ** p - 1.0)
    return Richardson(sizes, values, p, extrapolated, gci, "monotone", spread)
