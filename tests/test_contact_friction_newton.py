"""Newton through stick/slip: the secant tangent of reversed slip, the Newton start, step regrowth."""

import numpy as np
import pytest

from seatfem.contact import PenaltyContact
from seatfem.contact.friction import reversed_slip
from seatfem.errors import InputError
from seatfem.integrators.newmark import HHT
from seatfem.integrators.quasi_static import QuasiStatic
from seatfem.integrators.solution import SolutionState
from seatfem.integrators.step_control import StepControl
from seatfem.verification import friction_newton
from seatfem.verification.contact import flat_master


@pytest.mark.parametrize("problem", friction_newton.PROBLEMS, ids=lambda p: p.__name__)
def test_verification_problem(problem):
    record = problem()
    assert record.passed, record


def test_secant_tangent_is_continuous_with_the_stick_tangent_at_the_cone():
    # start stuck with +x drag (force on the slave −x), then go just inside / just outside the
    # cone on the other side: stick there, and reversed slip with ρ → 1
    contact, start, _ = friction_newton.pressed_node("reversed")
    band = friction_newton.FRICTION * friction_newton.DEPTH   # L / k_T with k_T = k_N
    x = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, -friction_newton.DEPTH]])
    blocks = []
    for u in (-band * (1 - 1e-9), -band * (1 + 1e-9)):
        x[2, 0] = u
        _, K, trial = contact.tangent(x, 0.0, start)
        blocks.append((K.toarray()[4:6, 4:6], int(trial.status[0])))
    (inside, s_in), (outside, s_out) = blocks
    assert (s_in, s_out) == (1, 2)
    # tangential column: the secant stiffness ρ k_T → k_T, as in stick
    np.testing.assert_allclose(outside[:, 0], inside[:, 0], rtol=1e-6,
                               atol=1e-6 * np.abs(inside).max())
    # normal column: slip adds ∂(μF_N sign)/∂y = μ k_N (the force on the slave is +x here)
    k_n = friction_newton.PENALTY
    assert outside[0, 1] == pytest.approx(inside[0, 1] - friction_newton.FRICTION * k_n)
    assert outside[1, 1] == pytest.approx(inside[1, 1])


def test_reversed_mode_keeps_the_consistent_tangent_when_no_slip_reverses():
    contact, points = flat_master()
    x = points.copy()
    slaves = contact.slave_nodes
    x[slaves, 1] -= 1e-3
    x[slaves, 0] += np.linspace(0.0, 2e-3, slaves.size)   # some stick, some slip, from rest
    state = contact.initial_state()
    assert contact.slip_tangent == "reversed"
    _, K_default, trial = contact.tangent(x, 0.0, state)
    assert np.any(trial.status == 2)
    contact.slip_tangent = "consistent"
    _, K_consistent, _ = contact.tangent(x, 0.0, state)
    np.testing.assert_array_equal(K_default.toarray(), K_consistent.toarray())


def test_reversed_slip_flags_only_opposite_signs():
    flags = reversed_slip(np.array([1.0, -1.0, 0.0, 2.0]), np.array([-1.0, -3.0, 1.0, 0.0]))
    assert flags.tolist() == [True, False, False, False]


def test_bad_slip_tangent_and_start_from():
    points = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 0.0]])
    with pytest.raises(InputError, match="slip_tangent"):
        PenaltyContact([2], [[0, 1]], points, 1.0, 1e6, tributary=1.0, slip_tangent="exact")
    with pytest.raises(InputError, match="start_from"):
        HHT(start_from="linear")


def test_newton_start_previous_or_extrapolated():
    start = SolutionState(0.0, np.array([1.0, 2.0]), np.array([1.0, 0.0]), np.array([2.0, 0.0]),
                          None, 0, 0.0, None)
    np.testing.assert_array_equal(HHT().predictor(start, 0.1), [1.0, 2.0])
    np.testing.assert_allclose(HHT(start_from="extrapolated").predictor(start, 0.1),
                               [1.0 + 0.1 + 0.01, 2.0])
    np.testing.assert_array_equal(QuasiStatic().predictor(start, 0.1), [1.0, 2.0])
    np.testing.assert_allclose(QuasiStatic(start_from="extrapolated").predictor(start, 0.1),
                               [1.1, 2.0])


def test_step_grows_back_after_a_cut_however_many_iterations():
    control = StepControl(initial=0.05, maximum=0.05)
    dt = control.after_failure(0.05)                       # 0.025
    dt = control.after_success(dt, iterations=8, ceiling=0.05)
    assert dt == pytest.approx(0.0375)
    assert control.after_success(dt, iterations=8, ceiling=0.05) == pytest.approx(0.05)
    # outside a retreat the old rule holds: 8 iterations neither grow nor cut
    assert control.after_success(0.025, iterations=8) == pytest.approx(0.025)
    # a hard increment in a retreat still does not grow
    assert control.after_success(0.025, iterations=12, ceiling=0.05) == pytest.approx(0.0125)
