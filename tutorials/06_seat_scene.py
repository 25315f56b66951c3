# # Tutorial 6 — The seat scene: build it, settle it, look at it
#
# **What you will learn.** How the buttock–thigh scene is put together (geometry, mesh,
# materials, rigid bones with point masses, contact, boundary conditions); why the body cannot
# simply be "solved" under gravity, and what the settle does instead (hold, lower, release,
# sit); how to look at the settled stresses and the pressure along the cushion; and what two
# modelling choices the paper leaves open do to the answer: the out-of-plane **thickness** of
# the plane-strain slice and the **long-term / instantaneous** reading of the material
# constants.
#
# **What you should know already.** Tutorials 1 (the foam, the elastic cushions, the muscle and
# their Prony series), 2 (Quad4R elements, static Newton solution), 3 (the explicit stable step)
# and 5 (penalty contact with friction). Everything here runs on the coarse mesh in quick mode
# (about 3 s per settle) and on the default mesh otherwise.

# +
import os
import tempfile
import warnings
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from seatfem.integrators.static import Static
from seatfem.materials import driver, saf6060
from seatfem.scene import PaperScene
from seatfem.study import Cushion, build_seat_model
from seatfem.study.sensors import SeatSensors
from seatfem.study.settle import settle
from seatfem.verification import seat as verify_seat
from seatfem.viz.fields import render_field
from seatfem.viz.frame import seat_frame
from seatfem.viz.offscreen import render_problem

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
MESH_SIZE = 0.03 if QUICK else None      # None: the scene's default far-field size, 0.012 m
# -

# ## 1. The scene and its mesh
#
# `PaperScene` is a frozen dataclass holding every number of the scene, in SI units with the
# unit in the name: the body outline (0.60 m long, a buttock curve round the ischial tuberosity
# *IT*, a thigh tapering to the knee), the two rigid bones, the 8 cm cushion under a 1 cm gap,
# the masses, the sensors. Change a parameter by making a new scene,
# `PaperScene(gap_m=0.02)`; a value out of range raises an `InputError` naming it.
# `build_mesh` meshes it with gmsh: the cushion and the muscle are separate meshes (they
# only touch through contact), the bones are holes in the muscle, and the cells shrink
# towards the IT and along the contact zone.

# +
scene = PaperScene()
mesh = scene.build_mesh(mesh_size=MESH_SIZE)
print(f"IT centre {scene.it_centre} m, radius {scene.it_radius_m} m; sensors at x = "
      + ", ".join(f"{k} {v:.3f}" for k, v in scene.sensor_x.items()) + " m")
print(f"{mesh.n_cells} cells ({', '.join(f'{b.part}: {b.n_cells} {b.cell_type}' for b in mesh.blocks)}), "
      f"{mesh.n_points} nodes; element sizes (m): "
      + ", ".join(f"{k} {v:.4g}" for k, v in scene.mesh_sizes(MESH_SIZE).items()))

fig, ax = plt.subplots(figsize=(11, 3.6))
for block, colour in zip(mesh.blocks, ("#b9d3ee", "#f4c7b8")):
    for cell in mesh.points[block.cells]:
        ax.fill(*cell.T, facecolor=colour, edgecolor="0.35", lw=0.3)
for name, style in (("cushion_top", "C0o"), ("body_skin", "C3."), ("it_boundary", "k."),
                    ("femur_boundary", "k."), ("body_top", "C2^"), ("cushion_bottom", "C4s")):
    points = mesh.points[mesh.node_sets[name]]
    ax.plot(*points.T, style, ms=3, label=name if name != "femur_boundary" else None)
for label, x in scene.sensor_x.items():
    ax.annotate(label, (x, scene.cushion_top_y), (x, scene.cushion_top_y - 0.03), ha="center",
                arrowprops=dict(arrowstyle="->"))
ax.set(aspect="equal", xlabel="x (m)", ylabel="y (m)", title="the scene's mesh and its node sets")
ax.legend(fontsize=7, ncol=6, loc="upper center", bbox_to_anchor=(0.5, -0.22))
plt.show()
# -

# The node sets are what the model is built from: `cushion_top` (contact slave nodes, where the
# pressure is read), `body_skin` (the master surface), `it_boundary` and `femur_boundary` (the
# muscle nodes that the rigid bones carry), `body_top` (the upper cut, held in x) and
# `cushion_bottom` (the seat pan, held in x and later driven in y).
#
# ## 2. The model
#
# `build_seat_model(scene, cushion)` assembles the pieces:
#
# * two deformable **bodies** of Quad4R elements: the cushion (the chosen cushion material) and
#   the muscle (polynomial + Prony), each `thickness_m` deep;
# * two **rigid bodies**, the IT and the femur, each made of its boundary nodes (so the muscle is
#   tied to the bone) and carrying a point mass: 27.3 kg of upper body on the IT, 4.5 kg of lower
#   leg on the femur;
# * **penalty contact** with friction μ = 0.5, cushion top (slave) on body skin (master), with
#   the penalty $\varepsilon = 10\,M/h$ of tutorial 5;
# * **conditions**: cushion bottom fixed in x and following $u_y = A\sin 2\pi f(t - t_{settle})$
#   (no drive here: `frequency_hz=None`), body top $u_x = 0$, gravity $-y$ on all the mass.
#
# The weight the cushion must carry is the muscle's own weight plus the two point masses:
# $W = g\,(\rho_m A_m h + m_{IT} + m_{femur})$.

# +
seat = build_seat_model(scene, Cushion.SAF6060, mesh=mesh)
muscle_kg = float(seat.muscle_body.lumped_mass().sum())
print(f"muscle: area {mesh.part_area('muscle'):.4f} m², mass {muscle_kg:.2f} kg; point masses "
      f"{scene.it_mass_kg + scene.femur_mass_kg:.1f} kg; weight W = {seat.weight_N:.1f} N "
      f"(thickness {scene.thickness_m} m)")
print(f"contact penalty {np.median(seat.contact.penalty):.3g} Pa/m on {seat.contact.slave_nodes.size} slave nodes; "
      f"{seat.model.n_dof} generalised dofs")
# -

# ## 3. Why a settle, and what it does
#
# At the start the body hangs 1 cm above the cushion, held by nothing in y. A static solve,
# "find $q$ with $f_{int}(q) = f_{ext}$", has no answer to find: the body can move up or down
# freely, so the stiffness matrix is singular. The solver says so:

try:
    Static(seat.model, steps=1).solve(0.1)
except ValueError as error:
    print(f"{type(error).__name__}: {str(error)[:150]}…")

# The physical settle is a drop: let the body fall through the gap, bounce and come to rest,
# integrating the 15 s of the settle step explicitly. The stable step of this mesh, from the
# smallest muscle cells at the IT, makes that expensive:

dt = seat.model.stable_time_step(np.zeros(seat.model.n_dof), seat.model.initial_state())
print(f"stable step {dt:.3g} s → {scene.settle_time_s / (0.9 * dt):,.0f} explicit increments for "
      f"{scene.settle_time_s:g} s of settle")

# On the default mesh the step starts near 3e-5 s and shrinks as the foam is compressed: more
# than half a million increments, over an hour of wall time. `seatfem.study.settle.settle`
# instead reaches the same equilibrium by a chain of static solves, none of them singular:
#
# 1. **hold and lower** — the IT and the femur are held in y and moved down through the gap into
#    the cushion. After each increment the force the holds carry, $S$, says how much of the
#    weight the cushion has not taken yet; a secant on $S(d)$ picks the next depth, and lowering
#    stops when $S \le 2\,\%$ of $W$.
# 2. **release** — the holds are replaced by the forces they carried, ramped to zero: the body
#    sinks the last millimetres under its own weight.
# 3. **sit** — nothing held, up to $t = 15$ s in large increments; each increment advances the
#    Prony terms by its $\Delta t$, so the tissue and the foam relax (creep) correctly.
#
# The end is an equilibrium at rest. Without friction it is *the* equilibrium, the one the
# explicit drop reaches too (checked on a coarse mesh to 2e-5 in every sensor,
# `bench/seat_settle_reference.py`). With friction the end state depends on the path: a
# bouncing drop lets the contact slip back and forth, a steady lowering does not, and the
# pressure under the IT of the two can differ by several per cent on the foam and by more on the
# elastic cushions. The quasi-static path is the slow limit of sitting down.

# +
def settled(seat):
    """Settle ``seat`` and read its sensors: (SettledState, SensorReading)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # Drucker and deep-penetration notices
        state = settle(seat)
    s = state.solution
    return state, SeatSensors(seat).read(s.q, s.system_state, time=s.time)


state, reading = settled(seat)
print(f"settled in {state.wall_s:.1f} s: lowered {state.lowering_depth_m * 1e3:.1f} mm "
      f"(the gap is {scene.gap_m * 1e3:.0f} mm), kinetic energy {state.kinetic_J:g} J")
for stage in state.stages:
    print(f"  {stage.name:8s} t = {stage.t_start:6.3f} … {stage.t_end:6.3f} s: "
          f"{stage.increments:3d} increments, {stage.iterations:3d} Newton iterations")
# -

# The holds went down some 50 mm: through the 10 mm gap and about 40 mm into the foam before
# the cushion carried the weight; the release and the 15 s of sitting added the rest of the
# IT's sink (see its displacement below) as the Prony terms relaxed and the foam crept. Most of the Newton iterations are spent while
# lowering, where the contact zone grows and the friction switches between stick and slip.

# ## 4. The settled fields
#
# `seatfem.viz.frame.seat_frame` collects the fields of a state (von Mises stress per cell,
# contact pressure on the cushion-top nodes, the bones' positions, the sensor marks) and
# `seatfem.viz.fields.render_field` draws one on the deformed mesh, off-screen, to a PNG.

# +
frame = seat_frame(seat, state, title="SAF 6060, settled")
problem = render_problem()
if problem is None:
    folder = Path(tempfile.mkdtemp(prefix="seatfem_06_"))
    mises_png, _ = render_field(frame, folder / "mises.png", "von_mises_Pa", window_size=(1400, 700))
    zoom_png, _ = render_field(frame, folder / "pressure.png", "contact_pressure_Pa", zoom_it=True,
                               window_size=(1400, 700))
    fig, axes = plt.subplots(2, 1, figsize=(11, 11))
    for ax, png in zip(axes, (mises_png, zoom_png)):
        ax.imshow(plt.imread(png)); ax.axis("off")
    plt.tight_layout()
    plt.show()
else:
    print(f"no pictures on this machine: {problem}")
# -

# The foam under the buttock is squeezed to about a third of its thickness; the muscle is most
# stressed round the IT, where the rigid bone presses the upper-body mass into the tissue, and
# the few cells touching the bone carry a mesh-dependent peak. The pressure band on the cushion
# top is highest under the IT (sensor B), lower under the posterior buttock (A), and spreads
# along the thigh. The same along the surface, as a curve, with the ±10 mm sensor windows (a
# sensor reads the largest nodal pressure in its window; the small rise at the right end is the
# cushion's front edge, where the thigh overhangs it):

# +
def pressure_profile(seat, state):
    """(current x of the cushion-top nodes sorted, pressure there in Pa)."""
    s = state.solution
    x = seat.model.current_positions(s.q)
    report = seat.contact.report(x, s.system_state.contacts[seat.model.contacts.index(seat.contact)])
    xs = x[report.slave_nodes, 0]
    order = np.argsort(xs)
    return xs[order], report.pressure[order]


xs, p = pressure_profile(seat, state)
plt.figure(figsize=(9, 3.6))
plt.plot(xs * 1e3, p / 1e3, "o-", ms=3, label="SAF 6060")
for label, x in scene.sensor_x.items():
    plt.axvspan((x - scene.sensor_window_m) * 1e3, (x + scene.sensor_window_m) * 1e3, color="0.85")
    plt.text(x * 1e3, 0.05, label, ha="center")
plt.xlabel("x (mm)"); plt.ylabel("contact pressure (kPa)"); plt.grid(alpha=0.3)
plt.title("settled contact pressure along the cushion top (grey: sensor windows)")
plt.show()
print(f"sensors: A {reading.pressure_A_Pa / 1e3:.2f}, B {reading.pressure_B_Pa / 1e3:.2f}, "
      f"C {reading.pressure_C_Pa / 1e3:.2f} kPa; von Mises near the IT {reading.mises_IT_Pa / 1e3:.2f} kPa; "
      f"compression under the IT {reading.compression_B:.1%}; IT moved {reading.it_displacement_y_m * 1e3:.1f} mm")
# -

# **The equilibrium check.** Nothing but the cushion holds the body up (its upper cut is held in
# x only), so the vertical resultant of all contact forces on the body, normal and friction,
# must equal the weight $W$. The *sum of the normal forces* is larger: the indented surface is
# inclined, so each normal force carries only part of its size upwards.

balance = reading.contact_vertical_N / seat.weight_N - 1
print(f"vertical contact resultant {reading.contact_vertical_N:.2f} N, weight {seat.weight_N:.2f} N "
      f"({balance:+.1e}); sum of normal forces {reading.contact_force_N:.2f} N "
      f"({reading.contact_force_N / seat.weight_N - 1:+.1%})")

# ## 5. The out-of-plane thickness
#
# A plane-strain model is a slice of depth $h$: every distributed quantity (tissue mass
# $\rho A h$, contact force $p\,\ell\,h$, stiffness) is proportional to $h$, so with tissue
# alone the pressures would not depend on $h$ at all. The two **point masses** are not
# distributed: 31.8 kg sit on the slice whatever its depth. Per metre of depth the load is
#
# $$\frac{W}{h} = g\Big(\rho_m A_m + \frac{m_{IT} + m_{femur}}{h}\Big),$$
#
# so a thinner slice carries more of the upper body per metre and the pressures rise. The
# paper does not state $h$; seatfem takes 1 m, the plane-strain default of common FE packages,
# while a slice through one buttock and thigh of a real person would be a fraction of a metre
# deep. Settle again with $h$ = 0.4 m:

# +
thin_scene = PaperScene(thickness_m=0.4)
thin_seat = build_seat_model(thin_scene, Cushion.SAF6060, mesh=mesh)
thin_state, thin = settled(thin_seat)
rho_A = muscle_kg / scene.thickness_m                     # kg per metre of depth
for h, s, r in ((scene.thickness_m, seat, reading), (0.4, thin_seat, thin)):
    expected = scene.gravity_m_s2 * (rho_A + (scene.it_mass_kg + scene.femur_mass_kg) / h)
    print(f"h = {h:.1f} m: W = {s.weight_N:6.1f} N, W/h = {s.weight_N / h:6.1f} N/m (formula {expected:6.1f}); "
          f"p_A {r.pressure_A_Pa / 1e3:.2f}, p_B {r.pressure_B_Pa / 1e3:.2f}, p_C {r.pressure_C_Pa / 1e3:.2f} kPa; "
          f"compression at B {r.compression_B:.0%}; von Mises at IT {r.mises_IT_Pa / 1e3:.2f} kPa")

plt.figure(figsize=(9, 3.6))
plt.plot(xs * 1e3, p / 1e3, label=f"h = {scene.thickness_m:g} m")
plt.plot(*(v * f for v, f in zip(pressure_profile(thin_seat, thin_state), (1e3, 1e-3))), label="h = 0.4 m")
plt.xlabel("x (mm)"); plt.ylabel("contact pressure (kPa)"); plt.grid(alpha=0.3); plt.legend()
plt.title("settled pressure on SAF 6060 for two slice depths")
plt.show()
# -

# The load per metre rises by half, but the pressure under the IT roughly doubles: the extra
# load is the upper-body mass, which bears on the IT, and the foam, already on its plateau,
# can only answer by compressing further towards the stiff end of its curve. The thickness is
# therefore not a detail: it sets how much of the point masses each metre of tissue carries.
# Every output of seatfem records it.
#
# ## 6. Long-term or instantaneous moduli
#
# A viscoelastic material has two elastic limits: the *instantaneous* response (before any
# relaxation) and the *long-term* one, softer by the factor $1 - \sum g_i$ (0.5 for these
# cushions and for the muscle). The paper gives one set of hyperelastic constants and a Prony
# series, without saying which limit the constants describe. seatfem reads them as
# **long-term** moduli (the convention of the package the paper used when a Prony series is
# attached), so the instantaneous law is the given one divided by $1 - \sum g_i$;
# `moduli="instantaneous"` reads them the other way. A step compression at one material point
# shows the two readings:

# +
times = np.geomspace(1e-4, 3.0, 40)
F_step = np.diag([1.0, 0.5, 1.0])                       # confined, 50 % compression
plt.figure(figsize=(7, 3.6))
for moduli in ("long-term", "instantaneous"):
    history = driver.step_relaxation(saf6060(moduli=moduli), F_step, times)
    plt.semilogx(times, -history.P[:, 1, 1] / 1e3, label=f'moduli="{moduli}"')
plt.xlabel("time after the step (s)"); plt.ylabel("nominal stress −P_yy (kPa)"); plt.grid(alpha=0.3)
plt.title("SAF 6060, 50 % confined compression held: the two readings"); plt.legend()
plt.show()
# -

# Both relax by the same factor, 0.5, within a few tenths of a second (τ = 0.01 and 0.1 s). With
# the long-term reading the relaxed stress is the published law; with the instantaneous
# reading the published law is the *start* and the relaxed material is half as stiff. After a
# 15 s settle everything has relaxed, so the settle sees the long-term material: the
# instantaneous reading settles on a foam (and a muscle) half as stiff.

soft_seat = build_seat_model(scene, Cushion.SAF6060, mesh=mesh, moduli="instantaneous")
soft_state, soft = settled(soft_seat)
for label, r in (('"long-term"', reading), ('"instantaneous"', soft)):
    print(f"{label:16s} p_A {r.pressure_A_Pa / 1e3:.2f}, p_B {r.pressure_B_Pa / 1e3:.2f}, "
          f"p_C {r.pressure_C_Pa / 1e3:.2f} kPa; compression at B {r.compression_B:.0%}; "
          f"IT moved {r.it_displacement_y_m * 1e3:.1f} mm; von Mises at IT {r.mises_IT_Pa / 1e3:.2f} kPa")

# The softer foam lets the body sink further (the compression under the IT goes from about
# two thirds towards 80 %) and wraps more of the buttock, so the pressure near the IT rises a
# little while the posterior buttock (A) is relieved. For the vibration the choice matters
# more: it also sets the instantaneous stiffness the foam shows at 10–50 Hz. Every run's
# summary names the convention it used. (Push both choices further, $h$ = 0.4 m *and* the
# instantaneous reading, and the foam bottoms out: a cushion cell inverts during the sit.)
#
# **The checked numbers.** In every settle the vertical contact resultant equals the weight
# within 0.5 %, the load per metre follows $g(\rho_m A_m + m/h)$, the thinner slice and the
# softer reading both raise the pressure under the IT, and the verification record of the
# settle (coarse mesh, `seatfem.verification.seat`) passes.

record = verify_seat.settle_weight_saf6060()
print(f"{record.name}: computed {record.computed:.3f} N, reference {record.reference:.3f} N, passed {record.passed}")
for s, r in ((seat, reading), (thin_seat, thin), (soft_seat, soft)):
    assert abs(r.contact_vertical_N / s.weight_N - 1) < 5e-3
h_thin = thin_scene.thickness_m
assert abs(thin_seat.weight_N / h_thin / (scene.gravity_m_s2 * (rho_A + (scene.it_mass_kg + scene.femur_mass_kg) / h_thin)) - 1) < 1e-9
assert thin.pressure_B_Pa > reading.pressure_B_Pa and soft.compression_B > reading.compression_B
assert record.passed
