# # Tutorial 5 — Contact: penalty, patch test, Hertz, friction and the stable step
#
# **What you will learn.** How penalty node-to-segment contact turns "the bodies must not
# overlap" into a stiff spring; the contact patch test; a classical benchmark (Hertz line
# contact of a cylinder on a half-space); Coulomb friction on a sliding block; and what the
# penalty costs an explicit run in time step — the trade-off between penetration and step.
#
# **What you should know already.** Tutorials 2–3 (elements, static solution, explicit
# dynamics and its stable step). The seat model has two contacts, muscle on cushion and cushion
# on the seat pan; everything here is the same code on small models.

# +
import os

import matplotlib.pyplot as plt
import numpy as np

from seatfem.contact import PenaltyContact, default_penalty, penalty_time_step
from seatfem.elements import Quad4
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.solution import initial_state
from seatfem.integrators.static import Static
from seatfem.materials import LinearElastic
from seatfem.model import Body, Dirichlet, Model, Ramp, RigidBody
from seatfem.model.boundary import RigidDirichlet
from seatfem.verification import contact as vc
from seatfem.verification import contact_benchmarks as vb
from seatfem.verification import contact_hertz as vh

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
HERTZ_CELLS = 10 if QUICK else 20          # elements across the Hertz half-width
# -

# ## 1. The penalty method
#
# A *slave* node is checked against a *master* surface, a chain of segments. Its gap is the
# signed distance to the closest point, $g = (x_s - x_m)\cdot n$, negative when it has
# penetrated. The penalty method lets it penetrate a little and pushes back with a pressure
# proportional to the penetration,
#
# $$p = \varepsilon\,\langle -g\rangle, \qquad F = p\,\ell\,h,$$
#
# with $\varepsilon$ the penalty (Pa/m), $\ell$ the node's tributary length and $h$ the
# out-of-plane thickness. The contact is exact only as $\varepsilon \to \infty$; a finite
# penalty leaves a penetration inversely proportional to it. Two checks on a flat master:

for record in (vc.flat_pressure_is_penalty_times_penetration(), vc.penetration_is_inverse_to_penalty()):
    print(f"{record.name:40s} computed {record.computed:.6g}, reference {record.reference:.6g}  "
          f"passed {record.passed}")

# ## 2. The contact patch test
#
# A flat elastic block pressed onto a flat floor by a uniform displacement $\delta$ of its top
# must transmit a *uniform* pressure. With penalty and block in series,
#
# $$p = \frac{\delta}{1/\varepsilon + H/E^*}, \qquad E^* = \frac{E}{1-\nu^2}$$
#
# (the block is held at its left side and free to expand to the right, floor fixed, no
# friction). The floor is held fixed, so it is a rigid flat master here, and the pressure is
# uniform whatever the floor's mesh. With a *deformable* master on a non-matching mesh a
# one-pass node-to-segment contact passes the test only approximately (a classical result),
# one reason for the symmetric two-pass variant `TwoPassContact`.

# +
E, NU, WIDTH, HEIGHT, DELTA = 1.0e6, 0.3, 1.0, 0.5, 1.0e-5
mesh = vb.block_on_floor(WIDTH, HEIGHT, 8, 4)
penalty = 10.0 * E / (HEIGHT / 4)
contact = vb.floor_contact(mesh, penalty, friction=0.0)
material = LinearElastic(E, NU, 1000.0)
floor_nodes = mesh.part_nodes("floor")
model = Model(mesh, [Body(mesh, "block", Quad4(), material), Body(mesh, "floor", Quad4(), material)],
              contacts=[contact], gravity=(0.0, 0.0), dirichlet=[
                  Dirichlet(floor_nodes, 0), Dirichlet(floor_nodes, 1),
                  Dirichlet(mesh.node_sets["block_left"], 0),
                  Dirichlet(mesh.node_sets["block_top"], 1, Ramp(0.0, 1.0, -DELTA))])
result = Static(model, steps=1).solve(1.0)
x = model.current_positions(result.q)
report = contact.report(x, result.state.contacts[0])
expected = DELTA / (1.0 / penalty + HEIGHT / (E / (1 - NU**2)))

fig, axes = plt.subplots(1, 2, figsize=(11, 3.2))
for block in mesh.blocks:
    corners = x[block.cells]
    for cell in corners:
        axes[0].fill(*cell.T, facecolor="C0" if block.part == "block" else "0.8", edgecolor="k", lw=0.5)
axes[0].set(aspect="equal", title="block on floor (slave: block bottom)")
order = np.argsort(mesh.points[report.slave_nodes, 0])
axes[1].plot(mesh.points[report.slave_nodes, 0][order], report.pressure[order], "o-", label="computed")
axes[1].axhline(expected, color="k", ls=":", label="δ/(1/ε + H/E*)")
axes[1].set(xlabel="x (m)", ylabel="contact pressure (Pa)", ylim=(0, 1.3 * expected), title="patch test")
axes[1].legend()
plt.show()
patch = vb.contact_patch_test()
print(f"mean pressure {report.pressure.mean():.4f} Pa, expected {expected:.4f} Pa, "
      f"spread (max−min)/mean {np.ptp(report.pressure) / report.pressure.mean():.1e}; passed {patch.passed}")
# -

# ## 3. Hertz: a rigid cylinder on an elastic layer
#
# A rigid cylinder of radius $R$ pressed with a force $P$ per unit length onto an elastic
# half-space makes a contact strip of half-width $a$ with an elliptic pressure,
#
# $$a = \sqrt{\frac{4PR}{\pi E^*}}, \qquad p(x) = p_0\sqrt{1 - x^2/a^2}, \qquad
#   p_0 = \frac{2P}{\pi a}.$$
#
# The half-space is a deep layer (0.1 m, much larger than $a \approx 4$ mm), meshed with
# elements graded towards the contact and symmetric about $x = 0$ (half model). The cylinder is
# a rigid body made of its arc nodes, the master surface; the layer's top is the slave.
# Penalty $\varepsilon = 10\,E/h$ with $h$ the element size at the surface.

# +
layer, arc_edges, arc_nodes = vh.hertz_mesh(HERTZ_CELLS)
h = vh.A_TARGET / HERTZ_CELLS
top = layer.node_sets["top"]
hertz_contact = PenaltyContact(top, arc_edges, layer.points, 1.0, 10.0 * vh.E / h, 0.0,
                               slave_edges=layer.side_sets["top"], warn_penetration=False)
cylinder = RigidBody("cylinder", arc_nodes)
hertz_model = Model(layer, [Body(layer, "layer", Quad4(), LinearElastic(vh.E, vh.NU, 1000.0))],
                    rigid_bodies=[cylinder], contacts=[hertz_contact], gravity=(0.0, 0.0), dirichlet=[
                        Dirichlet(layer.node_sets["bottom"], 0), Dirichlet(layer.node_sets["bottom"], 1),
                        Dirichlet(layer.node_sets["left"], 0),
                        RigidDirichlet(cylinder, 0), RigidDirichlet(cylinder, 2),
                        RigidDirichlet(cylinder, 1, Ramp(0.0, 1.0, -3.6e-4))])
solved = Static(hertz_model, steps=4).solve(1.0)
x = hertz_model.current_positions(solved.q)
hertz = hertz_contact.report(x, solved.state.contacts[0])
P = 2.0 * hertz.total_normal_force                                  # both halves
a = np.sqrt(4.0 * P * vh.RADIUS / (np.pi * vh.E_STAR))
p0 = 2.0 * P / (np.pi * a)

xc = layer.points[top, 0]
order = np.argsort(xc)
fine = np.linspace(0.0, a, 200)
plt.plot(xc[order] * 1e3, hertz.pressure[order] / 1e3, "o", mfc="none", label="computed (nodes)")
plt.plot(fine * 1e3, p0 * np.sqrt(1 - (fine / a) ** 2) / 1e3, "k", label="Hertz")
plt.xlim(0, 2.0 * a * 1e3)
plt.xlabel("x (mm)"); plt.ylabel("pressure (kPa)"); plt.legend(); plt.grid(alpha=0.3)
plt.title(f"Hertz line contact, P = {P:.1f} N/m, {HERTZ_CELLS} elements per a")
plt.show()
hertz_records = (vh.hertz_half_width(), vh.hertz_peak_pressure())
for record in hertz_records:
    print(f"{record.name:20s} computed {record.computed:.5g}, Hertz {record.reference:.5g}  passed {record.passed}")
# -

# The numerical profile is elliptic inside and has a short tail beyond $a$: the nodes at the
# edge are partly in contact, and a finite penalty smears the edge over about one element.
# The verification fits $p^2$ against $x^2$ (a straight line for an ellipse) to read $p_0$ and
# $a$, within 5 % at 10 elements per half-width.
#
# ## 4. Friction: a sliding block comes to rest
#
# Coulomb friction limits the tangential force to $\mu$ times the normal one. Stick is
# regularised by a stiff tangential spring; once the spring force reaches $\mu F_N$ the node
# slips and the friction work is dissipated. A block launched at $v_0$ on a fixed floor
# decelerates at $\mu g$, stops after $t = v_0/(\mu g)$ and slides $d = v_0^2/(2\mu g)$.
# The run is explicit (central difference), with the penalty from the block's stiffness.

# +
MU, V0, G = 0.5, 1.0, 9.81
block_model, block_contact, block, q0 = vb.sliding_block_model(MU)
dx = block_model.dofs.node_dofs(block, 0)
weights = block_model.nodal_mass[block] / block_model.nodal_mass[block].sum()
qdot = np.zeros(block_model.n_dof)
qdot[dx] = V0
rows = []
end = CentralDifference(safety_factor=0.8).advance(
    block_model, initial_state(block_model, q0, qdot), 1.1 * V0 / (MU * G),
    on_output=lambda s: rows.append((s.time, weights @ s.q[dx], weights @ s.qdot[dx])),
    output_interval=2e-3)
t, position, velocity = np.array(rows).T

fig, axes = plt.subplots(1, 2, figsize=(11, 3.4))
axes[0].plot(t, velocity, label="centre of mass")
axes[0].plot(t, np.maximum(V0 - MU * G * t, 0.0), "k:", label="v0 − μ g t")
axes[0].set(xlabel="t (s)", ylabel="v_x (m/s)"); axes[0].legend()
axes[1].plot(t, position * 1e3)
axes[1].axhline(V0**2 / (2 * MU * G) * 1e3, color="k", ls=":", label="v0²/(2 μ g)")
axes[1].set(xlabel="t (s)", ylabel="distance (mm)"); axes[1].legend()
plt.tight_layout()
plt.show()
distance, expected_distance = float(position[-1]), V0**2 / (2 * MU * G)
friction_report = block_contact.report(block_model.current_positions(end.q), end.system_state.contacts[0])
kinetic_0 = 0.5 * block_model.nodal_mass[block].sum() * V0**2
print(f"stopped after {distance * 1e3:.2f} mm (theory {expected_distance * 1e3:.2f} mm); "
      f"friction dissipated {friction_report.dissipation:.3f} J of the launch energy {kinetic_0:.3f} J")
# -

# The deceleration follows $\mu g$ closely; the small wiggles are the block rocking on its
# micron-deep contact springs (friction couples its normal and tangential vibration). Near the
# stop the node forces pass from slip to stick one by one, so the centre of mass creeps a
# little further: the distance is 0.8 % long. Friction has taken almost all of the launch
# energy; the rest is the block's residual vibration when the run ends.

# ## 5. What the penalty costs: the stable step
#
# A penalty spring $k = \varepsilon\ell h$ on a slave node of mass $m_s$, pressed against a
# master node of mass $m_m$, raises the highest frequency of the mesh:
#
# $$\omega^2 \approx \omega_e^2 + k\left(\frac{1}{m_s} + \frac{1}{m_m}\right),
#   \qquad \Delta t = 2/\omega.$$
#
# `default_penalty(M, h_e, scale=s)` takes $\varepsilon = s\,M/h_e$ from the dilatational
# modulus $M = K + \tfrac43 G$ of the element under the node and its size $h_e$: with $s = 1$
# the contact spring is as stiff as that element, so the penetration is about $1/s$ of the
# element's own compression. `penalty_time_step` gives the step the springs leave. Here the
# patch-test block of section 2, for a range of $s$.

# +
h_e = HEIGHT / 4
M = material.bulk_modulus + 4.0 * material.shear_modulus / 3.0
scales = np.geomspace(0.1, 1000.0, 9 if QUICK else 17)
model_steps, formula_steps = [], []
for s in scales:
    eps = default_penalty(M, h_e, scale=s)
    c = vb.floor_contact(mesh, eps, friction=0.0)
    m = Model(mesh, [Body(mesh, "block", Quad4(), material), Body(mesh, "floor", Quad4(), material)],
              contacts=[c], gravity=(0.0, 0.0))
    state0 = m.initial_state()
    model_steps.append(m.stable_time_step(np.zeros(m.n_dof), state0))
    element_step = min(b.stable_time_step(np.zeros((mesh.n_points, 2)), bs)
                       for b, bs in zip(m.bodies, state0.bodies))
    master = np.unique(mesh.side_sets["floor_top"])
    formula_steps.append(penalty_time_step(element_step, c.nodal_stiffness(),
                                           m.nodal_mass[c.slave_nodes], m.nodal_mass[master].mean()))
model_steps, formula_steps = np.array(model_steps), np.array(formula_steps)

fig, ax = plt.subplots(figsize=(7, 4))
ax.loglog(scales, model_steps / element_step, "o-", label="stable step / element step")
ax.loglog(scales, 1.0 / scales, "s--", label="penetration / element compression ≈ 1/s")
ax.set(xlabel="penalty scale s  (ε = s M / h_e)", title="the penalty trade-off")
ax.grid(alpha=0.3, which="both"); ax.legend()
plt.show()
for s, dt in zip(scales[::2], model_steps[::2]):
    print(f"s = {s:8.2f}: Δt = {dt * 1e6:7.2f} µs ({dt / element_step:.3f} of the elements' {element_step * 1e6:.2f} µs)")
# -

# Up to $s \approx 1$ the penalty is nearly free; beyond, the step falls as $1/\sqrt{s}$, so a
# hundred times less penetration costs ten times more steps. The default $s = 10$ keeps the
# penetration near a tenth of an element's compression for about a halving of the step. In the
# seat, whose cushion is soft and whose muscle is stiff, the penalty is taken from the elements
# under the slave nodes, which is why the slave side matters.
#
# **The checked numbers.** The patch test is uniform and matches the series-spring pressure
# (1e-4), Hertz's $a$ and $p_0$ are met within 5 %, the block stops at $v_0^2/(2\mu g)$ within
# 1 %, and the model's stable step is the closed form of `penalty_time_step`.

print(f"stop distance error {abs(distance / expected_distance - 1):.2%}; largest step mismatch "
      f"{np.abs(model_steps / formula_steps - 1).max():.1e}")
assert patch.passed and all(r.passed for r in hertz_records)
assert abs(distance / expected_distance - 1) < 0.01
assert np.allclose(model_steps, formula_steps, rtol=1e-12)
