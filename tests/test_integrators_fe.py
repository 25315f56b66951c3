"""Time integrators on finite element models: the verification records of
:mod:`seatfem.verification.integrators_fe`, and a multi-step analysis on a model."""

import pytest

from seatfem.verification import integrators_fe as problems


@pytest.mark.parametrize("problem", problems.PROBLEMS, ids=lambda f: f.__name__)
def test_verification_record(problem):
    record = problem()
    assert record.passed, record
