"""Material-point driver: a homogeneous deformation history in, a stress history out.

It calls a material exactly as an element does (F, state, dt → P, new state), one point at a time,
so it works for models with memory. Stress-free directions are found with Newton's method on the
material's own tangent at every increment.

>>> from seatfem.materials import saf6060
>>> history = confined(saf6060(), stretch=[1.0, 0.9, 0.5], times=[0.0, 1.0, 2.0])
>>> history.cauchy[:, 1, 1].round(1)
array([    0. ,  -887.9, -2050.3])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, NumericalFailure


@dataclass(frozen=True)
class History:
    """Stress history of one homogeneously deformed material point.

    Attributes
    ----------
    times : (n,) s
    F : (n, 3, 3) deformation gradients
    P : (n, 3, 3) first Piola–Kirchhoff stress, Pa
    cauchy : (n, 3, 3) Cauchy stress, Pa
    """

    times: np.ndarray
    F: np.ndarray
    P: np.ndarray
    cauchy: np.ndarray

    @property
    def pressure(self) -> np.ndarray:
        """(n,) pressure ``−tr σ / 3``, Pa (positive in compression)."""
        return -np.trace(self.cauchy, axis1=1, axis2=2) / 3.0


def _times(times, n: int) -> np.ndarray:
    t = np.arange(n, dtype=float) if times is None else np.asarray(times, dtype=float)
    if t.shape != (n,) or (np.diff(t) < 0.0).any():
        raise InputError(f"times of shape {t.shape} is not allowed: must be ({n},) and non-decreasing")
    return t


def run(material, F_history, times=None, free=(), *, tol: float = 1e-10) -> History:
    """Follow a deformation history; the diagonal entries listed in ``free`` are found so that the
    matching diagonal P vanishes.

    Parameters
    ----------
    material : Material
    F_history : (n, 3, 3) deformation gradients (the ``free`` diagonal entries are initial guesses
        for the first step; later steps start from the previous solution)
    times : (n,) s, default 0, 1, 2, …
    free : tuple of groups of diagonal indices; each group shares one unknown stretch whose
        P component (of the first index) must vanish, e.g. ``((1, 2),)`` for uniaxial tension
    """
    F_history = np.array(F_history, dtype=float)
    n = F_history.shape[0]
    t = _times(times, n)
    state = material.initial_state(())
    P_out, F_out = np.empty((n, 3, 3)), np.empty((n, 3, 3))
    guess = {group: 1.0 for group in free}
    for step in range(n):
        F = F_history[step].copy()
        dt = t[step] - t[step - 1] if step else 0.0
        for group in free:
            F[group, group] = guess[group]
        if not free:
            P, new_state = material.first_piola_kirchhoff(F, state, dt)
        for _ in range(50 if free else 0):
            P, A, new_state = material.stress_and_tangent(F, state, dt)
            residual = np.array([P[g[0], g[0]] for g in free])
            scale = np.abs(P).max() + material.shear_modulus
            if (np.abs(residual) <= tol * scale).all():
                break
            J = np.array([[sum(A[g[0], g[0], k, k] for k in h) for h in free] for g in free])
            delta = np.linalg.solve(J, -residual)
            for group, d in zip(free, delta):
                value = F[group[0], group[0]]
                F[group, group] = value + np.clip(d, -0.5 * value, 0.5 * value)
        else:
            if free:
                raise NumericalFailure("stress-free direction not found", time=float(t[step]), step=step)
        for group in free:
            guess[group] = F[group[0], group[0]]
        state = new_state
        P_out[step], F_out[step] = P, F
    cauchy = P_out @ np.swapaxes(F_out, 1, 2) / np.linalg.det(F_out)[:, None, None]
    return History(t, F_out, P_out, cauchy)


def _diagonal(stretches) -> np.ndarray:
    stretches = np.asarray(stretches, dtype=float)
    F = np.zeros((stretches.shape[0], 3, 3))
    F[:, [0, 1, 2], [0, 1, 2]] = stretches
    return F


def _stretch(stretch) -> np.ndarray:
    s = np.atleast_1d(np.asarray(stretch, dtype=float))
    if not (s > 0.0).all():
        raise InputError(f"stretch = {s.min()!r} is not allowed: must be > 0")
    return s


def uniaxial(material, stretch, times=None) -> History:
    """Uniaxial stress along x: λ₁ prescribed, λ₂ = λ₃ free with P₂₂ = P₃₃ = 0."""
    s = _stretch(stretch)
    return run(material, _diagonal(np.stack([s, np.ones_like(s), np.ones_like(s)], axis=1)), times,
               free=((1, 2),))


def planar(material, stretch, times=None) -> History:
    """Planar tension (pure shear) along x: λ₂ = 1, λ₃ free with P₃₃ = 0."""
    s = _stretch(stretch)
    return run(material, _diagonal(np.stack([s, np.ones_like(s), np.ones_like(s)], axis=1)), times,
               free=((2,),))


def volumetric(material, stretch, times=None) -> History:
    """Pure dilatation F = λ I (J = λ³)."""
    s = _stretch(stretch)
    return run(material, _diagonal(np.stack([s, s, s], axis=1)), times)


def confined(material, stretch, times=None) -> History:
    """Confined (uniaxial-strain) compression along y, the cushion's thickness: F = diag(1, λ, 1)."""
    s = _stretch(stretch)
    return run(material, _diagonal(np.stack([np.ones_like(s), s, np.ones_like(s)], axis=1)), times)


def simple_shear(material, shear, times=None) -> History:
    """Simple shear F = I + γ e_x ⊗ e_y."""
    g = np.atleast_1d(np.asarray(shear, dtype=float))
    F = np.tile(np.eye(3), (g.shape[0], 1, 1))
    F[:, 0, 1] = g
    return run(material, F, times)


def step_relaxation(material, F_step, times, rise_time: float = 1e-9) -> History:
    """Apply ``F_step`` (3, 3) over ``rise_time`` s at t = 0 and hold it; history at ``times`` (> 0)."""
    t = np.concatenate([[0.0, rise_time], rise_time + np.asarray(times, dtype=float)])
    F = np.concatenate([np.eye(3)[None], np.tile(np.asarray(F_step, dtype=float), (t.shape[0] - 1, 1, 1))])
    h = run(material, F, t)
    return History(h.times[2:] - rise_time, h.F[2:], h.P[2:], h.cauchy[2:])


def complex_modulus(material, frequency: float, amplitude: float = 1e-5, steps_per_cycle: int = 200):
    """Storage and loss shear moduli ``(G′, G″)`` in Pa from a harmonic simple shear at ``frequency`` Hz.

    The shear ``γ(t) = γ₀ sin ωt`` runs until the transient of the longest relaxation time has died
    out (``exp(−t/τ_max) < 1e-9``); over the last cycle ``σ_xy = γ₀ (G′ sin ωt + G″ cos ωt)`` is
    projected on sin and cos.
    """
    tau_max = float(np.max(getattr(material, "tau", [0.0])))
    cycles = int(np.ceil(21.0 * tau_max * frequency)) + 1
    n = cycles * steps_per_cycle
    t = np.linspace(0.0, cycles / frequency, n + 1)
    omega = 2.0 * np.pi * frequency
    h = simple_shear(material, amplitude * np.sin(omega * t), t)
    last = slice(n - steps_per_cycle, n)              # one full period, periodic samples
    s, c, stress = np.sin(omega * t[last]), np.cos(omega * t[last]), h.cauchy[last, 0, 1]
    return 2.0 * np.mean(stress * s) / amplitude, 2.0 * np.mean(stress * c) / amplitude


def frequency_sweep(material, frequencies, amplitude: float = 1e-5, steps_per_cycle: int = 100):
    """Storage and loss shear moduli over ``frequencies`` (Hz): two (n,) arrays in Pa.

    Each frequency is a separate harmonic run of :func:`complex_modulus`.
    """
    moduli = np.array([complex_modulus(material, f, amplitude, steps_per_cycle)
                       for f in np.atleast_1d(frequencies)])
    return moduli[:, 0], moduli[:, 1]
