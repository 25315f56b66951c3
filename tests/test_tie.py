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


def test_two_pass_contact_in_a_model_transmits_the_uniform_pressure():
    """Two stacked deformable blocks (matching meshes) in two-pass contact, pressed at the top:
    the contact pressure (sum of both passes) is uniform and equals the series-spring value."""
    from seatfem.elements import Quad4
    from seatfem.integrators.static import Static
    from seatfem.materials import LinearElastic
    from seatfem.mesh import CellBlock, Mesh, rectangle
    from seatfem.model import Dirichlet, Model, Ramp
    from seatfem.model.body import Body

    E, nu, H, delta, penalty = 1e6, 0.3, 0.5, 1e-5, 1e8
    lower = rectangle(1.0, H, 4, 2, part="lower")
    upper = rectangle(1.0, H, 4, 2, origin=(0.0, H), part="upper")
    o = lower.n_points
    mesh = Mesh(np.vstack([lower.points, upper.points]),
                [lower.blocks[0], CellBlock("quad4", upper.blocks[0].cells + o, "upper")])
    contact = TwoPassContact(lower.side_sets["top"], upper.side_sets["bottom"] + o, mesh.points,
                             1.0, penalty, 0.0)
    material = LinearElastic(E, nu, 1000.0)
    left = np.concatenate([lower.node_sets["left"], upper.node_sets["left"] + o])
    model = Model(mesh, [Body(mesh, "lower", Quad4(), material),
                         Body(mesh, "upper", Quad4(), material)], contacts=[contact],
                  gravity=(0.0, 0.0), dirichlet=[
                      Dirichlet(lower.node_sets["bottom"], 1), Dirichlet(left, 0),
                      Dirichlet(upper.node_sets["top"] + o, 1, Ramp(0.0, 1.0, -delta))])
    result = Static(model, steps=1, force_atol=1e-8).solve(1.0)
    x = model.current_positions(result.q)
    first, second = contact.report(x, result.state.contacts[0])
    pressure = first.pressure + second.pressure        # both faces list nodes by increasing x
    reference = delta / (2 * H / (E / (1 - nu ** 2)) + 1 / penalty)
    np.testing.assert_allclose(pressure, reference, rtol=1e-4)
    assert 0.0 < model.stable_time_step(result.q, result.state) < np.inf
