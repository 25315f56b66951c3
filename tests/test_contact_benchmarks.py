"""System benchmarks of contact on whole models: patch test, sliding block, incline, Hertz."""

import pytest

from seatfem.verification import contact_benchmarks, contact_hertz


@pytest.mark.parametrize("problem", contact_benchmarks.PROBLEMS, ids=lambda p: p.__name__)
def test_contact_benchmark(problem):
    record = problem()
    assert record.passed, record


@pytest.mark.parametrize("problem", contact_hertz.PROBLEMS, ids=lambda p: p.__name__)
def test_hertz(problem):
    record = problem()
    assert record.passed, record


@pytest.mark.slow
def test_hertz_peak_pressure_converges_with_refinement():
    errors = [abs(r["p0"] / r["p0_hertz"] - 1.0)
              for r in (contact_hertz.hertz_line_contact(n) for n in (5, 10, 20))]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.01
