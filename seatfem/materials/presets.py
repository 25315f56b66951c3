"""The materials of the seat study, with the published constants converted to SI.

* SAF 6060 foam cushion: hyperfoam N = 2 with a two-term Prony series (k_i = g_i).
* Elastic 15000 / 20000 cushions: Hencky elasticity, E = 15 / 20 kPa, ν = 0.3, ρ = 60 kg/m³, with
  the same Prony series as SAF 6060 unless ``prony=False``.
* Buttock–thigh muscle: polynomial N = 2 with a one-term Prony series (g₁ = k₁ = 0.5, τ₁ = 0.8 s).

With a Prony series the hyperelastic constants are read as long-term moduli by default
(``moduli="long-term"``; the instantaneous response is stiffer by 1/(1 − Σg)).
"""

from __future__ import annotations

from seatfem.materials.hencky import LinearElastic
from seatfem.materials.hyperfoam import Hyperfoam
from seatfem.materials.polynomial import Polynomial
from seatfem.materials.viscoelastic import Viscoelastic

#: Prony series of the cushions: (g_i, τ_i in s)
CUSHION_PRONY = ((0.3003, 0.1997), (0.010014, 0.1002))
#: Prony series of the muscle
MUSCLE_PRONY = ((0.5,), (0.8,))


def _with_prony(base, series, prony: bool, moduli: str):
    if not prony:
        return base
    g, tau = series
    return Viscoelastic(base, g=g, tau=tau, k=g, moduli=moduli)


def saf6060_foam():
    """SAF 6060 hyperfoam alone (no Prony series)."""
    return Hyperfoam(mu=(4.81e3, 3.6e3), alpha=(19.8, 19.8), beta=(0.0145, 0.0065), density=60.0)


def saf6060(prony: bool = True, moduli: str = "long-term"):
    """SAF 6060 polyurethane foam cushion (hyperfoam + Prony)."""
    return _with_prony(saf6060_foam(), CUSHION_PRONY, prony, moduli)


def elastic(E: float, prony: bool = True, moduli: str = "long-term"):
    """Linear elastic (Hencky) cushion of Young's modulus E (Pa), ν = 0.3, ρ = 60 kg/m³."""
    return _with_prony(LinearElastic(E=E, nu=0.3, density=60.0), CUSHION_PRONY, prony, moduli)


def elastic15000(prony: bool = True, moduli: str = "long-term"):
    """Elastic 15000 cushion: E = 15 kPa."""
    return elastic(15e3, prony, moduli)


def elastic20000(prony: bool = True, moduli: str = "long-term"):
    """Elastic 20000 cushion: E = 20 kPa."""
    return elastic(20e3, prony, moduli)


def muscle_polynomial():
    """Buttock–thigh muscle polynomial alone (no Prony series)."""
    return Polynomial(C10=85.56e3, C01=-58.41e3, C20=39.0e3, C11=-23.19e3, C02=8.51e3,
                      D1=3.65273e-6, D2=0.0, density=1000.0)


def muscle(prony: bool = True, moduli: str = "long-term"):
    """Muscle: polynomial N = 2 + Prony (g₁ = k₁ = 0.5, τ₁ = 0.8 s)."""
    return _with_prony(muscle_polynomial(), MUSCLE_PRONY, prony, moduli)
