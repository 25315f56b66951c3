# # Tutorial 7 — The vibration study: three cushions across the frequencies
#
# **What you will learn.** How the paper's study is run as a sweep of cases (cushion ×
# frequency) that skips what is done and survives a failure; how to read a case's results (its
# `summary.json` and `history.csv`); how the pressure under the ischial tuberosity (sensor B)
# moves during the base vibration, and how its amplitude depends on the cushion and the
# frequency; what a one-degree-of-freedom model of the body on its cushion predicts
# (transmissibility), where it holds and where it does not; and how our results compare with the
# paper's five claims.
#
# **What you should know already.** Tutorial 6 (the scene, the settle, the sensors), tutorials
# 3–4 (explicit and implicit time integration) and tutorial 8 for how each case's integrator and
# mesh are chosen (`integrator="auto"`). Quick mode runs a small study on the coarse mesh, two
# cycles a case; without it the notebook uses the full study (3 cushions × 6 frequencies, 50
# cycles each) that `seatfem figures` keeps in `runs/study` — tens of minutes on two cores the
# first time, instant afterwards because finished cases are skipped.

# +
import csv
import math
import os
import tempfile
import warnings
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from seatfem.integrators.static import Static
from seatfem.model import Model
from seatfem.scene import PaperScene
from seatfem.study import Cushion, build_seat_model
from seatfem.study.claims import check_claims
from seatfem.study.sensors import SeatSensors
from seatfem.study.settle import settle
from seatfem.study.sweep import (FIGURES_ACCURACY_TARGET, FIGURES_STUDY_DIR,
                                 FIGURES_STUDY_FREQUENCIES_HZ, Case, run_study, study_cases)

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
ROOT = next(p for p in (Path.cwd(), *Path.cwd().parents) if (p / "pyproject.toml").exists())
COMPARE_HZ = 50.0 if QUICK else 20.0          # the frequency at which the cushions are compared in time
# -

# ## 1. The study as a sweep of cases
#
# A *case* is one cushion at one base frequency; its name is also its directory.
# `study_cases()` lists them all: the paper's frequencies 0.1, 1, 10, 20 and 50 Hz and the
# 30 Hz its abstract mentions, for the three cushions.

print([case.name for case in study_cases()])

# `run_study(out_dir, cases)` runs `run_case` for every case (two worker processes by default,
# or any `concurrent.futures` executor, Dask included) into `out_dir/<case name>/`. It is
# built for long studies: a case whose `summary.json` was written with the same inputs is
# **skipped**, a case interrupted after a checkpoint **resumes**, and a case that fails is
# recorded with its error while the others go on. `study.json` and `claims.md` are rewritten
# after every case.
#
# In quick mode we run a small study that fits in a minute or so: the three cushions at 50 Hz
# and SAF 6060 at 20 Hz with central differences, and SAF 6060 at 1 Hz with HHT (at 1 Hz two
# cycles last 2 s, some 30 000 explicit increments on this mesh, but only 20 implicit ones;
# tutorial 8 explains the choice). Without quick mode: the full study, with each case's
# integrator and mesh chosen by `choose_fidelity`.

# +
with warnings.catch_warnings():
    warnings.simplefilter("ignore")                   # notices about deep penetration, Drucker
    if QUICK:
        study_dir = Path(tempfile.mkdtemp(prefix="seatfem_07_"))
        fast = run_study(study_dir, study_cases(frequencies=(COMPARE_HZ,)) + [Case(Cushion.SAF6060, 20.0)],
                         quick=True, cycles=2, integrator="explicit", progress=False)
        slow = run_study(study_dir, [Case(Cushion.SAF6060, 1.0)], quick=True, cycles=2,
                         integrator="implicit", progress=False)
        outcomes = fast.outcomes + slow.outcomes
    else:
        study_dir = ROOT / FIGURES_STUDY_DIR
        outcomes = run_study(study_dir, study_cases(frequencies=FIGURES_STUDY_FREQUENCIES_HZ),
                             accuracy_target=FIGURES_ACCURACY_TARGET).outcomes

for o in outcomes:
    fidelity = (o.summary or {}).get("fidelity", {})
    print(f"{o.case.name:20s} {o.status:8s} {o.wall_s:6.1f} s  {fidelity.get('integrator', '')} "
          f"mesh {fidelity.get('mesh_size_m', '')} m" + (f"  error: {o.error}" if o.error else ""))
summaries = {(o.case.cushion.value, float(o.case.frequency_hz)): o.summary
             for o in outcomes if o.summary is not None}
# -

# Ask for the same cases with the same inputs again and nothing runs: every case is found
# finished and skipped (this is what makes the full study instant the second time).

if QUICK:
    again = run_study(study_dir, [Case(Cushion.SAF6060, 1.0)], quick=True, cycles=2,
                      integrator="implicit", progress=False)
    print([(o.case.name, o.status, f"{o.wall_s:.1f} s") for o in again.outcomes])

# ## 2. Reading a case
#
# Each case directory holds `summary.json` (inputs, the settled sensors, peaks, the amplitude
# of B, energies, the fidelity and its reason), `history.csv` (every sensor at every output
# time; the first row, step `settle`, is the settled state, whose `time_step_s` cell is empty:
# it has taken no increment) and `fields.pvd` with the frames for ParaView. A small reader for
# the history:

# +
def history(case_dir: Path) -> dict[str, np.ndarray]:
    """Columns of ``history.csv`` as float arrays (the ``step`` column kept as text, an empty
    cell read as NaN)."""
    with open(case_dir / "history.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    columns = {key: [row[key] for row in rows] for key in rows[0]}
    return {key: np.array(values if key == "step" else [float(v) if v else math.nan for v in values])
            for key, values in columns.items()}


def steady_amplitude(h: dict, frequency_hz: float, settle_time: float, cycles: int = 10) -> float:
    """Half the peak-to-peak of the pressure at B over the last ``cycles`` cycles, leaving out
    the first cycle (the start-up transient), Pa."""
    t, p = h["time_s"], h["pressure_B_Pa"]
    n_cycles = int(round((t[-1] - settle_time) * frequency_hz))
    first = max(1, n_cycles - cycles)
    window = t >= settle_time + first / frequency_hz - 1e-9
    return 0.5 * float(p[window].max() - p[window].min())


settle_time = PaperScene().settle_time_s
fig, ax = plt.subplots(figsize=(10, 4))
for cushion in Cushion:
    if (cushion.value, COMPARE_HZ) not in summaries:
        continue
    h = history(study_dir / Case(cushion, COMPARE_HZ).name)
    late = h["time_s"] >= h["time_s"][-1] - 3 / COMPARE_HZ          # the last three cycles
    line, = ax.plot((h["time_s"][late] - settle_time) * 1e3, h["pressure_B_Pa"][late] / 1e3,
                    label=cushion.label)
    ax.axhline(h["pressure_B_Pa"][0] / 1e3, color=line.get_color(), ls=":", lw=1)
ax.set(xlabel="time since the vibration started (ms)", ylabel="pressure at B (kPa)",
       title=f"pressure under the IT at {COMPARE_HZ:g} Hz (dotted: settled value)")
ax.grid(alpha=0.3); ax.legend()
plt.show()
# -

# The pressure under the IT swings about its settled value at the drive frequency. The foam
# swings least: on its plateau a change of compression changes its stress little, so the same
# base motion moves less force through it. The elastic cushions carry the body at about a
# sixth of their thickness (the foam at two thirds), where they are stiffer, and pass more of
# the base motion on. The first cycle differs from the next: the drive starts from rest and
# the body needs a cycle or more to settle into the steady swing.
#
# ## 3. The amplitude against the frequency, and a one-degree-of-freedom model
#
# Treat the body as a rigid mass $m$ on the cushion, a spring $k$ with damping ratio $\zeta$,
# driven from below by $y = A\sin\omega t$. The body moves with $X = A\,T(r)$, with
# $r = \omega/\omega_n$ and the base-excitation transmissibility
#
# $$T(r) = \sqrt{\frac{1 + (2\zeta r)^2}{(1 - r^2)^2 + (2\zeta r)^2}},$$
#
# and the cushion must give it the force $m\omega^2 X$ on top of its weight $mg$. As long as the
# pressure under the IT is proportional to the force on the body, its amplitude is
#
# $$\Delta p_B \approx p_B\,\frac{\omega^2 A}{g}\,T(r).$$
#
# Far below resonance ($r \ll 1$, $T \approx 1$) this is the *quasi-static* answer: the body
# rides the base, and the only change is the inertial load $m\omega^2 A$ — at 1 Hz and
# $A$ = 3 mm, 1.2 % of the weight. To measure $k$ (and so $\omega_n$) and the quasi-static
# $\Delta p_B$ without the proportionality assumption, load the settled SAF 6060 scene as a
# slow cycle does: from the settled state, one static step of a quarter period (mean to peak)
# with gravity $g(1 + \omega^2A/g)$, and one with $g(1 - \omega^2A/g)$. Starting both from the
# settled state matters: with friction the answer depends on the path, and this is the path
# of the vibration (two fresh settles at the two loads would each take their own).

# +
saf_1hz = summaries.get(("saf6060", 1.0))
mesh_size = saf_1hz["fidelity"]["mesh_size_m"]
scene = PaperScene()
g, A, f_check = scene.gravity_m_s2, scene.base_amplitude_m, 1.0
epsilon = (2 * math.pi * f_check) ** 2 * A / g

seat = build_seat_model(scene, Cushion.SAF6060, mesh_size=mesh_size)
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    at_rest = settle(seat).solution
sensors = SeatSensors(seat)


def loaded_reading(factor: float):
    """Sensors after a quarter-period static step from the settled state with gravity × factor."""
    loaded = Model(seat.mesh, seat.model.bodies, rigid_bodies=seat.model.rigid_bodies,
                   contacts=seat.model.contacts, dirichlet=list(seat.dirichlet),
                   gravity=(0.0, -g * factor))
    end = at_rest.time + 0.25 / f_check
    result = Static(loaded, steps=1).solve(end, t0=at_rest.time, q0=at_rest.q, state=at_rest.system_state)
    return sensors.read(result.q, result.state, time=end)


heavy, light = loaded_reading(1 + epsilon), loaded_reading(1 - epsilon)
mass = seat.body_mass_kg
stiffness = 2 * epsilon * seat.weight_N / (light.it_displacement_y_m - heavy.it_displacement_y_m)
f_n = math.sqrt(stiffness / mass) / (2 * math.pi)
quasi_static = 0.5 * (heavy.pressure_B_Pa - light.pressure_B_Pa)
p_settled = saf_1hz["settled"]["pressure_B_Pa"]
print(f"ω²A/g at 1 Hz = {epsilon:.4f}; body {mass:.1f} kg on k = {stiffness / 1e3:.1f} kN/m (per metre of "
      f"depth, at the rate of a 1 Hz cycle): f_n = {f_n:.2f} Hz")
print(f"quasi-static Δp_B = {quasi_static:.1f} Pa (proportional estimate p_B ω²A/g = {p_settled * epsilon:.1f} Pa)")
# -

# Now the measured amplitudes (steady part: the first cycle, which carries the start-up
# transient, is left out) against the model, for SAF 6060 with $\zeta$ = 0.1 and 0.3 and the
# quasi-static value scaled by $\omega^2 T(r)$:

# +
def transmissibility(r, zeta):
    return np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r ** 2) ** 2 + (2 * zeta * r) ** 2))


freqs = np.geomspace(0.1, 60.0, 200)
plt.figure(figsize=(8, 4.5))
for zeta, style in ((0.1, "k--"), (0.3, "k:")):
    curve = quasi_static * (freqs / f_check) ** 2 * transmissibility(freqs / f_n, zeta) / transmissibility(f_check / f_n, zeta)
    plt.loglog(freqs, curve, style, lw=1, label=f"rigid body on a spring, ζ = {zeta} (SAF 6060)")
amplitudes = {}
for cushion, marker in zip(Cushion, "os^"):
    points = sorted((f, steady_amplitude(history(study_dir / Case(cushion, f).name), f, settle_time))
                    for (c, f) in summaries if c == cushion.value)
    amplitudes[cushion.value] = dict(points)
    if points:
        plt.loglog(*zip(*points), marker + "-", lw=0.8, label=cushion.label)
plt.axvline(f_n, color="0.6", lw=0.8)
plt.text(f_n * 1.05, plt.ylim()[0] * 1.5, "f_n (SAF 6060)", color="0.4", fontsize=8)
plt.xlabel("drive frequency (Hz)"); plt.ylabel("amplitude of the pressure at B (Pa)")
plt.grid(alpha=0.3, which="both"); plt.legend(fontsize=8)
plt.title("pressure amplitude under the IT against frequency")
plt.show()
for cushion, points in amplitudes.items():
    print(f"{cushion:13s} " + ", ".join(f"{f:g} Hz: {a:.0f} Pa" for f, a in points.items()))
# -

# Below the body's resonance the amplitude grows as $\omega^2$: the quasi-static law, which the
# 1 Hz point follows. Around $f_n$ (a few hertz) the body would resonate. Far above it the body
# is isolated, $X \to 0$: the base compresses the cushion under a body that hardly moves, and
# the pressure swing is the cushion's stiffness and damping times the 3 mm stroke. For an
# undamped spring that limit is $\Delta p_B \approx p_B\,\omega_n^2 A/g$, set by the
# *static* stiffness alone; damping adds a part growing with $\omega$ ($T \to 2\zeta/r$, so
# $\omega^2 T \propto \zeta\,\omega\,\omega_n$). How close the two curves come to the foam's
# points at 20–50 Hz depends on a damping ratio that is not a constant of the foam but follows
# from its Prony series at those rates, and on the body not being rigid; the finite element
# model needs neither guess. The elastic cushions, stiffer at their settled compression, have a higher $f_n$
# (not measured here) and larger swings. (In quick mode two cycles are not enough for the
# start-up transient to die out, so the 20 and 50 Hz amplitudes still contain some of it.)
#
# ## 4. The paper's claims
#
# `seatfem.study.claims.check_claims(summaries)` turns each of the paper's five claims into a
# criterion on our summaries, decided before any study ran: an "about X" figure read from the
# paper holds within a factor of 2, a percentage range within ±5 points. A claim whose cases
# were not run says which ones it needs. The claims read each case's summary, whose amplitude
# is taken over the last 10 cycles — in a two-cycle quick run over both, start-up transient
# included — so they can differ from the steady amplitudes of section 3.

for check in check_claims(summaries):
    verdict = {True: "holds", False: "does not hold", None: "not run"}[check.holds]
    print(f"{check.number}. {check.claim}\n   criterion: {check.criterion}\n   ours: {check.ours}\n"
          f"   → {verdict}{': ' + check.note if check.note else ''}\n")

# What each claim needs, and what it is sensitive to. Claims 1 and 2 rank the cushions at
# 20 Hz (peak pressures at A and B, peak von Mises stress near the IT); the pressure at A
# depends on how far the body sinks and how much of the buttock the cushion wraps, so the foam's
# deep settle can put *more* load at A. Claims 3–5 compare absolute swings with numbers read
# from the paper's figures. Section 3 says what sets them: at 1 Hz the inertial load
# $p_B\,\omega^2 A/g$, a number that needs no finite elements; above resonance the cushion's
# stiffness at its settled compression ($\omega_n$) and its damping. Both depend on the choices
# of tutorial 6 — the out-of-plane thickness sets $p_B$, the moduli convention the stiffness —
# which the paper does not state. A claim that fails here is a question about those inputs
# before it is one about the solver. In quick mode (coarse mesh, two cycles) the verdicts are
# only indicative.
#
# For scale: the rigid-body model without damping, at 20 Hz, with this foam's $f_n$:

undamped_20hz = p_settled * (2 * math.pi * 20.0) ** 2 * A / g * transmissibility(20.0 / f_n, 0.0)
print(f"p_B ω²A/g · T(r, ζ = 0) at 20 Hz = {undamped_20hz:.0f} Pa; the paper's 0.15 kPa would need "
      f"f_n ≈ {f_n * math.sqrt(150.0 / undamped_20hz):.1f} Hz with this p_B")
#
# **The checked number.** At 1 Hz, far below the body's resonance, the steady amplitude of the
# pressure at B must equal the quasi-static value times the rigid-body transmissibility
# $T(f/f_n)$, within 10 % (the HHT step error at this fidelity is about 1 %; the rest allows for
# the body not being rigid, for the viscoelastic stiffness over a quarter period standing in
# for the stiffness of a whole cycle, and for the pressure not being exactly linear in the
# load). At $r \approx 0.3$ the damping hardly matters: $T$ differs by less than 1 % between
# $\zeta$ = 0 and 0.2.

measured = amplitudes["saf6060"][1.0]
expected = quasi_static * transmissibility(f_check / f_n, 0.2)
print(f"steady amplitude of B at 1 Hz: {measured:.1f} Pa; quasi-static × T(r = {f_check / f_n:.2f}) = "
      f"{expected:.1f} Pa ({measured / expected - 1:+.1%})")
assert abs(measured / expected - 1) < 0.10
