"""Quadrature rules on the reference cells.

* the square ``[−1, 1]²``: tensor-product Gauss–Legendre, ``n × n`` points, exact for
  polynomials of degree ``2n − 1`` in each variable;
* the triangle ``{ξ, η ≥ 0, ξ + η ≤ 1}`` (area ½): symmetric rules of degree 1 (centroid),
  2 (three interior points) and 5 (seven points, Radon / Hammer–Marlowe–Stroud).

Every rule returns ``points (n_qp, 2)`` and ``weights (n_qp,)``; the weights sum to the
reference area (4 or ½).

>>> points, weights = square_rule(2)
>>> points.shape, float(weights.sum())
((4, 2), 4.0)
>>> float(triangle_rule(5)[1].sum())
0.5
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError


def square_rule(n: int) -> tuple[np.ndarray, np.ndarray]:
    """``n × n`` Gauss points on ``[−1, 1]²``, ordered with ξ fastest: ``(n², 2)``, ``(n²,)``."""
    if n < 1:
        raise InputError(f"n = {n!r} is not allowed: must be >= 1")
    x, w = np.polynomial.legendre.leggauss(n)
    xi, eta = np.meshgrid(x, x, indexing="xy")
    return np.stack([xi.ravel(), eta.ravel()], axis=1), np.outer(w, w).ravel()


def triangle_rule(degree: int) -> tuple[np.ndarray, np.ndarray]:
    """A symmetric rule exact to ``degree`` ∈ {1, 2, 5} on the unit triangle."""
    if degree <= 1:
        return np.array([[1.0 / 3.0, 1.0 / 3.0]]), np.array([0.5])
    if degree == 2:
        return (np.array([[1 / 6, 1 / 6], [2 / 3, 1 / 6], [1 / 6, 2 / 3]]), np.full(3, 1 / 6))
    if degree <= 5:
        s15 = np.sqrt(15.0)
        a1, a2 = (6.0 - s15) / 21.0, (6.0 + s15) / 21.0
        w1, w2 = (155.0 - s15) / 2400.0, (155.0 + s15) / 2400.0
        points = np.array([[1 / 3, 1 / 3],
                           [a1, a1], [1 - 2 * a1, a1], [a1, 1 - 2 * a1],
                           [a2, a2], [1 - 2 * a2, a2], [a2, 1 - 2 * a2]])
        return points, np.array([9 / 80, w1, w1, w1, w2, w2, w2])
    raise InputError(f"degree = {degree!r} is not allowed: must be <= 5")
