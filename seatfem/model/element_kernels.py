"""Component-major kernels of the explicit hot path: F from nodal displacements, nodal forces
from stresses.

numpy runs an elementwise operation as an inner loop over the LAST axis. With the natural
element-major layout ``(n_el, n_en, 2)`` that axis has length 2, and the loop overhead dominates.
These kernels keep the element index last — ``(2, n_en, n_el)`` for nodal vectors and
``(2, n_qp, n_en, n_el)`` for gradients — so every operation is a long loop over elements (the
contractions over nodes and components are ``np.einsum`` calls, which measured faster here than
unrolled products or batched ``matmul`` on 2 × 4 blocks). Only F, which the material takes
element-first, is written back as ``(n_el, n_qp, 3, 3)`` (still stored component-major, so each
component is one contiguous copy). Kernels take an optional ``out``
buffer so that a caller can keep its work arrays from call to call (fresh large arrays cost
page faults).

Formulas (per element e and quadrature point q, J ∈ {1, 2}):

    F_iJ = δ_iJ + Σ_a u_ia ∂N_a/∂X_J
    f_ia = Σ_q dV (P_i1 ∂N_a/∂X_1 + P_i2 ∂N_a/∂X_2)
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError
from seatfem.materials.blocks import component_major_zeros


def component_major(a: np.ndarray) -> np.ndarray:
    """``(n_el, ..., k)`` → contiguous ``(k, ..., n_el)`` (first and last axes swapped)."""
    return np.ascontiguousarray(np.moveaxis(np.moveaxis(a, -1, 0), 1, -1))


def gather_index(cells_t: np.ndarray) -> np.ndarray:
    """Flat indices ``2 · cells[e, a] + i`` of the dofs of every element, ``(2, n_en, n_el)``,
    from the transposed connectivity ``cells_t (n_en, n_el)``."""
    return 2 * cells_t[None] + np.arange(2)[:, None, None]


def gather(w: np.ndarray, index: np.ndarray, dtype=np.float64) -> np.ndarray:
    """Nodal vectors ``w (n_points, 2)`` at the nodes of each element: ``(2, n_en, n_el)`` of
    floating-point type ``dtype``; ``index`` is :func:`gather_index` of the connectivity.

    >>> w = np.array([[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]])
    >>> gather(w, gather_index(np.array([[2], [0]])))[:, :, 0].tolist()   # cell (2, 0)
    [[4.0, 0.0], [5.0, 1.0]]
    """
    # cast first (fewer values); the indices are valid by construction, and mode="wrap" skips
    # the bounds check of the default mode (the take ran 0.56× as long on 5,000 quads)
    return np.take(w.reshape(-1).astype(dtype, copy=False), index, mode="wrap")


def nodal_gradient(gradients_t: np.ndarray, w_t: np.ndarray,
                   out: np.ndarray | None = None) -> np.ndarray:
    """``Σ_a w_ia ∂N_a/∂X_J`` as ``(2 i, 2 J, n_qp, n_el)``.

    ``gradients_t (2, n_qp, n_en, n_el)``, ``w_t (2, n_en, n_el)``.
    """
    return np.einsum("iae,Jqae->iJqe", w_t, gradients_t, out=out)


def element_major(F2: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Plane-strain ``F (n_el, n_qp, 3, 3)`` (``F_zz = 1``, out-of-plane shears 0) from its
    in-plane block ``F2 (2, 2, n_qp, n_el)``, which :func:`nodal_gradient` of the displacements
    plus the identity gives.

    ``out``, if given, is an ``F`` from an earlier call (or :func:`plane_strain_identity`):
    only its in-plane block is written, in one copy through a component-major view (2.8×
    faster than a copy per component on 5,000 one-point quads).
    """
    F = plane_strain_identity(F2.shape[2], F2.shape[3], F2.dtype) if out is None else out
    F.transpose(2, 3, 1, 0)[:2, :2] = F2                           # (2, 2, n_qp, n_el) view
    return F


def plane_strain_identity(n_qp: int, n_el: int, dtype=np.float64) -> np.ndarray:
    """``F = I`` as ``(n_el, n_qp, 3, 3)``, the start of :func:`element_major`'s output, stored
    component-major like the materials' outputs (see :mod:`seatfem.materials.blocks`)."""
    F = component_major_zeros((n_el, n_qp), (3, 3), dtype)
    F[..., 0, 0] = F[..., 1, 1] = F[..., 2, 2] = 1.0
    return F


def weighted_stress(P: np.ndarray, volumes_t: np.ndarray, out: np.ndarray | None = None
                    ) -> np.ndarray:
    """``dV P`` in-plane and component-major, ``(2, 2, n_qp, n_el)``, from ``P (n_el, n_qp, 3, 3)``
    and ``volumes_t (n_qp, n_el)``: one product through a component-major view of P's in-plane
    block (as in :func:`element_major`)."""
    out = np.empty((2, 2) + volumes_t.shape, dtype=np.result_type(P, volumes_t)) if out is None else out
    return np.multiply(P.transpose(2, 3, 1, 0)[:2, :2], volumes_t, out=out)


def nodal_forces(stress_volume: np.ndarray, gradients_t: np.ndarray,
                 out: np.ndarray | None = None) -> np.ndarray:
    """``f_ia = Σ_q (dV P)_iJ ∂N_a/∂X_J``: ``(2 i, 2 J, n_qp, n_el)``, ``(2, n_qp, n_en, n_el)``
    → ``(2, n_en, n_el)``."""
    return np.einsum("iJqe,Jqae->iae", stress_volume, gradients_t, out=out)


def polygon_edges(x_t: np.ndarray) -> np.ndarray:
    """Edges ``e_a = x_(a+1) − x_a`` (the last one back to the first corner) of polygons
    ``x_t (2, n_c, n_el)``: ``(2, n_c, n_el)``, two subtractions."""
    edges = np.empty_like(x_t)
    np.subtract(x_t[:, 1:], x_t[:, :-1], out=edges[:, :-1])
    np.subtract(x_t[:, 0], x_t[:, -1], out=edges[:, -1])
    return edges


def corner_areas(edges: np.ndarray) -> np.ndarray:
    """``(x_(a+1) − x_a) × (x_(a−1) − x_a) = e_(a−1) × e_a`` at the corners of quadrilaterals
    whose :func:`polygon_edges` are ``edges (2, 4, n_el)``: ``(4, n_el)``, all positive for a
    convex counter-clockwise cell.

    >>> X = np.array([[[0.0], [2.0], [2.0], [0.0]], [[0.0], [0.0], [1.0], [1.0]]])   # 2 × 1
    >>> corner_areas(polygon_edges(X))[:, 0].tolist()
    [2.0, 2.0, 2.0, 2.0]
    """
    ex, ey = edges
    out = np.empty_like(ex)
    np.multiply(ex[-1], ey[0], out=out[0])
    out[0] -= ey[-1] * ex[0]
    np.multiply(ex[:-1], ey[1:], out=out[1:])
    out[1:] -= ey[:-1] * ex[1:]
    return out


def force_path_dtype(dtype) -> np.dtype:
    """``np.dtype(dtype)`` if it is float64 or float32, the two floating types these kernels run
    in; InputError naming ``dtype`` otherwise.

    >>> force_path_dtype("float32").name
    'float32'
    """
    try:
        chosen = np.dtype(dtype)
    except TypeError:
        chosen = None
    # (compared by name: a dtype compares equal to None, which numpy reads as float64)
    if dtype is None or chosen is None or chosen.name not in ("float64", "float32"):
        raise InputError(f"dtype = {dtype!r} is not allowed: must be numpy.float64 or numpy.float32")
    return chosen
