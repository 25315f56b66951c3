"""Total-Lagrangian reference geometry of a cell block: Jacobians, reference gradients, volumes.

With reference coordinates ``X`` and the isoparametric map, at every quadrature point

    J = ∂X/∂ξ = Σ_a X_a ⊗ ∂N_a/∂ξ          (2 × 2)
    ∇₀N_a = J⁻ᵀ ∂N_a/∂ξ                     (reference gradients, stored once)
    dV = w_q det J · thickness              (reference volume of the point)

F itself, on the hot path, is made by :mod:`.element_kernels`. Everything is computed for all
elements at once; shapes are written on every function.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, NumericalFailure


@dataclass(frozen=True)
class ReferenceGeometry:
    """Precomputed reference data of a block.

    Attributes
    ----------
    gradients : (n_el, n_qp, n_en, 2)
        ``∂N_a/∂X_J`` at each quadrature point.
    volumes : (n_el, n_qp)
        ``w_q det J_q · thickness`` in m³.
    """

    gradients: np.ndarray
    volumes: np.ndarray


def jacobians(coordinates: np.ndarray, shape_gradients: np.ndarray) -> np.ndarray:
    """``J[e, q] = Σ_a x[e, a] ⊗ ∂N_a/∂ξ(ξ_q)``: ``(n_el, n_en, 2)``, ``(n_qp, n_en, 2)`` →
    ``(n_el, n_qp, 2, 2)``."""
    return np.einsum("eai,qaj->eqij", coordinates, shape_gradients)


def det2(m: np.ndarray) -> np.ndarray:
    """Determinant of the trailing 2 × 2 block: ``(..., 2, 2)`` → ``(...)``."""
    return m[..., 0, 0] * m[..., 1, 1] - m[..., 0, 1] * m[..., 1, 0]


def inv2(m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverse and determinant of the trailing 2 × 2 block: ``(..., 2, 2)`` → same, ``(...)``."""
    det = det2(m)
    inv = np.empty_like(m)
    inv[..., 0, 0], inv[..., 1, 1] = m[..., 1, 1] / det, m[..., 0, 0] / det
    inv[..., 0, 1], inv[..., 1, 0] = -m[..., 0, 1] / det, -m[..., 1, 0] / det
    return inv, det


def reference_geometry(coordinates: np.ndarray, shape_gradients: np.ndarray,
                       weights: np.ndarray, thickness: float, *, first_element: int = 0,
                       part: str = "") -> ReferenceGeometry:
    """Reference gradients and volumes of cells ``coordinates (n_el, n_en, 2)``.

    ``shape_gradients (n_qp, n_en, 2)`` and ``weights (n_qp,)`` are the element's rule.
    Raises :class:`InputError` naming the first cell (global index ``first_element + e``) whose
    Jacobian is not positive (an inverted or clockwise cell).
    """
    jac = jacobians(coordinates, shape_gradients)
    inv, det = inv2(jac)
    bad = np.flatnonzero((det <= 0).any(axis=1))
    if bad.size:
        e = int(bad[0])
        raise InputError(f"mesh cell {first_element + e} of part {part!r} is inverted or clockwise "
                         f"(det J = {det[e].min():.3g}); {bad.size} such cells: must be "
                         f"counter-clockwise with det J > 0")
    gradients = np.einsum("qaj,eqji->eqai", shape_gradients, inv)
    return ReferenceGeometry(gradients=gradients, volumes=det * weights * thickness)


def gradient_operator(gradients: np.ndarray) -> np.ndarray:
    """``B`` with ``vec(∇₀u) = B u_e``: ``(n_el, n_qp, n_en, 2)`` → ``(n_el, n_qp, 4, 2 n_en)``.

    Rows are ``2 i + J`` (the flattened in-plane ``∂u_i/∂X_J``), columns ``2 b + k``:
    ``B[2i + J, 2b + k] = δ_ik ∂N_b/∂X_J``. It turns the tangent into one batched product,
    ``K_e = Σ_q dV Bᵀ A B`` with ``A`` flattened to ``(4, 4)``.
    """
    n_el, n_qp, n_en, _ = gradients.shape
    B = np.zeros((n_el, n_qp, 4, 2 * n_en))
    B[..., 0, 0::2], B[..., 1, 0::2] = gradients[..., 0], gradients[..., 1]
    B[..., 2, 1::2], B[..., 3, 1::2] = gradients[..., 0], gradients[..., 1]
    return B


def check_orientation(J: np.ndarray, first_element: int, part: str, what: str = "det F") -> None:
    """Raise :class:`NumericalFailure` at the first element with a value ``≤ 0`` in ``J (n_el, k)``
    (``what`` names the quantity in the message)."""
    if (J > 0.0).all():
        return
    bad = np.flatnonzero(~(J > 0.0).all(axis=1))
    if bad.size:
        e = int(bad[0])
        raise NumericalFailure(f"inverted element in part {part!r} ({what} = {J[e].min():.3g}; "
                               f"{bad.size} elements inverted)", element=first_element + e)


def hrz_mass(element, reference: np.ndarray, density: float, thickness: float,
             part: str = "") -> np.ndarray:
    """HRZ lumped masses ``(n_el, n_en)`` in kg of cells ``reference (n_el, n_en, 2)``: the
    diagonal of the consistent mass ``ρ ∫ N_a N_a dV`` (the element's mass rule), scaled per
    element so that it sums to the element's mass ``ρ A_e t``; positive for quadratic
    elements, where row sums are not."""
    points, weights = element.mass_quadrature
    N = element.shape_functions(points)                               # (n_qp, n_en)
    geometry = reference_geometry(reference, element.shape_gradients(points), weights,
                                  thickness, part=part)
    diag = density * geometry.volumes @ (N * N)                       # (n_el, n_en)
    total = density * geometry.volumes.sum(axis=1)                    # (n_el,)
    return diag * (total / diag.sum(axis=1))[:, None]
