"""Component-major kernels of the explicit hot path: F from nodal displacements, nodal forces
from stresses.

numpy runs an elementwise operation as an inner loop over the LAST axis. With the natural
element-major layout ``(n_el, n_en, 2)`` that axis has length 2, and the loop overhead dominates.
These kernels keep the element index last — ``(2, n_en, n_el)`` for nodal vectors and
``(2, n_qp, n_en, n_el)`` for gradients — so every operation is a long loop over elements, and
the short loops (components, nodes) are unrolled in Python. Only F, which the material needs
element-major, is written back as ``(n_el, n_qp, 3, 3)``.

Formulas (per element e and quadrature point q, J ∈ {1, 2}):

    F_iJ = δ_iJ + Σ_a u_ia ∂N_a/∂X_J
    f_ia = Σ_q dV (P_i1 ∂N_a/∂X_1 + P_i2 ∂N_a/∂X_2)
"""

from __future__ import annotations

import numpy as np


def component_major(a: np.ndarray) -> np.ndarray:
    """``(n_el, ..., k)`` → contiguous ``(k, ..., n_el)`` (first and last axes swapped)."""
    return np.ascontiguousarray(np.moveaxis(np.moveaxis(a, -1, 0), 1, -1))


def gather(w: np.ndarray, cells_t: np.ndarray) -> np.ndarray:
    """Nodal vectors ``w (n_points, 2)`` at the nodes of each element: ``(2, n_en, n_el)``;
    ``cells_t`` is the transposed connectivity ``(n_en, n_el)``."""
    return np.take(w.T, cells_t, axis=1)


def nodal_gradient(gradients_t: np.ndarray, w_t: np.ndarray) -> np.ndarray:
    """``Σ_a w_ia ∂N_a/∂X_J`` as ``(2 i, 2 J, n_qp, n_el)``.

    ``gradients_t (2, n_qp, n_en, n_el)``, ``w_t (2, n_en, n_el)``.
    """
    out = np.empty((2, 2) + gradients_t.shape[1:2] + gradients_t.shape[3:])
    for i in range(2):
        for J in range(2):
            out[i, J] = (w_t[i][None] * gradients_t[J]).sum(axis=1)
    return out


def deformation_gradient(gradients_t: np.ndarray, u_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Plane-strain ``F (n_el, n_qp, 3, 3)`` (``F_zz = 1``) and its component-major view
    ``(3, 3, n_qp, n_el)`` from ``gradients_t (2, n_qp, n_en, n_el)``, ``u_t (2, n_en, n_el)``."""
    n_qp, n_el = gradients_t.shape[1], gradients_t.shape[3]
    F = np.zeros((n_el, n_qp, 3, 3))
    view = F.transpose(2, 3, 1, 0)
    view[:2, :2] = nodal_gradient(gradients_t, u_t)
    view[0, 0] += 1.0
    view[1, 1] += 1.0
    view[2, 2] = 1.0
    return F, view


def nodal_forces(stress_volume: np.ndarray, gradients_t: np.ndarray) -> np.ndarray:
    """``f_ia = Σ_q (dV P)_iJ ∂N_a/∂X_J``: ``(2 i, 2 J, n_qp, n_el)``, ``(2, n_qp, n_en, n_el)``
    → ``(2, n_en, n_el)``."""
    gx, gy = gradients_t[0], gradients_t[1]
    out = np.empty((2,) + gx.shape[1:])
    for i in range(2):
        f = stress_volume[i, 0][:, None] * gx + stress_volume[i, 1][:, None] * gy
        out[i] = f[0] if f.shape[0] == 1 else f.sum(axis=0)
    return out


def corner_areas(x_t: np.ndarray) -> np.ndarray:
    """``(x_(a+1) − x_a) × (x_(a−1) − x_a)`` at the 4 corners of quadrilaterals
    ``x_t (2, 4, n_el)``: ``(4, n_el)``, all positive for a convex counter-clockwise cell."""
    X, Y = x_t
    out = np.empty(X.shape)
    for a in range(4):
        n, p = (a + 1) % 4, (a + 3) % 4
        out[a] = (X[n] - X[a]) * (Y[p] - Y[a]) - (Y[n] - Y[a]) * (X[p] - X[a])
    return out
