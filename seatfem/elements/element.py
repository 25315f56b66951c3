"""What every element knows: its cell type, shape functions and quadrature rules.

An element here is only the reference-cell part of the finite element method — interpolation
``u(ξ) = Σ_a N_a(ξ) u_a`` and where to sample the integrand. Everything that depends on the
mesh, the material or the deformation lives in :class:`seatfem.model.Body`.

Three rules per element, all ``(points (n_qp, 2), weights (n_qp,))``:

* ``quadrature_points / quadrature_weights`` — the stiffness rule (one point for ``Quad4R``);
* ``mass_quadrature`` — exact for ``N_a N_b det J`` (full rule even for reduced elements);
* ``error_quadrature`` — a rich rule for error norms in convergence studies.
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError


class Element:
    """Base of the element classes; subclasses fill in the class attributes and two methods."""

    cell_type: str = ""
    n_nodes: int = 0
    quadrature_points: np.ndarray
    quadrature_weights: np.ndarray
    mass_quadrature: tuple[np.ndarray, np.ndarray]
    error_quadrature: tuple[np.ndarray, np.ndarray]
    #: ``"quad4"`` and ``"tri3"`` have closed-form stable time steps; others use an eigenvalue bound
    time_step_formula: str = "eigenvalue"

    def shape_functions(self, xi: np.ndarray) -> np.ndarray:
        """``N_a(ξ)`` at points ``xi (n, 2)``: returns ``(n, n_nodes)``."""
        raise NotImplementedError

    def shape_gradients(self, xi: np.ndarray) -> np.ndarray:
        """``∂N_a/∂ξ_j`` at points ``xi (n, 2)``: returns ``(n, n_nodes, 2)``."""
        raise NotImplementedError

    def check_cells(self, cell_type: str, cells: np.ndarray) -> None:
        """Raise :class:`InputError` unless ``cells (n_el, k)`` are ``self.cell_type`` cells."""
        if cell_type != self.cell_type or np.ndim(cells) != 2 or np.shape(cells)[1] != self.n_nodes:
            raise InputError(f"element = {type(self).__name__} does not fit cell_type = "
                             f"{cell_type!r} with {np.shape(cells)[-1]} nodes per cell: it needs "
                             f"{self.cell_type!r} cells of {self.n_nodes} nodes")

    def __repr__(self) -> str:
        return f"{type(self).__name__}()"

    def __eq__(self, other) -> bool:
        """Same class with the same settings and rules (arrays compared by value).

        >>> from seatfem.elements import Quad4R
        >>> Quad4R() == Quad4R(), Quad4R() == Quad4R(coefficient=0.1)
        (True, False)
        """
        if type(other) is not type(self):
            return NotImplemented
        mine, theirs = vars(self), vars(other)
        return mine.keys() == theirs.keys() and all(_equal(mine[k], theirs[k]) for k in mine)

    def __hash__(self) -> int:
        return hash((type(self), repr(self)))      # repr names the settings


def _equal(a, b) -> bool:
    """``a == b`` for settings: arrays by value, tuples item by item."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    return a == b


def _points(xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Split ``xi (n, 2)`` into its two coordinate columns ``(n,)``, ``(n,)``."""
    xi = np.atleast_2d(np.asarray(xi, dtype=float))
    return xi[:, 0], xi[:, 1]
