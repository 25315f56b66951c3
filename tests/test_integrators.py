"""Time integrators on spring–mass systems: the verification records, bad input, failures."""

import math

import numpy as np
import pytest

from seatfem.errors import InputError, NumericalFailure
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.mass_scaling import MassScaling
from seatfem.integrators.newmark import HHT, Newmark
from seatfem.integrators.quasi_static import QuasiStatic
from seatfem.integrators.solution import initial_state
from seatfem.integrators.step_control import StepControl
from seatfem.verification import integrators as problems
from seatfem.verification.spring_chain import SpringChain


@pytest.mark.parametrize("problem", problems.PROBLEMS, ids=lambda f: f.__name__)
def test_verification_record(problem):
    record = problem()
    assert record.passed, record


def test_fixed_step_above_limit_is_refused_then_forced_with_warning():
    system = problems.oscillator()  # 2/ω = 2 s
    start = initial_state(system, q=[0.0, 1.0])
    with pytest.raises(InputError, match=r"time_step = 2\.1 s exceeds the stable limit 2 s"):
        CentralDifference(time_step=2.1).advance(system, start, 10.0)
    with pytest.warns(RuntimeWarning, match="exceeds the stable limit"):
        with pytest.raises(NumericalFailure) as failure:
            CentralDifference(time_step=2.1, force=True, reestimate_every=10).advance(
                system, start, 1e4)
    assert failure.value.time is not None and failure.value.step is not None
    assert "energy grew" in failure.value.reason


def test_nan_stops_with_time_and_step():
    system = SpringChain(stiffness=[1.0], point_mass=[0.0, 1.0], fixed=[0],
                         load=lambda t: np.array([0.0, np.nan if t > 0.5 else 0.0]))
    with pytest.raises(NumericalFailure, match="non-finite acceleration at degree of freedom 1"):
        CentralDifference(time_step=0.1).advance(system, initial_state(system), 2.0)


@pytest.mark.parametrize("make, match", [
    (lambda: HHT(alpha=-0.4), "alpha"),
    (lambda: HHT(alpha=0.1), "alpha"),
    (lambda: Newmark(beta=0.0), "beta"),
    (lambda: Newmark(beta=0.6), "beta"),
    (lambda: Newmark(gamma=1.5), "gamma"),
    (lambda: CentralDifference(safety_factor=1.2), "safety_factor"),
    (lambda: CentralDifference(time_step=-1e-3), "time_step"),
    (lambda: MassScaling(target_time_step=0.0), "target_time_step"),
    (lambda: StepControl(cut=1.0), "cut"),
])
def test_bad_parameters_name_themselves(make, match):
    with pytest.raises(InputError, match=match):
        make()


def test_gamma_below_half_warns():
    with pytest.warns(RuntimeWarning, match="gamma"):
        Newmark(beta=0.3, gamma=0.4)


def test_non_positive_duration_is_refused():
    system = problems.oscillator()
    start = initial_state(system)
    for integrator in (CentralDifference(), Newmark(), QuasiStatic()):
        with pytest.raises(InputError, match="end_time"):
            integrator.advance(system, start, 0.0)


def bar(n=20, stiff_element=None):
    """A fixed–free bar of ``n`` springs (k = 1e4 N/m, element mass 0.01 kg)."""
    k = np.full(n, 1e4)
    if stiff_element is not None:
        k[stiff_element] *= 100.0
    return SpringChain(stiffness=k, element_mass=np.full(n, 0.01), fixed=[0],
                       load=lambda t: np.r_[np.zeros(n), 1.0])


def test_mass_scaling_adds_the_formula_mass_and_takes_the_target_step():
    system = bar(stiff_element=5)
    steps = system.element_time_steps(None, None)
    target = float(np.sort(steps)[1])  # the second-smallest step: only element 5 is scaled
    taken = []
    cd = CentralDifference(safety_factor=0.9, mass_scaling=MassScaling(target))
    end = cd.advance(system, initial_state(system), 0.05, on_output=lambda s: taken.append(s),
                     output_interval=1e-3)
    # rho' = rho (dt_target c / L)^2  <=>  m_e' = dt_target^2 k_e for the bar element
    expected = target ** 2 * system.k[5] - system.m_el[5]
    assert end.added_mass == pytest.approx(expected, rel=1e-12)
    assert end.time_step == pytest.approx(0.9 * target, rel=1e-12) or end.time == 0.05
    assert taken[0].time_step == pytest.approx(0.9 * target, rel=1e-12)


def test_mass_scaling_target_below_stable_step_is_refused():
    system = bar()
    smallest = float(system.element_time_steps(None, None).min())
    cd = CentralDifference(mass_scaling=MassScaling(0.5 * smallest))
    with pytest.raises(InputError, match="target_time_step"):
        cd.advance(system, initial_state(system), 0.01)


def test_variable_step_follows_the_estimate():
    """A system whose estimate halves once q > 0.2: the step is re-estimated and shrinks."""

    class Stiffening(SpringChain):
        def stable_time_step(self, q, state):
            return super().stable_time_step(q, state) / (2.0 if q[1] > 0.2 else 1.0)

    system = Stiffening(stiffness=[1.0], point_mass=[0.0, 1.0], fixed=[0],
                        load=lambda t: np.array([0.0, 1.0]))
    seen = []
    CentralDifference(reestimate_every=1, safety_factor=0.5).advance(
        system, initial_state(system), 4.0, on_output=lambda s: seen.append(s.time_step),
        output_interval=1e-9)
    assert max(seen) == pytest.approx(1.0) and min(seen[:-1]) == pytest.approx(0.5)


def test_explicit_and_implicit_agree_on_a_slow_load():
    """A bar loaded by a ramp over 50 of its fundamental periods: central difference, Newmark and
    quasi-static end within 0.5 % of the static tip displacement F n / k."""
    n = 10
    period = 4 * math.sqrt(0.01 * n * n / 1e4)  # fixed-free bar: T1 = 4 L / c
    ramp = 50 * period
    system = SpringChain(stiffness=np.full(n, 1e4), element_mass=np.full(n, 0.01), fixed=[0],
                         load=lambda t: np.r_[np.zeros(n), min(t / ramp, 1.0)])
    static = n / 1e4
    ends = [integrator.advance(system, initial_state(system), ramp).q[-1] for integrator in
            (CentralDifference(), Newmark(step_control=StepControl(initial=period / 4)),
             QuasiStatic(step_control=StepControl(initial=ramp / 4)))]
    assert ends == pytest.approx([static] * 3, rel=5e-3)


def test_newton_failure_cuts_the_step_back():
    """A spring that refuses (raises) any increment longer than 0.05 s forces cut-backs."""

    class Picky(SpringChain):
        def tangent(self, q, qdot, dt, state):
            if dt > 0.05:
                raise NumericalFailure("increment too long for this test")
            return super().tangent(q, qdot, dt, state)

    system = Picky(stiffness=[1.0], point_mass=[0.0, 1.0], fixed=[0])
    end = Newmark(step_control=StepControl(initial=0.4)).advance(
        system, initial_state(system, q=[0.0, 1.0]), 1.0)
    assert end.time == pytest.approx(1.0) and end.time_step <= 0.05
    assert end.q[1] == pytest.approx(math.cos(1.0), rel=2e-3)


def test_an_inverted_element_stops_the_run_with_time_step_and_element():
    class Inverting(SpringChain):
        def internal_force(self, q, qdot, dt, state):
            if q[1] > 0.5:
                raise NumericalFailure("inverted element (det F = -0.01)", element=7)
            return super().internal_force(q, qdot, dt, state)

    system = Inverting(stiffness=[1.0], point_mass=[0.0, 1.0], fixed=[0],
                       load=lambda t: np.array([0.0, 1.0]))
    with pytest.raises(NumericalFailure) as failure:
        CentralDifference(time_step=0.01).advance(system, initial_state(system), 5.0)
    error = failure.value
    assert error.element == 7 and error.step > 0 and 0.9 < error.time < 1.1  # 1 − cos t = 0.5
    assert "inverted element" in str(error) and "element 7" in str(error)


def test_mass_scaling_keeps_a_contact_like_reduction_of_the_step():
    """A system whose estimate is half its smallest element step (as a stiff contact penalty
    makes it): the scaled step keeps that factor."""

    class Penalised(SpringChain):
        def stable_time_step(self, q, state):
            return 0.5 * float(self.element_time_steps(q, state).min())

    system = Penalised(stiffness=np.full(10, 1e4), element_mass=np.full(10, 0.01), fixed=[0],
                       load=lambda t: np.r_[np.zeros(10), 1.0])
    target = 2.0 * float(system.element_time_steps(None, None).min())
    steps = []
    CentralDifference(mass_scaling=MassScaling(target)).advance(
        system, initial_state(system), 20 * target, on_output=lambda s: steps.append(s.time_step),
        output_interval=1e-12)
    assert steps[1] == pytest.approx(0.9 * 0.5 * target, rel=1e-12)
