"""System benchmarks of contact: patch test, Hertz line contact, sliding block, incline.

These run whole models (bodies + contact + a solver), so they check the contact *together*
with the elements and integrators:

* patch test — a block pressed onto a flat fixed floor by a prescribed top displacement δ
  transmits a uniform pressure equal to the series-spring value ``δ / (1/ε + H/E*)``;
* Hertz line contact — a rigid cylinder on an elastic layer: half-width ``a = √(4PR/(πE*))`` and
  peak pressure ``p0 = 2P/(πa)``;
* sliding block — a block launched at v0 on a floor stops after ``v0²/(2μg)`` in ``v0/(μg)``;
* incline — a block under gravity tilted by θ sticks for tan θ < μ and slides with
  ``a = g (sin θ − μ cos θ)`` above (the floor stays flat; gravity is tilted).
"""

from __future__ import annotations

import numpy as np

from seatfem.contact import PenaltyContact
from seatfem.contact.stiffness import critical_damping
from seatfem.elements import Quad4
from seatfem.materials import LinearElastic
from seatfem.mesh import CellBlock, Mesh, rectangle
from seatfem.model import Dirichlet, Model, Ramp
from seatfem.model.body import Body
from seatfem.verification.record import Record

G = 9.81


def block_on_floor(width: float, height: float, nx: int, ny: int, *, floor_width: float | None = None,
                   floor_nx: int | None = None, floor_left: float | None = None) -> Mesh:
    """A ``block`` part resting on a one-element-thick ``floor`` part (as thick as the block).

    The block spans x ∈ [0, width]; the floor spans ``floor_width`` (default 3 × width) from
    ``floor_left`` (default: centred under the block), its top at y = 0.
    Node sets and side sets of both parts are kept with a part prefix (``block_bottom``,
    ``floor_top``, ...).
    """
    floor_width = 3.0 * width if floor_width is None else floor_width
    floor_nx = 3 * nx if floor_nx is None else floor_nx
    left = -0.5 * floor_width + 0.5 * width if floor_left is None else floor_left
    floor = rectangle(floor_width, height, floor_nx, 1, origin=(left, -height), part="floor")
    block = rectangle(width, height, nx, ny, part="block")
    offset = floor.n_points
    blocks = [CellBlock(floor.blocks[0].cell_type, floor.blocks[0].cells, "floor"),
              CellBlock(block.blocks[0].cell_type, block.blocks[0].cells + offset, "block")]
    node_sets = {f"floor_{k}": v for k, v in floor.node_sets.items()}
    node_sets.update({f"block_{k}": v + offset for k, v in block.node_sets.items()})
    side_sets = {f"floor_{k}": v for k, v in floor.side_sets.items()}
    side_sets.update({f"block_{k}": v + offset for k, v in block.side_sets.items()})
    return Mesh(np.vstack([floor.points, block.points]), blocks, node_sets, side_sets)


def floor_contact(mesh: Mesh, penalty: float, friction: float, damping: float = 0.0
                  ) -> PenaltyContact:
    """Block bottom (slave) against the floor top (master)."""
    return PenaltyContact(mesh.node_sets["block_bottom"], mesh.side_sets["floor_top"], mesh.points,
                          1.0, penalty, friction, slave_edges=mesh.side_sets["block_bottom"],
                          damping=damping)


def contact_patch_test():
    """Flat block pressed onto a fixed floor: uniform contact pressure, series-spring value."""
    from seatfem.integrators.static import Static

    E, nu, width, height, delta = 1.0e6, 0.3, 1.0, 0.5, 1.0e-5
    mesh = block_on_floor(width, height, 8, 4)
    penalty = 10.0 * E / (height / 4)
    contact = floor_contact(mesh, penalty, friction=0.0)
    material = LinearElastic(E, nu, 1000.0)
    bodies = [Body(mesh, "block", Quad4(), material), Body(mesh, "floor", Quad4(), material)]
    floor_nodes = mesh.part_nodes("floor")
    model = Model(mesh, bodies, contacts=[contact], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(floor_nodes, 0), Dirichlet(floor_nodes, 1),
        Dirichlet(mesh.node_sets["block_left"], 0),
        Dirichlet(mesh.node_sets["block_top"], 1, Ramp(0.0, 1.0, -delta))])
    result = Static(model, steps=1).solve(1.0)
    x = model.current_positions(result.q)
    _, state = contact.force(x, 0.0, result.state.contacts[0])
    pressure = contact.report(x, state).pressure
    E_star = E / (1.0 - nu ** 2)
    reference = delta / (1.0 / penalty + height / E_star)
    spread = float(np.ptp(pressure) / np.mean(pressure))
    err = max(abs(float(np.mean(pressure)) - reference) / reference, spread)
    return Record("contact_patch_test", float(np.mean(pressure)), reference, 1.0e-4, error=err,
                  unit="Pa", note=f"8x4 Quad4 block, δ = 10 µm; pressure spread "
                                  f"(max-min)/mean = {spread:.1e}; reference δ/(1/ε + H/E*) is "
                                  "small-strain (Hencky differs by O(strain) = 1e-5)")



def sliding_block_model(friction: float, gravity=(0.0, -G), nx: int = 5, height: float = 0.02,
                        damping_ratio: float = 0.0, E: float = 2.0e6, width: float = 0.1,
                        elastic_floor: bool = False):
    """A ``width`` × ``height`` elastic block (1000 kg/m³) on a long floor, for explicit runs.

    The floor is fixed (default) or, with ``elastic_floor``, made of the block's material and
    held only at its bottom, so that the master surface deforms under the sliding block.

    ``damping_ratio`` is the fraction of critical damping given to the contact springs. While
    the block slides, its micron-deep penalty contact chatters (nodes open and close, the block
    rocks a little: friction couples its normal and tangential vibration); the friction force
    is nevertheless μ times the normal force at every contacting node, so the mean deceleration
    is μg.

    Returns (model, contact, block nodes, q0): ``q0`` sinks the block by its static penetration
    ``m g_n / (ε W)`` so that the run starts near equilibrium in the normal direction.
    """
    nu, rho = 0.3, 1000.0
    # the floor reaches 0.3 m ahead of the block: it slides about 0.1 m
    floor_nx = int(np.ceil((width + 0.35) / (width / nx)))
    mesh = block_on_floor(width, height, nx, 1, floor_nx=floor_nx, floor_width=width + 0.35,
                          floor_left=-0.05)
    material = LinearElastic(E, nu, rho)
    M = material.bulk_modulus + 4.0 * material.shear_modulus / 3.0
    penalty = M / height
    damping = critical_damping(penalty, rho * height / 2.0, ratio=damping_ratio)
    contact = floor_contact(mesh, penalty, friction, damping)
    # a fixed floor gets a heavy material, so that its elements do not limit the step
    floor_material = material if elastic_floor else LinearElastic(E, nu, 1.0e3 * rho)
    bodies = [Body(mesh, "block", Quad4(), material), Body(mesh, "floor", Quad4(), floor_material)]
    floor_nodes = mesh.node_sets["floor_bottom"] if elastic_floor else mesh.part_nodes("floor")
    model = Model(mesh, bodies, contacts=[contact], gravity=gravity,
                  dirichlet=[Dirichlet(floor_nodes, 0), Dirichlet(floor_nodes, 1)])
    block = mesh.part_nodes("block")
    q0 = np.zeros(model.n_dof)
    q0[model.dofs.node_dofs(block, 1)] = gravity[1] * rho * width * height / (penalty * width)
    return model, contact, block, q0


def _centre_of_mass_history(model, block, start, end_time, interval=1.0e-3):
    """Times (n,), x-displacement and x-velocity (n,) of the block's centre of mass."""
    from seatfem.integrators.central_difference import CentralDifference

    weights = model.nodal_mass[block] / model.nodal_mass[block].sum()
    dx = model.dofs.node_dofs(block, 0)
    rows = [(start.time, weights @ start.q[dx], weights @ start.qdot[dx])]

    def record(snapshot):
        rows.append((snapshot.time, weights @ snapshot.q[dx], weights @ snapshot.qdot[dx]))

    CentralDifference(safety_factor=0.8, reestimate_every=1000).advance(
        model, start, end_time, on_output=record, output_interval=interval)
    return tuple(np.array(column) for column in zip(*rows))


def _launch(model, block, q0, v0):
    """Initial solution state with every block node moving at ``v0`` along x."""
    from seatfem.integrators.solution import initial_state

    qdot = np.zeros(model.n_dof)
    qdot[model.dofs.node_dofs(block, 0)] = v0
    return initial_state(model, q0, qdot)


def sliding_block_stops(elastic_floor: bool = False):
    """Block launched at v0 = 1 m/s with μ = 0.5: stops after v0²/(2μg) in v0/(μg)."""
    mu, v0 = 0.5, 1.0
    model, contact, block, q0 = sliding_block_model(mu, elastic_floor=elastic_floor)
    t_ref, d_ref = v0 / (mu * G), v0 ** 2 / (2.0 * mu * G)
    t, x, v = _centre_of_mass_history(model, block, _launch(model, block, q0, v0), 1.1 * t_ref)
    sliding = (v < 0.9 * v0) & (v > 0.1 * v0)
    slope, intercept = np.polyfit(t[sliding], v[sliding], 1)
    t_stop = -intercept / slope
    d_stop = float(x[-1])
    err = max(abs(t_stop - t_ref) / t_ref, abs(d_stop - d_ref) / d_ref)
    name = "sliding_block_on_elastic_floor_stops" if elastic_floor else "sliding_block_stops"
    return Record(name, d_stop, d_ref, 1.0e-2, error=err, unit="m",
                  note=f"stopping time {t_stop:.5f} s (velocity fit) vs {t_ref:.5f} s, distance "
                       f"{d_stop:.5f} m (at rest) vs {d_ref:.5f} m; 5x1 Quad4 block on a "
                       f"{'deformable' if elastic_floor else 'fixed'} floor, central "
                       "difference; error is the larger of the two")


def sliding_block_on_elastic_floor_stops():
    """Deformable on deformable: the block slides over an elastic floor held at its bottom."""
    return sliding_block_stops(elastic_floor=True)


def _incline(tan_theta: float, mu: float, duration: float):
    """Block under gravity tilted by θ (floor flat): times, x and v of its centre of mass."""
    theta = np.arctan(tan_theta)
    gravity = (G * np.sin(theta), -G * np.cos(theta))
    model, contact, block, q0 = sliding_block_model(mu, gravity=gravity)
    return _centre_of_mass_history(model, block, _launch(model, block, q0, 0.0), duration), theta


def incline_sticks():
    """tan θ = 0.2 < μ = 0.5: the block stays put (creep ≪ free-sliding distance)."""
    mu, duration = 0.5, 0.1
    (t, x, v), theta = _incline(0.2, mu, duration)
    free = 0.5 * G * np.sin(theta) * duration ** 2        # distance without friction
    creep = float(np.max(np.abs(x)))
    return Record("incline_sticks", creep / free, 0.0, 1.0e-3, error=creep / free,
                  note=f"largest centre-of-mass displacement {creep:.2e} m over {duration} s vs "
                       f"{free:.2e} m frictionless; tan θ = 0.2 keeps the overshoot of the "
                       "suddenly applied load below the Coulomb limit")


def incline_slides():
    """tan θ = 0.75 > μ = 0.5: the block slides with a = g (sin θ − μ cos θ) (1 %)."""
    mu = 0.5
    (t, x, v), theta = _incline(0.75, mu, 0.1)
    reference = G * (np.sin(theta) - mu * np.cos(theta))
    late = t > 0.02
    acceleration = float(np.polyfit(t[late], v[late], 1)[0])
    return Record("incline_slides", acceleration, reference, 1.0e-2, unit="m/s^2",
                  note="slope of the centre-of-mass velocity over 0.02-0.1 s, tan θ = 0.75")


PROBLEMS = [contact_patch_test, sliding_block_stops, sliding_block_on_elastic_floor_stops,
            incline_sticks, incline_slides]


def rigid_weight_on_block():
    """A rigid 27.3 kg weight resting on an elastic block: total contact force = M g (0.1 %).

    The weight is a rigid body made of the nodes of a small rectangle (no elements) with the
    paper's ischial-tuberosity point mass; its bottom edge is the master, the block's top the
    slave, μ = 0.5. It starts 1 µm deep in the block so that the static start is not singular;
    x, y and θ of the weight are all free (stick holds it sideways).
    """
    from seatfem.integrators.static import Static
    from seatfem.model import RigidBody

    E, nu, width, height, mass = 1.0e5, 0.3, 0.2, 0.1, 27.3
    block = rectangle(width, height, 8, 4, part="block")
    weight = rectangle(0.1, 0.02, 4, 1, origin=(0.05, height - 1.0e-6), part="weight")
    offset = block.n_points
    mesh = Mesh(np.vstack([block.points, weight.points]),
                [block.blocks[0], CellBlock("quad4", weight.blocks[0].cells + offset, "weight")],
                dict(block.node_sets), dict(block.side_sets))
    material = LinearElastic(E, nu, 1000.0)
    penalty = 10.0 * (material.bulk_modulus + 4.0 * material.shear_modulus / 3.0) / (height / 4)
    contact = PenaltyContact(block.node_sets["top"], weight.side_sets["bottom"] + offset,
                             mesh.points, 1.0, penalty, 0.5, slave_edges=block.side_sets["top"])
    rigid = RigidBody("weight", np.arange(offset, mesh.n_points), point_mass_kg=mass)
    model = Model(mesh, [Body(mesh, "block", Quad4(), material)], rigid_bodies=[rigid],
                  contacts=[contact], dirichlet=[Dirichlet(block.node_sets["bottom"], 0),
                                                 Dirichlet(block.node_sets["bottom"], 1)])
    result = Static(model, steps=1).solve(1.0)     # gravity is constant: one increment
    report = contact.report(model.current_positions(result.q), result.state.contacts[0])
    return Record("rigid_weight_contact_force", report.total_normal_force, mass * G, 1.0e-3,
                  unit="N", note=f"Static, 8x4 Quad4 block, μ = 0.5; tangential total "
                                 f"{report.total_tangential_force:.2e} N")


PROBLEMS.append(rigid_weight_on_block)


def tied_blocks_traction(n_lower: int, n_upper: int) -> tuple[np.ndarray, float]:
    """Two blocks tied along y = H (upper bottom = slave), pressed by δ = 10 µm at the top.

    Returns the tie traction at each slave node (Pa, + in compression) and the series-spring
    reference ``δ/(2H/E* + 1/ε)`` of a uniform state.
    """
    from seatfem.contact.tie import PenaltyTie
    from seatfem.integrators.static import Static

    E, nu, width, H, delta = 1.0e6, 0.3, 1.0, 0.5, 1.0e-5
    lower = rectangle(width, H, n_lower, 3, part="lower")
    upper = rectangle(width, H, n_upper, 3, origin=(0.0, H), part="upper")
    offset = lower.n_points
    mesh = Mesh(np.vstack([lower.points, upper.points]),
                [lower.blocks[0], CellBlock("quad4", upper.blocks[0].cells + offset, "upper")])
    penalty = 10.0 * E / (H / 3)
    tie = PenaltyTie(upper.node_sets["bottom"] + offset, lower.side_sets["top"], mesh.points, 1.0,
                     penalty, slave_edges=upper.side_sets["bottom"] + offset)
    material = LinearElastic(E, nu, 1000.0)
    left = np.concatenate([lower.node_sets["left"], upper.node_sets["left"] + offset])
    model = Model(mesh, [Body(mesh, "lower", Quad4(), material),
                         Body(mesh, "upper", Quad4(), material)],
                  contacts=[tie], gravity=(0.0, 0.0), dirichlet=[
                      Dirichlet(lower.node_sets["bottom"], 1), Dirichlet(left, 0),
                      Dirichlet(upper.node_sets["top"] + offset, 1, Ramp(0.0, 1.0, -delta))])
    # the problem is linear: the predictor solves it, so ask for an absolute residual
    result = Static(model, steps=1, force_atol=1.0e-8).solve(1.0)
    force = tie.report(model.current_positions(result.q))["force"]
    traction = force[:, 1] * penalty / tie.k_tie                  # f / (ℓ h)
    return traction, delta / (2.0 * H / (E / (1.0 - nu ** 2)) + 1.0 / penalty)


def tie_patch_test():
    """Tie of nested meshes (12 slave cells on 6 master cells) passes the patch test: uniform
    traction equal to the series-spring value (1e-4)."""
    traction, reference = tied_blocks_traction(6, 12)
    spread = float(np.ptp(traction) / np.mean(traction))
    err = max(abs(float(np.mean(traction)) - reference) / reference, spread)
    return Record("tie_patch_test", float(np.mean(traction)), reference, 1.0e-4, error=err,
                  unit="Pa", note=f"δ = 10 µm; traction spread (max-min)/mean = {spread:.1e}. "
                                  "Non-nested meshes (4 on 6) do not pass: one-pass node-to-"
                                  "segment load transfer is not patch-test exact there")


PROBLEMS.append(tie_patch_test)
