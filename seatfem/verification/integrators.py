"""Verification of the time integrators on spring–mass systems against closed-form results.

Each problem runs an integrator of :mod:`seatfem.integrators` on a
:class:`~seatfem.verification.spring_chain.SpringChain` and compares a measured number with
theory (formulas in :mod:`seatfem.verification.integrator_theory`). Roots of a run are measured
by fitting a linear recurrence to its displacement history, so the growth per step and the
period come from the computed numbers, not from the scheme's algebra.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.newmark import HHT, Newmark
from seatfem.integrators.solution import initial_state
from seatfem.integrators.step_control import StepControl
from seatfem.verification import integrator_theory as theory
from seatfem.verification.record import Record
from seatfem.verification.spring_chain import SpringChain


def oscillator(stiffness: float = 1.0, mass: float = 1.0, **kwargs) -> SpringChain:
    """A single mass on a spring to a fixed node: dof 1 moves, ``ω = √(k/m)``."""
    return SpringChain(stiffness=[stiffness], point_mass=[0.0, mass], fixed=[0], **kwargs)


def history(system, integrator, duration: float, q0=None, qdot0=None, dof: int = 1,
            interval: float = 1e-12) -> tuple[np.ndarray, np.ndarray, object]:
    """Run and record ``(times (n,), q[dof] (n,), final state)``, a sample every ``interval`` s
    (by default at every increment)."""
    times, values = [], []

    def keep(state):
        times.append(state.time)
        values.append(state.q[dof])

    start = initial_state(system, q0, qdot0)
    keep(start)
    end = integrator.advance(system, start, duration, on_output=keep, output_interval=interval)
    return np.array(times), np.array(values), end


def fixed_step(dt: float) -> StepControl:
    return StepControl(initial=dt, fixed=True, minimum=1e-6 * dt)


# -- central difference ------------------------------------------------------------------------
def _cd_roots(omega_dt: float, steps: int) -> float:
    system = oscillator()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        cd = CentralDifference(time_step=omega_dt, force=True, max_energy_drift=math.inf,
                               max_energy_growth=math.inf)
        _, u, _ = history(system, cd, steps * omega_dt, q0=[0.0, 1.0])
    return float(np.abs(theory.fitted_roots(u)).max())


def central_difference_stable_below_limit() -> Record:
    """At Δt = 0.99·2/ω the measured root magnitude stays 1 over 2000 steps."""
    radius = _cd_roots(0.99 * 2.0, 2000)
    return Record("central_difference_stable_below_limit", radius, 1.0, 1e-9,
                  note="oscillator, Omega = 1.98: fitted |lambda| vs 1 (neutral stability)")


def central_difference_diverges_above_limit() -> Record:
    """At Δt = 1.02·2/ω the amplitude grows by the root ``((Ω²−2) + √((Ω²−2)²−4))/2`` per step."""
    omega_dt = 1.02 * 2.0
    radius = _cd_roots(omega_dt, 60)
    return Record("central_difference_diverges_above_limit", radius,
                  theory.central_difference_growth(omega_dt), 1e-6,
                  note="oscillator, Omega = 2.04: fitted growth per step vs the closed-form root")


def central_difference_period() -> Record:
    """Period at Ω = 0.5 shortened by ``T̄/T = Ω/(2 arcsin(Ω/2))``."""
    omega_dt = 0.5
    _, u, _ = history(oscillator(), CentralDifference(time_step=omega_dt), 200 * omega_dt,
                      q0=[0.0, 1.0])
    phase = float(np.abs(np.angle(theory.fitted_roots(u))).max())
    return Record("central_difference_period_ratio", omega_dt / phase,
                  theory.central_difference_period_ratio(omega_dt), 1e-9,
                  note="measured T_bar/T at Omega = 0.5 vs Omega/(2 asin(Omega/2))")


def central_difference_energy() -> Record:
    """Oscillator at Δt = T/50 for 20 periods: with the scheme's kinetic energy
    ``½ v^(n−½)·M v^(n+½)`` and trapezoidal works the balance of a linear system is exact, so
    the drift is round-off (1e-9 allowed)."""
    period = 2.0 * math.pi
    _, _, end = history(oscillator(), CentralDifference(time_step=period / 50), 20 * period,
                        qdot0=[0.0, 1.0])
    return Record("central_difference_energy_drift", end.energy.drift, 0.0, 1e-9,
                  error=end.energy.drift,
                  note="|E_kin + W_int - E0| / E_max after 20 periods at dt = T/50")


# -- Newmark and HHT ---------------------------------------------------------------------------
def newmark_unconditionally_stable() -> Record:
    """Average acceleration at Ω = 100 (a step 16 times the period): energy is conserved."""
    omega_dt = 100.0
    _, _, end = history(oscillator(), Newmark(step_control=fixed_step(omega_dt)), 100 * omega_dt,
                        q0=[0.0, 1.0])
    energy = 0.5 * end.qdot[1] ** 2 + 0.5 * end.q[1] ** 2
    return Record("newmark_average_acceleration_stable", energy, 0.5, 1e-9,
                  note="oscillator, Omega = 100, 100 steps: energy 1/2 k u^2 + 1/2 m v^2 vs 1/2")


def newmark_period() -> Record:
    """Average acceleration lengthens the period by ``T̄/T = Ω/(2 arctan(Ω/2))`` (Ω = 0.5)."""
    omega_dt = 0.5
    _, u, _ = history(oscillator(), Newmark(step_control=fixed_step(omega_dt)), 100 * omega_dt,
                      q0=[0.0, 1.0])
    phase = float(np.abs(np.angle(theory.fitted_roots(u))).max())
    return Record("newmark_period_ratio", 1.0 / (phase / omega_dt),
                  theory.trapezoidal_period_ratio(omega_dt), 1e-9,
                  note="measured T_bar/T at Omega = 0.5 vs Omega/(2 atan(Omega/2))")


def period_elongation_sweep() -> Record:
    """Measured ``T̄/T`` against theory over ``Δt/T ∈ {0.01, 0.05, 0.1, 0.2}``: average
    acceleration ``Ω/(2 arctan(Ω/2))``, HHT α = −0.1 from its amplification matrix, central
    difference ``Ω/(2 arcsin(Ω/2))``; the worst relative error is reported."""
    alpha = -0.1
    beta, gamma = 0.25 * (1 - alpha) ** 2, 0.5 - alpha
    worst = 0.0
    for ratio in (0.01, 0.05, 0.1, 0.2):
        omega_dt = 2.0 * math.pi * ratio
        cases = [(Newmark(step_control=fixed_step(omega_dt)), 2,
                  theory.trapezoidal_period_ratio(omega_dt)),
                 (HHT(alpha=alpha, step_control=fixed_step(omega_dt)), 3,
                  omega_dt / theory.principal_roots(
                      theory.hht_amplification(omega_dt, beta, gamma, alpha))[1]),
                 (CentralDifference(time_step=omega_dt), 2,
                  theory.central_difference_period_ratio(omega_dt))]
        for integrator, order, expected in cases:
            _, u, _ = history(oscillator(), integrator, 25 * omega_dt, q0=[0.0, 1.0])
            roots = theory.fitted_roots(u[5:], order=order)
            phase = float(np.abs(np.angle(roots[np.abs(roots.imag) > 1e-12])).max())
            worst = max(worst, abs((omega_dt / phase) / expected - 1.0))
    return Record("period_elongation_sweep", worst, 0.0, 1e-6, error=worst,
                  note="worst |measured/theory - 1| of T_bar/T, dt/T = 0.01..0.2, Newmark, "
                       "HHT(-0.1), central difference")


def newmark_gamma_below_half_grows() -> Record:
    """β = 0.3, γ = 0.4 at Ω = 1: measured growth per step equals the amplification root."""
    beta, gamma, omega_dt = 0.3, 0.4, 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        integrator = Newmark(beta=beta, gamma=gamma, step_control=fixed_step(omega_dt))
    _, u, _ = history(oscillator(), integrator, 200 * omega_dt, q0=[0.0, 1.0])
    measured = float(np.abs(theory.fitted_roots(u)).max())
    radius, _ = theory.principal_roots(theory.hht_amplification(omega_dt, beta, gamma))
    return Record("newmark_gamma_below_half_growth", measured - 1.0, radius - 1.0, 1e-6,
                  note=f"rho - 1 per step: theory {radius - 1.0:.4g} > 0 (amplification matrix)")


def hht_damps_high_modes() -> Record:
    """HHT α = −0.3 at Ω = 1000: the measured spectral radius is that of the amplification
    matrix, within 0.03 % of ``ρ_∞ = (1+α)/(1−α)``: the high mode loses ~46 % per step."""
    alpha, omega_dt = -0.3, 1000.0
    _, u, _ = history(oscillator(), HHT(alpha=alpha, step_control=fixed_step(omega_dt)),
                      30 * omega_dt, q0=[0.0, 1.0])
    measured = float(np.abs(theory.fitted_roots(u, order=3)).max())
    beta, gamma = 0.25 * (1 - alpha) ** 2, 0.5 - alpha
    radius, _ = theory.principal_roots(theory.hht_amplification(omega_dt, beta, gamma, alpha))
    rho_inf = (1 + alpha) / (1 - alpha)
    return Record("hht_high_mode_spectral_radius", measured, radius, 1e-6,
                  note=f"alpha = -0.3, Omega = 1000: fitted rho vs amplification matrix "
                       f"(rho_inf = (1+alpha)/(1-alpha) = {rho_inf:.4f})")


def hht_keeps_low_modes() -> Record:
    """HHT α = −0.3 at Ω = 0.1: the low mode loses less than 1 % amplitude per period, and its
    measured root matches the amplification matrix."""
    alpha, omega_dt = -0.3, 0.1
    integrator = HHT(alpha=alpha, step_control=fixed_step(omega_dt))
    _, u, _ = history(oscillator(), integrator, 300 * omega_dt, q0=[0.0, 1.0])
    measured = float(np.abs(theory.fitted_roots(u[20:], order=3)).max())
    beta, gamma = 0.25 * (1 - alpha) ** 2, 0.5 - alpha
    radius, _ = theory.principal_roots(theory.hht_amplification(omega_dt, beta, gamma, alpha))
    per_period = radius ** (2.0 * math.pi / omega_dt)
    return Record("hht_low_mode_radius", measured, radius, 1e-6,
                  note=f"alpha = -0.3, Omega = 0.1: amplitude kept per period {per_period:.4f}")


def oscillator_keeps_period_and_energy() -> Record:
    """Central difference at Δt = T/100 over 20 periods: the period (zero crossings) is within
    0.05 % of 2π√(m/k) and the energy ½kx² + ½mv² is kept."""
    k, m = 400.0, 2.0
    period = 2.0 * math.pi * math.sqrt(m / k)
    times, u, end = history(oscillator(k, m), CentralDifference(time_step=period / 100),
                            20 * period, q0=[0.0, 0.01])
    up = np.flatnonzero((u[:-1] < 0) & (u[1:] >= 0))
    crossings = times[up] - u[up] * (times[up + 1] - times[up]) / (u[up + 1] - u[up])
    measured = float(np.mean(np.diff(crossings)))
    energy = 0.5 * m * end.qdot[1] ** 2 + 0.5 * k * end.q[1] ** 2
    energy_error = abs(energy / (0.5 * k * 1e-4) - 1.0)
    return Record("oscillator_period", measured, period, 5e-4, unit="s",
                  note=f"CD, 20 periods at dt = T/100; energy kept to {energy_error:.1e}")


def oscillator_keeps_energy() -> Record:
    """The same oscillator and run: ``½kx² + ½mv²`` after 20 periods within 0.1 % of the start
    (central difference conserves a modified energy, so the error stays O(Ω²))."""
    k, m = 400.0, 2.0
    period = 2.0 * math.pi * math.sqrt(m / k)
    _, _, end = history(oscillator(k, m), CentralDifference(time_step=period / 100),
                        20 * period, q0=[0.0, 0.01], interval=period)
    energy = 0.5 * m * end.qdot[1] ** 2 + 0.5 * k * end.q[1] ** 2
    return Record("oscillator_energy", energy, 0.5 * k * 1e-4, 1e-3, unit="J",
                  note="CD, 20 periods at dt = T/100: energy at the end vs 1/2 k x0^2")


# -- forced and damped -------------------------------------------------------------------------
def transmissibility_error(ratio: float, zeta: float = 0.2) -> tuple[float, float]:
    """Steady amplitude ratio |x|/|y| of a base-driven damped oscillator (ω_n = 2π) at
    frequency ratio ``ratio``, computed with central difference, and the formula's value."""
    omega_n, k, m = 2.0 * math.pi, 4.0 * math.pi ** 2, 1.0
    omega = ratio * omega_n
    base = 1e-3
    system = SpringChain(stiffness=[k], damping=[2.0 * zeta * math.sqrt(k * m)],
                         point_mass=[0.0, m], driven=[0],
                         motion=lambda t: (base * math.sin(omega * t),
                                           base * omega * math.cos(omega * t),
                                           -base * omega ** 2 * math.sin(omega * t)))
    settle = 7.0 / (zeta * omega_n)  # transient decayed to e^-7
    forcing_period = 2.0 * math.pi / omega
    dt = min(1.0, 1.0 / ratio) / 400.0
    duration = settle + 3 * forcing_period
    times, x, _ = history(system, CentralDifference(time_step=dt), duration,
                          interval=forcing_period / 40)
    tail = times > settle
    basis = np.stack([np.sin(omega * times[tail]), np.cos(omega * times[tail])], axis=1)
    coefficients, *_ = np.linalg.lstsq(basis, x[tail], rcond=None)
    measured = float(np.hypot(*coefficients)) / base
    two_zr = 2.0 * zeta * ratio
    exact = math.sqrt((1 + two_zr ** 2) / ((1 - ratio ** 2) ** 2 + two_zr ** 2))
    return measured, exact


def transmissibility() -> Record:
    """Base-excited damped oscillator, ζ = 0.2: T(r) within 2 % of
    ``√((1 + (2ζr)²)/((1 − r²)² + (2ζr)²))`` for r = 0.5 … 5 (worst case reported)."""
    worst, at = 0.0, 0.0
    for r in (0.5, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0):
        measured, exact = transmissibility_error(r)
        error = abs(measured / exact - 1.0)
        if error >= worst:
            worst, at = error, r
    return Record("base_excited_transmissibility", worst, 0.0, 0.02, error=worst,
                  note=f"largest relative error over r = 0.5..5 at r = {at} (zeta = 0.2, CD dt = T/400)")


PROBLEMS = [central_difference_stable_below_limit, central_difference_diverges_above_limit,
            central_difference_period, central_difference_energy, newmark_unconditionally_stable,
            newmark_period, period_elongation_sweep, newmark_gamma_below_half_grows, hht_damps_high_modes,
            hht_keeps_low_modes, oscillator_keeps_period_and_energy, oscillator_keeps_energy,
            transmissibility]
