"""Elements: shape-function identities, quadrature exactness, and the element verification records."""

import numpy as np
import pytest

from seatfem.elements import Quad4, Quad4R, Quad9, Tri3, Tri6
from seatfem.elements.quadrature import square_rule, triangle_rule
from seatfem.errors import InputError
from seatfem.verification import element_convergence, elements

ALL = [Tri3(), Tri6(), Quad4(), Quad4R(), Quad9()]
NODES = {
    "tri3": [[0, 0], [1, 0], [0, 1]],
    "tri6": [[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]],
    "quad4": [[-1, -1], [1, -1], [1, 1], [-1, 1]],
    "quad9": [[-1, -1], [1, -1], [1, 1], [-1, 1], [0, -1], [1, 0], [0, 1], [-1, 0], [0, 0]],
}


@pytest.mark.parametrize("element", ALL, ids=repr)
def test_shape_functions_interpolate_nodes_and_sum_to_one(element):
    nodes = np.array(NODES[element.cell_type], dtype=float)
    np.testing.assert_allclose(element.shape_functions(nodes), np.eye(element.n_nodes), atol=1e-14)
    xi = np.random.default_rng(0).uniform(0.0, 0.45, (7, 2))
    np.testing.assert_allclose(element.shape_functions(xi).sum(axis=1), 1.0, atol=1e-14)
    np.testing.assert_allclose(element.shape_gradients(xi).sum(axis=1), 0.0, atol=1e-13)


@pytest.mark.parametrize("element", ALL, ids=repr)
def test_shape_gradients_match_finite_differences(element):
    xi = np.random.default_rng(1).uniform(0.05, 0.4, (5, 2))
    h = 1e-6
    numeric = np.stack([(element.shape_functions(xi + d) - element.shape_functions(xi - d)) / (2 * h)
                        for d in (np.array([h, 0.0]), np.array([0.0, h]))], axis=2)
    np.testing.assert_allclose(element.shape_gradients(xi), numeric, atol=1e-8)


def test_quadrature_rules_are_exact_to_their_degree():
    # ∫_[-1,1]² ξ^4 η^2 = (2/5)(2/3); a 3×3 Gauss rule is exact to degree 5 per direction
    p, w = square_rule(3)
    assert w @ (p[:, 0] ** 4 * p[:, 1] ** 2) == pytest.approx(4 / 15, rel=1e-14)
    # ∫_T ξ^a η^b = a! b! / (a + b + 2)!; the 7-point rule is exact to total degree 5
    p, w = triangle_rule(5)
    assert w @ (p[:, 0] ** 3 * p[:, 1] ** 2) == pytest.approx(6 * 2 / 5040, rel=1e-13)
    p, w = triangle_rule(2)
    assert w @ (p[:, 0] * p[:, 1]) == pytest.approx(1 / 24, rel=1e-14)


def test_hourglass_vectors_are_orthogonal_to_linear_fields():
    rng = np.random.default_rng(2)
    x = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float) + 0.2 * rng.uniform(-1, 1, (3, 4, 2))
    from seatfem.model.kinematics import reference_geometry
    element = Quad4R()
    geo = reference_geometry(x, element.shape_gradients(element.quadrature_points),
                             element.quadrature_weights, 1.0)
    gamma = element.hourglass_vectors(x, geo.gradients[:, 0])
    np.testing.assert_allclose(gamma.sum(axis=1), 0.0, atol=1e-14)
    np.testing.assert_allclose(np.einsum("ea,eaj->ej", gamma, x), 0.0, atol=1e-14)
    np.testing.assert_allclose(gamma @ np.array([1.0, -1, 1, -1]), 1.0, rtol=1e-14)


def test_bad_element_input():
    with pytest.raises(InputError, match="hourglass"):
        Quad4R(hourglass="magic")
    with pytest.raises(InputError, match="coefficient"):
        Quad4R(coefficient=-0.1)
    with pytest.raises(InputError, match="Quad4 does not fit cell_type = 'tri3'"):
        Quad4().check_cells("tri3", np.zeros((2, 3), dtype=int))


@pytest.mark.parametrize("problem", elements.PROBLEMS + element_convergence.PROBLEMS,
                         ids=lambda f: f.__name__)
def test_element_verification_record(problem):
    record = problem()
    assert record.passed, record
