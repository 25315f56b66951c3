"""Explicit central-difference integration with a lumped mass and a variable stable step.

With ``a^n = M⁻¹ (f_ext^n − f_int^n)`` the scheme is

    v^(n+½) = v^(n−½) + ½ (Δt_n + Δt_(n+1)) a^n
    q^(n+1) = q^n + Δt_(n+1) v^(n+½)

It is written here in its equivalent "kick–drift–kick" form, which keeps the full-step velocity
``v^n`` for the outputs, the energy balance and the next analysis step:

    v^(n+½) = v^n + ½ Δt_(n+1) a^n,   q^(n+1) = q^n + Δt_(n+1) v^(n+½),
    a^(n+1) = M⁻¹ (f_ext^(n+1) − f_int(q^(n+1), v^(n+½))),   v^(n+1) = v^(n+½) + ½ Δt_(n+1) a^(n+1)

(two half kicks of different steps add up to the ½(Δt_n + Δt_(n+1)) of the first form).
The scheme is stable for ``Δt ≤ 2/ω_max``. The step is ``safety_factor`` times the system's
stable-step estimate, re-estimated every ``reestimate_every`` increments, because the foam's
wave speed changes as it deforms. Prescribed dofs take their prescribed values exactly each
increment; their reactions ``r = M a + f_int − f_ext`` enter the energy balance, whose kinetic
energy is the scheme's own ``½ v^(n−½)·M v^(n+½)`` (:func:`scheme_kinetic_energy`). A system
with the optional ``dissipated_power(state) -> {name: W}`` has those powers integrated into
named dissipated energies (bulk viscosity, viscous hourglass control).

The run stops with :class:`~seatfem.errors.NumericalFailure` (time, increment, dof/node) when
the numbers turn NaN, when the energy balance drifts beyond ``max_energy_drift``, when the
energy grows far beyond what the loads put in (``max_energy_growth``: a linear instability
keeps the discrete balance closed while its energies explode), or when the
system reports an inverted element. A system with ``describe_dof(dof) -> str`` has the
offending dof named in its own words (node and component).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, NumericalFailure, check_range
from seatfem.integrators.energy import EnergyBalance, add_dissipation
from seatfem.integrators.mass_scaling import MassScaling
from seatfem.integrators.solution import (OutputHook, ProgressHook, SolutionState,
                                          free_inverse_mass, next_output_time)
from seatfem.integrators.system import MechanicalSystem


def locate_failure(system: MechanicalSystem, values: np.ndarray) -> str:
    """Name the first non-finite entry of ``values`` ``(n_dof,)`` (or the largest one), in the
    system's words when it has the optional ``describe_dof(dof) -> str``."""
    bad = np.flatnonzero(~np.isfinite(values))
    dof = int(bad[0]) if bad.size else int(np.argmax(np.abs(values)))
    describe = getattr(system, "describe_dof", None)
    return describe(dof) if describe is not None else f"degree of freedom {dof}"


def scheme_kinetic_energy(mass: np.ndarray, v: np.ndarray, a: np.ndarray, dt: float,
                          work: np.ndarray) -> float:
    """``½ v^(n−½)·M v^(n+½) = ½ vᵀMv − ⅛ Δt² aᵀMa`` in J (all arrays ``(n_dof,)``; ``work`` is
    scratch space).

    This is the kinetic energy that the central-difference scheme conserves: with it and the
    trapezoidal internal work the balance of a linear system is exact at any stable step, where
    ``½ vᵀMv`` of the full-step velocity is off by ``O(Ω²)`` and, near ``Ω = 2``, by as much as
    the energy itself.
    """
    np.multiply(mass, v, out=work)
    kinetic = float(work @ v)
    np.multiply(mass, a, out=work)
    return 0.5 * kinetic - 0.125 * dt * dt * float(work @ a)


@dataclass
class CentralDifference:
    """Explicit central-difference integrator.

    Parameters
    ----------
    safety_factor : float
        Fraction of the estimated stable step that is taken, in (0, 1].
    time_step : float or None
        A fixed step in s instead of the estimate. A fixed step above the stable limit is
        refused unless ``force`` is set (then it warns with both numbers).
    force : bool
        Run a fixed step even above the stable limit (to show the instability).
    reestimate_every : int
        Increments between two estimates of the stable step (and between two energy checks).
    mass_scaling : MassScaling or None
        Scale element masses up to a target stable step (needs a :class:`MassScalableSystem`).
    max_energy_drift : float
        Stop when the energy-balance drift exceeds this fraction of the largest energy.
    max_energy_growth : float
        Stop when the kinetic energy or internal work exceeds this multiple of the energy the
        run can have received (:attr:`EnergyBalance.growth`); a stable run stays near 1, below
        ``1/(1 − Ω²/4)`` even at a step ``Ω = ω_max Δt`` close to the limit 2.
    max_time_step : float
        Upper bound on the step in s (e.g. to resolve a load), ``inf`` by default.
    progress_every : int
        Increments between two calls of the progress hook.
    """

    safety_factor: float = 0.9
    time_step: float | None = None
    force: bool = False
    reestimate_every: int = 100
    mass_scaling: MassScaling | None = None
    max_energy_drift: float = 0.5
    max_energy_growth: float = 100.0
    max_time_step: float = math.inf
    progress_every: int = 200

    def __post_init__(self):
        check_range("safety_factor", self.safety_factor, 0.0, 1.0, low_open=True)
        if self.time_step is not None:
            check_range("time_step", self.time_step, 0.0, low_open=True)
        if self.time_step is not None and self.mass_scaling is not None:
            raise InputError("time_step and mass_scaling are not allowed together: "
                             "mass scaling sets the step")
        check_range("reestimate_every", self.reestimate_every, 1)
        check_range("max_energy_drift", self.max_energy_drift, 0.0, low_open=True)
        check_range("max_energy_growth", self.max_energy_growth, 1.0)
        check_range("max_time_step", self.max_time_step, 0.0, low_open=True)
        check_range("progress_every", self.progress_every, 1)

    # -- the stable step --------------------------------------------------------------------
    def _mass_and_step(self, system, q, state, factors: np.ndarray | None):
        """``(scaled mass or None when unchanged, stable step before the safety factor, added
        mass, scaling factors)``; ``factors`` None at the start of a run."""
        scaling = self.mass_scaling
        if scaling is None:
            return None, float(system.stable_time_step(q, state)), 0.0, None
        if factors is None:
            steps = scaling.check_target(system, q, state)
        else:
            steps = np.asarray(system.element_time_steps(q, state), dtype=float)
        mass, added = None, 0.0
        if factors is None or scaling.variable:
            factors = scaling.factors(steps)
            mass, added = system.scaled_mass(factors)
        # what lowers the system's step below its elements' (the contact penalty) is kept, as a
        # ratio: conservative, since the scaled masses soften the contact frequency too
        reduction = min(1.0, float(system.stable_time_step(q, state)) / float(steps.min()))
        return mass, reduction * scaling.scaled_step(steps, factors), added, factors

    def _step_size(self, stable: float, first: bool) -> float:
        if self.time_step is None:
            return min(self.safety_factor * stable, self.max_time_step)
        if self.time_step > stable:
            message = (f"time_step = {self.time_step:.6g} s exceeds the stable limit "
                       f"{stable:.6g} s (2/omega_max estimate)")
            if first and not self.force:
                raise InputError(message + "; pass force=True to run it anyway")
            warnings.warn(message, RuntimeWarning, stacklevel=3)
        return self.time_step

    # -- the run ----------------------------------------------------------------------------
    def advance(self, system: MechanicalSystem, start: SolutionState, end_time: float,
                on_output: OutputHook | None = None, output_interval: float | None = None,
                on_progress: ProgressHook | None = None) -> SolutionState:
        """Integrate from ``start`` to ``end_time`` (s) and return the final state.

        ``on_output`` is called with a :class:`SolutionState` at the first increment at or after
        each multiple of ``output_interval`` past the start (and at the end).
        """
        t, t_end = start.time, float(end_time)
        if not t_end > t:
            raise InputError(f"end_time = {end_time!r} is not allowed: must be > start time {t}")
        q, v, a = start.q.copy(), start.qdot.copy(), start.qddot.copy()
        state, n = start.system_state, start.increment
        base_mass = np.asarray(system.mass(), dtype=float)
        scaled, stable, added, factors = self._mass_and_step(system, q, state, None)
        mass = base_mass if scaled is None else scaled
        bc = system.prescribed(t)
        inv_m = free_inverse_mass(mass, bc.dofs)
        dt = self._step_size(stable, first=True)

        # energies: re-base the kinetic energy on the (possibly scaled) mass of this step
        work = np.empty_like(v)
        kinetic = scheme_kinetic_energy(mass, v, a, dt, work)
        e0 = start.energy
        w_int, w_ext, w_reac = e0.internal_work, e0.external_work, e0.reaction_work
        e_init = e0.initial_kinetic + (kinetic - e0.kinetic)
        peak, lowest = max(e0.peak, kinetic), e0.lowest_internal_work
        # optional: powers the system dissipates (bulk viscosity, viscous hourglass), W
        power_of = getattr(system, "dissipated_power", None)
        dissipated = dict(e0.dissipated)
        power = power_of(state) if power_of is not None else None

        f_int, _ = system.internal_force(q, v, 0.0, state)
        f_ext = system.external_force(q, t)
        reaction = mass[bc.dofs] * bc.a + f_int[bc.dofs] - f_ext[bc.dofs]
        dq = np.empty_like(q)
        interval = math.inf if output_interval is None else check_range(
            "output_interval", output_interval, 0.0, low_open=True)
        origin, next_output = t, t + interval
        since_estimate = 0
        h = start.time_step

        def kinetic_now() -> float:     # evaluated when needed, not every increment
            return scheme_kinetic_energy(mass, v, a, h, work)

        def snapshot() -> SolutionState:
            kinetic = kinetic_now()
            energy = EnergyBalance(kinetic, w_int, w_ext, w_reac, e_init,
                                   max(peak, kinetic, abs(w_int), abs(w_ext), abs(w_reac)),
                                   lowest, tuple(dissipated.items()))
            return SolutionState(t, q.copy(), v.copy(), a.copy(), state, n, h, energy, added)

        while t < t_end:
            h = min(dt, t_end - t)
            if t_end - t - h < 1e-9 * h:
                h = t_end - t
            # kick and drift (in place: no per-increment allocation here)
            np.multiply(a, 0.5 * h, out=work)
            v += work
            np.multiply(v, h, out=dq)
            q += dq
            t_new = t + h
            bc = system.prescribed(t_new)
            p = bc.dofs
            dq_p = bc.u - (q[p] - dq[p])
            dq[p], q[p], v[p] = dq_p, bc.u, dq_p / h
            # forces at the new configuration (history advanced over h)
            try:
                f_int_new, state_new = system.internal_force(q, v, h, state)
            except NumericalFailure as failure:
                raise NumericalFailure(failure.reason, time=t_new, step=n + 1,
                                       element=failure.element, node=failure.node) from failure
            f_ext_new = system.external_force(q, t_new)
            # kick
            np.subtract(f_ext_new, f_int_new, out=a)
            a *= inv_m
            a[p] = bc.a
            np.multiply(a, 0.5 * h, out=work)
            v += work
            v[p] = bc.v
            # energy balance (trapezoidal works)
            reaction_new = mass[p] * bc.a + f_int_new[p] - f_ext_new[p]
            w_int += 0.5 * (float(dq @ f_int) + float(dq @ f_int_new))
            if f_ext_new is f_ext:                   # constant loads: ½(x + x) is x exactly
                w_ext += float(dq @ f_ext)
            else:
                w_ext += 0.5 * (float(dq @ f_ext) + float(dq @ f_ext_new))
            w_reac += 0.5 * float(dq_p @ (reaction + reaction_new))
            if w_int < lowest:
                lowest = w_int
            if power is not None:
                power_new = power_of(state_new)
                add_dissipation(dissipated, power, power_new, h)
                power = power_new
            f_int, f_ext, reaction, state = f_int_new, f_ext_new, reaction_new, state_new
            t, n = t_new, n + 1
            since_estimate += 1
            if not math.isfinite(w_int + w_ext):     # a NaN force reaches a work at once
                raise NumericalFailure(f"non-finite acceleration at {locate_failure(system, a)}",
                                       time=t, step=n)
            if since_estimate >= self.reestimate_every:
                since_estimate = 0
                now = snapshot()
                peak = now.energy.peak
                self._check_energy(system, now, a)
                scaled, stable, added_now, factors = self._mass_and_step(system, q, state,
                                                                         factors)
                if scaled is not None:
                    kinetic_old = kinetic_now()
                    mass, added = scaled, added_now
                    inv_m = free_inverse_mass(mass, bc.dofs)
                    e_init += kinetic_now() - kinetic_old
                dt = self._step_size(stable, first=False)
            if on_progress is not None and n % self.progress_every == 0:
                on_progress(t, h)
            if t >= next_output - 1e-9 * h or t >= t_end:
                next_output = next_output_time(origin, interval, t, 1e-9 * h)
                if on_output is not None:
                    on_output(snapshot())
        self._check_energy(system, snapshot(), a)
        return snapshot()

    def _check_energy(self, system, snapshot: SolutionState, a: np.ndarray) -> None:
        energy = snapshot.energy
        if energy.drift > self.max_energy_drift and energy.scale > 0.0:
            what = (f"energy balance drift {energy.drift:.3g} exceeds "
                    f"{self.max_energy_drift:.3g}")
        elif energy.growth > self.max_energy_growth:
            what = (f"energy grew {energy.growth:.3g} times the energy put in "
                    f"(limit {self.max_energy_growth:.3g})")
        else:
            return
        raise NumericalFailure(
            f"{what} (kinetic {energy.kinetic:.4g} J, internal work {energy.internal_work:.4g} J,"
            f" largest acceleration at {locate_failure(system, a)}): the integration is unstable",
            time=snapshot.time, step=snapshot.increment)
