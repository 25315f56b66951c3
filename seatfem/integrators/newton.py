"""Newton–Raphson with an energy line search, on any residual/tangent pair.

Solve ``r(x) = 0`` for ``x`` ``(n,)``: at each iterate solve ``J Δx = −r`` (``J = ∂r/∂x``) and
step ``x ← x + η Δx``. Quadratic convergence near the solution when ``J`` is the consistent
tangent; the line search picks ``η < 1`` only when the full step overshoots.

Convergence (both must hold at iterate ``k``; defaults in brackets)

* force:  ``‖r_k‖₂ ≤ force_tol · R``  [1e-8], with ``R = max(reference_force, ‖r_0‖₂)``, or
  ``‖r_k‖₂ ≤ force_atol`` [0] outright;
* energy: ``|Δx_(k−1) · r_k| ≤ energy_tol · E``  [1e-12], with
  ``E = max(|Δx_0 · r_0|, reference_force · ‖Δx_0‖)`` — the work the remaining out-of-balance
  force does over the last correction, relative to the work of the first one. It guards against
  a small residual on a soft mode whose displacement is still wrong, and needs one correction.

A start that already passes the force test against a given ``reference_force`` is accepted
with no correction (the caller's predictor was exact).

Line search (Crisfield's energy form): along ``Δx`` let ``g(η) = Δx · r(x + η Δx)``; ``g(0) < 0``
when ``J`` is positive definite. A step is accepted when ``|g(η)| ≤ line_search_tol · |g(0)|``
[0.8] or when ``g(η) < 0`` (still downhill); otherwise ``η`` shrinks by regula falsi between 0
and ``η`` (kept within ``[0.1 η, 0.9 η]``), at most ``max_line_search`` [8] times. A trial point
where ``fun`` raises :class:`seatfem.errors.NumericalFailure` (an element turned inside out)
halves ``η``.

``fun`` is always last called at the returned ``x``, so a caller that keeps the trial state of
its last evaluation holds the state of the solution.

>>> import numpy as np, scipy.sparse as sp
>>> def fun(x):  # r = x³ − 8, J = 3x²
...     return x**3 - 8.0, sp.csr_matrix(np.diag(3.0 * x**2))
>>> result = newton(fun, np.array([1.0]))
>>> result.converged, round(float(result.x[0]), 12)
(True, 2.0)
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from seatfem.errors import NumericalFailure
from seatfem.integrators.linear_solver import LinearSolver, SuperLU

Residual = Callable[[np.ndarray], tuple[np.ndarray, sp.spmatrix]]


@dataclass
class NewtonResult:
    """Outcome of :func:`newton`.

    Attributes
    ----------
    x : (n,) array
        Last accepted iterate (the solution when ``converged``).
    converged : bool
    iterations : int
        Number of linear solves (corrections) taken.
    residual_norms : list of float
        ``‖r_k‖₂`` at every accepted iterate, ``k = 0 … iterations``.
    energy_norms : list of float
        ``|Δx_k · r_k|`` of every correction, ``k = 0 … iterations − 1``.
    step_lengths : list of float
        Line-search factor ``η`` of every correction.
    residual : (n,) array
        ``r`` at ``x``.
    reason : str
        Why the iteration stopped.
    """

    x: np.ndarray
    converged: bool
    iterations: int
    residual_norms: list[float] = field(default_factory=list)
    energy_norms: list[float] = field(default_factory=list)
    step_lengths: list[float] = field(default_factory=list)
    residual: np.ndarray | None = None
    reason: str = ""


class LatestWarnings:
    """``fun`` with the warnings of its latest call held back (:meth:`emit` passes them on).

    >>> import warnings
    >>> def fun(x):
    ...     if x > 1.0:
    ...         warnings.warn(f"trial point {x}")
    ...     return x
    >>> latest = LatestWarnings(fun)
    >>> latest(2.0), latest(1.0), latest.caught
    (2.0, 1.0, [])
    """

    def __init__(self, fun: Residual):
        self.fun, self.caught = fun, []

    def __call__(self, x):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                return self.fun(x)
            finally:
                self.caught = list(caught)

    def emit(self) -> None:
        """Issue the held warnings again, through the caller's warning filters."""
        for w in self.caught:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)


def _line_search(fun: Residual, x, dx, r0, first, tol, max_steps):
    """Return ``(η, r, J)`` of the accepted point ``x + η dx``; ``first`` is ``fun(x + dx)``
    or None when it raised."""
    g0 = float(dx @ r0)
    eta, low = 1.0, 0.0
    trial = first
    for _ in range(max_steps + 1):
        if trial is None:
            eta_new = 0.5 * eta
        else:
            r, J = trial
            if not np.all(np.isfinite(r)):
                eta_new = 0.5 * eta
            else:
                g = float(dx @ r)
                if g0 >= 0.0 or g <= 0.0 or abs(g) <= tol * abs(g0):
                    return eta, r, J
                eta_new = low + (eta - low) * g0 / (g0 - g)
                eta_new = min(max(eta_new, low + 0.1 * (eta - low)), low + 0.9 * (eta - low))
        eta = eta_new
        try:
            trial = fun(x + eta * dx)
        except NumericalFailure:
            trial = None
    if trial is None or not np.all(np.isfinite(trial[0])):
        return None
    return (eta, *trial)


def newton(fun: Residual, x0: np.ndarray, *, solver: LinearSolver | None = None,
           force_tol: float = 1e-8, force_atol: float = 0.0, energy_tol: float = 1e-12,
           reference_force: float = 0.0, max_iterations: int = 25, line_search: bool = True,
           line_search_tol: float = 0.8, max_line_search: int = 8) -> NewtonResult:
    """Solve ``r(x) = 0`` by Newton–Raphson with line search.

    Parameters
    ----------
    fun : callable
        ``fun(x) -> (r, J)``: residual ``(n,)`` and its sparse Jacobian ``J = ∂r/∂x`` ``(n, n)``.
        It may raise :class:`NumericalFailure` at a bad trial point (the line search backs off).
    x0 : (n,) array
        Starting point (not modified).
    solver : LinearSolver, optional
        Solves ``J Δx = −r``; default :class:`SuperLU`.
    force_tol, force_atol, energy_tol, reference_force
        Convergence tolerances, see the module notes.
    max_iterations : int
        Corrections allowed before giving up (``converged = False``).
    line_search : bool
        ``False`` always takes the full step ``η = 1``.
    line_search_tol, max_line_search
        Acceptance ratio ``|g(η)/g(0)|`` and the most back-off steps per correction.

    Returns
    -------
    NewtonResult
        Never raises for non-convergence: check ``converged`` (the static solver cuts back).

    Warnings that ``fun`` issues are held back and, when the solve converges, only those of its
    last call — at the returned ``x`` — are passed on: the trial points on the way are not the
    solution (a contact may overlap deeply at one of them). A solve that does not converge
    passes none on; its caller cuts back or fails. (``warnings.catch_warnings`` is not
    thread-safe: two solves in threads of one process may lose warnings.)
    """
    latest = LatestWarnings(fun)
    result = _iterate(latest, x0, solver, force_tol, force_atol, energy_tol, reference_force,
                      max_iterations, line_search, line_search_tol, max_line_search)
    if result.converged:
        latest.emit()
    return result


def _iterate(fun, x0, solver, force_tol, force_atol, energy_tol, reference_force,
             max_iterations, line_search, line_search_tol, max_line_search) -> NewtonResult:
    """The iterations of :func:`newton` (its parameters, in order)."""
    solver = SuperLU() if solver is None else solver
    x = np.array(x0, dtype=float)
    r, J = fun(x)
    result = NewtonResult(x=x, converged=False, iterations=0, residual=r)
    norm = float(np.linalg.norm(r))
    result.residual_norms.append(norm)
    if not np.isfinite(norm):
        result.reason = "residual is NaN or inf at the start"
        return result
    scale = max(reference_force, norm)
    energy0 = None
    for k in range(max_iterations + 1):
        force_ok = norm <= force_atol or norm <= force_tol * scale
        if norm <= force_atol or norm == 0.0:
            result.converged, result.reason = True, "force norm below force_atol"
            return result
        if k == 0 and force_ok and reference_force > 0.0:
            result.converged, result.reason = True, "start already balanced to force_tol"
            return result
        if k > 0 and force_ok and abs(float(dx_applied @ r)) <= energy_tol * energy0:
            result.converged, result.reason = True, "force and energy norms below tolerance"
            return result
        if k == max_iterations:
            break
        dx = solver.solve(J, -r)
        energy = abs(float(dx @ r))
        result.energy_norms.append(energy)
        if energy0 is None:
            energy0 = max(energy, reference_force * float(np.linalg.norm(dx)),
                          np.finfo(float).tiny)
        try:
            first = fun(x + dx)
        except NumericalFailure:
            if not line_search:
                raise
            first = None
        if line_search:
            accepted = _line_search(fun, x, dx, r, first, line_search_tol, max_line_search)
            if accepted is None:
                result.reason = f"line search found no admissible point at iteration {k + 1}"
                return result
            eta, r, J = accepted
        else:
            eta, (r, J) = 1.0, first
        dx_applied = eta * dx
        x = x + dx_applied
        norm = float(np.linalg.norm(r))
        result.x, result.residual, result.iterations = x, r, k + 1
        result.residual_norms.append(norm)
        result.step_lengths.append(eta)
        if not np.isfinite(norm):
            result.reason = f"residual became NaN or inf at iteration {k + 1}"
            return result
    result.reason = f"not converged in {max_iterations} iterations (‖r‖ = {norm:.3e})"
    return result
