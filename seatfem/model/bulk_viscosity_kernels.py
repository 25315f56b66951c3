"""Bulk-viscosity kernels of a body: the volumetric rate, the pressure's stress and its damping.

Component-major like :mod:`.element_kernels`: ``F2``, ``Ḟ`` and stresses are ``(2, 2, n_qp,
n_el)``, scalars per point ``(n_qp, n_el)``. With ``cof F = J F⁻ᵀ = [[F₂₂, −F₂₁], [−F₁₂, F₁₁]]``
no inverse is needed:

    ε̇_vol = tr(Ḟ F⁻¹) = (Ḟ : cof F) / J
    dV P_bv = dV J p F⁻ᵀ = p dV cof F
    C_(ai)(bk) = Σ_q (∂p/∂ε̇_vol) J dV ∂N_a/∂x_i ∂N_b/∂x_k     (∂f/∂v of the pressure force)

>>> F2 = np.eye(2).reshape(2, 2, 1, 1); Fd = 0.1 * F2              # uniform expansion rate
>>> float(volumetric_rate(Fd, F2, np.ones((1, 1)))[0, 0])
0.2
"""

from __future__ import annotations

import numpy as np


def volumetric_rate(Fd: np.ndarray, F2: np.ndarray, J: np.ndarray) -> np.ndarray:
    """``ε̇_vol (n_qp, n_el)`` in 1/s from ``Ḟ``, ``F (2, 2, n_qp, n_el)`` and ``J (n_qp, n_el)``.

    The four products ``Ḟ_iJ F_(1−i)(1−J)`` come from one operation: flattened, the components
    of ``F`` in reverse order are ``(F₂₂, F₂₁, F₁₂, F₁₁)``."""
    products = _flat(Fd) * _flat(F2)[::-1]
    rate = np.subtract(products[0], products[1])
    rate -= products[2]
    rate += products[3]
    rate /= J
    return rate


def add_pressure_stress(stress_volume: np.ndarray, pdV: np.ndarray, F2: np.ndarray) -> None:
    """Add ``p dV cof F`` into ``stress_volume (2, 2, n_qp, n_el)``; ``pdV (n_qp, n_el)`` in N·m.

    Flattened to ``(xx, xy, yx, yy)``, the diagonal ``[::3]`` takes ``(F₂₂, F₁₁)`` and the
    off-diagonal ``[1:3]`` minus ``(F₂₁, F₁₂)``: two operations each."""
    flat, F = _flat(stress_volume), _flat(F2)
    flat[::3] += pdV * F[3::-3]
    flat[1:3] -= pdV * F[2:0:-1]


def _flat(a: np.ndarray) -> np.ndarray:
    """``(2, 2, ...)`` as ``(4, ...)`` in the order xx, xy, yx, yy: a view of ``a`` (an error,
    not a silent copy, when its strides do not allow one, since results are written into it)."""
    view = a.view()
    view.shape = (4,) + a.shape[2:]
    return view


def damping_matrices(gradients: np.ndarray, F2: np.ndarray, J: np.ndarray,
                     slope: np.ndarray) -> np.ndarray:
    """Element damping matrices ``(n_el, 2 n_en, 2 n_en)`` (rows ``2 a + i``).

    ``gradients (n_el, n_qp, n_en, 2)`` are the reference ``∂N_a/∂X_J``, ``slope (n_el, n_qp)``
    is ``(∂p/∂ε̇_vol) J dV`` in N·s·m.
    """
    cof = np.stack([np.stack([F2[1, 1], -F2[1, 0]]), np.stack([-F2[0, 1], F2[0, 0]])])
    inv_t = np.moveaxis(cof / J, (0, 1, 2, 3), (3, 2, 1, 0))        # F⁻¹ (n_el, n_qp, 2, 2)
    current = gradients @ inv_t                                      # ∂N_a/∂x_j
    C = np.einsum("eqai,eqbk,eq->eaibk", current, current, slope, optimize=True)
    return C.reshape(C.shape[0], 2 * C.shape[1], -1)
