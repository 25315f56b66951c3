"""Quasi-static equilibrium ``f_int(q) = f_ext(q, t)`` of any :class:`MechanicalSystem`,
by load stepping in pseudo-time with Newton–Raphson and automatic cut-back.

Each increment ``t → t + Δt``:

1. prescribed dofs ``p`` jump to their values at ``t + Δt`` (``Δq_p``); the free dofs ``f`` get
   the linear predictor ``K_ff Δq_f = −(r_f + K_fp Δq_p)`` from the tangent of the last converged
   state (``r = f_int − f_ext(t + Δt)``), so the first Newton evaluation is already close;
2. :func:`~seatfem.integrators.newton.newton` drives ``r_f(q) = 0`` (velocity zero, history
   variables advancing by ``Δt``);
3. if Newton fails (no convergence, an inverted element, a singular tangent), the increment is
   retried from the last converged state with ``Δt ← cutback · Δt``, at most ``max_cutbacks``
   times in a row; after two easy increments in a row (at most a third of Newton's
   iteration limit) the step grows back by ``1/cutback``,
   never beyond the nominal ``(t_end − t0)/steps``.

The loads and prescribed values follow the system's own amplitudes in pseudo-time (or, with
``ramp_loads``, the external force grows with the load factor). The result
holds every increment's residual history and the reactions ``r = f_int − f_ext`` (nonzero on
prescribed dofs) at the end.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from seatfem.errors import InputError, NumericalFailure, check_range
from seatfem.integrators.linear_solver import LinearSolver, SingularSystem, SuperLU
from seatfem.integrators.newton import newton
from seatfem.integrators.system import MechanicalSystem


@dataclass
class Increment:
    """One attempted increment: pseudo-times, outcome and Newton's residual norms."""

    t_start: float
    t_end: float
    converged: bool
    iterations: int
    residual_norms: list[float]
    reason: str = ""


@dataclass
class StaticResult:
    """Final ``q (n_dof,)``, ``state``, reactions ``(n_dof,)`` and every attempted increment."""

    q: np.ndarray
    state: Any
    t: float
    reactions: np.ndarray
    increments: list[Increment] = field(default_factory=list)

    @property
    def accepted(self) -> list[Increment]:
        return [i for i in self.increments if i.converged]


class Static:
    """Load-stepping Newton solver.

    Parameters
    ----------
    system : MechanicalSystem
    steps : int
        Nominal number of equal increments over ``[t0, t_end]`` (default 10).
    solver : LinearSolver
        Default :class:`SuperLU`.
    cutback : float
        Step reduction factor on failure, in (0, 1) (default 0.5).
    max_cutbacks : int
        Consecutive failures allowed before :class:`NumericalFailure` (default 8).
    ramp_loads : bool
        ``True`` scales the system's external force by the load factor
        ``λ = (t − t0)/(t_end − t0)`` (for loads that are constant in time, such as gravity);
        ``False`` (default) takes it as the system gives it at each pseudo-time.
    newton_options
        Passed to :func:`newton` (e.g. ``force_tol``, ``energy_tol``, ``max_iterations``);
        ``max_iterations`` defaults to 15 here.
    """

    def __init__(self, system: MechanicalSystem, steps: int = 10, *,
                 solver: LinearSolver | None = None, cutback: float = 0.5,
                 max_cutbacks: int = 8, ramp_loads: bool = False, **newton_options):
        if int(steps) != steps or steps < 1:
            raise InputError(f"steps = {steps!r} is not allowed: must be an integer >= 1")
        self.system, self.steps = system, int(steps)
        self.solver = SuperLU() if solver is None else solver
        self.cutback = check_range("cutback", cutback, 0.0, 1.0, low_open=True, high_open=True)
        self.max_cutbacks = int(max_cutbacks)
        self.ramp_loads = bool(ramp_loads)
        self._span = (0.0, 1.0)
        self.newton_options = {"max_iterations": 15, **newton_options}
        self._last = None       # (q, f_int, K) of the last converged increment, for the predictor

    def _describe(self, dofs: np.ndarray) -> str:
        name = getattr(self.system, "describe_dof", lambda d: f"dof {d}")
        shown = "; ".join(name(int(d)) for d in dofs[:6])
        return shown + (f"; and {dofs.size - 6} more" if dofs.size > 6 else "")

    def solve(self, t_end: float = 1.0, *, t0: float = 0.0, q0: np.ndarray | None = None,
              state: Any = None,
              on_increment: Callable[[float, np.ndarray, Any, np.ndarray], None] | None = None
              ) -> StaticResult:
        """Advance from ``t0`` (with ``q0``, ``state``; defaults: zero and the initial state)
        to ``t_end``. ``on_increment(t, q, state, reactions)`` is called after every
        converged increment."""
        sys = self.system
        check_range("t_end", t_end, t0, low_open=True)
        q = np.zeros(sys.n_dof) if q0 is None else np.array(q0, dtype=float)
        state = sys.initial_state() if state is None else state
        zero_v = np.zeros(sys.n_dof)
        nominal = (t_end - t0) / self.steps
        self._span = (t0, t_end)
        t, dt, easy, failures = t0, nominal, 0, 0
        history: list[Increment] = []
        first, self._last = True, None
        while t < t_end - 1e-12 * nominal:
            dt = min(dt, t_end - t)
            t_new = t + dt if t_end - (t + dt) > 1e-12 * nominal else t_end
            try:
                q_new, state_new, record = self._increment(q, state, t, t_new, zero_v, first)
            except SingularSystem as error:
                if first:
                    raise InputError(f"system is unconstrained: no stiffness at "
                                     f"{self._describe(error.equations)}; add Dirichlet "
                                     f"conditions that hold it") from None
                record = Increment(t, t_new, False, 0, [], str(error))
            except NumericalFailure as error:
                record = Increment(t, t_new, False, 0, [], str(error))
            history.append(record)
            if record.converged:
                q, state, t, failures, first = q_new, state_new, t_new, 0, False
                quick = record.iterations <= self.newton_options["max_iterations"] // 3
                easy = easy + 1 if quick else 0
                if easy >= 2:
                    dt, easy = min(dt / self.cutback, nominal), 0
                if on_increment is not None:
                    on_increment(t, q, state, self._reactions(q, state, t, zero_v))
                continue
            failures += 1
            easy = 0
            if failures > self.max_cutbacks:
                raise NumericalFailure(f"static solution failed after {self.max_cutbacks} "
                                       f"cut-backs (Δt = {dt:.3g}): {record.reason}", time=t)
            dt *= self.cutback
        reactions = self._reactions(q, state, t, zero_v)
        return StaticResult(q=q, state=state, t=t, reactions=reactions, increments=history)

    def _external(self, q: np.ndarray, t: float) -> np.ndarray:
        """The system's external force at ``t``, times the load factor when ``ramp_loads``."""
        f = self.system.external_force(q, t)
        if self.ramp_loads:
            t0, t_end = self._span
            f = f * ((t - t0) / (t_end - t0))
        return f

    def _reactions(self, q, state, t, zero_v) -> np.ndarray:
        """``f_int − f_ext (n_dof,)`` at the converged ``q`` (nonzero on prescribed dofs)."""
        if self._last is not None and self._last[0] is q:
            f_int = self._last[1]                 # Newton's last evaluation, at the solution
        else:
            f_int, _ = self.system.internal_force(q, zero_v, 0.0, state)
        return f_int - self._external(q, t)

    def _increment(self, q, state, t, t_new, zero_v, first):
        """Predictor + Newton for one increment; returns ``(q, state, Increment)``."""
        sys = self.system
        dt = t_new - t
        prescribed = sys.prescribed(t_new)
        p = np.asarray(prescribed.dofs, dtype=np.int64)
        free = np.setdiff1d(np.arange(sys.n_dof), p)
        if free.size == 0:
            raise InputError("Dirichlet conditions prescribe every dof: nothing to solve")
        f_ext = self._external(q, t_new)
        if self._last is not None and self._last[0] is q:   # tangent of the converged state
            f_int, K = self._last[1], self._last[2]
        else:
            f_int, K, _, _ = sys.tangent(q, zero_v, dt, state)
            K = K.tocsr()
        dq_p = prescribed.u - q[p]
        rhs = -(f_int - f_ext)[free] - K[free][:, p] @ dq_p
        q_pred = q.copy()
        q_pred[p] = prescribed.u
        q_pred[free] += self.solver.solve(K[free][:, free], rhs)
        trial = {}

        def residual(x_free):
            x = q_pred.copy()
            x[free] = x_free
            fi, Kx, _, st = sys.tangent(x, zero_v, dt, state)
            Kx = Kx.tocsr()
            trial.update(state=st, f_int=fi, K=Kx)
            r = fi - self._external(x, t_new)
            return r[free], Kx[free][:, free]

        # force scale: applied loads and the linearly predicted reactions
        dq = q_pred - q
        reaction = (f_int - f_ext)[p] + K[p] @ dq
        scale = max(float(np.linalg.norm(f_ext)), float(np.linalg.norm(reaction)))
        result = newton(residual, q_pred[free], solver=self.solver,
                        **{"reference_force": scale, **self.newton_options})
        q_new = q_pred.copy()
        q_new[free] = result.x
        record = Increment(t, t_new, result.converged, result.iterations,
                           list(result.residual_norms), result.reason)
        if result.converged:
            self._last = (q_new, trial["f_int"], trial["K"])
        return q_new, trial.get("state"), record
