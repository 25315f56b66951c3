"""Choosing the penalty, and the explicit time step it costs.

A penalty spring ``k = ε ℓ h`` on a slave node raises the highest frequency of the mesh. For a
slave node of mass ``m_s`` pressed against a master node of mass ``m_m`` the two-mass spring adds
``k (1/m_s + 1/m_m)`` to ω², so that the central-difference limit becomes

    ω² ≈ ω_e² + k (1/m_s + 1/m_m),      Δt = 2/ω,

with ``ω_e = 2/Δt_e`` of the elements. A rigid master (``m_m = ∞``) drops its term. The penalty
itself is taken from the stiffness of the element under each slave node, ``ε = s M/h_e``
(M = K + 4G/3 the dilatational modulus, ``h_e`` the element size normal to the surface): with
``s = 1`` the contact spring is as stiff as the element, ``s = 10`` keeps the penetration near a
tenth of the element's own compression, at a cost in time step that :func:`penalty_time_step`
shows.
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError, check_range


def default_penalty(dilatational_modulus, element_size, scale: float = 10.0) -> float:
    """Penalty ε in Pa/m from the elements under the slave nodes: ``scale · max(M / h)``.

    Parameters
    ----------
    dilatational_modulus : float or (k,) array
        Current ``K_t + 4/3 G_t`` of the element under each slave node, Pa.
    element_size : float or (k,) array
        Size of that element normal to the surface, m.
    scale : float
        Factor s > 0 (default 10).

    >>> default_penalty(17.0e3, 5.0e-3, scale=10.0)
    34000000.0
    """
    s = check_range("scale", scale, 0.0, low_open=True)
    M = np.atleast_1d(np.asarray(dilatational_modulus, dtype=float))
    h = np.atleast_1d(np.asarray(element_size, dtype=float))
    if np.any(~np.isfinite(M)) or np.any(M <= 0):
        raise InputError(f"dilatational_modulus = {M.min()!r} is not allowed: must be > 0")
    if np.any(~np.isfinite(h)) or np.any(h <= 0):
        raise InputError(f"element_size = {h.min()!r} is not allowed: must be > 0")
    return float(s * np.max(M / h))


def penalty_time_step(element_time_step: float, nodal_stiffness, slave_mass,
                      master_mass=np.inf) -> float:
    """Stable central-difference step with the penalty springs, ``2/√(ω_e² + max k(1/m_s+1/m_m))``.

    Parameters
    ----------
    element_time_step : float
        Stable step of the elements alone, Δt_e = 2/ω_e, s.
    nodal_stiffness : (k,) N/m, the contact's :meth:`nodal_stiffness`.
    slave_mass : (k,) kg, lumped mass of each slave node.
    master_mass : float or (k,) kg, mass of the master node(s) it pushes against (``inf`` for a
        rigid or much heavier master).

    >>> round(penalty_time_step(1.0e-3, [1.0e4], [1.0]), 7)   # ω² = 4e6 + 1e4
    0.0009988
    """
    dt_e = check_range("element_time_step", element_time_step, 0.0, low_open=True)
    k = np.asarray(nodal_stiffness, dtype=float)
    m_s = np.asarray(slave_mass, dtype=float)
    if np.any(m_s <= 0):
        raise InputError(f"slave_mass = {m_s.min()!r} is not allowed: must be > 0")
    inv_master = 1.0 / np.asarray(master_mass, dtype=float)
    omega2 = (2.0 / dt_e) ** 2 + float(np.max(k * (1.0 / m_s + inv_master), initial=0.0))
    return float(2.0 / np.sqrt(omega2))


def critical_damping(penalty: float, areal_mass: float, ratio: float = 1.0) -> float:
    """Contact damping c (Pa·s/m) that gives damping ``ratio`` ζ to a node on its penalty spring.

    A slave node of mass ``m = ρ_A ℓ h`` on the spring ``k = ε ℓ h`` is critically damped by
    ``c ℓ h = 2√(k m)``, i.e. ``c = 2 ζ √(ε ρ_A)`` per unit contact area, independent of ℓ h.

    Parameters
    ----------
    penalty : ε, Pa/m.  areal_mass : ρ_A, kg/m² (the slave node's lumped mass per tributary
    area ℓ h).  ratio : ζ ≥ 0.

    >>> critical_damping(1.0e6, 1.0, ratio=0.5)
    1000.0
    """
    eps = check_range("penalty", penalty, 0.0, low_open=True)
    rho = check_range("areal_mass", areal_mass, 0.0, low_open=True)
    zeta = check_range("ratio", ratio, 0.0)
    return float(2.0 * zeta * np.sqrt(eps * rho))
