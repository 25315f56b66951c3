"""Time integrators on finite element models: the verification records of
:mod:`seatfem.verification.integrators_fe`, and a multi-step analysis on a model."""

import pytest

from seatfem.verification import integrators_fe as problems


@pytest.mark.parametrize("problem", problems.PROBLEMS, ids=lambda f: f.__name__)
def test_verification_record(problem):
    record = problem()
    assert record.passed, record


def test_mass_scaling_on_a_mesh_adds_rho_area_times_factor():
    """Every element of a strip scaled to twice its step: added mass = Σ ρ A_e t (f_e − 1)
    with f_e = (Δt_target/Δt_e)², and the run takes the safety factor times the target."""
    import numpy as np

    from seatfem.elements import Quad4R
    from seatfem.integrators.central_difference import CentralDifference
    from seatfem.integrators.mass_scaling import MassScaling
    from seatfem.integrators.solution import initial_state
    from seatfem.materials import LinearElastic
    from seatfem.mesh import rectangle
    from seatfem.model import Body, Dirichlet, Model

    mesh = rectangle(0.2, 0.02, 20, 2, "quad4", part="strip")
    mesh.points[:, 1] *= 1.0 + 0.5 * mesh.points[:, 0]        # elements of different sizes
    material = LinearElastic(1e6, 0.3, 1000.0)
    model = Model(mesh, [Body(mesh, "strip", Quad4R(), material)], gravity=(0.0, -9.81),
                  dirichlet=[Dirichlet(mesh.node_sets["left"], 0),
                             Dirichlet(mesh.node_sets["left"], 1)])
    start = initial_state(model)
    steps = model.element_time_steps(start.q, start.system_state)
    target = 2.0 * steps.max()
    seen = []
    CentralDifference(mass_scaling=MassScaling(target)).advance(
        model, start, 20 * target, on_output=seen.append, output_interval=1e-9)
    expected = float(np.sum(1000.0 * mesh.areas() * ((target / steps) ** 2 - 1.0)))
    assert seen[0].added_mass == pytest.approx(expected, rel=1e-9)
    assert seen[0].time_step == pytest.approx(0.9 * target, rel=1e-9)
