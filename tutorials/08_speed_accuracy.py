# # Tutorial 8 — Speed versus accuracy: choosing the model a scene needs
#
# **What you will learn.** Where the wall time of a seat run goes; what sets the explicit
# stable step in the seat scene (the smallest muscle cells at the IT, and the contact penalty)
# and how safe the element estimate of it is; how many implicit (HHT) increments a cycle buy
# what accuracy; how the measured cost and error of every mesh and step form a *Pareto front*;
# and what `seatfem.study.fidelity.choose_fidelity` picks at each frequency of the study, and
# why.
#
# **What you should know already.** Tutorials 3 (the central-difference step and its stable
# limit), 4 (Newmark/HHT, period error and numerical damping), 5 (the penalty and the step) and
# 6 (the seat scene and its settle). Quick mode measures the two coarsest meshes; the full run
# adds the default one and a finer one.

# +
import json
import math
import os
import time
import warnings
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import scipy.linalg as sla
from matplotlib.ticker import NullFormatter

from seatfem.integrators.central_difference import CentralDifference
from seatfem.study import build_seat_model
from seatfem.study.fidelity import MESHES, choose_fidelity
from seatfem.study.settle import settle
from seatfem.study.sweep import STUDY_FREQUENCIES_HZ
from seatfem.verification import integrator_theory as theory
from seatfem.verification import integrators_fe as vfe

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
SIZES = (0.03, 0.02) if QUICK else (0.03, 0.02, 0.012, 0.008)   # far-field element sizes, m
EXPLICIT_INCREMENTS = 100 if QUICK else 300                    # timed per mesh
TARGET = 0.02                                                  # accepted error on the B pressure
ROOT = next(p for p in (Path.cwd(), *Path.cwd().parents) if (p / "pyproject.toml").exists())
RESULTS = ROOT / "bench" / "results" / "speed_accuracy.json"   # the measured runs (committed)
MEASURED = (json.loads(RESULTS.read_text()) if RESULTS.exists()  # written by bench/speed_accuracy.py
            else {"points": {}, "fronts": {}, "cycles": 0})
FIGURE = "steady_amplitude_B_Pa"                               # the error that the choice is judged by


def standard(point):
    """A benchmark run with the study's element and penalty (the settings choose_fidelity prices)."""
    return point["element"] == "quad" and point["penalty_scale"] == 10.0
# -

# ## 1. Where the time goes
#
# A run is a settle (seconds, tutorial 6) and then $n$ cycles of base vibration at frequency
# $f$. Explicitly, one cycle takes $1/(f\,\Delta t_{stable})$ increments of cost $c_e$ each;
# with HHT it takes $N$ increments (chosen for accuracy, not stability) of cost $c_i$, each a
# Newton solve with a factorised tangent:
#
# $$t_{explicit} = n\,\frac{c_e}{f\,\Delta t_{stable}}, \qquad t_{implicit} = n\,N\,c_i .$$
#
# Both grow with the mesh: $c_e$ and $c_i$ with the number of cells, and $1/\Delta t_{stable}$
# with the inverse of the smallest cell. Here each mesh is settled and then timed for a few
# hundred explicit increments at rest (the same force evaluations a vibrating run makes).

# +
def settled_seat(size):
    seat = build_seat_model(cushion="saf6060", mesh_size=size)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return seat, settle(seat)


def explicit_increment_cost(seat, state, increments, repeats=3):
    """Median wall time of one central-difference increment from ``state`` (s) and the step."""
    model, start = seat.model, state.solution
    dt = 0.9 * model.stable_time_step(start.q, start.system_state)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        end = CentralDifference().advance(model, start, start.time + increments * dt)
        times.append((time.perf_counter() - t0) / (end.increment - start.increment))
    return float(np.median(times)), dt


rows = {}
for size in SIZES:
    seat, state = settled_seat(size)
    c_e, dt = explicit_increment_cost(seat, state, EXPLICIT_INCREMENTS)
    rows[size] = dict(cells=seat.mesh.n_cells, c_e=c_e, dt=dt, seat=seat, state=state)
    print(f"mesh {size:5.3f} m: {seat.mesh.n_cells:5d} cells, settle {state.wall_s:5.1f} s, stable step "
          f"{dt:.3g} s, {c_e * 1e3:.2f} ms per explicit increment ({c_e / seat.mesh.n_cells * 1e6:.2f} µs per cell), "
          f"one 20 Hz cycle {c_e / (20.0 * dt):.2f} s")
print(f"(load average {os.getloadavg()[0]:.1f} on this machine while timing)")

table = {m.size_m: m for m in MESHES}
listed = [s for s in rows if s in table]
fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
axes[0].loglog([rows[s]["cells"] for s in rows], [r["c_e"] * 1e3 for r in rows.values()], "o-",
               label="measured here")
axes[0].loglog([rows[s]["cells"] for s in listed], [table[s].explicit_increment_s * 1e3 for s in listed],
               "s--", label="fidelity.MESHES (what choose_fidelity uses)")
axes[0].set(xlabel="cells", ylabel="ms per explicit increment", title="cost of one increment")
axes[1].loglog(list(rows), [r["dt"] for r in rows.values()], "o-", label="measured here (settled)")
axes[1].loglog(listed, [table[s].stable_step_s for s in listed], "s--", label="fidelity.MESHES")
axes[1].set(xlabel="far-field element size (m)", ylabel="stable step × 0.9 (s)", title="the step")
for ax in axes:
    ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=8)
plt.tight_layout()
plt.show()
# -

# Absolute times depend on the machine and its load; the *ratios* between meshes are what the
# choice uses. Coarse meshes are dominated by a fixed cost per increment (Python overhead), so
# the cost per cell falls as the mesh grows. The step falls with the far-field size because the
# smallest cells, at the IT, are a fixed fraction of it (`it_refinement` = 4).
#
# ## 2. What limits the stable step in the seat
#
# Every element has its own limit $\Delta t_e = L_e/c_d$ with the current dilatational wave
# speed $c_d = \sqrt{(K_t + \tfrac43 G_t)/\rho}$; the model takes the smallest and lowers it
# for the contact springs (tutorial 5). A map of $\Delta t_e$ on the settled coarse scene:

# +
seat, state = rows[SIZES[0]]["seat"], rows[SIZES[0]]["state"]
model, solution = seat.model, state.solution
q, system_state = solution.q, solution.system_state
u = model.dofs.nodal(q)
x = model.current_positions(q)
bodies = {"cushion": seat.cushion_body, "muscle": seat.muscle_body}
per_body = {part: body.element_time_steps(u, system_state.bodies[model.bodies.index(body)])
            for part, body in bodies.items()}
steps = model.element_time_steps(q, system_state)
fig, ax = plt.subplots(figsize=(11, 3.8))
cmap, norm = plt.cm.viridis, plt.Normalize(np.log10(steps.min()), np.log10(np.percentile(steps, 95)))
for part, body in bodies.items():
    for cell, dt_e in zip(x[body.cells], per_body[part]):
        ax.fill(*cell.T, facecolor=cmap(norm(np.log10(dt_e))), edgecolor="0.4", lw=0.2)
worst_part = min(per_body, key=lambda p: per_body[p].min())
worst = x[bodies[worst_part].cells[np.argmin(per_body[worst_part])]].mean(axis=0)
ax.plot(*worst, "r*", ms=14, label=f"smallest Δt_e ({worst_part})")
ax.set(aspect="equal", xlabel="x (m)", ylabel="y (m)", title="element stable step, settled (log colour)")
plt.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label="log10 Δt_e (s)")
ax.legend(loc="upper right")
plt.show()

element_only = float(steps.min())
with_contact = model.stable_time_step(q, system_state)
for part, dts in per_body.items():
    print(f"{part:8s} smallest Δt_e {dts.min():.3g} s, median {np.median(dts):.3g} s")
print(f"elements alone {element_only:.3g} s; with the contact penalty {with_contact:.3g} s "
      f"({with_contact / element_only - 1:+.1%})")
# -

# The limit sits in the muscle next to the IT: the smallest cells of the mesh, in the stiffest
# material (its instantaneous moduli, twice the long-term ones with $g_1 = 0.5$). The foam's
# cells are larger and the foam far softer, although its squeezed cells under the IT are thinner
# and stiffer than at the start. The contact springs, with $\varepsilon = 10\,M/h$ taken from
# the *cushion* elements, cost only a few per cent here: the soft slave side keeps them gentle.
# Mass scaling of the IT cells, or a larger `it_refinement`, would buy step; both change the
# answer near the IT, which is what the study measures.
#
# **How safe is the estimate?** The true limit is $2/\omega_{max}$, with $\omega_{max}^2$ the
# largest eigenvalue of $M^{-1}K$ of the settled model (free dofs, tangent with the contact).
# On the coarse mesh the dense eigenvalue problem is small enough to solve:

# +
_, K, _, _ = model.tangent(q, np.zeros_like(q), 0.0, system_state)
free = np.setdiff1d(np.arange(model.n_dof), model.prescribed(solution.time).dofs)
scale = 1.0 / np.sqrt(model.mass()[free])
A = scale[:, None] * K.toarray()[np.ix_(free, free)] * scale[None, :]
omega_max = math.sqrt(sla.eigvalsh(0.5 * (A + A.T))[-1])
ratio = with_contact / (2.0 / omega_max)
print(f"ω_max = {omega_max:.4g} rad/s, 2/ω_max = {2 / omega_max:.3g} s; the model's estimate is "
      f"{ratio:.2f} of it")
# -

# The element estimate is a bound that errs on the safe side, here by a factor of almost two
# (for the regular 4 × 4 block of tutorial 3 it was 0.72): a run at 0.9 of it is stable with
# room to spare, at the price of more increments than strictly needed.
#
# ## 3. Implicit: increments per cycle against accuracy
#
# HHT with $\alpha = -0.05$ is unconditionally stable, so its step is chosen for accuracy. For
# an oscillator at the drive frequency, $N$ increments a cycle mean $\Omega = \omega\Delta t =
# 2\pi/N$, and the amplification matrix of tutorial 4 gives the error of one cycle: the period
# lengthens and the amplitude decays by $\rho^N$.

# +
alpha = -0.05
beta, gamma = (1 - alpha) ** 2 / 4, 0.5 - alpha
ns = np.array([5, 10, 20, 40, 80])
period_error, decay = [], []
for n in ns:
    rho, phase = theory.principal_roots(theory.hht_amplification(2 * math.pi / n, beta, gamma, alpha))
    period_error.append((2 * math.pi / n) / phase - 1)
    decay.append(1 - rho ** n)
plt.figure(figsize=(10, 4))
plt.loglog(ns, period_error, "o-", label="oscillator: period error per cycle (theory)")
plt.loglog(ns, decay, "s-", label="oscillator: amplitude lost per cycle (theory)")
for case in ("1", "20", "50"):
    hht = [p for p in MEASURED["points"].get(case, []) if p["integrator"] == "implicit" and standard(p)
           and p["errors"].get(FIGURE, 0.0) > 0.0]
    for size in sorted({p["mesh_size_m"] for p in hht}):
        mine = sorted((p["increments_per_cycle"], p["errors"][FIGURE]) for p in hht if p["mesh_size_m"] == size)
        plt.loglog(*zip(*mine), "^--", label=f"seat, {case} Hz, {size * 1e3:g} mm mesh: B amplitude")
plt.axhline(TARGET, color="k", ls=":", label="2 % target")
plt.xlabel("HHT increments per cycle N"); plt.ylabel("relative error"); plt.grid(alpha=0.3, which="both")
plt.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
plt.title("HHT α = −0.05: accuracy bought by increments"); plt.tight_layout()
plt.show()
# -

# The oscillator's errors fall as $N^{-2}$ (a second-order scheme): twenty increments a cycle
# leave a period error near 1 %. Read the seat's lines against them. At 1 Hz on a fine enough
# mesh the errors fall with $N$ much as theory says. At 20 Hz on the coarse meshes they hardly
# fall: there the *mesh's* error dominates, and no time step removes it. At 50 Hz HHT stays
# far from the reference even at 20 increments a cycle: the pressure under the IT has content
# faster than the drive, which a few increments a cycle cannot follow (central differences,
# with hundreds of increments a cycle for stability's sake, resolve it as a by-product).
# Accuracy has to be bought in space and in time together.
#
# ## 4. The Pareto front of the measured runs
#
# `bench/speed_accuracy_reference.py` ran the seat scene (SAF 6060) at 1, 20 and 50 Hz on four
# meshes, explicitly and with HHT at 10–80 increments a cycle; `bench/speed_accuracy.py`
# compared every run with a reference (a Richardson extrapolation over the three finest meshes,
# `seatfem.study.richardson`) and kept the results in `bench/results/speed_accuracy.json`. A
# run is on the *Pareto front* when no other run is both cheaper and more accurate: only those
# are worth choosing, and the choice among them is the price one pays for accuracy.

# +
results = MEASURED
cases = [c for c in ("1", "20", "50") if results["points"].get(c)]
if not cases:
    print(f"no measured runs in {RESULTS}: run `python bench/speed_accuracy.py --run` to make them")
else:
    fig, axes = plt.subplots(1, len(cases), figsize=(4.5 * len(cases), 4), squeeze=False)
    for ax, case in zip(axes[0], cases):
        points = [p for p in results["points"][case]
                  if standard(p) and "@" not in p["label"] and p["errors"].get(FIGURE, 0.0) > 0.0]
        front = set(results["fronts"][case])
        for integrator, marker in (("explicit", "o"), ("implicit", "^")):
            mine = [p for p in points if p["integrator"] == integrator]
            ax.loglog([p["cost_s"] for p in mine], [p["errors"][FIGURE] for p in mine], marker, mfc="none",
                      label=integrator)
        on_front = sorted((p for p in points if p["label"] in front), key=lambda p: p["cost_s"])
        ax.loglog([p["cost_s"] for p in on_front], [p["errors"][FIGURE] for p in on_front], "k-", lw=0.8,
                  label="front")
        for p in on_front:
            ax.annotate(p["label"], (p["cost_s"], p["errors"][FIGURE]), fontsize=7)
        ax.axhline(TARGET, color="k", ls=":", lw=0.8)
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set(title=f"{case} Hz", xlabel="CPU time of the run (s)")
    axes[0][0].set_ylabel("relative error of the B amplitude")
    axes[0][0].legend(fontsize=8)
    plt.tight_layout()
    plt.show()
    load = np.median([p["load_average"] for c in cases for p in results["points"][c]])
    print(f"{results['cycles']} cycles a run, measured at a load average of about {load:.1f}")
# -

# Shown: the runs with the study's element (Quad4R) and penalty (10 M/h); the benchmark's
# variants (triangles, other penalties, reruns) are in the file too. The finest mesh anchors the
# reference, so its own error is not measurable and it is left out of the plot. Along the front the error falls about as fast as the cost rises: accuracy is
# bought with the mesh, and the integrator decides how cheaply a mesh is run. Points off the
# front are never worth choosing: they cost more than a front point of the same error.
#
# ## 5. The choice, frequency by frequency
#
# With $c_e$, $c_i$ and $\Delta t_{stable}$ of a mesh the two costs of one cycle are straight
# lines in $f$ on a log plot (explicit $\propto 1/f$, implicit flat); they cross at the *switch
# frequency* $f^* = c_e/(N\,c_i\,\Delta t_{stable})$. Below it implicit is cheaper, above it
# explicit. The open marks are the benchmark's measured cycles (circles explicit, triangles HHT
# with 20 increments a cycle, same colour as their mesh):

# +
freqs = np.geomspace(0.05, 100.0, 60)
plt.figure(figsize=(7, 4))
for mesh, colour in zip(MESHES, ("C0", "C1", "C2", "C3", "C4")):
    plt.loglog(freqs, mesh.explicit_increment_s / (freqs * mesh.stable_step_s), color=colour,
               label=f"{mesh.size_m:g} m explicit")
    plt.loglog(freqs, np.full_like(freqs, 20 * mesh.implicit_increment_s), "--", color=colour,
               label=f"{mesh.size_m:g} m HHT, N = 20")
colours = {m.size_m: c for m, c in zip(MESHES, ("C0", "C1", "C2", "C3", "C4"))}
for case, points in MEASURED["points"].items():
    for p in points:
        if (case == "settle" or not standard(p) or p["cycle_cost_s"] is None
                or (p["integrator"] == "implicit" and p["increments_per_cycle"] != 20)):
            continue
        plt.loglog(float(case), p["cycle_cost_s"], "o" if p["integrator"] == "explicit" else "^",
                   color=colours.get(p["mesh_size_m"], "k"), mfc="none", ms=7)
plt.xlabel("drive frequency (Hz)"); plt.ylabel("time per cycle (s)"); plt.grid(alpha=0.3, which="both")
plt.legend(fontsize=7, ncol=2)
plt.title("cost per cycle: lines from fidelity.MESHES, open marks measured by the benchmark")
plt.show()
# -

# Measurements and table agree in kind: explicit cost falls as $1/f$, HHT's does not. They do
# not agree in every number — compare each mark with the line of its colour. A table of costs
# is a model too; the benchmark that feeds it is what keeps it honest.
#
# `choose_fidelity(f, target=0.02)` turns these measurements into a choice: among the settings
# measured near the frequency (mesh, integrator, increments), take the cheapest whose measured
# error on the B amplitude is within the target. Its `reason` says why, in one sentence, and
# every run records it in its summary.

# +
print(f"{'f (Hz)':>7s} {'integrator':>10s} {'mesh (m)':>8s} {'N':>4s} {'error':>6s} {'50 cycles':>10s}")
choices = {}
for f in STUDY_FREQUENCIES_HZ:
    choice = choose_fidelity(f, target=TARGET)
    choices[f] = choice
    n = "" if choice.increments_per_cycle is None else str(choice.increments_per_cycle)
    print(f"{f:7g} {choice.integrator:>10s} {choice.mesh_size_m:8g} {n:>4s} "
          f"{choice.expected_error:6.1%} {choice.expected_wall_s / 60:8.1f} min")
print()
print("why, at 20 Hz:", choices[20.0].reason)
# -

# At 0.1 Hz a 50-cycle run lasts 500 s of simulated time: millions of explicit increments
# against a thousand HHT ones, so implicit wins by orders of magnitude. At the high
# frequencies a cycle is short, few explicit increments cover it, and HHT would need many
# increments a cycle, each a Newton solve, to follow the response: explicit wins. The mesh is
# chosen per frequency band too: a slow, nearly quasi-static response tolerates a coarser mesh
# than a fast one.
#
# One warning about reading a table of measured errors: errors of space and time can have
# opposite signs and cancel. Compare a chosen HHT setting with the same mesh at the most
# increments measured, where the time error is nearly gone, to see the mesh's own share:

for f, c in choices.items():
    if c.integrator != "implicit":
        continue
    same_mesh = [p for p in MEASURED["points"].get(f"{f:g}", []) if p["integrator"] == "implicit"
                 and standard(p) and math.isclose(p["mesh_size_m"], c.mesh_size_m) and FIGURE in p["errors"]]
    if same_mesh:
        finest_step = max(same_mesh, key=lambda p: p["increments_per_cycle"])
        print(f"{f:g} Hz: chosen HHT/{c.increments_per_cycle} on {c.mesh_size_m * 1e3:g} mm, error "
              f"{c.expected_error:.1%}; the same mesh with {finest_step['increments_per_cycle']} increments: "
              f"{finest_step['errors'][FIGURE]:.1%}")

# When the second number is the larger, the chosen setting's small error is partly a
# cancellation: it holds for the case that was measured, and may not for a neighbouring one.
#
# **The checked numbers.** The model's stable-step estimate is a safe bound (between 0.5 and 1
# of $2/\omega_{max}$) on the settled seat and in the verification record of a Quad4R block;
# every choice's expected error is within the target; and where the benchmark ran the chosen
# setting, its measured error is within the target too.

record = vfe.stable_step_quad4r_regular()
print(f"{record.name}: {record.computed:.3f} (must lie in [0.5, 1]), passed {record.passed}")
checked = []
for f, c in choices.items():
    same = [p for p in MEASURED["points"].get(f"{f:g}", []) if p["integrator"] == c.integrator
            and standard(p) and "@" not in p["label"] and math.isclose(p["mesh_size_m"], c.mesh_size_m)
            and p["increments_per_cycle"] == c.increments_per_cycle and FIGURE in p["errors"]]
    for p in same:
        if p["errors"][FIGURE] == 0.0:
            print(f"{f:g} Hz: chosen {p['label']}, the reference's own finest run (error not measurable)")
            continue
        print(f"{f:g} Hz: chosen {p['label']}, measured error {p['errors'][FIGURE]:.2%}")
        checked.append(p["errors"][FIGURE])
assert 0.5 <= ratio <= 1.0 and record.passed
assert all(c.expected_error <= TARGET for c in choices.values())
assert all(error <= TARGET for error in checked)
