"""Newton through Coulomb friction: the slip+ ↔ slip− cycle and the secant tangent that ends it.

The smallest problem that shows it: one slave node pressed a fixed depth ``d`` into a flat rigid
master (normal force ``F_N = k_N d``, friction limit ``L = μF_N``, stick spring ``k_T``), held
tangentially by a spring ``k_e`` anchored at its stick point. Its tangential equilibrium
``r(u) = k_e u − f_x(u) = 0`` has the solution ``u = 0`` (stick). Newton from a slipping start
``u₀`` with the consistent tangent (slope ``k_e`` in slip) jumps to ``u₁ = ∓L/k_e``; when
``k_T > k_e`` that lies beyond the stick band ``|u| ≤ L/k_T``, in slip the other way, and the
next step jumps back to ``±L/k_e``: a 2-cycle, whatever ``u₀``. The secant tangent of a
reversed slip (:func:`seatfem.contact.friction.reversed_slip`) has slope
``k_e + (L/|F_T^trial|) k_T`` and lands exactly on ``u = 0`` from ``u₁``, so Newton ends in
two corrections.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from seatfem.contact import PenaltyContact
from seatfem.integrators.newton import newton
from seatfem.verification.record import Record

PENALTY = 1.0e6        # Pa/m, normal and tangential (k_T = k_N = 1e6 N/m for ℓ h = 1 m²)
DEPTH = 1.0e-3         # m of penetration, F_N = 1000 N
FRICTION = 0.5         # L = 500 N, stick band |u| ≤ 0.5 mm
SPRING = 1.0e5         # N/m, k_e = k_T / 10


def pressed_node(slip_tangent: str):
    """The contact, the start state (stuck, dragged 0.1 mm in +x) and the residual ``r(u)``."""
    points = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 0.0]])   # master body below y = 0
    contact = PenaltyContact([2], [[0, 1]], points, 1.0, PENALTY, FRICTION, tributary=1.0,
                             warn_penetration=False, slip_tangent=slip_tangent)

    def positions(u):
        x = points.copy()
        x[2] = (float(u[0]), -DEPTH)
        return x

    _, start = contact.force(positions([1.0e-4]), 0.0, contact.initial_state())

    def residual(u):
        f, K, _ = contact.tangent(positions(u), 0.0, start)
        r = np.array([SPRING * u[0] - f[2, 0]])
        return r, sp.csr_matrix(np.array([[SPRING - K[4, 4]]]))

    return contact, start, residual


def _solve(slip_tangent: str):
    _, _, residual = pressed_node(slip_tangent)
    # start slipping in +x, 3 stick bands away; no line search: the bare Newton path
    return newton(residual, np.array([1.5e-3]), line_search=False, max_iterations=20,
                  force_atol=1.0e-9)


def newton_friction_reversal_consistent_cycles():
    """With the consistent slip tangent Newton 2-cycles between u = ±L/k_e = ±5 mm."""
    result = _solve("consistent")
    tail = np.array(result.residual_norms[-4:])
    cycling = (not result.converged) and np.allclose(tail, tail[0], rtol=1e-9)
    return Record("newton_friction_reversal_consistent_cycles", float(tail[-1]),
                  2.0 * FRICTION * PENALTY * DEPTH, 1e-9, unit="N",
                  error=0.0 if cycling else np.inf,
                  note="residual of the 2-cycle = 2 μ F_N; no convergence in 20 corrections")


def newton_friction_reversal_secant_converges():
    """With the secant tangent on reversed slip Newton reaches u = 0 in two corrections."""
    result = _solve("reversed")
    ok = result.converged and result.iterations <= 2
    return Record("newton_friction_reversal_secant_converges", float(result.x[0]), 0.0, 1e-12,
                  unit="m", error=abs(float(result.x[0])) if ok else np.inf,
                  note=f"stick solution u = 0 after {result.iterations} corrections (≤ 2 "
                       "expected: slip+, reversed slip, stick)")


PROBLEMS = [newton_friction_reversal_consistent_cycles, newton_friction_reversal_secant_converges]
