"""Rigid bodies in motion (the records of seatfem.verification.rigid)."""

import numpy as np
import pytest

from seatfem.verification import rigid


@pytest.mark.parametrize("problem", rigid.PROBLEMS, ids=lambda p: p.__name__)
def test_rigid_record_passes(problem):
    record = problem()
    assert record.passed, record


def test_free_fall_leaves_the_block_unstressed():
    from seatfem.integrators.central_difference import CentralDifference
    from seatfem.integrators.solution import initial_state

    model, _ = rigid._rigid_block()
    end = CentralDifference(time_step=1e-3).advance(model, initial_state(model), 0.2)
    u = model.nodal_displacement(end.q)
    body = model.bodies[0]
    assert np.abs(body.cauchy_stress(u, end.system_state.bodies[0])).max() < 1e-9
