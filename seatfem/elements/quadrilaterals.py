"""Quadrilaterals: bilinear ``Quad4`` (2×2 Gauss), one-point ``Quad4R``, biquadratic ``Quad9``.

Reference square ``[−1, 1]²``; corners counter-clockwise from (−1, −1). Bilinear shape
functions ``N_a = ¼ (1 + ξ_a ξ)(1 + η_a η)``. ``Quad9`` is the tensor product of the 1D
quadratic Lagrange functions ``l_−1 = ξ(ξ − 1)/2, l_0 = 1 − ξ², l_1 = ξ(ξ + 1)/2`` with nodes
corners, mid-edges (edges 0–1, 1–2, 2–3, 3–0), centre (VTK / gmsh order).

``Quad4R`` integrates the stiffness at the centroid only. That cures volumetric and shear
locking, but leaves two zero-energy *hourglass* modes per element, ``u_x = h`` and ``u_y = h``
with ``h = (1, −1, 1, −1)``. Flanagan & Belytschko (1981) resist them with forces along the
hourglass shape vectors

    γ_a = ¼ [h_a − (h · x) b_xa − (h · y) b_ya],     b_ja = ∂N_a/∂x_j at the centroid,

which are orthogonal to every linear field (``γ · 1 = γ · x = γ · y = 0``), so the control does
not spoil the patch test. The forces themselves (stiffness or viscous form) are made in
:mod:`seatfem.model.hourglass`; this class holds only the choice and its coefficient.
"""

from __future__ import annotations

import numpy as np

from seatfem.elements.element import Element, _points
from seatfem.elements.quadrature import square_rule
from seatfem.errors import InputError, check_range

_CORNERS = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
HOURGLASS_BASE = np.array([1.0, -1.0, 1.0, -1.0])


class Quad4(Element):
    """Four-node bilinear quadrilateral (CPE4-like), full 2×2 Gauss integration."""

    cell_type, n_nodes = "quad4", 4

    def __init__(self):
        self.quadrature_points, self.quadrature_weights = square_rule(2)
        self.mass_quadrature = square_rule(2)
        self.error_quadrature = square_rule(4)

    def shape_functions(self, xi):
        x, y = _points(xi)
        return 0.25 * (1 + np.outer(x, _CORNERS[:, 0])) * (1 + np.outer(y, _CORNERS[:, 1]))

    def shape_gradients(self, xi):
        x, y = _points(xi)
        dxi = 0.25 * _CORNERS[:, 0] * (1 + np.outer(y, _CORNERS[:, 1]))
        deta = 0.25 * _CORNERS[:, 1] * (1 + np.outer(x, _CORNERS[:, 0]))
        return np.stack([dxi, deta], axis=2)


class Quad4R(Quad4):
    """One-point ``Quad4`` (CPE4R-like) with Flanagan–Belytschko hourglass control.

    Parameters
    ----------
    hourglass : {"stiffness", "viscous", None}
        ``"stiffness"``: ``Q = κ_s q`` with ``κ_s = c · 2G · A t (b · b)`` (an elastic spring on
        the hourglass amplitude ``q = γ · u``, ``G`` the small-strain shear modulus);
        ``"viscous"``: ``Q = κ_v q̇`` with ``κ_v = c · ρ c_d A t √(b · b)``;
        ``None``: no control (shows the zero-energy modes — for teaching only).
    coefficient : float
        ``c`` in ``[0, 1]``; default 0.05.
    """

    time_step_formula = "quad4"

    def __init__(self, hourglass: str | None = "stiffness", coefficient: float = 0.05):
        super().__init__()
        if hourglass not in ("stiffness", "viscous", None):
            raise InputError(f"hourglass = {hourglass!r} is not allowed: must be 'stiffness', "
                             f"'viscous' or None")
        self.hourglass = hourglass
        self.coefficient = check_range("coefficient", coefficient, 0.0, 1.0)
        self.quadrature_points, self.quadrature_weights = square_rule(1)

    def hourglass_vectors(self, x: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Flanagan–Belytschko ``γ (n_el, 4)`` from corner coordinates ``x (n_el, 4, 2)`` and
        centroid gradients ``b (n_el, 4, 2)`` (``b[e, a, j] = ∂N_a/∂x_j``)."""
        hx = np.einsum("a,eaj->ej", HOURGLASS_BASE, x)               # (n_el, 2): h·x, h·y
        return 0.25 * (HOURGLASS_BASE - np.einsum("ej,eaj->ea", hx, b))

    def __repr__(self) -> str:
        return f"Quad4R(hourglass={self.hourglass!r}, coefficient={self.coefficient})"


def _lagrange2(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """1D quadratic Lagrange functions on nodes (−1, 0, 1) and their derivatives: (n, 3) each."""
    values = np.stack([0.5 * t * (t - 1), 1 - t * t, 0.5 * t * (t + 1)], axis=1)
    slopes = np.stack([t - 0.5, -2 * t, t + 0.5], axis=1)
    return values, slopes


# index (i, j) into the 1D functions (0 ↔ −1, 1 ↔ 0, 2 ↔ +1) of each Quad9 node
_Q9 = np.array([[0, 0], [2, 0], [2, 2], [0, 2], [1, 0], [2, 1], [1, 2], [0, 1], [1, 1]])


class Quad9(Element):
    """Nine-node biquadratic Lagrange quadrilateral, 3×3 Gauss integration."""

    cell_type, n_nodes = "quad9", 9

    def __init__(self):
        self.quadrature_points, self.quadrature_weights = square_rule(3)
        self.mass_quadrature = square_rule(3)
        self.error_quadrature = square_rule(5)

    def shape_functions(self, xi):
        x, y = _points(xi)
        lx, _ = _lagrange2(x)
        ly, _ = _lagrange2(y)
        return lx[:, _Q9[:, 0]] * ly[:, _Q9[:, 1]]

    def shape_gradients(self, xi):
        x, y = _points(xi)
        lx, dx = _lagrange2(x)
        ly, dy = _lagrange2(y)
        return np.stack([dx[:, _Q9[:, 0]] * ly[:, _Q9[:, 1]],
                         lx[:, _Q9[:, 0]] * dy[:, _Q9[:, 1]]], axis=2)
