"""Time integrators on finite element models: the verification records of
:mod:`seatfem.verification.integrators_fe`, and a multi-step analysis on a model."""

import numpy as np
import pytest

from seatfem.analysis import Analysis, Step
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.newmark import HHT
from seatfem.integrators.step_control import StepControl
from seatfem.materials import saf6060
from seatfem.verification import integrators_fe as problems


@pytest.mark.parametrize("problem", problems.PROBLEMS, ids=lambda f: f.__name__)
def test_verification_record(problem):
    record = problem()
    assert record.passed, record
