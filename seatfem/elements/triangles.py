"""Triangles: the linear ``Tri3`` (constant strain) and the quadratic ``Tri6``.

Reference triangle with corners (0, 0), (1, 0), (0, 1); area coordinates
``L1 = 1 − ξ − η``, ``L2 = ξ``, ``L3 = η``. ``Tri6`` adds mid-edge nodes on edges 0–1, 1–2, 2–0
(VTK / gmsh order).

* ``Tri3``: ``N_a = L_a``; one quadrature point (the strain is constant).
* ``Tri6``: corners ``N = L(2L − 1)``, mid-edges ``N = 4 L_i L_j``; three-point rule
  (degree 2: exact stiffness on straight-sided cells for a linear material).

>>> (Tri6().shape_functions([[0.5, 0.0]]).round(12) + 0.0).tolist()
[[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]]
"""

from __future__ import annotations

import numpy as np

from seatfem.elements.element import Element, _points
from seatfem.elements.quadrature import triangle_rule


class Tri3(Element):
    """Three-node linear triangle (CPE3-like), one quadrature point."""

    cell_type, n_nodes, time_step_formula = "tri3", 3, "tri3"

    def __init__(self):
        self.quadrature_points, self.quadrature_weights = triangle_rule(1)
        self.mass_quadrature = triangle_rule(2)
        self.error_quadrature = triangle_rule(5)

    def shape_functions(self, xi):
        x, y = _points(xi)
        return np.stack([1.0 - x - y, x, y], axis=1)

    def shape_gradients(self, xi):
        x, _ = _points(xi)
        grad = np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]])
        return np.broadcast_to(grad, (x.size, 3, 2)).copy()


class Tri6(Element):
    """Six-node quadratic triangle (CPE6-like), three-point rule."""

    cell_type, n_nodes = "tri6", 6

    def __init__(self):
        self.quadrature_points, self.quadrature_weights = triangle_rule(2)
        self.mass_quadrature = triangle_rule(5)
        self.error_quadrature = triangle_rule(5)

    def shape_functions(self, xi):
        x, y = _points(xi)
        L1, L2, L3 = 1.0 - x - y, x, y
        return np.stack([L1 * (2 * L1 - 1), L2 * (2 * L2 - 1), L3 * (2 * L3 - 1),
                         4 * L1 * L2, 4 * L2 * L3, 4 * L3 * L1], axis=1)

    def shape_gradients(self, xi):
        x, y = _points(xi)
        L1 = 1.0 - x - y
        # ∂/∂ξ and ∂/∂η with ∂L1 = (−1, −1), ∂L2 = (1, 0), ∂L3 = (0, 1)
        dxi = np.stack([-(4 * L1 - 1), 4 * x - 1, 0 * x, 4 * (L1 - x), 4 * y, -4 * y], axis=1)
        deta = np.stack([-(4 * L1 - 1), 0 * x, 4 * y - 1, -4 * x, 4 * x, 4 * (L1 - y)], axis=1)
        return np.stack([dxi, deta], axis=2)
