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
from seatfem.elements import Quad4
from seatfem.materials import LinearElastic
from seatfem.mesh import CellBlock, Mesh, rectangle
from seatfem.model import Dirichlet, Model, Ramp
from seatfem.model.body import Body
from seatfem.verification.record import Record

G = 9.81


def block_on_floor(width: float, height: float, nx: int, ny: int, *, floor_width: float | None = None,
                   floor_nx: int | None = None) -> Mesh:
    """A ``block`` part resting on a one-element-thick ``floor`` part, one mesh.

    The floor spans ``floor_width`` (default 3 × width) centred under the block, its top at y = 0.
    Node sets and side sets of both parts are kept with a part prefix (``block_bottom``,
    ``floor_top``, ...).
    """
    floor_width = 3.0 * width if floor_width is None else floor_width
    floor_nx = 3 * nx if floor_nx is None else floor_nx
    floor = rectangle(floor_width, 0.1 * height, floor_nx, 1, origin=(-0.5 * floor_width + 0.5 * width,
                                                                      -0.1 * height), part="floor")
    block = rectangle(width, height, nx, ny, part="block")
    offset = floor.n_points
    blocks = [CellBlock(floor.blocks[0].cell_type, floor.blocks[0].cells, "floor"),
              CellBlock(block.blocks[0].cell_type, block.blocks[0].cells + offset, "block")]
    node_sets = {f"floor_{k}": v for k, v in floor.node_sets.items()}
    node_sets.update({f"block_{k}": v + offset for k, v in block.node_sets.items()})
    side_sets = {f"floor_{k}": v for k, v in floor.side_sets.items()}
    side_sets.update({f"block_{k}": v + offset for k, v in block.side_sets.items()})
    return Mesh(np.vstack([floor.points, block.points]), blocks, node_sets, side_sets)


def floor_contact(mesh: Mesh, penalty: float, friction: float) -> PenaltyContact:
    """Block bottom (slave) against the floor top (master)."""
    return PenaltyContact(mesh.node_sets["block_bottom"], mesh.side_sets["floor_top"], mesh.points,
                          1.0, penalty, friction, slave_edges=mesh.side_sets["block_bottom"])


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


PROBLEMS = [contact_patch_test]
