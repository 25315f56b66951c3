"""The bulk viscosity's wave speed and element length: kept in the body state between
evaluations every ``wave_speed_interval`` calls, with the dissipated power still exact."""

import numpy as np
import pytest

from seatfem.elements import Quad4R
from seatfem.errors import InputError
from seatfem.materials import saf6060
from seatfem.mesh import rectangle
from seatfem.model.body import Body
from seatfem.model.bulk_viscosity import BulkViscosity


def squeezed(mesh, amount):
    """Displacement of a uniform vertical squeeze by ``amount`` (a fraction of the height)."""
    return np.column_stack([np.zeros(mesh.n_points), -amount * mesh.points[:, 1]])


def setup(interval):
    mesh = rectangle(0.1, 0.1, 3, 3)
    body = Body(mesh, "block", Quad4R(), saf6060(), bulk_viscosity=BulkViscosity(
        wave_speed_interval=interval))
    v = np.column_stack([0.02 * mesh.points[:, 0], -1.0 * mesh.points[:, 1]])
    return mesh, body, v


def test_scales_are_evaluated_every_interval_calls_and_kept_in_between():
    mesh, body, v = setup(3)
    state = body.initial_state()
    ages, waves = [], []
    for k in range(7):
        u = squeezed(mesh, 0.05 * k)
        _, state = body.internal_force(u, v, 1e-5, state)
        ages.append(state.wave_speed_age)
        waves.append(state.wave_speed)
    assert ages == [0, 1, 2, 0, 1, 2, 0]
    assert waves[1] is waves[0] and waves[2] is waves[0] and waves[4] is waves[3]
    # at an evaluation, c_d = √(M/ρ) of the current state (the foam stiffens as it is squeezed)
    F = body.deformation_gradient(squeezed(mesh, 0.3))
    fresh = np.sqrt(body.material.dilatational_modulus(F, state.material) / body.density).T
    np.testing.assert_allclose(state.wave_speed, fresh, rtol=1e-14)
    assert waves[3].mean() != pytest.approx(waves[0].mean(), rel=1e-3)


def test_an_evaluating_call_equals_evaluating_every_call():
    mesh, kept, v = setup(4)
    _, every, _ = setup(1)
    s_kept, s_every = kept.initial_state(), every.initial_state()
    for k in range(5):                                   # the fifth call of interval 4 evaluates
        u = squeezed(mesh, 0.04 * k)
        f_kept, s_kept = kept.internal_force(u, v, 1e-5, s_kept)
        f_every, s_every = every.internal_force(u, v, 1e-5, s_every)
    assert s_kept.wave_speed_age == 0
    np.testing.assert_allclose(f_kept, f_every, rtol=1e-12, atol=1e-12 * np.abs(f_every).max())


def test_power_is_exact_with_kept_scales():
    """f_bv · v equals the reported dissipation also when c_d, L_e are from an earlier call."""
    mesh, body, v = setup(10)
    off = Body(mesh, "block", Quad4R(), saf6060(), bulk_viscosity=None)
    _, state = body.internal_force(squeezed(mesh, 0.0), v, 1e-5, body.initial_state())
    u = squeezed(mesh, 0.2)
    f_on, trial = body.internal_force(u, v, 1e-5, state)
    f_off, _ = off.internal_force(u, v, 1e-5, off.initial_state())
    assert trial.wave_speed_age == 1 and trial.wave_speed is state.wave_speed
    assert trial.bulk_viscosity_power > 0
    assert float(((f_on - f_off) * v).sum()) == pytest.approx(trial.bulk_viscosity_power,
                                                              rel=1e-12)


@pytest.mark.parametrize("bad", [0, -2, 2.5, True])
def test_wave_speed_interval_must_be_a_whole_number_of_calls(bad):
    with pytest.raises(InputError, match="wave_speed_interval"):
        BulkViscosity(wave_speed_interval=bad)


def test_an_evaluating_call_asks_the_material_for_stress_and_modulus_at_once(monkeypatch):
    """The calls that refresh the scales share one kinematics and one principal response
    between the stress and the modulus (``stress_and_modulus``); the others ask for the stress
    alone. The forces and states are those of the two separate calls, bit for bit."""
    mesh, body, v = setup(3)
    calls = []
    material = type(body.material)
    for name in ("first_piola_kirchhoff", "stress_and_modulus", "dilatational_modulus"):
        real = getattr(material, name)
        monkeypatch.setattr(material, name, lambda self, *a, _r=real, _n=name, **k:
                            calls.append(_n) or _r(self, *a, **k))
    state, separate = body.initial_state(), body.initial_state()
    for k in range(5):
        u = squeezed(mesh, 0.05 * k)
        calls.append("|")
        f, state = body.internal_force(u, v, 1e-5, state)
        F = body.deformation_gradient(u)
        P, new = material.first_piola_kirchhoff(body.material, F, separate.material, 1e-5)
        M = material.dilatational_modulus(body.material, F, new)
        P2, new2, M2 = material.stress_and_modulus(body.material, F, separate.material, 1e-5)
        assert np.array_equal(P, P2) and np.array_equal(M, M2)
        assert all(np.array_equal(a, b) for a, b in zip(new.arms, new2.arms))
        separate = state
    per_call = " ".join(calls).split("|")
    assert [c.split()[0] for c in per_call[1:]] == [
        "stress_and_modulus", "first_piola_kirchhoff", "first_piola_kirchhoff",
        "stress_and_modulus", "first_piola_kirchhoff"]
    # at rest nothing asks for a modulus
    calls.clear()
    body.internal_force(squeezed(mesh, 0.1), None, 1e-5, state)
    assert calls == ["first_piola_kirchhoff"]


def test_bulk_viscosity_acts_when_any_node_moves_and_not_at_rest():
    """The moving test looks at the first, last and middle gathered velocities first: a body
    where those are zero but another node moves still gets its bulk-viscous pressure (the scan
    of all values), and zero velocity gets none."""
    mesh, body, _ = setup(1)
    u = squeezed(mesh, 0.05)
    first_node = int(body.cells[0, 0])
    for node, expect_moving in ((first_node, True), (int(body.cells[-1, 2]), True), (None, False)):
        v = np.zeros((mesh.n_points, 2))
        if node is not None:
            v[node] = (0.1, -0.5)
        v_t = body.force_path.gather(v)
        assert (v_t.flat[0] != 0.0) == (node == first_node)
        if node is not None and node != first_node:        # found by the scan alone
            assert v_t.flat[-1] == v_t.flat[v_t.size // 2] == 0.0
        _, trial = body.internal_force(u, v, 1e-5, body.initial_state())
        assert (trial.bulk_viscosity_power > 0.0) == expect_moving
        assert bool(np.any(trial.volumetric_rate != 0.0)) == expect_moving
