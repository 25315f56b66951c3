"""Penalty choice and the explicit step it costs."""

import numpy as np
import scipy.linalg

from seatfem.contact import default_penalty, penalty_time_step
from seatfem.materials import saf6060
from seatfem.verification.contact import flat_master


def test_default_penalty_from_the_foam_under_the_cushion_top():
    foam = saf6060()
    F = np.broadcast_to(np.eye(3), (4, 3, 3))
    M = foam.dilatational_modulus(F, foam.initial_state((4,)))
    h = np.array([5e-3, 5e-3, 4e-3, 5e-3])
    eps = default_penalty(M, h, scale=10.0)
    np.testing.assert_allclose(eps, 10.0 * np.max(M / h))
    assert eps == default_penalty(M, h, scale=1.0) * 10.0


def test_penalty_time_step_is_exact_for_two_masses_on_a_spring():
    """Slave and master masses joined by the penalty spring alone: ω² = k(1/m_s + 1/m_m)."""
    k, m_s, m_m = 2.0e5, 1.5e-3, 4.0e-2
    K = k * np.array([[1.0, -1.0], [-1.0, 1.0]])
    omega = np.sqrt(scipy.linalg.eigh(K, np.diag([m_s, m_m]), eigvals_only=True).max())
    dt = penalty_time_step(np.inf, [k], [m_s], m_m)         # no element limit
    np.testing.assert_allclose(dt, 2.0 / omega, rtol=1e-12)


def test_stiffer_penalty_costs_time_step():
    contact, _ = flat_master()
    steps = []
    for scale in (1.0, 10.0, 100.0):
        k = contact.nodal_stiffness() * scale
        steps.append(penalty_time_step(1e-4, k, np.full(k.size, 0.01)))
    assert steps[0] > steps[1] > steps[2]
    assert steps[0] <= 1e-4
