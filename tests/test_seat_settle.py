"""The seat settle (quasi-static hold, lower, release, sit) and the scene's sensors, coarse mesh."""

import numpy as np
import pytest

from seatfem.errors import InputError
from seatfem.study import build_seat_model
from seatfem.study.sensors import SeatSensors, window_max
from seatfem.study.settle import prony_fraction, settle
from seatfem.verification import seat as seat_verification


@pytest.mark.parametrize("problem", seat_verification.PROBLEMS, ids=lambda p: p.__name__)
def test_settle_verification(problem):
    record = problem()
    assert record.passed, record


@pytest.fixture(scope="module", params=["elastic20000", "saf6060"])
def settled(request):
    return seat_verification._settled(request.param)


def test_settled_state_is_at_rest_and_in_equilibrium(settled):
    seat, reading, result = settled
    state = result.solution
    model = seat.model
    assert state.time == pytest.approx(seat.scene.settle_time_s)
    assert result.kinetic_J == 0.0
    # out-of-balance force on the free dofs, relative to the weight
    f_int, _ = model.internal_force(state.q, np.zeros_like(state.q), 0.0, state.system_state)
    free = np.setdiff1d(np.arange(model.n_dof), model.prescribed(state.time).dofs)
    residual = (model.external_force(state.q, state.time) - f_int)[free]
    assert np.linalg.norm(residual) < 1e-5 * seat.weight_N
    # the body rests on the cushion: contact under the IT, IT moved down by more than the gap
    assert reading.pressure_B_Pa > 0.0
    assert reading.it_displacement_y_m < -seat.scene.gap_m
    assert 0.0 < reading.compression_B < 1.0


def test_prony_terms_relaxed_after_15_s(settled):
    # creep under the weight decays with the muscle's retardation time τ/(1 − g) = 1.6 s:
    # e^(−15/1.6) ≈ 9e-5 of the long-term stress remains in the arms (a few times that with
    # the sit's large increments)
    seat, _, result = settled
    fraction = prony_fraction(seat, result.solution.system_state)
    assert 0.0 < fraction < 1e-3


def test_sum_of_normal_forces_exceeds_weight_by_obliquity(settled):
    # Σ F_N ≥ W: part of each normal force is horizontal on the inclined indentation
    seat, reading, _ = settled
    assert reading.contact_force_N >= reading.contact_vertical_N * (1 - 1e-9)
    assert reading.contact_force_N < 1.05 * seat.weight_N


def test_sensors_at_rest_before_contact():
    seat = build_seat_model(cushion="elastic20000", mesh_size=0.03)
    model = seat.model
    q, state = np.zeros(model.n_dof), model.initial_state()
    _, state = model.internal_force(q, q, 0.0, state)
    reading = SeatSensors(seat).read(q, state)
    assert reading.contact_force_N == 0.0 and reading.pressure_max_Pa == 0.0
    assert reading.mises_IT_Pa == 0.0 and reading.compression_max == pytest.approx(0.0, abs=1e-12)
    # undeformed: the supports carry only the lumped weight of the bottom nodes themselves
    bottom = seat.mesh.node_sets["cushion_bottom"]
    expected = seat.scene.gravity_m_s2 * model.nodal_mass[bottom].sum()
    assert reading.reaction_y_N == pytest.approx(expected, rel=1e-12)


def test_window_max():
    values, x = np.array([1.0, 5.0, 3.0]), np.array([0.0, 0.02, 0.005])
    assert window_max(values, x, 0.0, 0.01) == 3.0
    assert window_max(values, x, 1.0, 0.01) == 0.0


def test_variant_shares_parts_and_dofs():
    seat = build_seat_model(cushion="elastic20000", mesh_size=0.03)
    variant = seat.variant()
    assert variant.n_dof == seat.model.n_dof
    assert variant.bodies == seat.model.bodies and variant.contacts == seat.model.contacts
    np.testing.assert_array_equal(variant.prescribed(1.0).dofs, seat.model.prescribed(1.0).dofs)


def test_bad_settle_input():
    seat = build_seat_model(cushion="elastic20000", mesh_size=0.03)
    with pytest.raises(InputError, match="method"):
        settle(seat, "implicit")
    with pytest.raises(InputError, match="lowering_speed"):
        settle(seat, lowering_speed=-1.0)


def test_explicit_step_from_the_settled_state_stays_at_rest(settled):
    # the vibration step starts from the settled state: with the base still, central
    # differences must find an equilibrium there (hourglass and bulk viscosity included)
    from seatfem.analysis import Analysis, Step
    from seatfem.integrators.central_difference import CentralDifference

    seat, reading, result = settled
    final = Analysis(seat.model, [Step("rest", 0.01, CentralDifference())],
                     quiet=True).run(start=result.solution).final
    after = SeatSensors(seat).read(final.q, final.system_state, time=final.time)
    assert final.energy.kinetic < 1e-9 * seat.weight_N * seat.scene.gap_m
    assert abs(after.it_displacement_y_m - reading.it_displacement_y_m) < 1e-7
    assert after.pressure_B_Pa == pytest.approx(reading.pressure_B_Pa, rel=1e-5)


@pytest.mark.slow
def test_quasi_static_settle_matches_the_explicit_drop_without_friction():
    # without friction the settled state is unique, so the dynamic drop (central differences,
    # mass-scaled to 1e-4 s, below the penalty's own limit) must end where the quasi-static
    # settle ends; 6 s leave e^(-6/1.6) ≈ 2 % of the muscle's creep, about 1e-3 of u_IT
    from dataclasses import replace

    from seatfem.scene import PaperScene

    scene = replace(PaperScene(), friction=0.0, settle_time_s=6.0)
    seat = build_seat_model(scene=scene, cushion="elastic20000", mesh_size=0.03)
    sensors = SeatSensors(seat)
    readings = []
    for method, options in (("quasi-static", {}), ("explicit", {"mass_scaling_step": 1e-4})):
        state = settle(seat, method, **options).solution
        readings.append(sensors.read(state.q, state.system_state, time=state.time))
    quasi, explicit = readings
    assert quasi.it_displacement_y_m == pytest.approx(explicit.it_displacement_y_m, rel=5e-3)
    assert quasi.pressure_B_Pa == pytest.approx(explicit.pressure_B_Pa, rel=5e-3)
    assert quasi.contact_force_N == pytest.approx(explicit.contact_force_N, rel=5e-3)
