"""Penalty tie: rigid motions are free, the tangent is exact, a pulled tie carries the load."""

import numpy as np

from seatfem.contact.tie import PenaltyTie
from seatfem.contact.two_pass import TwoPassContact
from seatfem.verification.contact import fd_tangent_error


def _tie():
    master = np.column_stack([np.linspace(1.0, -1.0, 6), 0.05 * np.sin(np.linspace(0, 3, 6))])
    slave = np.column_stack([np.linspace(-0.8, 0.8, 5), np.full(5, -0.01)])
    points = np.vstack([master, slave])
    edges = np.column_stack([np.arange(5), np.arange(1, 6)])
    return PenaltyTie(np.arange(6, 11), edges, points, 1.0, 1e6), points


def test_rigid_motion_gives_no_tie_force():
    tie, points = _tie()
    c, s = np.cos(0.7), np.sin(0.7)
    x = points @ np.array([[c, -s], [s, c]]).T + [0.3, -2.0]
    f, _ = tie.force(x, 0.0)
    assert np.abs(f).max() < 1e-8 * 1e6


def test_tie_tangent_matches_finite_differences_and_forces_balance():
    tie, points = _tie()
    x = points + np.random.default_rng(0).normal(scale=1e-3, size=points.shape)
    assert fd_tangent_error(tie, x, None) < 1e-6
    f, _ = tie.force(x, 0.0)
    assert np.abs(f.sum(axis=0)).max() < 1e-9 * np.abs(f).max()


def test_pulled_tie_transmits_k_times_separation():
    tie, points = _tie()
    x = points.copy()
    x[tie.slave_nodes, 1] -= 1e-4
    f, _ = tie.force(x, 0.0)
    np.testing.assert_allclose(f[tie.slave_nodes, 1], tie.k_tie * 1e-4, rtol=1e-10)
    assert abs(tie.report(x)["max_separation"] - 1e-4) < 1e-15


def test_two_pass_contact_of_two_flat_faces_gives_the_single_pass_pressure():
    """Two coincident flat faces pressed 1 mm into each other: each pass carries half of ε g."""
    n = 11
    lower = np.column_stack([np.linspace(1, -1, n), np.zeros(n)])              # body below
    upper = np.column_stack([np.linspace(-1, 1, n) + 0.01, np.zeros(n)])       # body above
    points = np.vstack([lower, upper])
    edges_lower = np.column_stack([np.arange(n - 1), np.arange(1, n)])
    edges_upper = np.column_stack([np.arange(n, 2 * n - 1), np.arange(n + 1, 2 * n)])
    contact = TwoPassContact(edges_lower, edges_upper, points, 1.0, 1e6, 0.0)
    x = points.copy()
    x[n:, 1] -= 1e-3
    f, state = contact.force(x, 0.0, contact.initial_state())
    # interior of the upper face: each node's share is ε g ℓ (half from each pass)
    interior = np.arange(n + 2, 2 * n - 2)
    np.testing.assert_allclose(f[interior, 1], 1e6 * 1e-3 * 0.2, rtol=1e-9)
    assert abs(f[:, 1].sum()) < 1e-9
