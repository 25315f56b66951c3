"""Bodies that share one force path: each body's forces and trial state are those of its own
path, bit for bit where the bodies share no node; groups form only where the paths match."""

from dataclasses import fields

import numpy as np
import pytest

from seatfem.elements import Quad4, Quad4R
from seatfem.errors import NumericalFailure
from seatfem.materials import muscle, saf6060
from seatfem.mesh import rectangle
from seatfem.model import Model
from seatfem.model.body import Body
from seatfem.model.bulk_viscosity import BulkViscosity
from seatfem.model.joined_bodies import join_bodies
from seatfem.verification.precision import muscle_on_cushion


def layered(dtype=np.float64):
    return muscle_on_cushion(0.2, (0.04, 0.03), (8, 3, 2), dtype)


def motion(model, k):
    """A smooth displacement and velocity of every point (squeeze, shear), call ``k``."""
    x, y = model.points.T
    u = np.column_stack([0.002 * k * np.sin(20 * y), -0.01 * k * y + 0.001 * np.cos(15 * x)])
    v = np.column_stack([0.05 * np.cos(10 * y + k), -0.3 * y - 0.02 * k * x])
    return u, v


def assert_states_equal(a, b, exact=True, eps=np.finfo(np.float64).eps):
    """Arrays bit for bit; the energies (sums of positive terms over the elements, which the
    joined path adds over views of its arrays, in another order) to 16 roundings ``eps``."""
    for field in fields(a):
        x, y = getattr(a, field.name), getattr(b, field.name)
        if field.name == "material":
            for arr_x, arr_y in zip(*(np.concatenate([s.instantaneous[None], *(a[None] for a in s.arms)])
                                      for s in (x, y))):
                np.testing.assert_array_equal(arr_x, arr_y)
        elif isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y)
        elif exact and field.name not in ("hourglass_energy", "hourglass_power",
                                          "bulk_viscosity_power"):
            assert x == y, field.name
        else:
            assert x == pytest.approx(y, rel=16 * float(eps), abs=1e-300), field.name


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_joined_path_equals_each_body_on_its_own(dtype):
    """Over 12 calls (two refreshes of the bulk viscosity's scales, interval 10) the joined
    call's nodal forces equal the sum of the bodies' own bit for bit, and so does each state."""
    model = layered(dtype)
    (group,) = model.force_groups
    assert group.members == (0, 1) and len(group.path.sections) == 2
    joined = separate = model.initial_state().bodies
    for k in range(12):
        u, v = motion(model, k)
        f, joined = group.internal_force(u, v, 1e-4, joined)
        own = [body.internal_force(u, v, 1e-4, s) for body, s in zip(model.bodies, separate)]
        separate = tuple(s for _, s in own)
        np.testing.assert_array_equal(f, own[0][0] + own[1][0])
        for a, b in zip(joined, separate):
            assert_states_equal(a, b, eps=np.finfo(dtype).eps)
    assert [s.wave_speed_age for s in joined] == [1, 1]


def test_states_of_different_ages_run_body_by_body():
    model = layered()
    (group,) = model.force_groups
    u, v = motion(model, 3)
    states = list(model.initial_state().bodies)
    _, states[0] = model.bodies[0].internal_force(u, v, 1e-4, states[0])    # one is a call ahead
    assert not group.path.in_step(states)
    f, trials = group.internal_force(u, v, 1e-4, states)
    own = [body.internal_force(u, v, 1e-4, s) for body, s in zip(model.bodies, states)]
    np.testing.assert_array_equal(f, own[0][0] + own[1][0])
    assert [t.wave_speed_age for t in trials] == [1, 0]


def test_bodies_on_shared_nodes_agree_to_round_off():
    """Two bodies on one block share every node: the joined nodal sum adds each node's element
    forces in one pass, so it equals the two sums added to round-off only."""
    mesh = rectangle(0.1, 0.05, 6, 3)
    bodies = [Body(mesh, "block", Quad4R(), saf6060()), Body(mesh, "block", Quad4R(), muscle())]
    (group,) = join_bodies(bodies)
    states = [b.initial_state() for b in bodies]
    u, v = motion(Model(mesh, bodies), 2)
    f, trials = group.internal_force(u, v, 1e-4, states)
    own = [b.internal_force(u, v, 1e-4, s) for b, s in zip(bodies, states)]
    total = own[0][0] + own[1][0]
    np.testing.assert_allclose(f, total, rtol=0, atol=1e-14 * np.abs(total).max())
    for a, (_, b) in zip(trials, own):
        assert_states_equal(a, b, exact=False)


def test_only_matching_paths_are_joined():
    mesh = rectangle(0.1, 0.05, 4, 2)
    def body(element=None, **kw):
        return Body(mesh, "block", element or Quad4R(), saf6060(), **kw)
    groups = join_bodies([body(), body(Quad4R(coefficient=0.1)), body(), body(Quad4()),
                          body(dtype=np.float32), body(bulk_viscosity=None),
                          body(bulk_viscosity=BulkViscosity(wave_speed_interval=3)), body(Quad4())])
    assert [g.members for g in groups] == [(0, 2), (1,), (3, 7), (4,), (5,), (6,)]
    assert groups[1].path is groups[1].bodies[0].force_path      # alone: the body's own path


def test_bodies_are_joined_up_to_the_limit_of_elements():
    """A joined path stops growing at the limit (32 elements each here): larger paths lose more
    in cache misses between their stages than they save in numpy calls."""
    mesh = rectangle(0.1, 0.05, 8, 4)
    bodies = [Body(mesh, "block", Quad4R(), saf6060()) for _ in range(5)]
    assert [g.members for g in join_bodies(bodies, limit=64)] == [(0, 1), (2, 3), (4,)]
    assert [g.members for g in join_bodies(bodies, limit=31)] == [(k,) for k in range(5)]


def test_an_inverted_element_is_named_in_its_own_part():
    """The joined path names the part and mesh element of an inverted cell, as the body's own
    path does."""
    model = layered()
    muscle_body = model.bodies[1]
    u = np.zeros_like(model.points)
    cell = muscle_body.cells[5]
    u[cell[2]] = model.points[cell[0]] - model.points[cell[2]] + (0.0, -0.001)   # folded over
    messages = []
    for call in (lambda: model.force_groups[0].internal_force(u, None, 1e-4, model.initial_state().bodies),
                 lambda: muscle_body.internal_force(u, None, 1e-4, muscle_body.initial_state())):
        with pytest.raises(NumericalFailure) as failure:
            call()
        messages.append((str(failure.value), failure.value.element))
    assert messages[0] == messages[1]
    assert "'muscle'" in messages[0][0] and messages[0][1] >= muscle_body.first_element


def test_model_forces_are_those_of_its_bodies():
    """The model's explicit internal force (joined) equals the sum over its bodies' own calls
    minus the contact force, bit for bit, and its trial states are the bodies'."""
    model = layered()
    state = model.initial_state()
    u, v = motion(model, 4)
    q = u.ravel().copy()
    qdot = v.ravel().copy()
    f, trial = model.internal_force(q, qdot, 1e-4, state)
    own = [b.internal_force(u, v, 1e-4, s) for b, s in zip(model.bodies, state.bodies)]
    fc, _ = model.contacts[0].force(model.points + u, 1e-4, state.contacts[0])
    np.testing.assert_array_equal(f, (own[0][0] + own[1][0] - fc).ravel())
    for a, (_, b) in zip(trial.bodies, own):
        assert_states_equal(a, b)
