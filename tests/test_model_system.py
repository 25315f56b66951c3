"""The Model's dof map, rigid bodies, loads and Dirichlet data, checked with a truss 'body'."""

import numpy as np
import pytest
import scipy.sparse as sp

from seatfem.errors import InputError
from seatfem.model import (Constant, Dirichlet, Harmonic, Model, NodalLoad, RigidBody, RigidDirichlet,
                           RigidLoad)


class _Mesh:
    def __init__(self, points):
        self.points = np.asarray(points, float)


class TrussBody:
    """Linear springs (in the current length) between node pairs: a stand-in Body for these tests."""

    def __init__(self, points, edges, stiffness=100.0, node_mass=1.0):
        self.X = np.asarray(points, float)
        self.edges = np.asarray(edges)
        self.k = stiffness
        self.nodes = np.unique(self.edges)
        self.m = node_mass

    def initial_state(self):
        return None

    def lumped_mass(self):
        m = np.zeros(len(self.X))
        m[self.nodes] = self.m
        return m

    def internal_force(self, u, v, dt, state):
        x = self.X + u
        a, b = self.edges.T
        d = x[b] - x[a]
        L = np.linalg.norm(d, axis=1)
        L0 = np.linalg.norm(self.X[b] - self.X[a], axis=1)
        t = (self.k * (L - L0) / L)[:, None] * d
        f = np.zeros_like(u)
        np.add.at(f, a, -t)
        np.add.at(f, b, t)
        return f, state

    def tangent(self, u, v, dt, state):
        f, _ = self.internal_force(u, v, dt, state)
        n = u.size
        K = np.zeros((n, n))
        h = 1e-7
        for j in range(n):  # central differences: fine for a handful of dofs
            du = np.zeros(n)
            du[j] = h
            fp, _ = self.internal_force(u + du.reshape(u.shape), v, dt, state)
            fm, _ = self.internal_force(u - du.reshape(u.shape), v, dt, state)
            K[:, j] = (fp - fm).ravel() / (2 * h)
        return f, sp.csr_matrix(K), None, state

    def stable_time_step(self, u, state):
        return 2.0 / np.sqrt(4 * self.k / self.m)


def square_with_rigid_triangle():
    pts = [[0, 0], [1, 0], [1, 1], [0, 1], [2, 0.5], [2.5, 0.2], [2.4, 0.9]]
    edges = [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 4], [2, 4], [4, 5], [5, 6], [6, 4], [4, 6]]
    body = TrussBody(pts, edges)
    rigid = RigidBody("tri", [4, 5, 6], point_mass_kg=2.0, point_mass_position=(2.3, 0.5),
                      rotary_inertia_kgm2=0.1)
    model = Model(_Mesh(pts), [body], rigid_bodies=[rigid],
                  dirichlet=[Dirichlet([0, 3], 0), Dirichlet([0], 1)])
    return model, body, rigid


def test_rigid_mass_properties_and_dof_count():
    model, body, rigid = square_with_rigid_triangle()
    assert model.n_dof == 2 * 4 + 3
    m = model.mass()
    assert m[8] == pytest.approx(2.0 + 3.0) and m[9] == pytest.approx(5.0)
    xc = (2.0 * np.array([2.3, 0.5]) + model.points[[4, 5, 6]].sum(axis=0)) / 5.0
    assert np.allclose(model.rigid_centre[0], xc)
    d = model.points[[4, 5, 6]] - xc
    inertia = 0.1 + 2.0 * np.sum((np.array([2.3, 0.5]) - xc) ** 2) + np.sum(d**2)
    assert m[10] == pytest.approx(inertia)
    assert model.total_mass() == pytest.approx(7.0 + 2.0)


def test_jacobian_matches_finite_differences_and_reduce_is_its_transpose():
    model, _, _ = square_with_rigid_triangle()
    rng = np.random.default_rng(0)
    q = rng.normal(scale=0.1, size=model.n_dof)
    q[10] = 0.7  # a large rotation
    G = model.dofs.jacobian(q).toarray()
    h = 1e-6
    for j in range(model.n_dof):
        dq = np.zeros(model.n_dof)
        dq[j] = h
        fd = (model.dofs.nodal(q + dq) - model.dofs.nodal(q - dq)).ravel() / (2 * h)
        assert np.allclose(G[:, j], fd, atol=1e-8)
    f = rng.normal(size=(model.points.shape[0], 2))
    assert np.allclose(model.dofs.reduce(f, q), G.T @ f.ravel())
    qdot = rng.normal(size=model.n_dof)
    assert np.allclose(model.dofs.nodal_velocity(q, qdot).ravel(), G @ qdot)


def test_rigid_motion_leaves_shape_unchanged():
    model, _, _ = square_with_rigid_triangle()
    q = np.zeros(model.n_dof)
    q[8:11] = (0.3, -0.2, 1.1)
    x = model.current_positions(q)
    X = model.points
    for a, b in [(4, 5), (5, 6), (4, 6)]:
        assert np.linalg.norm(x[a] - x[b]) == pytest.approx(np.linalg.norm(X[a] - X[b]))


def test_reduced_tangent_matches_finite_differences_of_reduced_force():
    model, _, _ = square_with_rigid_triangle()
    rng = np.random.default_rng(1)
    q = rng.normal(scale=0.05, size=model.n_dof)
    q[10] = 0.4
    state = model.initial_state()
    v = np.zeros(model.n_dof)
    _, K, _, _ = model.tangent(q, v, 0.0, state)
    h = 1e-6
    K_fd = np.empty((model.n_dof, model.n_dof))
    for j in range(model.n_dof):
        dq = np.zeros(model.n_dof)
        dq[j] = h
        fp, _ = model.internal_force(q + dq, v, 0.0, state)
        fm, _ = model.internal_force(q - dq, v, 0.0, state)
        K_fd[:, j] = (fp - fm) / (2 * h)
    assert np.allclose(K.toarray(), K_fd, rtol=1e-5, atol=1e-5 * np.abs(K_fd).max())


def test_gravity_and_loads():
    model, body, rigid = square_with_rigid_triangle()
    model = Model(model.mesh, [body], rigid_bodies=[rigid],
                  loads=[NodalLoad([1, 2], 0, 3.0, Harmonic(1.0, 1.0)), RigidLoad(rigid, 2, 5.0)])
    f = model.external_force(np.zeros(model.n_dof), 0.25)
    assert f[1::2][:4] == pytest.approx(-9.81 * np.ones(4))
    assert f[2] == pytest.approx(3.0) and f[4] == pytest.approx(3.0)
    assert f[9] == pytest.approx(-9.81 * 5.0) and f[10] == pytest.approx(5.0)
    assert f[1:8:2].sum() + f[9] == pytest.approx(-9.81 * model.total_mass())


def test_external_force_is_kept_while_the_load_values_are_unchanged():
    """Constant loads give the same read-only array back; a load that changes gives a new
    array with its new value, and the old one is left as it was."""
    model, body, rigid = square_with_rigid_triangle()
    model = Model(model.mesh, [body], rigid_bodies=[rigid],
                  loads=[NodalLoad([1, 2], 0, 3.0, Harmonic(1.0, 1.0)), RigidLoad(rigid, 2, 5.0)])
    q = np.zeros(model.n_dof)
    first = model.external_force(q, 0.25)                # sin(2π · 0.25) = 1: the peak
    again = model.external_force(q, 0.25)
    assert again is first and not first.flags.writeable
    later = model.external_force(q, 0.5)                 # sin(π) ≈ 0
    assert later is not first and later[2] == pytest.approx(0.0, abs=1e-12)
    assert first[2] == pytest.approx(3.0)
    with pytest.raises(ValueError):
        first[2] = 0.0
    steady = Model(model.mesh, [body], rigid_bodies=[rigid], loads=[RigidLoad(rigid, 2, 5.0)])
    assert steady.external_force(q, 0.1) is steady.external_force(q, 7.0)


def test_prescribed_values_rates_and_last_condition_wins():
    model, body, rigid = square_with_rigid_triangle()
    drive = Harmonic(0.003, 20.0, start_time=1.0)
    model = Model(model.mesh, [body], rigid_bodies=[rigid],
                  dirichlet=[Dirichlet([0, 1], 1), Dirichlet([1], 1, drive), RigidDirichlet(rigid, 2)])
    p = model.prescribed(1.0125)
    assert list(p.dofs) == [1, 3, 10]
    assert p.u == pytest.approx([0.0, 0.003, 0.0])
    assert p.v[1] == pytest.approx(0.003 * 2 * np.pi * 20 * np.cos(np.pi / 2), abs=1e-12)
    assert p.a[1] == pytest.approx(-0.003 * (2 * np.pi * 20) ** 2)


def test_bad_input_names_the_culprit():
    model, body, rigid = square_with_rigid_triangle()
    with pytest.raises(InputError, match="node 4 belongs to a rigid body"):
        Model(model.mesh, [body], rigid_bodies=[rigid], dirichlet=[Dirichlet([4], 0)])
    with pytest.raises(InputError, match="empty"):
        Dirichlet([], 0)
    with pytest.raises(InputError, match="component"):
        Dirichlet([1], 2)
    with pytest.raises(InputError, match="nodes is empty"):
        RigidBody("IT", [])
    massless = RigidBody("bare", [4, 5, 6])
    light = TrussBody(model.points, [[0, 1], [1, 2], [2, 3], [3, 0]], node_mass=1.0)
    with pytest.raises(InputError, match="rigid body 'bare' dof x has zero mass"):
        Model(model.mesh, [light], rigid_bodies=[massless]).mass()
    with pytest.raises(InputError, match="two rigid bodies"):
        Model(model.mesh, [body], rigid_bodies=[rigid, RigidBody("b", [6])])


def test_constant_amplitude_defaults_to_fixed():
    assert Dirichlet([1], 0).amplitude == Constant(0.0)


def test_prescribed_is_cached_but_follows_time():
    model, body, rigid = square_with_rigid_triangle()
    drive = Harmonic(0.01, 1.0)
    model = Model(model.mesh, [body], rigid_bodies=[rigid], dirichlet=[Dirichlet([1], 1, drive)])
    assert model.prescribed(0.25).u == pytest.approx([0.01])
    assert model.prescribed(0.75).u == pytest.approx([-0.01])
    empty = Model(model.mesh, [body], rigid_bodies=[rigid]).prescribed(0.0)
    assert empty.dofs.size == 0 and empty.u.size == 0


def test_rigid_slave_nodes_take_the_rigid_mass_in_the_stable_step():
    from seatfem.contact import PenaltyContact
    from seatfem.elements import Quad4
    from seatfem.materials import NeoHookean
    from seatfem.mesh import rectangle
    from seatfem.model import Body

    mesh = rectangle(0.1, 0.02, 5, 2)
    body = Body(mesh, "block", Quad4(), NeoHookean(mu=1e4, K=5e4, density=100.0))
    top = mesh.node_sets["top"]
    plate = RigidBody("plate", top, point_mass_kg=1.0)
    contact = PenaltyContact(top, mesh.side_sets["bottom"], mesh.points, thickness=1.0, penalty=1e6,
                             friction=0.0, warn_penetration=False)  # only the step estimate matters
    model = Model(mesh, [body], rigid_bodies=[plate], contacts=[contact])
    dt = model.stable_time_step(np.zeros(model.n_dof), model.initial_state())
    dt_elements = body.stable_time_step(np.zeros((mesh.n_points, 2)), body.initial_state())
    assert np.isfinite(dt) and 0.0 < dt <= dt_elements
