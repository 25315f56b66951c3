"""The body's component-major kernels: element-major F, dV P, the bulk-viscosity kernels, and
the work arrays a body reuses from call to call."""

import numpy as np
import pytest

from seatfem.elements import Quad4, Quad4R, Tri3
from seatfem.materials import muscle, saf6060
from seatfem.model.body import Body
from seatfem.model.bulk_viscosity_kernels import add_pressure_stress, volumetric_rate
from seatfem.model.element_kernels import element_major, plane_strain_identity, weighted_stress
from seatfem.verification.elements import distorted_square


def random_in_plane(rng, n_qp=4, n_el=5):
    return np.eye(2)[:, :, None, None] + 0.1 * rng.standard_normal((2, 2, n_qp, n_el))


def test_element_major_into_a_kept_array_equals_a_fresh_one():
    rng = np.random.default_rng(0)
    F2 = random_in_plane(rng)
    kept = plane_strain_identity(4, 5)
    element_major(random_in_plane(rng), out=kept)          # an earlier call's values
    F = element_major(F2, out=kept)
    assert F is kept
    expected = np.zeros((5, 4, 3, 3))
    expected[..., :2, :2] = np.moveaxis(F2, (0, 1, 2, 3), (2, 3, 1, 0))
    expected[..., 2, 2] = 1.0
    assert np.array_equal(F, expected)
    assert np.array_equal(element_major(F2), expected)


def test_weighted_stress_is_dV_times_the_in_plane_block():
    rng = np.random.default_rng(1)
    P = rng.standard_normal((5, 4, 3, 3))
    dV = rng.random((4, 5))
    expected = np.moveaxis(P[..., :2, :2], (0, 1, 2, 3), (3, 2, 0, 1)) * dV
    assert np.array_equal(weighted_stress(P, dV), expected)


def test_bulk_viscosity_kernels_against_the_inverse():
    """ε̇_vol = tr(Ḟ F⁻¹) and dV J p F⁻ᵀ, computed here with numpy.linalg.inv."""
    rng = np.random.default_rng(2)
    F2, Fd = random_in_plane(rng), rng.standard_normal((2, 2, 4, 5))
    F = np.moveaxis(F2, (0, 1), (2, 3))                      # (q, e, 2, 2)
    J = np.linalg.det(F)
    Finv = np.linalg.inv(F)
    rate = np.einsum("qeij,qeji->qe", np.moveaxis(Fd, (0, 1), (2, 3)), Finv)
    assert np.allclose(volumetric_rate(Fd, F2, J), rate, rtol=1e-13, atol=1e-13)
    pdV = rng.standard_normal((4, 5))
    stress = np.zeros((2, 2, 4, 5))
    add_pressure_stress(stress, pdV, F2)
    expected = np.moveaxis((pdV * J)[..., None, None] * np.swapaxes(Finv, -1, -2), (2, 3), (0, 1))
    assert np.allclose(stress, expected, rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("element, cell_type", [(Quad4R(), "quad4"), (Quad4(), "quad4"),
                                                (Tri3(), "tri3")], ids=repr)
def test_deformation_gradient_is_not_overwritten_by_later_calls(element, cell_type):
    mesh, _ = distorted_square(cell_type, n=3)
    body = Body(mesh, "block", element, saf6060())
    rng = np.random.default_rng(3)
    u1 = 0.02 * rng.standard_normal((mesh.n_points, 2))
    F1 = body.deformation_gradient(u1)
    kept = F1.copy()
    body.internal_force(0.5 * u1, None, 1e-4, body.initial_state())
    body.deformation_gradient(-u1)
    assert np.array_equal(F1, kept)


def test_repeated_force_calls_give_identical_results():
    """The work arrays a body keeps (F, Ḟ, dV P, element forces) leave no trace in a result."""
    mesh, _ = distorted_square("quad4", n=4)
    body = Body(mesh, "block", Quad4R(), muscle())
    rng = np.random.default_rng(5)
    u, v = 0.02 * rng.standard_normal((2, mesh.n_points, 2))
    state = body.initial_state()
    f1, s1 = body.internal_force(u, v, 1e-4, state)
    body.internal_force(-u, 3.0 * v, 1e-3, state)
    f2, s2 = body.internal_force(u, v, 1e-4, state)
    assert np.array_equal(f1, f2)
    assert np.array_equal(s1.material.instantaneous, s2.material.instantaneous)
    assert s1.bulk_viscosity_power == s2.bulk_viscosity_power
