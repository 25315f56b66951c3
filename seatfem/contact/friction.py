"""Coulomb friction with a regularised stick: the return mapping and the pair forces.

Each pair in contact carries a *stick point*: the material point ``ξ₀`` of the master segment
where the slave node would be if it had not slipped. The elastic tangential gap and the trial
friction force are

    g_T = (ξ − ξ₀) L,        F_T^trial = −k_T g_T,

with the tangential penalty ``k_T`` in N/m. Coulomb's law ``|F_T| ≤ μ F_N`` is enforced by a
return mapping (backward Euler, exact for this 1D law):

* stick, ``|F_T^trial| ≤ μ F_N``: ``F_T = F_T^trial``, ξ₀ stays;
* slip: ``F_T = μ F_N sign(F_T^trial)``, the stick point moves to ``ξ₀ = ξ + F_T/(k_T L)`` and
  the slip increment ``Δγ = (|F_T^trial| − μF_N)/k_T`` dissipates ``|F_T| Δγ``.

The force on the pair's nodes ``q = (x_s, x_1, x_2)`` derives from the penalty potentials
``½k_N g²`` and ``½k_T g_T²``:

    f = F_N ∇g + F_T T,    T = L ∇ξ + c ∇L,    c = ξ − ξ₀ = −F_T/(k_T L),

so that it conserves linear and angular momentum exactly. Its derivative (the consistent
tangent, with ``∇F_N = −k_N ∇g``; in stick ``∇F_T = −k_T T`` and ``∇c = ∇ξ``, in slip
``∇F_T = μ sign ∇F_N`` and ``∇c = −∇F_T/(k_T L) + F_T ∇L/(k_T L²)``) is

    K = ∇g ⊗ ∇F_N + F_N ∇²g + T ⊗ ∇F_T + F_T (∇ξ ⊗ ∇L + L ∇²ξ + ∇L ⊗ ∇c + c ∇²L).

It is symmetric in stick and unsymmetric in slip, as Coulomb friction is.

Newton and the stick band. A slipping pair has no tangential stiffness of its own, so a Newton
correction from slip moves its slave node by about ``μF_N/k_e`` (``k_e`` the tangential
stiffness of the bodies behind it). With a stiff stick spring (``k_T > k_e``; the default
penalty makes the elastic slip ``μF_N/k_T = μ × penetration``, a fraction of a percent of the
element size) that step jumps clean over the stick band into slip the other way, and the
iterates of a pair that should stick cycle slip+ ↔ slip− (residual ``2μF_N``, see
:mod:`seatfem.verification.friction_newton`). :func:`pair_tangent` can therefore give a
reversed slip the secant stiffness of the clamp instead; the forces, and so the solution,
are unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.contact.kinematics import PairKinematics


@dataclass(frozen=True)
class FrictionResult:
    """Outcome of the return mapping for p pairs, all ``(p,)``."""

    tangential_force: np.ndarray   # F_T, N, along the segment's unit tangent (on the slave)
    slipping: np.ndarray           # bool
    slip_increment: np.ndarray     # Δγ, m (0 in stick)
    stick_xi: np.ndarray           # updated ξ₀
    fresh: np.ndarray              # bool: stick point set in this very call (F_T ≡ 0, no stiffness)


def return_mapping(normal_force: np.ndarray, xi: np.ndarray, stick_xi: np.ndarray,
                   length: np.ndarray, k_tangent: np.ndarray, friction: float,
                   fresh: np.ndarray | None = None) -> FrictionResult:
    """Coulomb return mapping of the trial force ``−k_T (ξ − ξ₀) L`` (all arrays ``(p,)``).

    ``fresh`` marks pairs whose stick point is placed at the current ξ in this call (a contact
    that appeared from nowhere): their force is zero whatever x is, so they add no stiffness.

    >>> r = return_mapping(np.array([10.0]), np.array([0.6]), np.array([0.5]), np.array([1.0]),
    ...                    np.array([1000.0]), 0.5)
    >>> float(r.tangential_force[0]), bool(r.slipping[0]), round(float(r.slip_increment[0]), 12)
    (-5.0, True, 0.095)
    """
    trial = -k_tangent * (xi - stick_xi) * length
    limit = friction * normal_force
    magnitude = np.abs(trial)
    slipping = magnitude >= limit          # so that μ = 0 is frictionless from the start
    if np.count_nonzero(slipping):
        force = np.where(slipping, np.sign(trial) * limit, trial)
        slip_increment = np.where(slipping, (magnitude - limit) / k_tangent, 0.0)
    else:                                  # all stick: the trial force stands
        force, slip_increment = trial, np.zeros(trial.shape)
    new_stick = xi + force / (k_tangent * length)
    fresh = np.zeros(xi.shape, dtype=bool) if fresh is None else np.asarray(fresh, dtype=bool)
    return FrictionResult(force, slipping, slip_increment, new_stick, fresh)


def pair_forces(normal: np.ndarray, unit_tangent: np.ndarray, gap: np.ndarray, xi: np.ndarray,
                length: np.ndarray, normal_force: np.ndarray, tangential_force: np.ndarray,
                k_tangent: np.ndarray) -> np.ndarray:
    """Force on the pair's nodes ``f = F_N ∇g + F_T (L∇ξ + c∇L)``, shape ``(p, 6)``.

    ``normal`` and ``unit_tangent`` are the segments' ``n``, ``t̂`` ``(2, p)``; ``gap``, ``xi``,
    ``length`` the pairs' ``g``, ``ξ``, ``L``; the forces and ``k_tangent`` ``(p,)``. With the
    gradients of :mod:`~seatfem.contact.kinematics` (``w = d − 2ξt = g n − ξLt̂``) the sum is,
    on the slave node and the segment's second end,

        f_s = F_N n + F_T t̂,        f_2 = (F_T g/L − F_N ξ) n + F_T (c − ξ) t̂,

    and ``f_1 = −f_s − f_2`` (the pair's forces balance).

    >>> n, t = np.array([[0.0], [-1.0]]), np.array([[1.0], [0.0]])
    >>> pair_forces(n, t, np.array([-0.1]), np.array([0.25]), np.array([1.0]), np.array([2.0]),
    ...             np.array([0.0]), np.array([1.0]))[0] + 0.0    # F_N shared as 1 − ξ, ξ
    array([ 0. , -2. ,  0. ,  1.5,  0. ,  0.5])
    """
    c_minus_xi = -(tangential_force / (k_tangent * length)) - xi     # c − ξ
    p = gap.shape[0]
    along = np.empty((2, 2, p))                    # (f_s, f_2) × (along n, along t̂)
    along[0, 0], along[0, 1] = normal_force, tangential_force
    np.multiply(tangential_force / length, gap, out=along[1, 0])
    along[1, 0] -= normal_force * xi
    np.multiply(tangential_force, c_minus_xi, out=along[1, 1])
    f = np.empty((3, 2, p))                        # nodes (s, 1, 2) × (x, y)
    ends = f[::2]                                  # (f_s, f_2)
    np.multiply(along[:, :1], normal, out=ends)
    ends += along[:, 1:] * unit_tangent
    np.add(f[0], f[2], out=f[1])
    np.negative(f[1], out=f[1])
    return f.reshape(6, p).T


def pair_tangent(kin: PairKinematics, normal_force: np.ndarray, k_normal: np.ndarray,
                 result: FrictionResult, k_tangent: np.ndarray, friction: float,
                 slip_secant: np.ndarray | bool = False) -> np.ndarray:
    """Tangent ``∂f/∂q`` of :func:`pair_forces`, shape ``(p, 6, 6)``.

    Consistent, except for slipping pairs flagged in ``slip_secant`` (bool or ``(p,)``): there
    the friction force keeps, besides ``μ sign ∇F_N``, the *secant* stiffness of the Coulomb
    clamp ``ρ ∇F_T^trial`` with ``ρ = μF_N/|F_T^trial|`` ∈ (0, 1] (1 on the cone, so the
    matrix is continuous across stick/slip). See :func:`reversed_slip`.
    """
    outer = lambda a, b: a[:, :, None] * b[:, None, :]  # noqa: E731  (p,6)x(p,6) -> (p,6,6)
    L, F_T = kin.length, result.tangential_force
    c = -F_T / (k_tangent * L)
    T = L[:, None] * kin.d_xi + c[:, None] * kin.d_length
    d_normal = -k_normal[:, None] * kin.d_gap
    slip = result.slipping[:, None]
    d_slip = (friction * np.sign(F_T))[:, None] * d_normal
    secant = result.slipping & np.asarray(slip_secant, dtype=bool)
    if np.any(secant):
        # trial force and its derivative with the stick point of the increment's start
        trial = F_T + np.sign(F_T) * k_tangent * result.slip_increment
        safe = np.where(trial != 0.0, trial, 1.0)
        c_trial = -trial / (k_tangent * L)
        d_trial = -k_tangent[:, None] * (L[:, None] * kin.d_xi + c_trial[:, None] * kin.d_length)
        rho = np.where(secant, F_T / safe, 0.0)
        d_slip = d_slip + rho[:, None] * d_trial
    d_tangential = np.where(slip, d_slip, -k_tangent[:, None] * T)
    d_tangential[result.fresh & ~result.slipping] = 0.0
    d_c = np.where(slip, -d_tangential / (k_tangent * L)[:, None]
                   + (F_T / (k_tangent * L ** 2))[:, None] * kin.d_length, kin.d_xi)
    geometric = (outer(kin.d_xi, kin.d_length) + L[:, None, None] * kin.h_xi
                 + outer(kin.d_length, d_c) + c[:, None, None] * kin.h_length)
    return (outer(kin.d_gap, d_normal) + normal_force[:, None, None] * kin.h_gap
            + outer(T, d_tangential) + F_T[:, None, None] * geometric)


def reversed_slip(start_force: np.ndarray, tangential_force: np.ndarray) -> np.ndarray:
    """Pairs whose friction force points against the one they had at the increment's start (p,).

    Why it matters to Newton: a slipping pair has no tangential stiffness of its own
    (``∇F_T = μ sign ∇F_N``), so a Newton correction from slip moves the slave node as if it
    were free, by about ``μF_N/k_e`` (``k_e`` the tangential stiffness of the bodies behind
    it). When the stick spring is stiffer than that, ``k_T > k_e``, the step jumps over the
    whole stick band ``2μF_N/k_T`` into slip the other way, and from there back: the
    iterates of a pair that should stick cycle slip+ ↔ slip−. A reversed pair is one such
    jump; giving it the secant tangent of :func:`pair_tangent` lands the next correction
    inside the stick band.

    >>> reversed_slip(np.array([2.0, -1.0, 0.0]), np.array([-0.5, -0.5, 0.3])).tolist()
    [True, False, False]
    """
    return np.sign(start_force) * np.sign(tangential_force) < 0.0
