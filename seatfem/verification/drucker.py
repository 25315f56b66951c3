"""The muscle's Drucker band, cross-checked against an independent incompressible calculation."""

from __future__ import annotations

import numpy as np

from seatfem.materials import Polynomial, muscle_polynomial
from seatfem.materials.stability import stable_ranges
from seatfem.verification.record import Record

def incompressible_limits(material: Polynomial, mode: str = "planar", tol: float = 1e-7) -> tuple[float, float]:
    """Drucker limits (nominal strains) of the isochoric part of a polynomial at J = 1.

    Written from the energy alone: with ``e₃ = −e₁ − e₂``, ``W(e₁, e₂)``; stability needs the
    Hessian H = ∂²W/∂e_i∂e_j positive definite and ``(τ_a − τ_b)/(e_a − e_b) > 0``, where
    ``τ_i − τ₃ = ∂W/∂e_i``. Derivatives by central differences (step 1e-4). Modes: uniaxial
    (e, −e/2, −e/2), equibiaxial (e, e, −2e), planar (e, 0, −e).
    """
    def W(e1, e2):
        b = np.exp(2 * np.array([e1, e2, -e1 - e2]))
        x, y = b.sum() - 3, b[0] * b[1] + b[1] * b[2] + b[0] * b[2] - 3
        return (material.C10 * x + material.C01 * y + material.C20 * x * x + material.C11 * x * y
                + material.C02 * y * y)

    def stable(strain):
        e = np.log1p(strain)
        e1, e2 = {"uniaxial": (e, -e / 2), "equibiaxial": (e, e), "planar": (e, 0.0)}[mode]
        h = 1e-4
        g = [(W(e1 + h, e2) - W(e1 - h, e2)) / (2 * h), (W(e1, e2 + h) - W(e1, e2 - h)) / (2 * h)]
        H11 = (W(e1 + h, e2) - 2 * W(e1, e2) + W(e1 - h, e2)) / h**2
        H22 = (W(e1, e2 + h) - 2 * W(e1, e2) + W(e1, e2 - h)) / h**2
        H12 = (W(e1 + h, e2 + h) - W(e1 + h, e2 - h) - W(e1 - h, e2 + h) + W(e1 - h, e2 - h)) / (4 * h * h)
        tau = np.array([g[0], g[1], 0.0])          # up to a common pressure
        ee = np.array([e1, e2, -e1 - e2])
        shear = all((tau[a] - tau[b]) / (ee[a] - ee[b]) > 0 for a, b in ((0, 1), (1, 2), (0, 2))
                    if abs(ee[a] - ee[b]) > 1e-12)
        return H11 > 0 and H11 * H22 - H12 * H12 > 0 and shear

    limits = []
    for outer in (-0.9, 9.0):
        grid = np.geomspace(1e-4, abs(outer), 800) * np.sign(outer)
        first = next((s for s in grid if not stable(s)), None)
        if first is None:
            limits.append(outer)
            continue
        a, b = 0.0, first
        while abs(b - a) > tol:
            a, b = ((a + b) / 2, b) if stable((a + b) / 2) else (a, (a + b) / 2)
        limits.append((a + b) / 2)
    return limits[0], limits[1]


def nearly_incompressible_muscle() -> Polynomial:
    """The muscle polynomial with D1 reduced 10⁵ times (K0/μ0 ≈ 10⁶)."""
    m = muscle_polynomial()
    return Polynomial(C10=m.C10, C01=m.C01, C20=m.C20, C11=m.C11, C02=m.C02, D1=m.D1 * 1e-5, density=1000.0)


def muscle_drucker_planar_incompressible_limit():
    """Planar Drucker limits of a nearly incompressible muscle equal the incompressible ones."""
    planar = next(r for r in stable_ranges(nearly_incompressible_muscle()) if r.mode == "planar")
    low, high = incompressible_limits(muscle_polynomial(), "planar")
    error = max(abs(planar.lower - low), abs(planar.upper - high))
    return Record("muscle_drucker_planar_incompressible_limit", planar.upper, high, 1e-3, error=error,
                  note=f"planar range {planar.lower:+.4f} … {planar.upper:+.4f} vs incompressible "
                       f"{low:+.4f} … {high:+.4f} (max abs difference of the limits)")


PROBLEMS = [muscle_drucker_planar_incompressible_limit]
