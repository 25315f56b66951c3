"""Element stable time steps of the explicit central-difference method (lumped mass).

In the current configuration ``x``, with dilatational wave speed ``c_d = √(M/ρ)``:

* one-point quadrilateral (Flanagan & Belytschko 1981): ``ω_max ≤ 2 c_d √(b·b)`` with ``b`` the
  centroid gradients ``b_1 = (y₂ − y₄, y₃ − y₁, y₄ − y₂, y₁ − y₃)/(2A)``,
  ``b_2 = (x₄ − x₂, x₁ − x₃, x₂ − x₄, x₃ − x₁)/(2A)``, so ``Δt = 1 / (c_d √(b·b))``;
* linear triangle: ``Δt = 4A / (√3 c_d √(Σ l_k²))`` (not the minimum altitude over c_d, which
  is not safe);
* any other element: ``Δt = 2/ω_max`` with ``ω_max² = λ_max(M_e⁻¹ K_e)``, the element
  eigenvalue bound (Irons), for an isotropic element of the current moduli
  (``λ = M − 2G``, ``G``) on the current geometry with the HRZ-lumped mass. It costs about
  5 µs per element (a batched 2n_en × 2n_en eigenvalue problem) against ~0.3 µs for the closed
  forms, so explicit runs should use ``Quad4R`` or ``Tri3``.

A damping fraction ``ξ`` of the highest mode (bulk viscosity) reduces each step by
``√(1 + ξ²) − ξ``.

>>> x_t = np.array([[[0.0], [1.0], [1.0], [0.0]], [[0.0], [0.0], [1.0], [1.0]]])  # (2, 4, 1)
>>> round(float(quad_time_steps(x_t, np.array([1.0]))[0]), 12)  # unit square: 1/√2
0.707106781187
"""

from __future__ import annotations

import numpy as np


def quad_time_steps(x_t: np.ndarray, wave_speed: np.ndarray) -> np.ndarray:
    """``Δt (n_el,)`` of one-point quadrilaterals with corners ``x_t (2, 4, n_el)``
    (component-major, see :mod:`.element_kernels`)."""
    X, Y = x_t
    dx13, dy13 = X[2] - X[0], Y[2] - Y[0]                             # diagonal 1 → 3
    dx24, dy24 = X[3] - X[1], Y[3] - Y[1]                             # diagonal 2 → 4
    area = 0.5 * (dx13 * dy24 - dx24 * dy13)
    # b·b = 2 (|d13|² + |d24|²) / (2A)²: each b entry is ± a diagonal component over 2A
    bb = 2.0 * (dx13**2 + dy13**2 + dx24**2 + dy24**2) / (2.0 * area) ** 2
    return 1.0 / (wave_speed * np.sqrt(bb))


def triangle_time_steps(x_t: np.ndarray, wave_speed: np.ndarray) -> np.ndarray:
    """``Δt (n_el,)`` of linear triangles with corners ``x_t (2, 3, n_el)`` (component-major)."""
    X, Y = x_t
    e1x, e1y, e2x, e2y = X[1] - X[0], Y[1] - Y[0], X[2] - X[0], Y[2] - Y[0]
    area = 0.5 * (e1x * e2y - e1y * e2x)
    e3x, e3y = e2x - e1x, e2y - e1y
    lengths2 = e1x**2 + e1y**2 + e2x**2 + e2y**2 + e3x**2 + e3y**2
    return 4.0 * area / (np.sqrt(3.0) * wave_speed * np.sqrt(lengths2))


def eigenvalue_time_steps(gradients: np.ndarray, volumes: np.ndarray, mass: np.ndarray,
                          dilatational: np.ndarray, shear: float) -> np.ndarray:
    """``Δt = 2/√λ_max(M⁻¹K)`` per element.

    Parameters
    ----------
    gradients : (n_el, n_qp, n_en, 2)  current ``∂N_a/∂x_j``
    volumes : (n_el, n_qp)             current ``dv``
    mass : (n_el, n_en)                lumped element masses (kg)
    dilatational : (n_el,)             ``M = K + 4G/3`` (Pa)
    shear : float                      ``G`` (Pa)
    """
    lam = dilatational - 2.0 * shear                                    # (n_el,)
    gx, gy = gradients[..., 0], gradients[..., 1]                        # (n_el, n_qp, n_en)
    n_el, _, n_en = gx.shape
    B = np.zeros(gx.shape[:2] + (3, 2 * n_en))
    B[:, :, 0, 0::2], B[:, :, 1, 1::2] = gx, gy
    B[:, :, 2, 0::2], B[:, :, 2, 1::2] = gy, gx
    D = np.zeros((n_el, 3, 3))
    D[:, :2, :2] = lam[:, None, None]
    D[:, 0, 0] += 2 * shear
    D[:, 1, 1] += 2 * shear
    D[:, 2, 2] = shear
    DB = (D[:, None] @ B) * volumes[..., None, None]                    # (n_el, n_qp, 3, 2 n_en)
    K = np.swapaxes(B.reshape(n_el, -1, 2 * n_en), 1, 2) @ DB.reshape(n_el, -1, 2 * n_en)
    s = 1.0 / np.sqrt(np.repeat(mass, 2, axis=1))                       # (n_el, 2 n_en)
    omega2 = np.linalg.eigvalsh(s[:, :, None] * K * s[:, None, :])[:, -1]
    return 2.0 / np.sqrt(np.maximum(omega2, np.finfo(float).tiny))


def element_lengths(formula: str, x_t: np.ndarray, area: np.ndarray) -> np.ndarray:
    """Characteristic element length ``L_e = c_d Δt_e`` (n_el,) in m of cells ``x_t (2, n_en,
    n_el)`` in the current configuration, by the element's ``time_step_formula`` ("quad4",
    "tri3"; any other: ``√A / 2`` of the reference areas ``area (n_el,)``)."""
    if formula == "quad4":
        return quad_time_steps(x_t, 1.0)
    if formula == "tri3":
        return triangle_time_steps(x_t, 1.0)
    return np.sqrt(area) / 2.0


def viscous_reduction(xi: np.ndarray) -> np.ndarray:
    """``√(1 + ξ²) − ξ`` (≤ 1 for ξ ≥ 0), ``(...)``."""
    return np.sqrt(1.0 + xi * xi) - xi
