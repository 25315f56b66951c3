# # Tutorial 4 — Implicit dynamics: Newmark and HHT
#
# **What you will learn.** How the Newmark family integrates $M\ddot q + f_{int}(q) = f_{ext}$
# with a Newton solve per step; why the average-acceleration rule is stable at any step but
# *lengthens the period*; how the HHT-α method adds *numerical damping* that removes high
# frequencies and keeps the low ones; and, on a real mesh, when an implicit run beats an explicit
# one (and when it does not).
#
# **What you should know already.** Tutorial 3 (central difference, the stable step, the
# energy balance); Newton's method for nonlinear equations; eigenvalues of a small matrix.

# +
import math
import os
import time

import matplotlib.pyplot as plt
import numpy as np

from seatfem.elements import Quad4R
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.newmark import HHT, Newmark
from seatfem.integrators.solution import initial_state
from seatfem.integrators.static import Static
from seatfem.integrators.step_control import StepControl
from seatfem.materials import LinearElastic
from seatfem.mesh import rectangle
from seatfem.model import Body, Dirichlet, Model, Ramp
from seatfem.verification import integrator_theory as theory
from seatfem.verification import integrators as vi
from seatfem.verification import integrators_fe as vfe

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
RATIOS = (0.02, 0.05, 0.1, 0.2, 0.3) if QUICK else (0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5)
# -

# ## 1. The Newmark family
#
# Newmark's method assumes
#
# $$q^{n+1} = q^n + \Delta t\, v^n + \Delta t^2\big((\tfrac12 - \beta)a^n + \beta a^{n+1}\big),
# \qquad v^{n+1} = v^n + \Delta t\big((1-\gamma)a^n + \gamma a^{n+1}\big),$$
#
# and enforces equilibrium at $t^{n+1}$: $M a^{n+1} + f_{int}(q^{n+1}) = f_{ext}^{n+1}$. Since
# $a^{n+1}$ depends on the unknown $q^{n+1}$, each step is a nonlinear system solved by Newton's
# method with the *effective stiffness* $K + \tfrac{\gamma}{\beta\Delta t}C +
# \tfrac{1}{\beta\Delta t^2}M$. With $\beta = \tfrac14$, $\gamma = \tfrac12$ (the average
# acceleration or trapezoidal rule) the scheme is unconditionally stable and conserves the energy
# of a linear system exactly — here at a step 16 times the period:

record = vi.newmark_unconditionally_stable()
print(f"oscillator, Ω = ωΔt = 100, 100 steps: energy {record.computed:.12f} J "
      f"(start {record.reference} J), passed {record.passed}")

# Stable is not accurate: a step that long makes the oscillator oscillate at the wrong
# frequency. For the linear oscillator one step is $x^{n+1} = A(\Omega)\,x^n$ on
# $x = (u, \Delta t v, \Delta t^2 a)$, and the eigenvalues of the amplification matrix $A$ give
# the numerical frequency (their phase per step, $\bar\omega\Delta t$) and the numerical damping
# (their magnitude $\rho$). `integrator_theory.hht_amplification` builds $A$;
# `integrator_theory.fitted_roots` *measures* the roots of a computed history by fitting the
# linear recurrence it obeys, so theory and run are compared number for number.
#
# ## 2. Period elongation against the step
#
# For the average-acceleration rule $\bar T/T = \Omega/(2\arctan(\Omega/2)) > 1$; central
# difference shortens the period, $\Omega/(2\arcsin(\Omega/2)) < 1$. Both errors are
# $O(\Omega^2)$: about $\pi^2(\Delta t/T)^2/3$ and $-\pi^2(\Delta t/T)^2/6$.

# +
def hht_parameters(alpha):
    return 0.25 * (1 - alpha) ** 2, 0.5 - alpha


def oscillating_pair(matrix):
    """(|λ|, phase) of the complex eigenvalue pair of an amplification matrix."""
    roots = np.linalg.eigvals(matrix)
    pair = roots[np.abs(roots.imag) > 1e-14]
    root = pair[0] if pair.size else roots[np.argmax(np.abs(roots))]
    return float(abs(root)), float(abs(np.angle(root)))


def measured(integrator, omega_dt, order, steps=25):
    """(|λ|, T̄/T) of the oscillating roots fitted to a run of ``steps`` increments."""
    _, u, _ = vi.history(vi.oscillator(), integrator, steps * omega_dt, q0=[0.0, 1.0])
    roots = theory.fitted_roots(u[5:], order=order)
    root = roots[np.argmax(np.abs(roots.imag))]
    return float(abs(root)), omega_dt / float(abs(np.angle(root)))


schemes = {"average acceleration": 0.0, "HHT α = −0.1": -0.1, "HHT α = −0.3": -0.3}
fine = np.linspace(0.005, max(RATIOS), 200)
fig, ax = plt.subplots(figsize=(7, 4))
worst = 0.0
for k, (name, alpha) in enumerate(schemes.items()):
    beta, gamma = hht_parameters(alpha)
    curve = [2 * math.pi * r / oscillating_pair(theory.hht_amplification(2 * math.pi * r, beta, gamma, alpha))[1]
             for r in fine]
    ax.plot(fine, curve, color=f"C{k}", label=f"{name}: theory")
    for r in RATIOS:
        omega_dt = 2 * math.pi * r
        scheme = HHT(alpha=alpha, step_control=vi.fixed_step(omega_dt)) if alpha else \
            Newmark(step_control=vi.fixed_step(omega_dt))
        _, ratio = measured(scheme, omega_dt, order=3 if alpha else 2)
        expected = omega_dt / oscillating_pair(theory.hht_amplification(omega_dt, beta, gamma, alpha))[1]
        worst = max(worst, abs(ratio / expected - 1))
        ax.plot(r, ratio, "o", color=f"C{k}", mfc="none")
cd_fine = fine[2 * math.pi * fine < 2]
ax.plot(cd_fine, [theory.central_difference_period_ratio(2 * math.pi * r) for r in cd_fine], "k--",
        label="central difference: theory")
for r in RATIOS:
    if 2 * math.pi * r < 2:
        ax.plot(r, measured(CentralDifference(time_step=2 * math.pi * r), 2 * math.pi * r, 2)[1], "ko", mfc="none")
ax.set(xlabel="Δt / T", ylabel="T̄ / T", title="period error (lines: theory, circles: measured runs)")
ax.grid(alpha=0.3); ax.legend(fontsize=8)
plt.show()
print(f"worst |measured/theory − 1| over the implicit runs: {worst:.1e}")
# -

# Twenty steps per period ($\Delta t/T = 0.05$) keep the period within 1 %; the seat's
# vibration at 50 Hz would need $\Delta t \le 1$ ms for that accuracy, whatever the scheme.
#
# ## 3. Numerical damping: HHT-α
#
# Real meshes have spurious high frequencies (the smallest elements, the contact springs) that
# carry noise and no physics. HHT evaluates the forces at $t^{n+1+\alpha}$ ($-\tfrac13 \le
# \alpha \le 0$) with $\gamma = \tfrac12 - \alpha$ and $\beta = (1-\alpha)^2/4$: the scheme
# stays unconditionally stable and second-order accurate, and damps the modes with
# $\Delta t \gg T$ by the factor $\rho_\infty = (1+\alpha)/(1-\alpha)$ per step. The plot shows
# the amplitude kept per step, $\rho = |\lambda|$, against the step.

# +
omega_dts = np.geomspace(0.01, 1000.0, 200)
fig, ax = plt.subplots(figsize=(7, 4))
for k, (name, alpha) in enumerate(schemes.items()):
    beta, gamma = hht_parameters(alpha)
    rho = [oscillating_pair(theory.hht_amplification(w, beta, gamma, alpha))[0] for w in omega_dts]
    ax.semilogx(omega_dts / (2 * math.pi), rho, color=f"C{k}", label=name)
    ax.axhline((1 + alpha) / (1 - alpha), color=f"C{k}", ls=":", lw=0.8)
checks = (0.1, 1.0, 1000.0)
alpha = -0.3
for w in checks:
    rho_run, _ = measured(HHT(alpha=alpha, step_control=vi.fixed_step(w)), w, order=3, steps=30)
    ax.plot(w / (2 * math.pi), rho_run, "o", color="C2", mfc="none")
ax.set(xlabel="Δt / T", ylabel="spectral radius ρ (amplitude kept per step)",
       title="numerical damping (dotted: ρ∞ = (1+α)/(1−α); circles: runs)")
ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=8)
plt.show()

for record in (vi.hht_damps_high_modes(), vi.hht_keeps_low_modes()):
    print(f"{record.name:32s} measured {record.computed:.6f}, theory {record.reference:.6f}; {record.note}")
# -

# With $\alpha = -0.3$ a mode resolved by 60 steps per period keeps 99.99 % of its
# amplitude per period, while a mode with a step a hundred times its period loses 46 % per step.
# That is exactly what a settle wants: the body comes to rest without ringing in the contact
# springs.
#
# ## 4. When implicit beats explicit
#
# Each implicit step costs a few Newton iterations, each a sparse factorisation: far more than an
# explicit step. Implicit wins when the step it needs *for accuracy* is much longer than the
# explicit *stability* limit, i.e. when the response is slow compared to the mesh's highest
# frequency. The strip below (0.2 m, 20 × 2 Quad4R, E = 1 MPa) is pulled by 200 N that rises
# smoothly over 0.25 s, ten periods of its first mode: a slow, almost static load. Both schemes
# end at the static solution.

# +
def timed(integrator):
    model = vfe.loaded_strip()
    start = time.perf_counter()
    end = integrator.advance(model, initial_state(model), 0.25)
    return end, time.perf_counter() - start


model = vfe.loaded_strip()
static = Static(model, steps=4).solve(0.25)
tip = 2 * model.mesh.node_sets["right"]
runs = {"central difference": timed(CentralDifference()),
        "HHT α = −0.05, Δt = 2.5 ms": timed(HHT(alpha=-0.05, step_control=StepControl(initial=2.5e-3, fixed=True)))}
print(f"static tip displacement {np.mean(static.q[tip]) * 1e3:.4f} mm")
for name, (end, wall) in runs.items():
    print(f"{name:28s} {end.increment:6d} increments, {wall:5.2f} s, tip "
          f"{np.mean(end.q[tip]) * 1e3:.4f} mm")
# -

# The explicit run needs some 1500 steps of $0.9\,\Delta t_{stable} \approx 0.16$ ms where HHT
# takes 100 of 2.5 ms. On a small mesh the two cost about the same wall time; the ratio moves
# with the problem:
#
# * the explicit cost grows as (number of elements) × (steps ∝ 1/smallest element): refining
#   a mesh by 2 in 2D costs 8 times more;
# * the implicit cost grows with the factorisation (worse than linear in the dofs) and with the
#   Newton iterations, which contact and strongly nonlinear materials multiply (and can stall);
# * waves, impacts and vibration at high frequency need small steps anyway for accuracy, which
#   removes the implicit advantage.
#
# The reverse case is a wave. The 1 m strip of tutorial 3 is pushed at its left end; central
# difference at its stable step against HHT at ten and at forty times that step, both ending at
# the same time. The implicit runs are stable, as promised, but a step much longer than the
# time the wave needs to cross an element smears the front over many elements and fills its
# wake with oscillations of the wrong period (section 2 at $\Delta t/T$ near 1): accuracy, not
# stability, sets the step here, and then explicit is cheaper.

# +
cells, v0 = 100, 0.01
c_d = vfe.dilatational_speed()


def pushed_strip():
    mesh = rectangle(1.0, 1.0 / cells, cells, 1, "quad4", part="strip")
    body = Body(mesh, "strip", Quad4R(), LinearElastic(vfe.E, vfe.NU, vfe.RHO))
    return Model(mesh, [body], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(np.arange(mesh.n_points), 1), Dirichlet(mesh.node_sets["left"], 0, Ramp(0.0, 1.0, v0))])


strip = pushed_strip()
dt_explicit = 0.9 * strip.stable_time_step(np.zeros(strip.n_dof), strip.initial_state())
duration = 40 * dt_explicit * math.ceil(0.6 / c_d / (40 * dt_explicit))
bottom = strip.mesh.node_sets["bottom"][np.argsort(strip.mesh.points[strip.mesh.node_sets["bottom"], 0])]
for label, integrator in (("central difference, Δt_stable", CentralDifference(time_step=dt_explicit)),
                          ("HHT α = −0.05, 10 Δt_stable", HHT(step_control=vi.fixed_step(10 * dt_explicit))),
                          ("HHT α = −0.05, 40 Δt_stable", HHT(step_control=vi.fixed_step(40 * dt_explicit)))):
    end = integrator.advance(strip, initial_state(strip), duration)
    v = strip.dofs.nodal_velocity(end.q, end.qdot)[bottom, 0]
    plt.plot(strip.mesh.points[bottom, 0], v / v0, label=f"{label}: {end.increment} increments")
plt.axvline(c_d * duration, color="k", ls=":", label="exact front")
plt.xlabel("x (m)"); plt.ylabel("v_x / v0"); plt.legend(fontsize=8); plt.grid(alpha=0.3)
plt.title("a wave: long implicit steps smear the front and distort the wake")
plt.show()
# -

# The seat study uses both: an implicit settle under gravity (slow, seconds long) and the
# vibration, whose 50 Hz content needs steps of a fraction of a millisecond, explicitly.
#
# **The checked numbers.** Measured period ratios equal the amplification-matrix theory for
# every implicit run of section 2 (1e-6), the verification sweep agrees, and both runs of
# section 4 end at the static tip displacement (0.5 %).

sweep = vi.period_elongation_sweep()
print(f"{sweep.name}: worst error {sweep.computed:.1e}, passed {sweep.passed}")
assert worst < 1e-6 and sweep.passed
for name, (end, _) in runs.items():
    assert abs(np.mean(end.q[tip]) / np.mean(static.q[tip]) - 1) < 5e-3, name
