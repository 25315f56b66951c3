# # Tutorial 3 — Explicit dynamics: the central-difference step
#
# **What you will learn.** How the central-difference scheme advances a mechanical system with
# a lumped (diagonal) mass and no equation solving; why it has a *stable step* $2/\omega_{max}$
# and what happens just above it; how a finite element model estimates that step element by
# element; what bulk viscosity does to a shock; how the energy balance tells a good run from a
# bad one; what mass scaling buys and costs; and what single precision buys and costs.
#
# **What you should know already.** Tutorials 1–2; Newton's second law $M\ddot q = f_{ext} -
# f_{int}(q)$; the undamped oscillator $\omega = \sqrt{k/m}$. Small systems only: a single
# spring–mass, a 4 × 4 block, a 1 m strip carrying a wave.

# +
import math
import os
import time
import warnings

import matplotlib.pyplot as plt
import numpy as np

from seatfem.elements import Quad4R
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.mass_scaling import MassScaling
from seatfem.integrators.solution import initial_state
from seatfem.materials import LinearElastic
from seatfem.mesh import rectangle
from seatfem.model import Body, Dirichlet, Model, Ramp
from seatfem.model.bulk_viscosity import BulkViscosity
from seatfem.verification import integrator_theory as theory
from seatfem.verification import integrators as vi
from seatfem.verification import integrators_fe as vfe
from seatfem.verification import precision

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
CELLS = 100 if QUICK else 400          # elements along the 1 m strip of sections 3–5
# -

# ## 1. The scheme
#
# With $a^n = M^{-1}(f_{ext}^n - f_{int}^n)$ the central-difference scheme is
#
# $$v^{n+1/2} = v^{n-1/2} + \Delta t\, a^n, \qquad q^{n+1} = q^n + \Delta t\, v^{n+1/2}.$$
#
# One force evaluation per step, no matrix, no solve: with a lumped mass $M^{-1}$ is a division.
# For the oscillator $m\ddot u + ku = 0$ one step is the linear recurrence
# $u^{n+1} - (2 - \Omega^2)u^n + u^{n-1} = 0$ with $\Omega = \omega\Delta t$, whose roots
# $\lambda$ have $|\lambda| = 1$ while $\Omega \le 2$ and one root of magnitude
# $\big((\Omega^2 - 2) + \sqrt{(\Omega^2-2)^2 - 4}\big)/2 > 1$ beyond. Hence
# $\Delta t_{crit} = 2/\omega$.
#
# `seatfem.verification.integrators.oscillator()` is a mass of 1 kg on a spring of 1 N/m
# ($\omega = 1$ rad/s); `history` runs an integrator and records the displacement.

# +
fig, ax = plt.subplots(figsize=(7, 3.8))
growth = {}
for factor in (0.5, 0.99, 1.02, 1.05):
    omega_dt = 2.0 * factor
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)       # "above the stable limit": we know
        cd = CentralDifference(time_step=omega_dt, force=True, max_energy_drift=math.inf,
                               max_energy_growth=math.inf)
        t, u, _ = vi.history(vi.oscillator(), cd, 60 * omega_dt, q0=[0.0, 1.0])
    ax.semilogy(np.arange(u.size), np.abs(u) + 1e-16, ".-", ms=3, label=f"Δt = {factor} · 2/ω")
    growth[factor] = float(np.abs(theory.fitted_roots(u)).max())
ax.set(xlabel="step n", ylabel="|u| (m)", title="oscillator: below and just above the stable step")
ax.legend(); ax.grid(alpha=0.3)
plt.show()
for factor, measured in growth.items():
    print(f"Δt = {factor:4} · 2/ω: measured root {measured:.6f}, "
          f"theory {theory.central_difference_growth(2 * factor):.6f}")
# -

# Just 2 % above the limit the amplitude grows by half each step: after 60 steps it is
# $10^{10}$ times larger. There is no gentle degradation; an explicit run either respects the
# stable step or blows up within tens of steps. Below the limit the scheme does not damp at all,
# it only shortens the period a little: $\bar T/T = \Omega/(2\arcsin(\Omega/2))$.

record = vi.central_difference_period()
print(f"period ratio at Ω = 0.5: {record.computed:.6f} (theory {record.reference:.6f})")

# ## 2. The stable step of a mesh
#
# A mesh has many frequencies; the highest one, $\omega_{max}$ of $K\phi = \omega^2 M\phi$,
# sets the step. Computing it is as expensive as the whole run, so the model estimates it element
# by element: each element's step is its size over the dilatational wave speed,
# $\Delta t_e = L_e / c_d$ with $c_d = \sqrt{(K + \tfrac43 G)/\rho}$, and the estimate is the
# smallest $\Delta t_e$. Because an element's own highest frequency bounds the assembled one
# from above, the estimate is *conservative*. The verification checks it against the exact
# eigenvalue on a 4 × 4 block.

# +
model = vfe.block_model("quad4")
omega_max, mode = vfe.highest_mode(model)
estimate = model.stable_time_step(np.zeros(model.n_dof), model.initial_state())
print(f"exact 2/ω_max = {2 / omega_max * 1e6:.2f} µs, element estimate = {estimate * 1e6:.2f} µs, "
      f"ratio {estimate * omega_max / 2:.3f}")
for record in (vfe.stable_step_quad4r_regular(), vfe.stable_step_quad4r_distorted(),
               vfe.stable_step_tri3_regular(), vfe.stable_step_tri3_distorted()):
    print(f"   {record.name:42s} estimate/(2/ω_max) = {record.computed:.3f}  passed {record.passed}")
for record in (vfe.mesh_central_difference_stable_below_limit(),
               vfe.mesh_central_difference_diverges_above_limit()):
    print(f"   {record.name:48s} |λ| = {record.computed:.4f} (theory {record.reference:.4f})")
# -

# The integrator takes `safety_factor` (0.9 by default) times the estimate. The last two lines
# are the oscillator's story again on a real mesh: started in its highest mode, the block is
# neutrally stable at $0.98 \cdot 2/\omega_{max}$ and grows by the closed-form root at
# $1.02 \cdot 2/\omega_{max}$.
#
# ## 3. A wave, and bulk viscosity
#
# A 1 m strip, held in $y$ everywhere, is suddenly pushed at its left end with a velocity
# $v_0$: a compression front runs to the right at $c_d$. The velocity jumps from $v_0$ to 0
# across the front, a shock, which a mesh cannot represent: the solution rings behind it
# (Gibbs-like oscillations at the highest mesh frequencies). *Bulk viscosity* adds a pressure
# proportional to the volumetric strain rate,
# $p_1 = b_1 \rho c_d L_e \dot\varepsilon_{vol}$ (plus a quadratic term in compression), that
# damps exactly those frequencies and smears the front over a few elements.

# +
E, NU, RHO, V0 = vfe.E, vfe.NU, vfe.RHO, 0.01
c_d = vfe.dilatational_speed()


def strip(bulk_viscosity):
    """The strip of ``CELLS`` Quad4R, y held everywhere, the left end driven at ``V0``."""
    mesh = rectangle(1.0, 1.0 / CELLS, CELLS, 1, "quad4", part="strip")
    body = Body(mesh, "strip", Quad4R(), LinearElastic(E, NU, RHO), bulk_viscosity=bulk_viscosity)
    ramp = Ramp(0.0, 1.0, V0 * 1.0)                 # u = V0 t: velocity V0 from the first step
    return Model(mesh, [body], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(np.arange(mesh.n_points), 1), Dirichlet(mesh.node_sets["left"], 0, ramp)])


def run(model, duration, integrator=None, samples=40):
    """Run; return the final state and the energy history (t, E_kin, W_int, W_reac, diss.)."""
    records = []

    def keep(state):
        e = state.energy
        records.append((state.time, e.kinetic, e.internal_work, e.reaction_work,
                        sum(v for _, v in e.dissipated)))

    end = (integrator or CentralDifference()).advance(
        model, initial_state(model), duration, on_output=keep, output_interval=duration / samples)
    return end, np.array(records)


# a fixed step, 0.9 of the stable one, and a duration of a whole number of steps (see section 4)
reference = strip(None)
dt = 0.9 * float(reference.stable_time_step(np.zeros(reference.n_dof), reference.initial_state()))
steps = 40 * math.ceil(0.6 / c_d / dt / 40)
duration = steps * dt
runs = {}
for label, bv in (("no bulk viscosity", None), ("bulk viscosity b1 = 0.06, b2 = 1.2", BulkViscosity())):
    model = strip(bv)
    end, energies = run(model, duration, CentralDifference(time_step=dt))
    runs[label] = (model, end, energies)

bottom = model.mesh.node_sets["bottom"]
bottom = bottom[np.argsort(model.mesh.points[bottom, 0])]
for label, (model, end, _) in runs.items():
    v = model.dofs.nodal_velocity(end.q, end.qdot)[bottom, 0]
    plt.plot(model.mesh.points[bottom, 0], v / V0, label=label)
plt.axvline(c_d * duration, color="k", ls=":", label="front at c_d t")
plt.xlabel("x (m)"); plt.ylabel("v_x / v0"); plt.legend(); plt.grid(alpha=0.3)
plt.title(f"velocity along the strip at t = {duration * 1e3:.1f} ms ({CELLS} elements)")
plt.show()
# -

# Without bulk viscosity the front overshoots by tens of per cent and a wake of oscillations
# follows it; with the default coefficients the overshoot nearly disappears and the front is a
# few elements wide. The front still travels at $c_d$.
#
# ## 4. The energy balance
#
# For a conservative system $E_{kin} + W_{int} - W_{ext} - W_{reac} = E_{kin}(0)$: the kinetic
# energy plus the internal work (strain energy plus whatever the material and the bulk viscosity
# dissipated) equals the work put in, here by the driven end (the reaction work). The
# integrator tracks every term with the scheme's own kinetic energy
# $\tfrac12 v^{n-1/2} \cdot M v^{n+1/2}$, for which the balance of a linear system closes to
# round-off. A drift of this residual, or energies far beyond the input, is how the integrator
# detects an instability and stops with a `NumericalFailure`.

# +
fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), sharey=True)
for ax, (label, (_, end, e)) in zip(axes, runs.items()):
    t = e[:, 0] * 1e3
    ax.plot(t, e[:, 1], label="kinetic")
    ax.plot(t, e[:, 2], label="internal work")
    ax.plot(t, e[:, 3], "k--", label="reaction work (input)")
    ax.plot(t, e[:, 4], label="dissipated by bulk viscosity")
    ax.plot(t, e[:, 1] + e[:, 2] - e[:, 3], ":", label="residual")
    ax.set(title=label, xlabel="t (ms)")
    ax.grid(alpha=0.3)
    print(f"{label:36s} drift {end.energy.drift:.1e}; dissipated "
          f"{e[-1, 4] / e[-1, 3]:.1%} of the input")
axes[0].set_ylabel("J (per m of depth)")
axes[1].legend(fontsize=8)
plt.tight_layout()
plt.show()
# -

# A driven front splits the input in half between kinetic and strain energy (a classical result
# for a step in velocity); bulk viscosity takes about a per cent of it, from the ringing.
#
# Both runs above used one fixed step and a duration and output interval that are whole numbers
# of steps, and their residual is round-off. The scheme's kinetic energy is exact for a
# *constant* step. Whenever the step changes, the balance takes a small hit: here the same
# strip with the default settings: the step is the estimate (re-estimated every 100
# increments) and the last one is shortened to land exactly on the end time.

# +
cut, _ = run(strip(None), 0.6 / c_d, CentralDifference())
fixed_drift = max(r[1].energy.drift for r in runs.values())
print(f"fixed step, whole number of steps     : drift {fixed_drift:.1e}")
print(f"estimated step, last one cut to t_end : drift {cut.energy.drift:.1e}")
# -

# A residual of $10^{-4}$ is harmless (the integrator stops a run only at a drift of 0.5 by
# default), but it shows what the balance can and cannot tell: it is a check of *stability*,
# not of accuracy.
#
# ## 5. Mass scaling and its price
#
# The step is set by the smallest, stiffest element. *Mass scaling* raises the density of the
# elements whose step is below a target, by $f_e = (\Delta t_{target}/\Delta t_e)^2$, since
# $\Delta t_e \propto \sqrt{\rho}$. Fewer steps, but the model is no longer the same: the
# added inertia slows every wave in the scaled elements by $1/\sqrt{f_e}$ and adds inertial
# forces to slow motions too. Here every element of the strip is scaled to twice its step
# ($f = 4$): the run needs half the steps and the wave travels at **half** the speed.

# +
def front_speed(model, integrator, duration):
    """Speed of the point where v_x = v0/2, fitted over the run's outputs (m/s)."""
    fronts = []
    x = model.mesh.points[bottom, 0]

    def front(state):
        v = model.dofs.nodal_velocity(state.q, state.qdot)[bottom, 0]
        if state.time <= 0.0 or v[-2] >= 0.5 * V0:
            return
        i = int(np.flatnonzero(v >= 0.5 * V0).max())
        fronts.append((state.time, x[i] + (x[i + 1] - x[i]) * (v[i] - 0.5 * V0) / (v[i] - v[i + 1])))

    end = integrator.advance(model, initial_state(model), duration, on_output=front,
                             output_interval=duration / 8)
    t, position = np.array(fronts).T
    return float(np.polyfit(t, position, 1)[0]), end


model = strip(BulkViscosity())
dt_e = float(model.stable_time_step(np.zeros(model.n_dof), model.initial_state()))
plain_speed, plain = front_speed(model, CentralDifference(), duration)
scaled_speed, scaled = front_speed(model, CentralDifference(mass_scaling=MassScaling(2.0 * dt_e)),
                                   duration)
physical_mass = RHO * 1.0 * (1.0 / CELLS)
print(f"increments: {plain.increment} unscaled, {scaled.increment} scaled")
print(f"added mass {scaled.added_mass:.3f} kg on a strip of {physical_mass:.3f} kg")
print(f"front speed: unscaled {plain_speed:.2f} m/s, scaled {scaled_speed:.2f} m/s; "
      f"c_d = {c_d:.2f} m/s, c_d/2 = {c_d / 2:.2f} m/s")
# -

# So mass scaling is safe only where inertia does not matter: a slow settle, or a few tiny
# elements far from the region of interest. For the seat study's vibration up to 50 Hz it must
# stay small, and the added mass is reported so that one can judge.
#
# ## 6. Single precision: half the bytes
#
# An explicit increment is a long chain of whole-array operations (F, the material, the forces),
# and on large models each one is limited by how fast its operands stream through memory. In
# float32 they are half as many bytes, and numpy's vectorised float32 `exp` and `log` run about
# four times as fast as its float64 ones. Explicit codes offer single precision for large models
# for that reason; in seatfem it is a property of a body, `Body(..., dtype=np.float32)`. The
# gather, F, material, bulk viscosity, hourglass and element forces then run in float32; the
# nodal forces come back as float64, and u, v, a and the energy balance stay float64. Implicit
# integrators need the tangent in float64, and a float32 body refuses to give one.
#
# The price is rounding: about $6\cdot10^{-8}$ relative per operation instead of
# $10^{-16}$. Below, a muscle strip is pressed onto a SAF 6060 cushion (penalty contact with
# friction) whose base moves ±1 mm at 20 Hz, in both precisions.

# +
double = precision.contact_force_history(np.float64)
single = precision.contact_force_history(np.float32)
second = slice(40, None)                        # 40 samples a cycle: the second cycle
amplitude = {name: float(h[second].max() - h[second].min()) for name, h in
             (("float64", double), ("float32", single))}
amplitude_difference = abs(amplitude["float32"] / amplitude["float64"] - 1.0)
instant_difference = float(np.abs(single - double).max() / np.abs(double).max())
print(f"second-cycle amplitude of the contact force: {amplitude['float64']:.4f} N (float64), "
      f"{amplitude['float32']:.4f} N (float32), relative difference {amplitude_difference:.1e}")
print(f"largest difference at one instant: {instant_difference:.1e} of the peak force")

fig, ax = plt.subplots(figsize=(7, 3))
t = np.arange(double.size) / (40 * 20.0)
ax.plot(t, double, label="float64")
ax.plot(t, single, "--", label="float32")
ax.set_xlabel("time (s)")
ax.set_ylabel("total contact force (N)")
ax.legend()
plt.show()
# -

# The two curves lie on each other; the amplitude over a cycle (the kind of number the study
# reports) agrees to about $10^{-5}$, while single instants differ by up to $10^{-3}$ of the peak:
# single precision rounds every increment's forces afresh, and that noise feeds the undamped
# chatter of the penalty springs, which averages out over a cycle. What it buys shows on a larger
# body: one force call of each precision on the cushion of an 8,000-element strip (720 in quick
# mode, too small to gain much: there the fixed cost of each numpy call dominates). These are
# timings on your machine; `bench/precision_check.py` measures the ratio properly, with repeats.

# +
def force_call_seconds(dtype, repeats=5):
    model = precision.strip_on_cushion(dtype, n_x=60 if QUICK else 200)
    body, state = model.bodies[0], initial_state(model).system_state.bodies[0]
    u = np.zeros((model.mesh.n_points, 2))
    v = np.full_like(u, 1e-3)
    body.internal_force(u, v, 1e-5, state)                   # warm up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        body.internal_force(u, v, 1e-5, state)
        times.append(time.perf_counter() - start)
    return float(np.median(times)), body.n_elements


(t64, n_el), (t32, _) = force_call_seconds(np.float64), force_call_seconds(np.float32)
print(f"cushion body of {n_el} elements: {1e3 * t64:.2f} ms in float64, {1e3 * t32:.2f} ms in "
      f"float32 (ratio {t32 / t64:.2f})")
# -

# **The checked numbers.** The measured front speeds are $c_d$ without scaling and $c_d/2$
# with $f = 4$ (2 %), the energy balance of the fixed-step runs closes to round-off, the oscillator's
# growth just above the limit is the closed-form root, and single precision moves the contact
# force's cycle amplitude by less than $10^{-4}$.

print(f"unscaled {plain_speed / c_d:.4f} c_d, scaled {scaled_speed / (c_d / 2):.4f} c_d/2, "
      f"drift {fixed_drift:.1e}")
assert abs(plain_speed / c_d - 1.0) < 0.02
assert abs(scaled_speed / (c_d / 2) - 1.0) < 0.02
assert fixed_drift < 1e-12
assert vi.central_difference_diverges_above_limit().passed
assert amplitude_difference < 1e-4
