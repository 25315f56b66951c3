"""Bulk viscosity: a volumetric viscous pressure that damps ringing at the highest frequencies
of explicit dynamics and smears shocks over a few elements.

With the volumetric strain rate ``ε̇_vol = tr(D) = J̇/J``, element length ``L_e``, density ``ρ``
and current dilatational wave speed ``c_d``:

    p₁ = b₁ ρ c_d L_e ε̇_vol                              (linear, always)
    p₂ = ρ (b₂ L_e)² |ε̇_vol| min(0, ε̇_vol)               (quadratic, compression only)
    σ_bv = (p₁ + p₂) I   (Cauchy, in-plane and out-of-plane), P_bv = J σ_bv F⁻ᵀ

The dissipated power ``∫ σ_bv : D dv = (p₁ + p₂) ε̇_vol J dV`` is never negative. It lowers the
stable step by the damping fraction of the highest mode

    ξ = b₁ − b₂² (L_e / c_d) min(0, ε̇_vol),   Δt ← Δt (√(1 + ξ²) − ξ).

The wave speed ``c_d`` needs the material's current P-wave modulus, which costs about as much
as a stress evaluation. A body re-evaluates ``c_d`` and ``L_e`` every ``wave_speed_interval``
force calls and keeps them in its state in between (1: every call); on the calls that
re-evaluate, it asks the material for the stress and the modulus together, from one
kinematics and one principal response (:meth:`~seatfem.materials.Material.stress_and_modulus`;
at 5,012 points SAF 6060 took 732 µs for both against 651 + 425 µs for two calls, the muscle
908 against 558 + 692). That changes only how much
numerical damping the pressure applies (its scales lag the deformation by at most that many
increments, while ``ε̇_vol`` is always current); the force and its dissipated power always use
the same ``p``, so the energy balance stays exact.

>>> bv = BulkViscosity()
>>> round(float(bv.pressure(np.array(-10.0), 60.0, 5.0, 0.01)), 6)  # p1 = -1.8, p2 = -0.864
-2.664
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, check_range


@dataclass(frozen=True)
class BulkViscosity:
    """Coefficients ``b₁`` (linear, default 0.06) and ``b₂`` (quadratic, default 1.2), and the
    number of force calls between evaluations of the wave speed (default 10)."""

    linear: float = 0.06
    quadratic: float = 1.2
    wave_speed_interval: int = 10

    def __post_init__(self):
        check_range("linear", self.linear, 0.0)
        check_range("quadratic", self.quadratic, 0.0)
        n = self.wave_speed_interval
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise InputError(f"wave_speed_interval = {n!r} is not allowed: must be a whole "
                             "number >= 1")

    def scales_due(self, wave_speed, age: int) -> bool:
        """Whether a force call evaluates ``c_d`` and ``L_e`` afresh: none are kept
        (``wave_speed`` None), or the kept ones are ``wave_speed_interval`` calls old (``age``
        calls have kept them so far).

        >>> BulkViscosity(wave_speed_interval=3).scales_due(np.ones(2), 1), BulkViscosity().scales_due(None, 0)
        (False, True)
        """
        return wave_speed is None or age + 1 >= self.wave_speed_interval

    def pressure(self, rate: np.ndarray, density: float, wave_speed: np.ndarray,
                 length: np.ndarray) -> np.ndarray:
        """``p₁ + p₂`` in Pa (negative in compression); all arguments broadcast, ``(...)``."""
        return self.pressure_from(rate, *self.coefficients(density, wave_speed, length))

    def coefficients(self, density: float, wave_speed: np.ndarray, length: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """``(b₁ ρ c_d L_e, ρ (b₂ L_e)²)`` in Pa·s and Pa·s²: the factors of ``ε̇_vol`` in the
        pressure, which change only with the wave speed and the length (a body keeps them
        while it keeps those)."""
        return self.linear * density * wave_speed * length, density * (self.quadratic * length) ** 2

    @staticmethod
    def pressure_from(rate: np.ndarray, linear: np.ndarray, quadratic: np.ndarray) -> np.ndarray:
        """``p = linear · ε̇_vol + quadratic · |ε̇_vol| min(0, ε̇_vol)`` from :meth:`coefficients`."""
        quad = quadratic * np.abs(rate)
        quad *= np.minimum(rate, 0.0)
        out = linear * rate
        out += quad
        return out

    def pressure_slope(self, rate: np.ndarray, density: float, wave_speed: np.ndarray,
                       length: np.ndarray) -> np.ndarray:
        """``∂(p₁ + p₂)/∂ε̇_vol`` in Pa·s, ``(...)`` — the damping of implicit integrators."""
        quad = 2.0 * density * (self.quadratic * length) ** 2 * np.abs(np.minimum(rate, 0.0))
        return self.linear * density * wave_speed * length + quad

    def damping_fraction(self, rate: np.ndarray, wave_speed: np.ndarray,
                         length: np.ndarray) -> np.ndarray:
        """``ξ`` of the highest element mode, ``(...)``."""
        return self.linear - self.quadratic**2 * (length / wave_speed) * np.minimum(rate, 0.0)
