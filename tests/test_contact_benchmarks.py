"""System benchmarks of contact on whole models: patch test, sliding block, incline."""

import pytest

from seatfem.verification import contact_benchmarks


@pytest.mark.parametrize("problem", contact_benchmarks.PROBLEMS, ids=lambda p: p.__name__)
def test_contact_benchmark(problem):
    record = problem()
    assert record.passed, record
