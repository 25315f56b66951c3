"""Geometry of cells: the isoparametric map, its Jacobian, cell areas and centroids.

A cell maps the reference cell onto the plane by x(ξ) = Σ_a N_a(ξ) x_a. The shape functions N_a are
found once per cell type from its node positions: with a polynomial basis m_k(ξ) = ξ^i η^j of as
many terms as nodes, N(ξ) = m(ξ) V⁻¹ where V_ak = m_k(ξ_a) (so N_a(ξ_b) = δ_ab). This is only the
*geometry* of a mesh; the finite elements of :mod:`seatfem.elements` carry their own interpolation
and quadrature.

The Jacobian is J = ∂x/∂ξ = Σ_a x_a ⊗ ∂N_a/∂ξ, shape (2, 2) per point; a cell is valid when
det J > 0 everywhere, which is checked at the corners and at the quadrature points. For tri3
det J is constant and for quad4 it is linear in ξ and η, so the corners decide it exactly.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from seatfem.mesh.cells import CellKind

_GAUSS_2 = 1.0 / np.sqrt(3.0)
_QUAD_POINTS = np.array([[-_GAUSS_2, -_GAUSS_2], [_GAUSS_2, -_GAUSS_2],
                         [_GAUSS_2, _GAUSS_2], [-_GAUSS_2, _GAUSS_2]])
_QUAD_WEIGHTS = np.ones(4)
_TRI_POINTS = np.array([[1 / 6, 1 / 6], [2 / 3, 1 / 6], [1 / 6, 2 / 3]])
_TRI_WEIGHTS = np.full(3, 1 / 6)


def quadrature(kind: CellKind) -> tuple[np.ndarray, np.ndarray]:
    """Points (n_qp, 2) and weights (n_qp,) that integrate det J of ``kind`` exactly.

    Three-point (degree 2) rule on the triangle, 2×2 Gauss (degree 3 per direction) on the square.
    """
    if kind.is_triangle:
        return _TRI_POINTS, _TRI_WEIGHTS
    return _QUAD_POINTS, _QUAD_WEIGHTS


@lru_cache(maxsize=None)
def _coefficients(kind: CellKind) -> np.ndarray:
    """V⁻¹, shape (n_terms, n_nodes): shape-function coefficients in the monomial basis."""
    nodes = np.asarray(kind.reference_nodes)
    powers = np.asarray(kind.monomials)
    vandermonde = np.prod(nodes[:, None, :] ** powers[None, :, :], axis=2)
    return np.linalg.inv(vandermonde)


def shape_functions(kind: CellKind, xi: np.ndarray) -> np.ndarray:
    """N_a(ξ) at points ``xi`` (n, 2): returns (n, n_nodes).

    >>> from seatfem.mesh.cells import cell_kind
    >>> shape_functions(cell_kind("quad4"), np.zeros((1, 2))).round(3).tolist()
    [[0.25, 0.25, 0.25, 0.25]]
    """
    xi = np.atleast_2d(np.asarray(xi, dtype=float))
    powers = np.asarray(kind.monomials)
    basis = np.prod(xi[:, None, :] ** powers[None, :, :], axis=2)
    return basis @ _coefficients(kind)


def shape_gradients(kind: CellKind, xi: np.ndarray) -> np.ndarray:
    """∂N_a/∂ξ_j at points ``xi`` (n, 2): returns (n, n_nodes, 2)."""
    xi = np.atleast_2d(np.asarray(xi, dtype=float))
    powers = np.asarray(kind.monomials)
    grads = []
    for j in range(2):
        shifted = powers.copy()
        shifted[:, j] = np.maximum(powers[:, j] - 1, 0)
        basis = powers[None, :, j] * np.prod(xi[:, None, :] ** shifted[None, :, :], axis=2)
        grads.append(basis @ _coefficients(kind))
    return np.stack(grads, axis=-1)


def jacobian_determinants(kind: CellKind, coordinates: np.ndarray) -> np.ndarray:
    """det J at the corners and then the quadrature points of each cell.

    Parameters
    ----------
    coordinates : (n_cells, n_nodes, 2)
        Node coordinates of every cell.

    Returns
    -------
    (n_cells, n_corners + n_qp)
    """
    samples = np.vstack([np.asarray(kind.reference_nodes[: kind.n_corners]), quadrature(kind)[0]])
    dn = shape_gradients(kind, samples)                        # (n_s, n_nodes, 2)
    jac = np.einsum("cai,saj->csij", coordinates, dn)          # (n_cells, n_s, 2, 2)
    return jac[..., 0, 0] * jac[..., 1, 1] - jac[..., 0, 1] * jac[..., 1, 0]


def areas_and_centroids(kind: CellKind, coordinates: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cell areas (n_cells,) and centroids (n_cells, 2) from ``coordinates`` (n_cells, n_nodes, 2).

    Straight-sided cells (tri3, quad4) use the exact polygon (shoelace) formulas
    A = ½ Σ (x_k y_{k+1} − x_{k+1} y_k), c = Σ (x_k + x_{k+1})(x_k y_{k+1} − x_{k+1} y_k) / (6A).
    Higher-order cells integrate A = ∫ det J dξ exactly and c = ∫ x det J dξ / A by quadrature.
    """
    if kind.n_nodes == kind.n_corners:
        x = coordinates[..., 0]
        y = coordinates[..., 1]
        xn = np.roll(x, -1, axis=1)
        yn = np.roll(y, -1, axis=1)
        cross = x * yn - xn * y                                 # (n_cells, n_corners)
        area = 0.5 * cross.sum(axis=1)
        cx = ((x + xn) * cross).sum(axis=1) / (6.0 * area)
        cy = ((y + yn) * cross).sum(axis=1) / (6.0 * area)
        return area, np.stack([cx, cy], axis=1)
    points, weights = quadrature(kind)
    det = jacobian_determinants(kind, coordinates)[:, kind.n_corners:]       # (n_cells, n_qp)
    positions = np.einsum("qa,cai->cqi", shape_functions(kind, points), coordinates)
    area = det @ weights
    centroid = np.einsum("cq,q,cqi->ci", det, weights, positions) / area[:, None]
    return area, centroid


def corner_sines(kind: CellKind, coordinates: np.ndarray) -> np.ndarray:
    """Signed sine of every corner angle, a shape-quality measure (the scaled Jacobian at corners).

    At corner k with edges e⁺ = x_{k+1} − x_k and e⁻ = x_{k−1} − x_k, s_k = (e⁺ × e⁻)/(|e⁺||e⁻|):
    1 for a right angle, 0 for a flat or collapsed corner, < 0 for an inverted one; an
    equilateral triangle scores sin 60° ≈ 0.866. Only the corner nodes are used.

    Parameters
    ----------
    coordinates : (n_cells, n_nodes, 2)

    Returns
    -------
    (n_cells, n_corners)
    """
    c = coordinates[:, : kind.n_corners]
    ahead, behind = np.roll(c, -1, axis=1) - c, np.roll(c, 1, axis=1) - c
    cross = ahead[..., 0] * behind[..., 1] - ahead[..., 1] * behind[..., 0]
    return cross / (np.linalg.norm(ahead, axis=-1) * np.linalg.norm(behind, axis=-1))
