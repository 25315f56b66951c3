"""Hertz line contact: a rigid cylinder pressed into an elastic layer (plane strain).

For a rigid cylinder of radius R pressed with a force P per unit depth into an elastic
half-space (plane-strain modulus ``E* = E/(1 − ν²)``), Hertz's solution is

    a = √(4 P R / (π E*)),   p0 = 2P / (π a),   p(x) = p0 √(1 − x²/a²),

valid for ``a/R ≪ 1`` and a layer deep and wide compared with ``a`` (here ≥ 25 a). The model is
the half x ≥ 0 (symmetry ``u_x = 0`` at x = 0), the layer bonded at its bottom, the cylinder a
rigid body of nodes on its arc pushed down by a prescribed displacement with Newton (Static).
The computed P is the contact's total normal force; ``a`` and ``p0`` come from a least-squares
fit of ``p² = p0² − (p0²/a²) x²`` to the slave-node pressures above 0.2 p0 (the nodes near the
edge of the patch see the penalty and the mesh smear the square-root edge).
"""

from __future__ import annotations

import numpy as np

from seatfem.contact import PenaltyContact
from seatfem.elements import Quad4
from seatfem.materials import LinearElastic
from seatfem.mesh import CellBlock, Mesh, rectangle
from seatfem.model import Dirichlet, Model, Ramp, RigidBody
from seatfem.model.body import Body
from seatfem.model.boundary import RigidDirichlet
from seatfem.verification.record import Record

E, NU, RADIUS = 1.0e6, 0.3, 0.1
E_STAR = E / (1.0 - NU ** 2)
A_TARGET = 4.0e-3                                           # about the half-width reached


def graded(length: float, fine_length: float, n_fine: int, n_coarse: int) -> np.ndarray:
    """Node coordinates on [0, length]: n_fine equal cells over [0, fine_length], then n_coarse
    cells growing geometrically from the fine size to the end, (n_fine + n_coarse + 1,)."""
    h = fine_length / n_fine
    fine = np.linspace(0.0, fine_length, n_fine + 1)
    rest = length - fine_length
    # solve h (r + r² + ... + r^n) = rest for the growth ratio r by bisection
    low, high = 1.0 + 1e-9, 2.0
    for _ in range(200):
        r = 0.5 * (low + high)
        total = h * r * (r ** n_coarse - 1.0) / (r - 1.0)
        low, high = (r, high) if total < rest else (low, r)
    steps = h * r ** np.arange(1, n_coarse + 1)
    coarse = fine_length + np.cumsum(steps * rest / steps.sum())
    return np.concatenate([fine, coarse])


def hertz_mesh(cells_per_a: int, width: float = 0.1, depth: float = 0.1):
    """Layer x ∈ [0, width], y ∈ [−depth, 0] graded towards (0, 0), plus the cylinder's arc nodes.

    Returns (mesh, arc_edges (n, 2), arc_nodes (n + 1,)).
    """
    n_fine = int(round(1.5 * cells_per_a))
    n_coarse = max(8, int(2.5 * np.log(width / (A_TARGET / cells_per_a))))
    xs = graded(width, 1.5 * A_TARGET, n_fine, n_coarse)
    ys = graded(depth, 1.5 * A_TARGET, n_fine, n_coarse)
    n = xs.size - 1
    unit = rectangle(1.0, 1.0, n, n, part="layer")
    grid = np.linspace(0.0, 1.0, n + 1)
    points = np.column_stack([np.interp(unit.points[:, 0], grid, xs),
                              -np.interp(1.0 - unit.points[:, 1], grid, ys)])
    # the arc: from slightly left of the symmetry plane to x = 3a, counter-clockwise
    h = A_TARGET / cells_per_a
    start, stop = -np.arcsin(h / RADIUS), np.arcsin(3.0 * A_TARGET / RADIUS)
    angles = -0.5 * np.pi + np.linspace(start, stop, int(np.ceil((stop - start) * RADIUS / h)) + 1)
    arc = np.column_stack([RADIUS * np.cos(angles), RADIUS + RADIUS * np.sin(angles)])
    arc_nodes = np.arange(points.shape[0], points.shape[0] + arc.shape[0])
    mesh = Mesh(np.vstack([points, arc]), [CellBlock("quad4", unit.blocks[0].cells, "layer")],
                dict(unit.node_sets), dict(unit.side_sets))
    return mesh, np.column_stack([arc_nodes[:-1], arc_nodes[1:]]), arc_nodes


def hertz_line_contact(cells_per_a: int = 10, penalty_scale: float = 10.0) -> dict:
    """Solve the half model; return computed and Hertz values of P, a and p0 (SI)."""
    from seatfem.integrators.static import Static

    mesh, arc_edges, arc_nodes = hertz_mesh(cells_per_a)
    h = A_TARGET / cells_per_a
    penalty = penalty_scale * E / h
    top = mesh.node_sets["top"]
    contact = PenaltyContact(top, arc_edges, mesh.points, 1.0, penalty, 0.0,
                             slave_edges=mesh.side_sets["top"], warn_penetration=False)
    cylinder = RigidBody("cylinder", arc_nodes)
    # the indentation that gives a ≈ A_TARGET on a 0.1 m deep layer (found by a trial run)
    indentation = 3.6e-4
    model = Model(mesh, [Body(mesh, "layer", Quad4(), LinearElastic(E, NU, 1000.0))],
                  rigid_bodies=[cylinder], contacts=[contact], gravity=(0.0, 0.0), dirichlet=[
                      Dirichlet(mesh.node_sets["bottom"], 0), Dirichlet(mesh.node_sets["bottom"], 1),
                      Dirichlet(mesh.node_sets["left"], 0),
                      RigidDirichlet(cylinder, 0), RigidDirichlet(cylinder, 2),
                      RigidDirichlet(cylinder, 1, Ramp(0.0, 1.0, -indentation))])
    result = Static(model, steps=4).solve(1.0)
    x = model.current_positions(result.q)
    report = contact.report(x, result.state.contacts[0])
    P = 2.0 * report.total_normal_force                      # both halves
    p, xc = report.pressure, mesh.points[top, 0]    # linear theory: reference coordinates
    a_hertz = np.sqrt(4.0 * P * RADIUS / (np.pi * E_STAR))
    p0_hertz = 2.0 * P / (np.pi * a_hertz)
    fit = p > 0.2 * p.max()
    slope, intercept = np.polyfit(xc[fit] ** 2, p[fit] ** 2, 1)
    p0, a = np.sqrt(intercept), np.sqrt(-intercept / slope)
    return {"P": P, "a": a, "a_hertz": a_hertz, "p0": p0, "p0_hertz": p0_hertz,
            "a_over_h": a / h, "newton_increments": len(result.accepted)}


def hertz_half_width():
    """Hertz half-width a = √(4PR/(πE*)) within 5 % (rigid cylinder, 10 cells per a)."""
    r = hertz_line_contact(10)
    return Record("hertz_half_width", r["a"], r["a_hertz"], 0.05, unit="m",
                  note=f"P = {r['P']:.4g} N/m, a/R = {r['a'] / RADIUS:.3f}, fit of p² vs x²; "
                       f"peak pressure {r['p0']:.4g} Pa vs {r['p0_hertz']:.4g} Pa")


def hertz_peak_pressure():
    """Hertz peak pressure p0 = 2P/(πa) within 5 % (rigid cylinder, 10 cells per a)."""
    r = hertz_line_contact(10)
    return Record("hertz_peak_pressure", r["p0"], r["p0_hertz"], 0.05, unit="Pa",
                  note=f"P = {r['P']:.4g} N/m, a = {r['a']:.4g} m vs {r['a_hertz']:.4g} m")


PROBLEMS = [hertz_half_width, hertz_peak_pressure]
