"""Sparse direct solution of ``K x = b``, behind a one-method interface.

Newton's method, the static solver and the implicit integrators only ever call
``solver.solve(K, b)``. Any object with that method plugs in (a PARDISO or CHOLMOD wrapper,
an iterative solver); :class:`SuperLU` — scipy's ``splu`` — is the default.

A singular matrix (a body nobody holds, a mechanism) does not come back as a scipy traceback
or as a vector of NaN: :class:`SuperLU` raises :class:`seatfem.errors.NumericalFailure` whose
``equations`` attribute lists the equations that lost their pivot, and whose message says that
the system is unconstrained there. Callers that know what the equations mean (the static
solver maps them to nodes and components) re-raise it in their own words.

>>> import numpy as np, scipy.sparse as sp
>>> K = sp.csr_matrix(np.array([[2.0, -1.0], [-1.0, 2.0]]))
>>> SuperLU().solve(K, np.array([1.0, 1.0]))
array([1., 1.])
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from seatfem.errors import InputError, NumericalFailure


class LinearSolver(Protocol):
    """Anything that solves a sparse square system."""

    def solve(self, K: sp.spmatrix, b: np.ndarray) -> np.ndarray:
        """Return ``x`` with ``K x = b``; ``K`` is ``(n, n)`` sparse, ``b`` and ``x`` are ``(n,)``."""


class SingularSystem(NumericalFailure):
    """``K`` is singular: the listed equations (``equations``, int array) have no stiffness."""

    def __init__(self, equations: np.ndarray, detail: str = ""):
        self.equations = np.asarray(equations, dtype=np.int64)
        shown = ", ".join(str(e) for e in self.equations[:8])
        more = f" and {self.equations.size - 8} more" if self.equations.size > 8 else ""
        super().__init__(f"singular stiffness matrix: the system is unconstrained (a rigid-body "
                         f"mode or mechanism) at equations [{shown}{more}]{detail}")


def _zero_pivot_equations(K: sp.csc_matrix, pivot_tolerance: float) -> np.ndarray:
    """Equations with (numerically) no stiffness, found by a rank-revealing dense-free test.

    A null vector of ``K`` is sought with a few steps of inverse iteration on ``K + s I``
    (``s`` tiny); its large entries name the equations that move freely. Shapes: ``K`` is
    ``(n, n)``; the result is ``(k,)`` sorted equation numbers.
    """
    n = K.shape[0]
    scale = float(abs(K).max()) if K.nnz else 1.0
    empty = np.flatnonzero(abs(K).sum(axis=1).A1 <= pivot_tolerance * scale)
    if empty.size:
        return empty
    shifted = (K + (pivot_tolerance * scale) * sp.identity(n, format="csc")).tocsc()
    try:
        lu = spla.splu(shifted, permc_spec="MMD_AT_PLUS_A")
    except RuntimeError:
        return np.arange(n)
    rng = np.random.default_rng(0)
    x = rng.standard_normal(n)
    for _ in range(3):
        x = lu.solve(x)
        x /= np.abs(x).max()
    return np.flatnonzero(np.abs(x) > 1e-3)


class SuperLU:
    """scipy's SuperLU with a fill-reducing ordering; the default :class:`LinearSolver`.

    Parameters
    ----------
    ordering : str
        Column ordering passed to ``splu`` as ``permc_spec``: ``"MMD_AT_PLUS_A"`` (default: minimum
        degree on ``Kᵀ + K``, the right choice for the structurally symmetric matrices of FE) or
        ``"COLAMD"`` (general unsymmetric) or ``"NATURAL"``.
    symmetric : bool or None
        ``True`` turns on SuperLU's symmetric mode (diagonal pivots, no row interchanges: about
        twice as fast on SPD stiffness matrices). ``None`` (default) decides per matrix by testing
        ``max|K − Kᵀ| ≤ 1e-10 max|K|``.
    pivot_tolerance : float
        A pivot with ``|U_ii| ≤ pivot_tolerance · max|K|`` counts as zero (singular system);
        the same number scales the shift of the inverse iteration that names the free equations.

    A singular ``K`` is recognised by an exactly zero or a tiny pivot, or by a solution that is
    not finite or leaves a relative residual ``‖K x − b‖ / ‖b‖ > 1e-6``.
    """

    orderings = ("MMD_AT_PLUS_A", "COLAMD", "MMD_ATA", "NATURAL")

    def __init__(self, ordering: str = "MMD_AT_PLUS_A", symmetric: bool | None = None,
                 pivot_tolerance: float = 1e-13):
        if ordering not in self.orderings:
            raise InputError(f"ordering = {ordering!r} is not allowed: must be one of "
                             f"{', '.join(self.orderings)}")
        self.ordering = ordering
        self.symmetric = symmetric
        self.pivot_tolerance = pivot_tolerance

    def _is_symmetric(self, K: sp.csc_matrix) -> bool:
        """``wᵀ K v = vᵀ K w`` for two random vectors, to 1e-10 relative: two products instead
        of forming ``K − Kᵀ`` (an asymmetric ``K`` passes with probability zero)."""
        if self.symmetric is not None:
            return self.symmetric
        rng = np.random.default_rng(0)
        v, w = rng.standard_normal((2, K.shape[0]))
        Kv, Kw = K @ v, K @ w
        return abs(w @ Kv - v @ Kw) <= 1e-10 * np.linalg.norm(w) * np.linalg.norm(Kv)

    def factorize(self, K: sp.spmatrix):
        """Return the ``splu`` factor object of ``K`` ``(n, n)``; raise :class:`SingularSystem`."""
        if K.shape[0] != K.shape[1]:
            raise InputError(f"K.shape = {K.shape} is not allowed: must be square")
        K = sp.csc_matrix(K)
        if not np.all(np.isfinite(K.data)):
            raise NumericalFailure("stiffness matrix holds NaN or inf entries")
        symmetric = self._is_symmetric(K)
        options = {"SymmetricMode": True} if symmetric else {}
        try:
            lu = spla.splu(K, permc_spec=self.ordering,
                           diag_pivot_thresh=0.0 if symmetric else 1.0, options=options)
        except RuntimeError as error:  # "Factor is exactly singular"
            raise SingularSystem(_zero_pivot_equations(K, self.pivot_tolerance),
                                 f" ({error})") from None
        pivots = np.abs(lu.U.diagonal())
        scale = float(abs(K).max()) if K.nnz else 1.0
        if pivots.size and pivots.min() <= self.pivot_tolerance * scale:
            raise SingularSystem(_zero_pivot_equations(K, self.pivot_tolerance))
        return lu

    def solve(self, K: sp.spmatrix, b: np.ndarray) -> np.ndarray:
        """Return ``x`` ``(n,)`` with ``K x = b``; ``K`` ``(n, n)`` sparse, ``b`` ``(n,)``."""
        b = np.asarray(b, dtype=float)
        if b.shape != (K.shape[0],):
            raise InputError(f"b.shape = {b.shape} is not allowed: must be ({K.shape[0]},)")
        if K.shape[0] == 0:
            return np.zeros(0)
        K = sp.csc_matrix(K)
        x = self.factorize(K).solve(b)
        # a pivot lost to round-off does not stop SuperLU; it shows as a solution that is
        # huge or does not satisfy the equations
        residual = np.linalg.norm(K @ x - b)
        if not np.all(np.isfinite(x)) or residual > 1e-6 * np.linalg.norm(b):
            raise SingularSystem(_zero_pivot_equations(K, self.pivot_tolerance),
                                 f" (relative residual {residual / np.linalg.norm(b):.1e})")
        return x
