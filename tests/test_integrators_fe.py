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


def _strip_model():
    from seatfem.elements import Quad4R
    from seatfem.materials import LinearElastic
    from seatfem.mesh import rectangle
    from seatfem.model import Body, Dirichlet, Model

    mesh = rectangle(0.2, 0.02, 20, 2, "quad4", part="strip")
    return Model(mesh, [Body(mesh, "strip", Quad4R(), LinearElastic(1e6, 0.3, 1000.0))],
                 gravity=(0.0, -9.81), dirichlet=[Dirichlet(mesh.node_sets["left"], 0),
                                                  Dirichlet(mesh.node_sets["left"], 1)])


def test_a_mass_scaling_target_below_the_stable_step_is_refused_or_runs_unscaled():
    """By default a target that adds no mass is an input error naming target_time_step; with
    refuse_useless=False the run goes on unscaled, to the same numbers as no scaling."""
    import numpy as np

    from seatfem.errors import InputError
    from seatfem.integrators.central_difference import CentralDifference
    from seatfem.integrators.mass_scaling import MassScaling
    from seatfem.integrators.solution import initial_state

    model = _strip_model()
    start = initial_state(model)
    low = 0.5 * float(model.element_time_steps(start.q, start.system_state).min())
    with pytest.raises(InputError, match="target_time_step = .* must be > the stable step"):
        CentralDifference(mass_scaling=MassScaling(low)).advance(model, start, 1e-3)
    lenient = CentralDifference(mass_scaling=MassScaling(low, refuse_useless=False))
    scaled = lenient.advance(model, start, 1e-3)
    plain = CentralDifference().advance(model, start, 1e-3)
    assert scaled.added_mass == 0.0
    assert scaled.increment == plain.increment
    np.testing.assert_allclose(scaled.q, plain.q, rtol=1e-12, atol=1e-15)
