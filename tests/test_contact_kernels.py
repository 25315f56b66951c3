"""Contact kernel verification problems, and properties of the search and the corners."""

from dataclasses import replace

import numpy as np
import pytest

from seatfem.contact import SLIP, STICK, PenaltyContact
from seatfem.contact.friction import pair_forces
from seatfem.contact.kinematics import segment_pair, vertex_pair
from seatfem.contact.state import ContactState
from seatfem.contact.stick_transport import carried_stick_points
from seatfem.contact.surface import MasterSurface
from seatfem.verification import contact as problems
from seatfem.verification.contact import arc_scene, flat_master


@pytest.mark.parametrize("problem", problems.PROBLEMS, ids=lambda p: p.__name__)
def test_verification_problem(problem):
    record = problem()
    assert record.passed, record


def _fd(fun, q, h=1e-6):
    """Central-difference Jacobian of fun: (p, 6) -> (p, ...) along the last axis of q."""
    cols = []
    for j in range(q.shape[1]):
        qp, qm = q.copy(), q.copy()
        qp[:, j] += h
        qm[:, j] -= h
        cols.append((fun(qp) - fun(qm)) / (2 * h))
    return np.stack(cols, axis=-1)


@pytest.mark.parametrize("name", ["gap", "xi", "length"])
def test_segment_kinematics_derivatives(name):
    q = np.random.default_rng(0).normal(size=(5, 6))
    kin = segment_pair(q[:, :2], q[:, 2:4], q[:, 4:])
    value = lambda qq: getattr(segment_pair(qq[:, :2], qq[:, 2:4], qq[:, 4:]), name)  # noqa: E731
    grad = lambda qq: getattr(segment_pair(qq[:, :2], qq[:, 2:4], qq[:, 4:]),  # noqa: E731
                              "d_" + name)
    np.testing.assert_allclose(_fd(value, q), getattr(kin, "d_" + name), atol=1e-8)
    np.testing.assert_allclose(_fd(grad, q), getattr(kin, "h_" + name), atol=1e-7)


def test_pair_forces_in_closed_form_are_the_penalty_gradients():
    """f = F_N ∇g + F_T (L∇ξ + c∇L), c = −F_T/(k_T L), from segment_pair's gradients."""
    rng = np.random.default_rng(3)
    q = rng.normal(size=(7, 6))
    kin = segment_pair(q[:, :2], q[:, 2:4], q[:, 4:])
    fn, ft, k_t = rng.random(7), rng.normal(size=7), 1.0 + rng.random(7)
    c = -ft / (k_t * kin.length)
    expected = fn[:, None] * kin.d_gap + ft[:, None] * (kin.length[:, None] * kin.d_xi
                                                        + c[:, None] * kin.d_length)
    f = pair_forces(kin.normal.T, kin.tangent.T, kin.gap, kin.xi, kin.length, fn, ft, k_t)
    np.testing.assert_allclose(f, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())
    np.testing.assert_allclose(f[:, 0::2].sum(axis=1), 0.0, atol=1e-12)   # balanced
    np.testing.assert_allclose(f[:, 1::2].sum(axis=1), 0.0, atol=1e-12)


def test_vertex_kinematics_derivatives():
    q = np.random.default_rng(1).normal(size=(4, 6))
    sign, slot = np.array([1.0, -1.0, 1.0, -1.0]), np.array([1, 2, 2, 1])

    def kin(qq):
        xv = np.where(slot[:, None] == 1, qq[:, 2:4], qq[:, 4:])
        return vertex_pair(qq[:, :2], xv, sign, slot)

    _, _, d_gap, h_gap = kin(q)
    np.testing.assert_allclose(_fd(lambda qq: kin(qq)[0], q), d_gap, atol=1e-8)
    np.testing.assert_allclose(_fd(lambda qq: kin(qq)[2], q), h_gap, atol=1e-7)


def test_force_is_pure_and_state_untouched():
    contact, points = arc_scene()
    x = points.copy()
    x[contact.slave_nodes, 1] += 0.03
    s0 = contact.initial_state()
    _, s1 = contact.force(x, 0.0, s0)
    x[contact.slave_nodes, 0] += 1e-3
    kept = {name: np.copy(getattr(s1, name)) for name in ("segment", "stick_xi", "slip")}
    f_a, _ = contact.force(x, 0.0, s1)
    f_b, _, _ = contact.tangent(x, 0.0, s1)
    np.testing.assert_array_equal(f_a, f_b)
    for name, value in kept.items():
        np.testing.assert_array_equal(getattr(s1, name), value)
    assert np.all(s0.status == 0) and np.all(s0.slip == 0) and np.all(s1.segment[s1.status > 0] >= 0)


def test_reused_search_gives_the_same_forces_as_a_fresh_search():
    contact, points = arc_scene(friction=0.3)
    fresh, _ = arc_scene(friction=0.3)
    rng = np.random.default_rng(3)
    x = points.copy()
    x[contact.slave_nodes, 1] += 0.02
    s_reuse = s_fresh = contact.initial_state()
    for _ in range(60):
        x[contact.slave_nodes, 0] += 2e-3
        x += rng.normal(scale=2e-4, size=x.shape)
        fresh.search._x_at_search = None              # force a new search every call
        f1, s_reuse = contact.force(x, 0.0, s_reuse)
        f2, s_fresh = fresh.force(x, 0.0, s_fresh)
        np.testing.assert_array_equal(f1, f2)
    assert contact.search.n_searches < 30 < fresh.search.n_searches


def test_sliding_round_a_concave_vertex_has_no_force_jump():
    """A slave kept 1 mm inside a V valley, walked along the arms and round the vertex fan:
    the force keeps its size ε·1 mm·ℓ·h and turns smoothly with the contact normal."""
    points = np.array([[1.0, 1.0], [0.0, 0.0], [-1.0, 1.0], [0.0, -0.001]])
    contact = PenaltyContact([3], [[0, 1], [1, 2]], points, 1.0, 1e6, 0.0, tributary=1.0,
                             warn_penetration=False)
    depth, r = 1e-3, np.sqrt(0.5)
    left = [np.array([-u, u]) + depth * np.array([-r, -r]) for u in np.linspace(0.05, 0.0, 100)]
    fan = [depth * np.array([np.cos(a), np.sin(a)])
           for a in np.linspace(-0.75 * np.pi, -0.25 * np.pi, 100)]
    right = [np.array([u, u]) + depth * np.array([r, -r]) for u in np.linspace(0.0, 0.05, 100)]
    forces = []
    for position in left + fan + right:
        x = points.copy()
        x[3] = position
        f, _ = contact.force(x, 0.0, contact.initial_state())
        forces.append(f[3])
    forces = np.array(forces)
    np.testing.assert_allclose(np.linalg.norm(forces, axis=1), 1e6 * depth, rtol=1e-9)
    turn = np.linalg.norm(np.diff(forces, axis=0), axis=1) / (1e6 * depth)
    assert turn.max() < 0.02                   # ≤ 1° per step of the 100-step quarter turn


def test_stick_then_slip_on_a_flat_master():
    contact, points = flat_master(friction=0.5)
    x = points.copy()
    x[contact.slave_nodes, 1] -= 1e-3
    _, state = contact.force(x, 0.0, contact.initial_state())
    F_N = contact.k_normal * 1e-3
    limit = 0.5 * F_N / contact.k_tangent                      # elastic slip at the Coulomb limit
    x[contact.slave_nodes, 0] += 0.5 * limit
    f, s_stick = contact.force(x, 0.0, state)
    assert np.all(s_stick.status == STICK)
    np.testing.assert_allclose(-f[contact.slave_nodes, 0], contact.k_tangent * 0.5 * limit)
    x[contact.slave_nodes, 0] += limit
    f, s_slip = contact.force(x, 0.0, state)
    assert np.all(s_slip.status == SLIP)
    np.testing.assert_allclose(-f[contact.slave_nodes, 0], 0.5 * F_N)
    np.testing.assert_allclose(s_slip.slip, 0.5 * limit, rtol=1e-12)


def test_stick_point_is_carried_across_segments():
    """A node stuck at a shear near the limit keeps its force when it moves onto the next segment."""
    _, points = flat_master(n_master=3, n_slave=2, friction=0.5)  # two 1 m segments
    points[3:, 0] = [-0.001, 0.4]                              # slaves start at these x
    contact = PenaltyContact([3, 4], [[0, 1], [1, 2]], points, 1.0, 1e6, 0.5)
    x = points.copy()
    x[contact.slave_nodes, 1] -= 1e-2                          # elastic slip limit 5 mm
    _, state = contact.force(x, 0.0, contact.initial_state())
    x[contact.slave_nodes, 0] += 2e-3                          # node 0 crosses x = 0
    f, trial = contact.force(x, 0.0, state)
    assert trial.segment[0] != state.segment[0]
    assert np.all(trial.status == STICK)
    np.testing.assert_allclose(-f[contact.slave_nodes, 0], contact.k_tangent * 2e-3, rtol=1e-9)


def test_one_open_chain_carries_stick_points_as_the_general_route_does():
    """A single open chain skips the wrap round and the change of chain; the stick points it
    carries equal, bit for bit, those of the route for any surface."""
    surface = MasterSurface(np.array([[0, 1], [1, 2], [2, 3], [3, 4]]))
    general = MasterSurface(surface.edges)
    general.one_open_chain = False
    assert surface.one_open_chain
    rng = np.random.default_rng(5)
    lengths = 0.5 + rng.random(4)
    state = replace(ContactState.empty(6, lengths, np.concatenate([[0.0], np.cumsum(lengths)[:-1]])),
                    segment=np.array([0, 1, 2, 3, -1, 1]), stick_xi=rng.random(6))
    j, seg, xi = np.arange(6), np.array([1, 0, 3, 3, 2, 2]), rng.random(6)
    fast, slow = (carried_stick_points(s, state, j, seg, xi) for s in (surface, general))
    assert np.array_equal(fast, slow) and not np.array_equal(fast, state.stick_xi)


def test_frictionless_new_contact_tangent_has_no_stick_stiffness():
    """μ = 0 at a fresh contact: the tangent is the derivative of the frictionless force."""
    contact, points = flat_master(friction=0.0)
    x = points.copy()
    x[contact.slave_nodes, 1] -= 1e-3
    x += np.random.default_rng(5).normal(scale=1e-5, size=x.shape)
    assert problems.fd_tangent_error(contact, x, contact.initial_state()) < 1e-6


def test_damped_contact_tangent_matches_finite_differences():
    """With contact damping the tangent carries c/Δt from the backward-difference gap rate."""
    contact, points = arc_scene(friction=0.5)
    damped = PenaltyContact(contact.slave_nodes, contact.master_edges, points, 1.0, 1e6, 0.5,
                            damping=300.0)
    x = points.copy()
    x[damped.slave_nodes, 1] += 0.02
    _, before = damped.force(x, 1e-3, damped.initial_state())
    x[damped.slave_nodes] += [2e-4, 1e-3]
    assert problems.fd_tangent_error(damped, x, before, dt=1e-3) < 1e-6


def test_contact_present_at_the_start_sticks_where_it_was():
    """A node that starts on the master (gap 0) and is then pressed and dragged feels friction
    from the first call on, and the tangent is consistent with that."""
    contact, points = flat_master(friction=0.5)
    x = points.copy()
    x[contact.slave_nodes] += [1e-4, -1e-3]
    state = contact.initial_state()
    f, trial = contact.force(x, 0.0, state)
    assert np.all(trial.status == STICK)
    np.testing.assert_allclose(-f[contact.slave_nodes, 0], contact.k_tangent * 1e-4)
    assert problems.fd_tangent_error(contact, x, state) < 1e-6


def test_convex_corner_keeps_the_force_size_and_turns_by_at_most_the_corner_angle():
    """1 mm inside a convex corner (a roof of two 10° slopes), walked across the ridge: the
    nearest segment switches at the bisector, the force keeps its size and its direction turns
    by the corner angle there (node-to-segment contact has no smoothing of the normal)."""
    s10, c10 = np.sin(np.radians(10.0)), np.cos(np.radians(10.0))
    # body below the roof: walking right to left keeps it on the left
    points = np.array([[c10, -s10], [0.0, 0.0], [-c10, -s10], [0.0, -0.001]])
    contact = PenaltyContact([3], [[0, 1], [1, 2]], points, 1.0, 1e6, 0.0, tributary=1.0,
                             warn_penetration=False)
    forces = []
    edge = 0.001 * s10          # where the two 1 mm offset lines meet, on the bisector x = 0
    walk = np.concatenate([np.linspace(-0.05, -edge, 100), np.linspace(edge, 0.05, 100)])
    for u in walk:
        x = points.copy()
        # 1 mm below the slope under u, measured along its normal
        normal = np.array([np.sign(u) * s10, c10])
        x[3] = np.array([u, -abs(u) * s10 / c10]) - 0.001 * normal
        f, _ = contact.force(x, 0.0, contact.initial_state())
        forces.append(f[3])
    forces = np.array(forces)
    np.testing.assert_allclose(np.linalg.norm(forces, axis=1), 1e3, rtol=1e-9)
    angles = np.degrees(np.arctan2(forces[:, 0], forces[:, 1]))
    assert np.max(np.abs(np.diff(angles))) <= 20.0 + 1e-9


def test_elastic_energy_is_the_work_of_the_contact_force():
    """Press a row of nodes into a flat master in 50 steps, then drag it inside the stick
    range: the work done against the contact forces equals the reported elastic energy."""
    contact, points = flat_master(friction=0.5)
    x = points.copy()
    state = contact.initial_state()
    f, state = contact.force(x, 0.0, state)
    work = 0.0
    path = [np.array([0.0, -2e-5])] * 50 + [np.array([1e-5, 0.0])] * 20
    for step in path:
        x_new = x.copy()
        x_new[contact.slave_nodes] += step
        f_new, state = contact.force(x_new, 0.0, state)
        work -= 0.5 * np.sum((f + f_new) * (x_new - x))        # trapezoidal work on the nodes
        x, f = x_new, f_new
    report = contact.report(x, state)
    assert np.all(report.status == STICK)
    np.testing.assert_allclose(work, report.elastic_energy, rtol=1e-12)


def test_stick_point_is_carried_across_the_seam_of_a_closed_loop():
    """A node stuck on a closed master loop (a 12-gon, body inside) moves over the vertex where
    the loop's numbering starts again: the stick force is k_T times the arc length between the
    old and the new foot point."""
    n = 12
    angle = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)             # vertex 0 at (1, 0)
    loop = np.column_stack([np.cos(angle), np.sin(angle)])                 # counter-clockwise
    edges = np.column_stack([np.arange(n), np.roll(np.arange(n), -1)])
    # 1 cm inside, just below and just above the seam vertex; crossing the bisector of a
    # convex corner moves the foot point by 2 g tan(15°) on top of the slide, so μ = 2 keeps
    # the node in stick
    old = 0.956 * np.array([np.cos(-0.0025), np.sin(-0.0025)])             # under segment 11
    new = 0.956 * np.array([np.cos(0.0025), np.sin(0.0025)])               # under segment 0
    points = np.vstack([loop, old])
    contact = PenaltyContact([n], edges, points, 1.0, 1e6, 2.0, tributary=0.1)
    assert contact.surface.closed[0]
    state = contact.initial_state()
    assert state.segment[0] == n - 1
    x = points.copy()
    x[n] = new
    f, trial = contact.force(x, 0.0, state)
    assert trial.segment[0] == 0 and trial.status[0] == STICK

    def foot_distance_from_vertex0(p, a, b):
        t = b - a
        foot = a + np.dot(p - a, t) / np.dot(t, t) * t
        return np.linalg.norm(foot - loop[0])

    arc = (foot_distance_from_vertex0(old, loop[n - 1], loop[0])
           + foot_distance_from_vertex0(new, loop[0], loop[1]))
    np.testing.assert_allclose(abs(trial.tangential_force[0]), contact.k_tangent[0] * arc,
                               rtol=1e-12)
