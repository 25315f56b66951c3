"""Single-precision force path of a body (``Body(dtype=np.float32)``): the verification records of
:mod:`seatfem.verification.precision`, its input checks, and that no array of the force path
turns back into float64 on the way (which would cost the speed it is there for)."""

import numpy as np
import pytest

from seatfem.elements import Quad4R
from seatfem.errors import InputError
from seatfem.integrators.newmark import HHT
from seatfem.integrators.solution import initial_state
from seatfem.materials import saf6060
from seatfem.mesh import rectangle
from seatfem.model import Body
from seatfem.verification import integrators_fe, precision


@pytest.mark.parametrize("problem", precision.PROBLEMS, ids=lambda f: f.__name__)
def test_verification_record(problem):
    record = problem()
    assert record.passed, record


@pytest.mark.parametrize("dtype", ["float16", np.int64, None, "complex64", "not a type"])
def test_a_dtype_other_than_float64_or_float32_is_refused_by_name(dtype):
    mesh = rectangle(0.1, 0.04, 2, 1, "quad4", part="foam")
    with pytest.raises(InputError, match="dtype = .* must be numpy.float64 or numpy.float32"):
        Body(mesh, "foam", Quad4R(), saf6060(), dtype=dtype)


def test_float32_is_accepted_as_a_name_or_a_type():
    mesh = rectangle(0.1, 0.04, 2, 1, "quad4", part="foam")
    for dtype in ("float32", np.float32, np.dtype(np.float32)):
        assert Body(mesh, "foam", Quad4R(), saf6060(), dtype=dtype).dtype == np.float32


def test_the_tangent_of_a_float32_body_is_refused_and_an_implicit_run_stops_with_that_error():
    model = integrators_fe.foam_block(saf6060(), dtype=np.float32)
    start = initial_state(model)
    body = model.bodies[0]
    u = np.zeros((model.mesh.n_points, 2))
    with pytest.raises(InputError, match="float32 is for explicit runs only"):
        body.tangent(u, None, 1e-3, start.system_state.bodies[0])
    with pytest.raises(InputError, match="float32 is for explicit runs only"):
        HHT().advance(model, start, 0.01)


def test_the_force_path_stays_float32_and_the_nodal_forces_come_back_float64():
    model = precision.strip_on_cushion(np.float32, n_x=10)
    start = initial_state(model)
    rng = np.random.default_rng(3)
    u = 1e-3 * rng.standard_normal((model.mesh.n_points, 2))
    v = 1e-2 * rng.standard_normal((model.mesh.n_points, 2))
    for body, state in zip(model.bodies, start.system_state.bodies):
        state = body.internal_force(u, v, 1e-4, state)[1]     # a second call reads the first's
        f, state = body.internal_force(u, v, 1e-4, state)
        assert f.dtype == np.float64 and np.isfinite(f).all()
        material = state.material
        arrays = [material.instantaneous, *material.arms, state.volumetric_rate, state.wave_speed,
                  state.element_length]
        assert all(a.dtype == np.float32 for a in arrays), [a.dtype for a in arrays]


def test_float32_forces_agree_with_float64_at_the_same_state():
    """Nodal forces of both bodies (material, bulk viscosity, hourglass) at a random motion,
    second call: within 1e-5 of the largest force (single-precision rounding; see the
    verification module for the estimate)."""
    results = []
    for dtype in (np.float64, np.float32):
        model = precision.strip_on_cushion(dtype, n_x=10)
        n = model.mesh.n_points
        r = np.random.default_rng(4)
        u, v = 1e-3 * r.standard_normal((n, 2)), 1e-2 * r.standard_normal((n, 2))
        forces = []
        for body, state in zip(model.bodies, initial_state(model).system_state.bodies):
            state = body.internal_force(u, v, 1e-4, state)[1]
            forces.append(body.internal_force(u, v, 1e-4, state)[0])
        results.append(np.array(forces))
    scale = np.abs(results[0]).max()
    assert np.abs(results[1] - results[0]).max() <= 1e-5 * scale


def test_a_body_state_changes_type_and_keeps_its_values():
    model = integrators_fe.foam_block(saf6060())
    state = initial_state(model).system_state.bodies[0]
    single = state.astype(np.float32)
    assert single.material.arms[0].dtype == np.float32
    assert single.volumetric_rate.dtype == np.float32
    back = single.astype(np.float64)
    assert back.material.instantaneous.dtype == np.float64
    np.testing.assert_array_equal(back.material.instantaneous, state.material.instantaneous)
