# # Tutorial 8 — Speed versus accuracy: choosing the model a scene needs
#
# **What you will learn.** Where the wall time of a seat run goes, on each of the three
# cushions; what sets the explicit stable step in the seat scene (the smallest muscle cells at
# the IT, and the contact penalty) and how safe the element estimate of it is; how many
# implicit (HHT) increments a cycle buy what accuracy; how the measured cost and error of every
# mesh and step form a *Pareto front*, cushion by cushion; and what
# `seatfem.study.fidelity.choose_fidelity` picks for each cushion at each frequency of the
# study, and why the foam and the elastic cushions need different settings.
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
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

from seatfem.integrators.central_difference import CentralDifference
from seatfem.scene import PaperScene
from seatfem.study import build_seat_model
from seatfem.study.cases import STUDY_FREQUENCIES_HZ
from seatfem.study.cushions import Cushion
from seatfem.study.fidelity import choose_fidelity, table
from seatfem.study.run_inputs import STUDY_CYCLES
from seatfem.study.settle import settle
from seatfem.verification import integrator_theory as theory
from seatfem.verification import integrators_fe as vfe

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
SIZES = (0.03, 0.02) if QUICK else (0.03, 0.02, 0.012, 0.008)   # far-field element sizes, m
EXPLICIT_INCREMENTS = 100 if QUICK else 300                    # timed per mesh
TARGET = 0.02                                                  # accepted error on the B amplitude
CUSHIONS = tuple(Cushion)                                      # SAF 6060, Elastic 15000, Elastic 20000
COLOURS = dict(zip(CUSHIONS, ("C2", "C1", "C3")))              # one colour per cushion in every plot
ROOT = next(p for p in (Path.cwd(), *Path.cwd().parents) if (p / "pyproject.toml").exists())
# the measured runs, written by bench/speed_accuracy.py and committed (another file: set the variable)
RESULTS = Path(os.environ.get("SEATFEM_SPEED_ACCURACY_JSON", ROOT / "bench" / "results" / "speed_accuracy.json"))
MEASURED = (json.loads(RESULTS.read_text()) if RESULTS.exists()
            else {"cushions": {}, "cycles": 0, "main_code": None})
assert "cushions" in MEASURED, f"{RESULTS} predates the per-cushion study: run python bench/speed_accuracy.py"
CASES = ("1", "10", "20", "50")                                # the measured drive frequencies (Hz)
FIGURE = "steady_amplitude_B_Pa"                               # the error that the choice is judged by


def measured(cushion, case):
    """The benchmark's entry of ``cushion`` ("references", "points", "fronts", "goals") for ``case``
    ("settle", "1", "10", "20", "50"), as a dict of those four (empty where nothing was measured)."""
    entry = MEASURED["cushions"].get(cushion.value, {})
    return {key: entry.get(key, {}).get(case, {} if key in ("references", "goals") else [])
            for key in ("references", "points", "fronts", "goals")}


def plain_log_ticks(axis):
    """Label a log axis at 1, 2, 5 × 10^k with plain numbers (readable over less than a decade too)."""
    axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
    axis.set_minor_formatter(NullFormatter())


def standard(point):
    """A run of the main code with the study's element and penalty (what the tables are made of)."""
    return (point["element"] == "quad" and point["penalty_scale"] == 10.0
            and point["code"] == MEASURED["main_code"])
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
# with the inverse of the smallest cell. Here each mesh is settled on each cushion and then
# timed for a few hundred explicit increments at rest (the same force evaluations a vibrating
# run makes). The dashed lines are the measured tables that `choose_fidelity` prices with
# (`seatfem.study.fidelity.table(cushion).meshes`, from the benchmark's vibrating runs).

# +
def settled_seat(cushion, size):
    seat = build_seat_model(cushion=cushion, mesh_size=size)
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
for cushion in CUSHIONS:
    for size in SIZES:
        seat, state = settled_seat(cushion, size)
        c_e, dt = explicit_increment_cost(seat, state, EXPLICIT_INCREMENTS)
        rows[cushion, size] = dict(cells=seat.mesh.n_cells, c_e=c_e, dt=dt, seat=seat, state=state)
        print(f"{cushion.label:13s} mesh {size:5.3f} m: {seat.mesh.n_cells:5d} cells, settle "
              f"{state.wall_s:4.1f} s, stable step {dt:.3g} s, {c_e * 1e3:.2f} ms per explicit increment "
              f"({c_e / seat.mesh.n_cells * 1e6:.2f} µs per cell), one 20 Hz cycle {c_e / (20.0 * dt):.2f} s")
print(f"(load average {os.getloadavg()[0]:.1f} on this machine while timing)")
foam = Cushion.SAF6060
for cushion in CUSHIONS[1:]:
    print(f"{cushion.label} against SAF 6060, mesh by mesh: stable step × "
          + ", ".join(f"{rows[cushion, s]['dt'] / rows[foam, s]['dt']:.3f}" for s in SIZES)
          + "; cost of an increment × "
          + ", ".join(f"{rows[cushion, s]['c_e'] / rows[foam, s]['c_e']:.2f}" for s in SIZES))
step_spread = max(abs(rows[c, s]["dt"] / rows[foam, s]["dt"] - 1) for c in CUSHIONS for s in SIZES)
print(f"the settled steps of the three cushions differ by {step_spread:.1%} at most")

fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
for cushion in CUSHIONS:
    mine = {s: rows[cushion, s] for s in SIZES}
    listed = {s: m for s in SIZES for m in table(cushion.value).meshes if math.isclose(m.size_m, s)}
    colour = COLOURS[cushion]
    axes[0].loglog([r["cells"] for r in mine.values()], [r["c_e"] * 1e3 for r in mine.values()], "o-",
                   color=colour, label=f"{cushion.label}, measured here")
    axes[0].loglog([mine[s]["cells"] for s in listed], [m.explicit_increment_s * 1e3 for m in listed.values()],
                   "s--", color=colour, mfc="none", label=f"{cushion.label}, its table")
    axes[1].loglog(list(mine), [r["dt"] for r in mine.values()], "o-", color=colour)
    axes[1].loglog(list(listed), [m.stable_step_s for m in listed.values()], "s--", color=colour, mfc="none")
axes[0].set(xlabel="cells", ylabel="ms per explicit increment", title="cost of one increment")
axes[1].set(xlabel="far-field element size (m)", ylabel="stable step × 0.9 (s)",
            title="the step (solid: settled here; dashed: its table)")
for ax in axes:
    ax.grid(alpha=0.3, which="both")
    plain_log_ticks(ax.xaxis)
    plain_log_ticks(ax.yaxis)
axes[0].legend(fontsize=7)
plt.tight_layout()
plt.show()
# -

# Absolute times depend on the machine and its load; the *ratios* between meshes are what the
# choice uses. Coarse meshes are dominated by a fixed cost per increment (Python overhead), so
# the cost per cell falls as the mesh grows. The step falls with the far-field size because the
# smallest cells, at the IT, are a fixed fraction of it (`it_refinement` = 4). The three
# cushions share the mesh, and the step is set in the muscle (section 2), so at rest their
# steps differ little (the printed ratios and their largest difference). The cost of an
# increment differs with the cushion's material law (the foam's hyperfoam, the elastic
# cushions' Hencky law) and with the load of the machine while each was timed: run the cell
# again to see how much of the printed ratio is noise. What differs between cushions
# is how the seat *responds* to the drive, which is what sections 4 and 5 measure. The tables'
# steps come from the vibrating runs, where the cushion is squeezed and released, and may sit
# a little off the settled ones.
#
# ### The same array in two memory orders
#
# Most of an increment is whole-array numpy operations on a few thousand points each, and numpy
# runs every one of them as a loop over memory. The material kernels read and write whole
# *components* — the push-forward $P = F S$ writes $P_{00}, P_{01}, P_{10}, P_{11}$ one after the
# other — and in a point-major `(n, 3, 3)` array one component is every ninth number in memory.
# seatfem's materials therefore store their `(n, 3, 3)` and `(n, 6)` arrays **component-major**
# (`seatfem.materials.blocks.component_major_zeros`): the same shape and values, other
# `strides`, so that `P[:, 0, 1]` is one contiguous run. The cell below writes four components
# both ways.

# +
from seatfem.materials.blocks import component_major_zeros

n_points = 5000
rng = np.random.default_rng(8)
a, b = rng.random(n_points), rng.random(n_points)


def write_components(P):
    """Four whole components, as the push-forward writes them."""
    for i in range(2):
        for j in range(2):
            np.multiply(a, b, out=P[:, i, j])
    return P


layouts = {"point-major": np.zeros((n_points, 3, 3)),
           "component-major": component_major_zeros((n_points,), (3, 3))}
seconds = {}
for name, P in layouts.items():
    samples = []
    for _ in range(200):
        t0 = time.perf_counter()
        write_components(P)
        samples.append(time.perf_counter() - t0)
    seconds[name] = float(np.median(samples))
    print(f"{name:15s}: shape {P.shape}, strides {P.strides} bytes, "
          f"P[:, 0, 1] contiguous: {P[:, 0, 1].flags.c_contiguous}, {seconds[name] * 1e6:.1f} µs")
print(f"point-major takes {seconds['point-major'] / seconds['component-major']:.1f}× as long here")
same = np.array_equal(*layouts.values())
assert same        # the layout changes where the numbers live, never what they are
# -

# The ratio depends on the machine (on the one that wrote this, about 2.5× for the real
# push-forward at 5k points); the values are bit-identical, so the change of layout cost the
# explicit increment nothing in accuracy and saved 8-17 % of it at 10k elements and 6-7 % at 50k (two A/B runs)
# (`bench/results/explicit_throughput.json`, "layout_change_ab").
#
# A second choice of the same kind: how many points a material call takes at once. Cutting a
# batch into blocks keeps each temporary small enough for the cache, but every numpy call then
# runs once per block, and its fixed cost (about a microsecond) is paid that many times. Which
# side wins was measured, not guessed: the stress call of the explicit step runs as one block
# (4096-point blocks made the increment of 50k elements 1.1-1.6× slower, three A/B runs), while
# the stress with its tangent — 81 numbers a point for the tangent alone — keeps 4096-point
# blocks (one block took 1.15-1.6× as long at 50k points, `bench/material_throughput.py
# --tangent-block 0`). Again the numbers are bit-identical either way (`seatfem.materials.blocks`;
# "block_change_ab" in the same JSON).
#
# Work that two calls share is a saving of the same bit-identical kind. The bulk viscosity needs
# the current wave speed, $c_d = \sqrt{M/\rho}$ with the material's dilatational modulus $M$, and
# a body evaluates it every tenth force call. Asked as its own call, $M$ repeats the stress
# call's kinematics and principal stretches; `Material.stress_and_modulus` returns both from
# one pass (at 5,012 points SAF 6060 with its Prony series: 732 µs, against 651 µs for the
# stress and 425 µs for the modulus; the muscle 908 against 558 + 692), with the same numbers
# to the last bit. Likewise the polynomial muscle never reads $\ln\lambda_1$, so its kinematics
# no longer take that logarithm. With the nodal forces summed into the first body's array
# instead of a zeroed one, the explicit increment at 10k elements took 0.94× as long, at 50k
# 0.99× (`bench/explicit_ab.py`, three alternating rounds).
#
# Work that a bound proves unneeded can be skipped with the same guarantee. A quadrilateral
# that turns inside out shows it first at a corner: its $\det J$ is linear in $\xi$ and $\eta$,
# so four positive corner areas $C_a = e_{a-1} \times e_a$ make it positive everywhere. Checking
# them is a dozen passes over every element's four nodes, on every force call. But if no node
# has moved more than $\delta$ since a full check that found every corner at least $C_{min}$
# and no edge longer than $L$, each edge has changed by at most $2\delta$, and
#
# $$C_a' \ge C_a - 4\delta\,(L + \delta),$$
#
# so while $4\delta(L + \delta) < C_{min}/2$ no corner can have reached zero
# (`seatfem.model.corner_watch`). Measuring $\delta$ takes three passes over the nodal
# displacements; the corners are computed only when the bound no longer holds, and an element
# that does invert still stops the very call that inverts it (a NaN fails the bound and reaches
# the full check too). The cell below counts the full checks of the settled foam seat over a
# few hundred increments.

# +
seat_model, seat_start = rows[foam, SIZES[0]]["seat"].model, rows[foam, SIZES[0]]["state"].solution
watches = [group.path.corner_watch for group in seat_model.force_groups]
checks_before = sum(w.full_checks for w in watches)
step = 0.9 * seat_model.stable_time_step(seat_start.q, seat_start.system_state)
seat_end = CentralDifference().advance(seat_model, seat_start, seat_start.time + 300 * step)
calls = (seat_end.increment - seat_start.increment) * len(watches)
full = sum(w.full_checks for w in watches) - checks_before
print(f"{calls} force calls of the seat's {len(watches)} force path(s): the corners were computed "
      f"in full {full} times ({full / calls:.0%})")
assert full < calls      # the bound lets most calls through (and never an inverted corner)
# -

# At rest after the settle the nodes hardly move, and hardly any call needs the full check. On
# the 10k-element throughput model of `bench/explicit_throughput.py`, still ringing after its
# impact on the cushion, 56 of 814 calls computed the corners, and an increment took 0.96-0.98×
# as long as with the old check on every call (two runs, alternating in one process; at 50k
# elements 0.975×).
#
# The fixed cost of a numpy call also decides how bodies are run. The muscle and the cushion
# are both one-point quadrilaterals with the same bulk viscosity, so the model runs them as one
# force path (`seatfem.model.joined_bodies`): one gather, one F, one set of element forces and
# one sum over all their elements, and only the material is called per body, on its share of
# F. Every value is elementwise, so each body's forces are bit for bit the ones its own path
# gives. On two bodies of 100 elements each an increment took 1.08 ms joined against 1.23 ms
# apart; on the 10k-element throughput model 0.91-0.95× as long (three runs alternating in one
# process), and up to 70k elements still 0.96-0.99×. At 100k the larger arrays fall out of
# the cache between the stages and the joined path lost (1.01-1.03×), so bodies are joined up
# to 80,000 elements.
#
# A third choice trades a little accuracy, and is therefore an option, not a default: the number
# type. `Body(..., dtype=np.float32)` runs the force path in single precision (tutorial 3,
# section 6). On the throughput model an increment then took 0.6-0.8× as long at 10k elements
# and 0.5-0.65× at 50k (`bench/precision_check.py`), while a vibration cycle's contact-force
# amplitude moved by 1e-5 to 2e-4 (`seatfem.verification.precision`); `figures/explicit_cost.png`
# draws both precisions. Small models gain little (×0.9 at 1k elements): there the fixed cost
# of each numpy call, not the bytes, sets the time, which is why the study keeps float64.
# `seatfem run --precision float32` runs the cycles of an explicit run this way (the settle
# stays float64); at 20 Hz the cycles took 0.87× as long on the default 12 mm mesh and 0.82× on
# a 6 mm one, and the B amplitude moved by 1.2e-4 and 3.5e-5 over those 2 and 1 cycles.
# `seatfem study --precision float32` does the same for every explicit case of a study. Over its
# 50 cycles the B amplitudes moved by 2e-5 to 3.3e-3. How much of that is float32? Rerun each
# case in float64 with its settle 1 µs longer, which changes the settled state by about 1e-12
# (`bench/study_sensitivity.py`): SAF 6060 and the HHT cases then move by 1e-10 or less — the
# foam's Prony series damps a small change away, so its float32 shift (1.6e-4, 3.2e-4) is the
# price of float32 — while the elastic cushions' explicit cases move by 2e-5 to 2.8e-3, the size
# of float32's shifts there. Their response is chaotic: the difference of the two runs' contact
# forces grows geometrically (3 to 15 times a cycle on Elastic 15000, faster on Elastic 20000) and
# passes 1 % of their range after 2 to 20 cycles; only statistics over cycles, like the B
# amplitude, still agree. Differences below that floor
# say nothing about accuracy.
#
# ## 2. What limits the stable step in the seat
#
# Every element has its own limit $\Delta t_e = L_e/c_d$ with the current dilatational wave
# speed $c_d = \sqrt{(K_t + \tfrac43 G_t)/\rho}$; the model takes the smallest and lowers it
# for the contact springs (tutorial 5). A map of $\Delta t_e$ on the settled coarse scene with
# the foam cushion:

# +
seat, state = rows[foam, SIZES[0]]["seat"], rows[foam, SIZES[0]]["state"]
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
# the *cushion* elements, cost only the printed few per cent: the soft slave side keeps them
# gentle. Mass scaling buys step here cheaply: only the few cells near the IT are far below the
# median, so bringing every cell up to $k$ times the smallest step (`run_case(...,
# mass_scaling=k)`) scales the density of those few and raises the step by nearly $k$. The price is
# inertia added next to the IT, which the run's summary reports (0.03–0.05 kg of the 96 kg seat
# model on the 12 mm mesh at $k = 1.5$). Whether the answer survives is measured like any other setting
# (`bench/speed_accuracy_reference.py --set mass-scaling`): the chooser below takes a
# mass-scaled setting only where its own measured error meets the target.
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
      f"{ratio:.2f} of it (a factor {1 / ratio:.2f} on the safe side)")
# -

# The element estimate is a bound that errs on the safe side, here by the printed factor (for
# the regular Quad4R block checked at the end of this tutorial the ratio is closer to one): a
# run at 0.9 of it is stable with room to spare, at the price of more increments than strictly
# needed.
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
hht_lines = {}                   # (case, mesh size) -> [(N, error)] of the foam's HHT runs
for case in CASES:
    hht = [p for p in measured(foam, case)["points"] if p["integrator"] == "implicit" and standard(p)
           and p["errors"].get(FIGURE, 0.0) > 0.0]
    for size in sorted({p["mesh_size_m"] for p in hht}):
        line = sorted((p["increments_per_cycle"], p["errors"][FIGURE]) for p in hht if p["mesh_size_m"] == size)
        hht_lines[case, size] = line
        plt.loglog(*zip(*line), "^--", label=f"seat, {case} Hz, {size * 1e3:g} mm mesh: B amplitude")
plt.axhline(TARGET, color="k", ls=":", label="2 % target")
plt.xlabel("HHT increments per cycle N"); plt.ylabel("relative error"); plt.grid(alpha=0.3, which="both")
plain_log_ticks(plt.gca().xaxis)
plt.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
plt.title("HHT α = −0.05, SAF 6060: accuracy bought by increments"); plt.tight_layout()
plt.show()
print(f"oscillator at N = 20: period error {period_error[list(ns).index(20)]:.2%} a cycle; "
      f"doubling N divides it by {period_error[list(ns).index(20)] / period_error[list(ns).index(40)]:.2f}")
for (case, size), line in hht_lines.items():
    (n_few, e_few), (n_many, e_many) = line[0], line[-1]
    print(f"seat {case:>2s} Hz, {size * 1e3:2g} mm: N = {n_few} → {e_few:.2%}"
          + (f", N = {n_many} → {e_many:.2%} (error ÷ {e_few / e_many:.1f} for N × {n_many // n_few})"
             if n_many > n_few else " (one step measured)"))
for case in CASES:
    runs = [p for p in measured(foam, case)["points"] if standard(p) and p["errors"].get(FIGURE, 0.0) > 0.0]
    for size in sorted({p["mesh_size_m"] for p in runs}, reverse=True):
        mine = [p for p in runs if p["mesh_size_m"] == size]
        explicit = [p["errors"][FIGURE] for p in mine
                    if p["integrator"] == "explicit" and p.get("mass_scaling", 1.0) == 1.0]
        hht = min((p for p in mine if p["integrator"] == "implicit"), key=lambda p: p["errors"][FIGURE], default=None)
        print(f"{case:>2s} Hz, {size * 1e3:2g} mm: explicit "
              + (f"{explicit[0]:.2%}" if explicit else "not run")
              + ", most accurate HHT " + (f"{hht['errors'][FIGURE]:.2%} (N = {hht['increments_per_cycle']})"
                                          if hht else "not run"))
# -

# The oscillator's errors fall as $N^{-2}$ (a second-order scheme: doubling $N$ divides them
# by about four, as printed). Read the seat's lines against them: where a mesh's error falls
# with $N$ about as theory says, the *time step's* error dominates and more increments buy
# accuracy; where it hardly falls, the *mesh's* error dominates, and no time step removes it.
# Where it *grows* with $N$, the few-increment run was right for the wrong reason: its time
# error cancelled part of the mesh's (section 5 comes back to this). The last lines set the
# two integrators side by side on each mesh: where both were run and their errors are close,
# the mesh sets the error floor, and the choice between them is one of cost alone. Accuracy
# has to be bought in space and in time together.
#
# ## 4. The Pareto front of the measured runs, cushion by cushion
#
# `bench/speed_accuracy_reference.py` ran the seat scene on each cushion at 1, 10, 20 and
# 50 Hz on four meshes, explicitly and with HHT at 10–80 increments a cycle;
# `bench/speed_accuracy.py` compared every run with its cushion's reference (a Richardson
# extrapolation over the three finest meshes, `seatfem.study.richardson`, or the finest mesh
# where the sequence does not extrapolate) and kept the results in
# `bench/results/speed_accuracy.json`. A run is on the *Pareto front* when no other run is both
# cheaper and more accurate: only those are worth choosing, and the choice among them is the
# price one pays for accuracy. One row of panels per cushion:

# +
shown = [(c, case) for c in CUSHIONS for case in CASES
         if any(standard(p) and p["errors"].get(FIGURE, 0.0) > 0.0 for p in measured(c, case)["points"])]
rows_shown = [c for c in CUSHIONS if any(c == s for s, _ in shown)]
cols_shown = [case for case in CASES if any(case == k for _, k in shown)]
if not shown:
    print(f"no measured runs in {RESULTS}: run `python bench/speed_accuracy.py --run` to make them")
else:
    fig, axes = plt.subplots(len(rows_shown), len(cols_shown), squeeze=False, sharey=True,
                             figsize=(3.8 * len(cols_shown), 3.3 * len(rows_shown)))
    for i, cushion in enumerate(rows_shown):
        for j, case in enumerate(cols_shown):
            ax, entry = axes[i][j], measured(cushion, case)
            points = [p for p in entry["points"] if standard(p) and p["errors"].get(FIGURE, 0.0) > 0.0]
            if not points:
                ax.set_axis_off()
                ax.text(0.5, 0.5, f"{cushion.label}, {case} Hz:\nnot measured", ha="center",
                        transform=ax.transAxes)
                continue
            for integrator, marker in (("explicit", "o"), ("implicit", "^")):
                mine = [p for p in points if p["integrator"] == integrator]
                ax.loglog([p["cost_s"] for p in mine], [p["errors"][FIGURE] for p in mine], marker,
                          mfc="none", color=COLOURS[cushion], label=integrator)
            front = set(entry["fronts"])
            on_front = sorted((p for p in points if p["label"] in front), key=lambda p: p["cost_s"])
            ax.loglog([p["cost_s"] for p in on_front], [p["errors"][FIGURE] for p in on_front], "k-",
                      lw=0.8, label="front")
            for p in on_front:
                ax.annotate(p["label"], (p["cost_s"], p["errors"][FIGURE]), fontsize=6)
            ax.axhline(TARGET, color="k", ls=":", lw=0.8)
            plain_log_ticks(ax.xaxis)
            ax.set_title(f"{cushion.label}, {case} Hz", fontsize=9)
            ax.set_xlabel("CPU time of the run (s)", fontsize=8)
        first = next(ax for ax in axes[i] if ax.axison)      # the row's first panel with data
        first.set_ylabel("error of the B amplitude")
        first.yaxis.set_tick_params(labelleft=True)
    next(ax for ax in axes.flat if ax.axison).legend(fontsize=7)
    plt.tight_layout()
    plt.show()
    load = np.median([p["load_average"] for c, case in shown for p in measured(c, case)["points"]])
    print(f"{MEASURED['cycles']} cycles a run, measured at a load average of about {load:.1f}")
for cushion in CUSHIONS:
    for case in CASES:
        entry = measured(cushion, case)
        points = [p for p in entry["points"] if standard(p) and FIGURE in p["errors"]]
        if not points:
            continue
        anchors = [p["label"] for p in points if p["errors"][FIGURE] == 0.0]
        within = [p for p in points if 0.0 < p["errors"][FIGURE] <= TARGET]
        cheapest = min(within, key=lambda p: p["cost_s"], default=None)
        reference = entry["references"][FIGURE]
        print(f"{cushion.label:13s} {case:>2s} Hz: reference {reference['behaviour']} "
              f"(± {reference['uncertainty']:.1%})"
              + (f", is the run {anchors[0]}" if anchors else "")
              + f"; {len(within)} of {len(points) - len(anchors)} runs within {TARGET:.0%}, the cheapest "
              + (f"{cheapest['label']} ({cheapest['cost_s']:.3g} s)" if cheapest else "none"))
# -

# Shown: the runs with the study's element (Quad4R) and penalty (10 M/h); the benchmark's
# variants (triangles, other penalties, runs on other codes) are in the file too. Where the
# finest meshes do not extrapolate, the finest run *is* the reference, its own error is not
# measurable, and it is left out of the plot (the printed lines name it). Along each front the
# error falls as the cost rises: accuracy is bought with the mesh, and the integrator decides
# how cheaply a mesh is run. Points off the front are never worth choosing: they cost more
# than a front point of the same error. Compare the rows: where the cheapest run within the
# target differs between cushions at one frequency, one table for all would price some
# cushion wrongly, so each cushion gets its own table.
#
# ## 5. The choice, cushion by cushion and frequency by frequency
#
# With $c_e$, $c_i$ and $\Delta t_{stable}$ of a mesh the two costs of one cycle are straight
# lines in $f$ on a log plot (explicit $\propto 1/f$, implicit flat); they cross at the *switch
# frequency* $f^* = c_e/(N\,c_i\,\Delta t_{stable})$. Below it implicit is cheaper, above it
# explicit. One panel per cushion, lines from its table; the open marks are the benchmark's
# measured cycles (circles explicit, triangles HHT with 20 increments a cycle, same colour as
# their mesh; black for a mesh that its table does not list):

# +
freqs = np.geomspace(0.05, 100.0, 60)
MESH_COLOURS = ("C0", "C1", "C2", "C3", "C4")
fig, axes = plt.subplots(1, len(CUSHIONS), figsize=(5 * len(CUSHIONS), 4), sharey=True)
for ax, cushion in zip(axes, CUSHIONS):
    meshes = table(cushion.value).meshes
    for mesh, colour in zip(meshes, MESH_COLOURS):
        ax.loglog(freqs, mesh.cycle_s("explicit", freqs, None), color=colour,
                  label=f"{mesh.size_m:g} m explicit")
        if math.isfinite(mesh.implicit_increment_s):
            ax.loglog(freqs, np.full_like(freqs, mesh.cycle_s("implicit", 1.0, 20)), "--", color=colour,
                      label=f"{mesh.size_m:g} m HHT, N = 20")
            print(f"{cushion.label:13s} {mesh.size_m:5g} m: switch frequency f* = "
                  f"{mesh.explicit_increment_s / (20 * mesh.implicit_increment_s * mesh.stable_step_s):.3g} Hz "
                  f"for N = 20")
    colour_of = {m.size_m: c for m, c in zip(meshes, MESH_COLOURS)}
    for case in CASES:
        for p in measured(cushion, case)["points"]:
            if (not standard(p) or p["cycle_cost_s"] is None or p.get("mass_scaling", 1.0) != 1.0
                    or (p["integrator"] == "implicit" and p["increments_per_cycle"] != 20)):
                continue
            ax.loglog(float(case), p["cycle_cost_s"], "o" if p["integrator"] == "explicit" else "^",
                      color=colour_of.get(p["mesh_size_m"], "k"), mfc="none", ms=7)
    ax.set(xlabel="drive frequency (Hz)", title=cushion.label)
    ax.grid(alpha=0.3, which="both")
axes[0].set_ylabel("CPU time per cycle (s)")
axes[0].legend(fontsize=7, ncol=2)
plt.suptitle("cost per cycle: lines from fidelity.table(cushion), open marks measured by the benchmark")
plt.tight_layout()
plt.show()
for cushion in CUSHIONS:
    hht20 = [(float(case), p["mesh_size_m"], p["cycle_cost_s"]) for case in CASES
             for p in measured(cushion, case)["points"]
             if standard(p) and p["integrator"] == "implicit" and p["increments_per_cycle"] == 20]
    for size in sorted({h for _, h, _ in hht20}, reverse=True):
        print(f"{cushion.label:13s} {size * 1e3:2g} mm, one HHT/20 cycle: "
              + ", ".join(f"{f:g} Hz {cost:.3g} s" for f, h, cost in sorted(hht20) if h == size))
# -

# Measurements and table agree in kind: explicit cost falls as $1/f$, HHT's does not. They do
# not agree in every number — compare each mark with the line of its colour. HHT's cost per
# cycle is not the same at every frequency (printed): a more dynamic response, and contact
# that opens and closes, cost more Newton iterations and cut-backs; that is why the tables
# keep each HHT setting's cost *as measured at its frequency*. A table of costs is a model too; the benchmark that feeds it is what keeps it
# honest.
#
# **Why the cushions need different settings.** The base moves as $u_y = A\sin 2\pi f t$, so
# its acceleration amplitude is $A(2\pi f)^2$. A body that rests on the cushion under gravity
# can leave it only when the cushion would have to pull it down faster than gravity, which the
# drive makes possible from $f_g = \sqrt{g/A}/(2\pi)$ on. Whether contact is lost there depends
# on how much of the base motion the cushion passes on to the body: the foam carries the body
# on its plateau, where a change of compression changes its stress little (tutorial 7), while
# the elastic cushions, stiffer at their settled compression, pass more of it on. The
# benchmark's reference runs tell which: the smallest pressure at B over the steady cycles is
# the peak less twice the amplitude (on the finest mesh of each reference).

# +
scene = PaperScene()
A, g = scene.base_amplitude_m, scene.gravity_m_s2
print(f"base amplitude A = {A * 1e3:g} mm; A(2πf)² exceeds g = {g} m/s² from "
      f"f_g = {math.sqrt(g / A) / (2 * math.pi):.2f} Hz on")
for f in STUDY_FREQUENCIES_HZ:
    print(f"  {f:5g} Hz: base acceleration {A * (2 * math.pi * f) ** 2:7.3g} m/s² = "
          f"{A * (2 * math.pi * f) ** 2 / g:6.3g} g")
lost_contact = {}                # cushion -> frequencies (Hz) at which B loses contact
for cushion in CUSHIONS:
    settled = measured(cushion, "settle")["references"].get("settled_pressure_B_Pa")
    for case in CASES:
        refs = measured(cushion, case)["references"]
        if not settled or not {"steady_peak_B_Pa", FIGURE} <= set(refs):
            continue
        finest = int(np.argmin(refs[FIGURE]["sizes"]))
        low = refs["steady_peak_B_Pa"]["values"][finest] - 2 * refs[FIGURE]["values"][finest]
        if low < 0.01 * settled["value"]:
            lost_contact.setdefault(cushion, []).append(float(case))
        print(f"{cushion.label:13s} {case:>2s} Hz, {1e3 * refs[FIGURE]['sizes'][finest]:g} mm: B pressure "
              f"between {low:7.0f} and {refs['steady_peak_B_Pa']['values'][finest]:6.0f} Pa "
              f"(settled {settled['value']:.0f} Pa)")
for cushion in CUSHIONS:
    where = lost_contact.get(cushion)
    print(f"{cushion.label}: " + ("contact at B lost for part of each cycle at "
                                  + ", ".join(f"{f:g}" for f in where) + " Hz"
                                  if where else "contact at B kept at every measured frequency"))
# -

# Where contact at B is lost for part of each cycle, the pressure there is a train of impacts
# rather than a sine: its peaks are sharper, a coarse mesh or a long step misses more of them,
# and the settings that reach the target need not be those of a cushion that stays in contact.
#
# `choose_fidelity(f, cushion=..., target=0.02)` turns these measurements into a choice: among
# the settings its cushion's table measured at the band's frequency (mesh, integrator,
# increments; a drive frequency uses the first band whose upper edge is at or above it, printed
# first), take the cheapest whose measured error on the B amplitude is within the target. An
# error is only as good as the reference it is measured against: where the band's reference is
# itself uncertain by more than the target (its Richardson estimate, or the spread of its
# meshes where they do not extrapolate), a closer target cannot be checked, and the choice is
# held to that uncertainty instead (the column "held to"). Its `reason` says why, in one
# sentence, and every run records it in its summary.

# +
def held_to(cushion, f):
    """The error a choice at ``f`` is held to: the target, or its band's reference uncertainty
    where that is larger."""
    return max(TARGET, table(cushion.value).band(f).reference_uncertainty)


for cushion in CUSHIONS:
    bands = table(cushion.value).bands
    print(f"{cushion.label:13s} bands: " + ", ".join(
        (f"f ≤ {edge:g} Hz" if math.isfinite(edge) else "above")
        + f" → measured at {bands[edge].frequency_hz:g} Hz ({len(bands[edge].settings)} settings, "
        f"reference ± {bands[edge].reference_uncertainty:.1%})" for edge in sorted(bands)))
print(f"{'f (Hz)':>7s} {'cushion':>13s} {'integrator':>10s} {'mesh (m)':>8s} {'N/mass':>6s} {'error':>6s} "
      f"{'held to':>7s} {f'{STUDY_CYCLES} cycles':>10s}  (measured at)")
choices = {}
for f in STUDY_FREQUENCIES_HZ:
    for cushion in CUSHIONS:
        choice = choose_fidelity(f, cushion=cushion.value, target=TARGET)
        choices[f, cushion] = choice
        n = ("" if choice.increments_per_cycle is None else str(choice.increments_per_cycle)) + (
            f"m×{choice.mass_scaling:g}" if choice.mass_scaling > 1.0 else "")
        print(f"{f:7g} {cushion.label:>13s} {choice.integrator:>10s} {choice.mesh_size_m:8g} {n:>6s} "
              f"{choice.expected_error:6.1%} {held_to(cushion, f):7.1%} {choice.expected_wall_s / 60:8.1f} min  "
              f"({table(cushion.value).band(f).frequency_hz:g} Hz)")
print()
for cushion in CUSHIONS:
    print(f"why, {cushion.label} at 10 Hz:", choices[10.0, cushion].reason)
slowest = min(STUDY_FREQUENCIES_HZ)
for cushion in CUSHIONS:
    c = choices[slowest, cushion]
    mesh = table(cushion.value).mesh_cost(c.mesh_size_m)
    if c.integrator == "implicit":
        print(f"{cushion.label}, {slowest:g} Hz: {STUDY_CYCLES} cycles last {STUDY_CYCLES / slowest:g} s of "
              f"simulated time: {STUDY_CYCLES / slowest / mesh.stable_step_s:.3g} explicit increments on the "
              f"{c.mesh_size_m * 1e3:g} mm mesh against {STUDY_CYCLES * c.increments_per_cycle} HHT ones")
# -

# At the lowest frequency a study run lasts hundreds of seconds of simulated time: millions of
# explicit increments against at most a few thousand HHT ones (printed), so implicit wins by
# orders of magnitude. At the high frequencies a cycle is short, few explicit increments cover
# it, and HHT would need many increments a cycle, each a Newton solve, to follow the response:
# explicit wins. The mesh is chosen per band too (compare the mesh column): a slow, nearly quasi-static
# response tolerates a coarser mesh than a fast one, and a cushion that loses contact may need
# a finer one than a cushion that does not.
#
# The benchmark checked the choice against its own measurements: for each cushion and measured
# frequency, the cheapest run within the target, and the cost of the chosen setting's run
# against it (the goal: within 1.5×).

# +
for cushion in CUSHIONS:
    for case in CASES:
        goal = measured(cushion, case)["goals"]
        if not goal:
            continue
        cheapest = goal.get("cheapest_meeting_target")
        line = f"{cushion.label:13s} {case:>2s} Hz: cheapest offered within target " + (
            f"{cheapest['label']} ({cheapest['cost_s']:.3g} s)" if cheapest else "none")
        if "cost_ratio" in goal:
            line += (f"; chosen {goal['chosen_measured']['label']} ({goal['chosen_measured']['cost_s']:.3g} s), "
                     f"× {goal['cost_ratio']:.2f}")
        else:
            line += f"; {goal.get('note', '')}"
        print(line)
# -

# One warning about reading a table of measured errors: errors of space and time can have
# opposite signs and cancel. Compare a chosen HHT setting with the same mesh at the most
# increments measured, where the time error is nearly gone, to see the mesh's own share:

for (f, cushion), c in choices.items():
    if c.integrator != "implicit" or table(cushion.value).band(f).frequency_hz != f:
        continue
    same_mesh = [p for p in measured(cushion, f"{f:g}")["points"] if p["integrator"] == "implicit"
                 and standard(p) and math.isclose(p["mesh_size_m"], c.mesh_size_m) and FIGURE in p["errors"]]
    finest_step = max(same_mesh, key=lambda p: p["increments_per_cycle"], default=None)
    if finest_step and finest_step["increments_per_cycle"] > c.increments_per_cycle:
        print(f"{cushion.label}, {f:g} Hz: chosen HHT/{c.increments_per_cycle} on {c.mesh_size_m * 1e3:g} mm, "
              f"error {c.expected_error:.1%}; the same mesh with {finest_step['increments_per_cycle']} "
              f"increments: {finest_step['errors'][FIGURE]:.1%}")

# When the second number is the larger, the chosen setting's small error is partly a
# cancellation: it holds for the case that was measured, and may not for a neighbouring one.
#
# **The checked numbers.** The model's stable-step estimate is a safe bound (between 0.5 and 1
# of $2/\omega_{max}$) on the settled seat and in the verification record of a Quad4R block;
# every choice's expected error is within what it is held to (the target, or the reference's
# uncertainty where that is larger); and where the benchmark ran a chosen setting (on its
# cushion, at the frequency of the choice or the one its band was measured at), that run's
# error is within the same bound, taken at the frequency of the run.

record = vfe.stable_step_quad4r_regular()
print(f"{record.name}: {record.computed:.3f} (must lie in [0.5, 1]), passed {record.passed}")
checked = {}                    # (cushion, measured frequency) -> (chosen run, its measured error)
for (f, cushion), c in choices.items():
    for at in {table(cushion.value).band(f).frequency_hz, f}:
        for p in measured(cushion, f"{at:g}")["points"]:
            if (p["integrator"] == c.integrator and standard(p) and math.isclose(p["mesh_size_m"], c.mesh_size_m)
                    and p["increments_per_cycle"] == c.increments_per_cycle
                    and p.get("mass_scaling", 1.0) == c.mass_scaling and FIGURE in p["errors"]):
                checked[cushion, at] = (p["label"], p["errors"][FIGURE])
for (cushion, at), (label, error) in sorted(checked.items(),
                                           key=lambda item: (item[0][1], CUSHIONS.index(item[0][0]))):
    print(f"{cushion.label}, {at:g} Hz: chosen {label}, measured error {error:.2%} "
          f"(held to {held_to(cushion, at):.1%})")
missed = {f"{cushion.label} {at:g} Hz": error for (cushion, at), (_, error) in checked.items()
          if error > held_to(cushion, at)}
assert 0.5 <= ratio <= 1.0 and record.passed
assert all(c.expected_error <= held_to(cushion, f) for (f, cushion), c in choices.items())
assert not missed, f"chosen settings measured outside what they are held to: {missed}"
