"""Node-to-segment kinematics with first and second derivatives.

A slave node ``x_s`` and a master segment ``x_1 → x_2`` form a *contact pair*. With
``t = x_2 − x_1``, ``L = |t|``, the outward normal ``n = (t_y, −t_x)/L`` and ``d = x_s − x_1``,

* master coordinate (closest-point projection): ``ξ = d·t / L²``
* normal gap: ``g = d·n`` (negative when the slave has penetrated)

The local degrees of freedom of a pair are ``q = (x_s, x_1, x_2)``, 6 numbers. Everything is
first differentiated with respect to ``(d, t)`` (4 numbers) and then mapped with the constant
matrix ``B`` (``d = x_s − x_1``, ``t = x_2 − x_1``): ``∇_q = Bᵀ ∇_(d,t)``,
``∇²_q = Bᵀ ∇²_(d,t) B``. The formulas (with ``t̂ = t/L``):

* ``∂ξ/∂d = t/L²``, ``∂ξ/∂t = (d − 2ξt)/L²``,
  ``∂²ξ/∂d∂t = I/L² − 2 t tᵀ/L⁴``,
  ``∂²ξ/∂t² = −2[t (d − 2ξt)ᵀ + (d − 2ξt) tᵀ]/L⁴ − 2ξ I/L²``
* ``∂L/∂t = t̂``, ``∂²L/∂t² = (I − t̂ t̂ᵀ)/L``
* ``∂g/∂d = n``, ``∂g/∂t = −ξ n``, ``∂²g/∂d∂t = −t̂ nᵀ/L``,
  ``∂²g/∂t² = −g n nᵀ/L² + ξ (n t̂ᵀ + t̂ nᵀ)/L``

The ``∂²g`` and ``∂²ξ`` terms are the *geometric* part of the contact stiffness (rotation and
sliding of the segment) that simpler codes drop. ``∂g/∂q = (n, −(1−ξ)n, −ξn)`` shows that the
normal force is shared between the master nodes with the linear shape functions.

At a vertex (the closest point is a segment end) the pair is point-to-point: ``r = x_s − x_v``,
``g = σ|r|`` with the sign σ from the vertex pseudo-normal, and the contact normal ``r/|r|``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# (d, t) = B @ (x_s, x_1, x_2): d = x_s − x_1, t = x_2 − x_1
_I2 = np.eye(2)
_B = np.block([[_I2, -_I2, np.zeros((2, 2))], [np.zeros((2, 2)), -_I2, _I2]])  # (4, 6)


@dataclass(frozen=True)
class PairKinematics:
    """Gap, master coordinate and segment length of p pairs, with derivatives in q (6 dofs).

    Shapes: scalars ``(p,)``; gradients ``(p, 6)``; Hessians ``(p, 6, 6)``. ``normal`` and
    ``tangent`` are ``(p, 2)`` unit vectors of the segment.
    """

    gap: np.ndarray
    xi: np.ndarray
    length: np.ndarray
    normal: np.ndarray
    tangent: np.ndarray
    d_gap: np.ndarray
    d_xi: np.ndarray
    d_length: np.ndarray
    h_gap: np.ndarray
    h_xi: np.ndarray
    h_length: np.ndarray


def _hessian_to_q(h_dd, h_dt, h_tt) -> np.ndarray:
    """(p, 2, 2) blocks of the (d, t) Hessian → (p, 6, 6) Hessian in (x_s, x_1, x_2)."""
    top = np.concatenate([h_dd, h_dt], axis=2)
    bottom = np.concatenate([np.swapaxes(h_dt, 1, 2), h_tt], axis=2)
    h = np.concatenate([top, bottom], axis=1)  # (p, 4, 4)
    return np.einsum("ai,pab,bj->pij", _B, h, _B, optimize=True)


def segment_pair(xs: np.ndarray, x1: np.ndarray, x2: np.ndarray) -> PairKinematics:
    """Kinematics of slave points ``xs`` against segments ``x1→x2`` (all ``(p, 2)``).

    >>> k = segment_pair(np.array([[0.25, -0.1]]), np.array([[0.0, 0.0]]), np.array([[1.0, 0.0]]))
    >>> float(k.xi[0]), round(float(k.gap[0]), 12), k.d_gap[0].tolist()
    (0.25, 0.1, [0.0, -1.0, 0.0, 0.75, 0.0, 0.25])

    (the segment runs left to right, so the master body is above it and its outward normal
    points down: a point below it has a positive gap).
    """
    # one component at a time, (p,) arrays, so that every numpy call is a plain loop over the
    # pairs; the (p, 2) and (p, 6) results are transposed views of component-major blocks
    s_, a_, b_ = (np.asarray(v, dtype=float).T for v in (xs, x1, x2))    # (2, p) each
    p = s_.shape[1]
    tw = np.empty((4, p))                                                 # rows t_x, t_y, w_x, w_y
    tc, dc = np.subtract(b_, a_, out=tw[:2]), s_ - a_                     # t, d
    (tx, ty), (dx, dy) = tc, dc
    L2 = tx * tx + ty * ty
    L = np.sqrt(L2)
    grad = np.empty((4, 3, p))    # ∂(gap, ξ, L)/∂(d_x, d_y, t_x, t_y), filled in place
    thx, thy = np.divide(tc, L, out=grad[2:, 2])                          # t̂
    grad[0, 0] = thy                                                       # n = (t̂_y, −t̂_x)
    nx, ny = grad[0, 0], np.negative(thx, out=grad[1, 0])
    xi = (dx * tx + dy * ty) / L2
    g = dx * nx + dy * ny
    two_xi, minus_xi = 2.0 * xi, -xi
    wc = tw[2:]                                                           # w = d − 2ξt = g n − ξ t
    np.subtract(dx, two_xi * tx, out=wc[0])
    np.subtract(dy, two_xi * ty, out=wc[1])
    np.multiply(minus_xi, nx, out=grad[2, 0])
    np.multiply(minus_xi, ny, out=grad[3, 0])
    np.divide(tw, L2, out=grad[:, 1])                                     # (t, w)/L²
    grad[:2, 2] = 0.0
    in_q = (_B.T @ grad.reshape(4, 3 * p)).reshape(6, 3, p)               # ∇_q = Bᵀ ∇_(d,t)
    d_gap, d_xi, d_len = in_q[:, 0].T, in_q[:, 1].T, in_q[:, 2].T
    t, d, th, n, w = tc.T, dc.T, grad[2:, 2].T, grad[:2, 0].T, wc.T
    eye = np.broadcast_to(_I2, (p, 2, 2))
    outer = lambda a, b: a[:, :, None] * b[:, None, :]  # noqa: E731  (p,2)x(p,2) -> (p,2,2)
    zero22 = np.zeros((p, 2, 2))
    inv_L2, inv_L4 = (1.0 / L2)[:, None, None], (1.0 / L2 ** 2)[:, None, None]
    xi3 = xi[:, None, None]
    h_xi = _hessian_to_q(zero22, eye * inv_L2 - 2.0 * outer(t, t) * inv_L4,
                         -2.0 * (outer(t, w) + outer(w, t)) * inv_L4 - 2.0 * xi3 * eye * inv_L2)
    h_len = _hessian_to_q(zero22, zero22, (eye - outer(th, th)) / L[:, None, None])
    h_gap = _hessian_to_q(zero22, -outer(th, n) / L[:, None, None],
                          -g[:, None, None] * outer(n, n) * inv_L2
                          + xi3 * (outer(n, th) + outer(th, n)) / L[:, None, None])
    return PairKinematics(g, xi, L, n, th, d_gap, d_xi, d_len, h_gap, h_xi, h_len)


def vertex_pair(xs: np.ndarray, xv: np.ndarray, sign: np.ndarray, slot: np.ndarray,
                second: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """Point-to-point kinematics of slave points against segment ends.

    Parameters
    ----------
    xs, xv : (p, 2) slave points and the vertices closest to them.
    sign : (p,) ±1, the side of the vertex pseudo-normal the slave is on.
    slot : (p,) 1 or 2, whether the vertex is the segment's first or second node (its place
        in the pair's dofs ``(x_s, x_1, x_2)``).

    Returns
    -------
    gap : (p,) ``σ|x_s − x_v|``; normal : (p, 2) contact normal ``σ r/|r|``;
    d_gap : (p, 6); h_gap : (p, 6, 6) ``σ (I − r̂ r̂ᵀ)/|r|`` on the (s, v) blocks, or None.
    """
    r = xs - xv
    rho = np.hypot(r[:, 0], r[:, 1])
    rho_safe = np.where(rho > 0.0, rho, 1.0)
    normal = sign[:, None] * r / rho_safe[:, None]
    p = xs.shape[0]
    d_gap = np.zeros((p, 6))
    d_gap[:, 0:2] = normal
    columns = 2 * slot[:, None] + np.arange(2)[None, :]  # (p, 2) dofs of the vertex
    np.put_along_axis(d_gap, columns, -normal, axis=1)
    if not second:
        return sign * rho, normal, d_gap, None
    unit = r / rho_safe[:, None]
    block = (sign / rho_safe)[:, None, None] * (np.eye(2) - unit[:, :, None] * unit[:, None, :])
    h = np.zeros((p, 6, 6))
    h[:, 0:2, 0:2] = block
    rows = np.arange(p)[:, None, None]
    vi = columns[:, :, None]
    vj = columns[:, None, :]
    h[rows, vi, vj] = block
    h[rows, np.arange(2)[None, :, None], vj] = -block
    h[rows, vi, np.arange(2)[None, None, :]] = -block
    return sign * rho, normal, d_gap, h


def unit_normals(x: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Outward unit normals ``(t_y, −t_x)/|t|`` of segments, (p, 2)."""
    t = x[edges[:, 1]] - x[edges[:, 0]]
    return np.stack([t[:, 1], -t[:, 0]], axis=1) / np.hypot(t[:, 0], t[:, 1])[:, None]
