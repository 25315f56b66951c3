"""The increment loop that the implicit integrators share: Newton on each increment, step-size
control, outputs and the energy balance.

Every implicit scheme here solves, for the unknown ``q^(n+1)`` on the free dofs,

    R(q) = c_M M a(q) + w (f_int(q, v(q)) − f_ext(q, t_(n+1))) + (1 − w)(f_int^n − f_ext^n) = 0

where ``v(q)`` and ``a(q)`` are linear in ``q`` (``∂v/∂q = c_v``, ``∂a/∂q = c_a``, scalars) and
``w`` weighs the new forces against the old ones. Its consistent Jacobian is

    J = c_M c_a M + w (K + c_v C)

with ``K = ∂f_int/∂q`` and ``C = ∂f_int/∂q̇`` from ``system.tangent`` (contact and the
viscoelastic algorithmic tangent included). A subclass supplies the kinematics: Newmark/HHT
(``c_M = 1``) or quasi-static (``c_M = 0``, inertia off). Prescribed dofs take their prescribed
values and never enter the solve; ``f_ext`` is sampled at the end of the increment.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp

from seatfem.errors import InputError, NumericalFailure, check_range
from seatfem.integrators.energy import add_dissipation
from seatfem.integrators.linear_solver import LinearSolver
from seatfem.integrators.newton import newton
from seatfem.integrators.solution import (OutputHook, ProgressHook, SolutionState,
                                          next_output_time)
from seatfem.integrators.step_control import StepControl
from seatfem.integrators.system import MechanicalSystem


@dataclass
class ImplicitIntegrator:
    """Base of :class:`~seatfem.integrators.newmark.Newmark`, ``HHT`` and ``QuasiStatic``.

    Parameters
    ----------
    step_control : StepControl
        Increment size, grown and cut from the Newton iteration count.
    force_tol : float
        Newton's relative force tolerance, relative to the largest of the forces in the
        increment (``‖f_ext‖`` old and new, ``‖f_int‖``, ``‖M a‖``). 1e-6 by default: stresses
        computed from ``F`` carry an absolute error of about ``ε_machine · modulus``, which
        at small strains is a relative floor well above 1e-8.
    max_iterations : int
        Newton corrections per increment before it is cut back.
    solver : LinearSolver or None
        Sparse solver for the Newton corrections (default SuperLU).
    line_search : bool
        Newton's energy line search.
    start_from : {"previous", "extrapolated"}
        Newton's first iterate: the displacements of the last converged increment (with the
        prescribed dofs at their new values; default), or the constant-acceleration
        extrapolation ``q + Δt q̇ + ½Δt² q̈``. Only the number of iterations differs. With
        frictional contact the extrapolation is the worse start: it slides every slave node
        along the master by far more than the elastic slip ``μF_N/k_T``, so Newton begins
        with nearly every pair slipping, each in a direction of its own, while the solution
        mostly sticks (the seat at 1 Hz: about 8 iterations per increment and repeated cuts,
        against under 4 from the previous displacements).
    """

    step_control: StepControl = field(default_factory=StepControl)
    force_tol: float = 1e-6
    max_iterations: int = 20
    solver: LinearSolver | None = None
    line_search: bool = True
    start_from: str = "previous"

    #: weight of the inertia term (1 for dynamics, 0 quasi-static)
    inertia: float = field(default=1.0, init=False, repr=False)

    def __post_init__(self):
        check_range("force_tol", self.force_tol, 0.0, low_open=True)
        check_range("max_iterations", self.max_iterations, 1)
        if self.start_from not in ("previous", "extrapolated"):
            raise InputError(f"start_from = {self.start_from!r} is not allowed: must be "
                             "'previous' or 'extrapolated'")

    # -- kinematics, supplied by the schemes ---------------------------------------------------
    @property
    def force_weight(self) -> float:
        """``w``: 1 except for HHT, where it is 1 + α."""
        return 1.0

    def kinematics(self, start: SolutionState, q: np.ndarray, dt: float
                   ) -> tuple[np.ndarray, np.ndarray, float, float]:
        """``(v, a, c_v, c_a)`` at the end of an increment ``dt`` that ends at ``q`` ``(n_dof,)``."""
        raise NotImplementedError

    def predictor(self, start: SolutionState, dt: float) -> np.ndarray:
        """First guess of ``q^(n+1)`` ``(n_dof,)``: ``q^n``, or the constant-acceleration
        extrapolation (see ``start_from``)."""
        if self.start_from == "previous":
            return start.q.copy()
        return start.q + dt * start.qdot + (0.5 * dt * dt) * start.qddot

    # -- one increment ---------------------------------------------------------------------
    def increment(self, system: MechanicalSystem, start: SolutionState, dt: float,
                  mass: np.ndarray, f_old: tuple[np.ndarray, np.ndarray]):
        """Try one increment of ``dt``; return ``(state, forces, iterations)`` or ``None``."""
        t_new = start.time + dt
        bc = system.prescribed(t_new)
        free = np.ones(system.n_dof, dtype=bool)
        free[bc.dofs] = False
        q = self.predictor(start, dt)
        q[bc.dofs] = bc.u
        w = self.force_weight
        f_int_old, f_ext_old = f_old
        history = (1.0 - w) * (f_int_old - f_ext_old)
        last = {}

        def fun(x_free):
            q[free] = x_free
            v, a, c_v, c_a = self.kinematics(start, q, dt)
            v[bc.dofs], a[bc.dofs] = bc.v, bc.a
            f_int, K, C, trial = system.tangent(q, v, dt, start.system_state)
            f_ext = system.external_force(q, t_new)
            r = self.inertia * mass * a + w * (f_int - f_ext) + history
            J = w * K if C is None else w * (K + c_v * C)
            if self.inertia and c_a:
                J = J + (self.inertia * c_a) * sp.diags(mass, format="csr")
            J = J.tocsr()[free][:, free]
            last.update(q=q.copy(), v=v, a=a, f_int=f_int, f_ext=f_ext, state=trial)
            return r[free], J

        f_ext_new = system.external_force(q, t_new)
        reference = max(float(np.linalg.norm(f_ext_old[free])), float(np.linalg.norm(
            f_ext_new[free])), float(np.linalg.norm(f_int_old[free])),
            float(np.linalg.norm((mass * start.qddot)[free])))
        try:
            # force_atol: accept outright a predictor (or iterate) whose residual is at
            # round-off level, where the energy criterion cannot be met any more
            result = newton(fun, q[free], solver=self.solver, force_tol=self.force_tol,
                            force_atol=1e-3 * self.force_tol * reference,
                            reference_force=reference, max_iterations=self.max_iterations,
                            line_search=self.line_search)
        except NumericalFailure:
            return None
        if not result.converged:
            return None
        q_new, v_new, a_new = last["q"], last["v"], last["a"]
        f_int, f_ext = last["f_int"], last["f_ext"]
        dq = q_new - start.q
        r_old = (mass * start.qddot + f_int_old - f_ext_old)[bc.dofs]
        r_new = (mass * a_new + f_int - f_ext)[bc.dofs]
        energy = start.energy.advance(dq, f_int_old, f_int, f_ext_old, f_ext,
                                      kinetic=0.5 * float(v_new @ (mass * v_new)),
                                      reaction_work_increment=0.5 * float(dq[bc.dofs] @ (r_old + r_new)))
        power_of = getattr(system, "dissipated_power", None)
        if power_of is not None:
            dissipated = dict(energy.dissipated)
            add_dissipation(dissipated, power_of(start.system_state), power_of(last["state"]), dt)
            energy = replace(energy, dissipated=tuple(dissipated.items()))
        new = SolutionState(t_new, q_new, v_new, a_new, last["state"], start.increment + 1, dt,
                            energy)
        return new, (f_int, f_ext), result.iterations

    # -- the run ---------------------------------------------------------------------------
    def advance(self, system: MechanicalSystem, start: SolutionState, end_time: float,
                on_output: OutputHook | None = None, output_interval: float | None = None,
                on_progress: ProgressHook | None = None) -> SolutionState:
        """Integrate from ``start`` to ``end_time`` (s) with automatic increments; return the
        final state. ``on_output`` sees the state at the first increment at or after each
        multiple of ``output_interval`` past the start, and at the end."""
        t_end = float(end_time)
        if not t_end > start.time:
            raise InputError(f"end_time = {end_time!r} is not allowed: must be > start time "
                             f"{start.time}")
        interval = np.inf if output_interval is None else check_range(
            "output_interval", output_interval, 0.0, low_open=True)
        mass = np.asarray(system.mass(), dtype=float)
        f_int, _ = system.internal_force(start.q, start.qdot, 0.0, start.system_state)
        forces = (f_int, system.external_force(start.q, start.time))
        control = self.step_control
        dt = control.first(t_end - start.time)
        ceiling = np.inf   # the size the run had when a retreat began: it grows back up to it
        state, origin, next_output = start, start.time, start.time + interval
        while state.time < t_end:
            remaining = t_end - state.time
            # no sliver at the end: the last two increments share what is left
            h = remaining if remaining <= dt * (1 + 1e-9) else min(dt, 0.5 * remaining)
            attempt = self.increment(system, state, h, mass, forces)
            if attempt is None:
                ceiling = h if ceiling == np.inf else ceiling
                dt = control.after_failure(h)
                if dt < control.minimum:
                    raise NumericalFailure(f"increment cut below the minimum {control.minimum:.3g}"
                                           " s without convergence", time=state.time,
                                           step=state.increment + 1)
                continue
            state, forces, iterations = attempt
            dt = control.after_success(h, iterations, ceiling)
            if dt >= ceiling:
                ceiling = np.inf
            if on_progress is not None:
                on_progress(state.time, h)
            if state.time >= next_output - 1e-9 * h or state.time >= t_end:
                next_output = next_output_time(origin, interval, state.time, 1e-9 * h)
                if on_output is not None:
                    on_output(state)
        return state

