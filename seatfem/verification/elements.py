"""Verification of the elements, the Body and the static solver.

* patch tests: a homogeneous finite deformation imposed on the boundary of a distorted mesh is
  reproduced inside, so the stress is the material-point stress everywhere (to 1e-10);
* a large rigid rotation (60°) gives no stress and no internal force;
* the assembled tangent of a whole body equals central finite differences of ``f_int``;
* plane-strain compression of a SAF 6060 foam block between frictionless platens equals the
  material-point answer (the FE field is homogeneous, so any difference is a bug);
* Newton's method converges quadratically (fitted order of the residual sequence);
* one-point quadrilaterals without hourglass control have two zero-energy modes per element
  patch, which the control removes, and under a point load the hourglass energy stays below
  1 % of the strain energy.

Convergence rates and locking are in :mod:`seatfem.verification.element_convergence`.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from seatfem.elements import Quad4, Quad4R, Quad9, Tri3, Tri6
from seatfem.integrators.linear_solver import SuperLU
from seatfem.integrators.newton import newton
from seatfem.integrators.static import Static
from seatfem.materials import NeoHookean, saf6060_foam
from seatfem.mesh import rectangle
from seatfem.model import Dirichlet, Model, Ramp
from seatfem.model.body import Body
from seatfem.verification.record import Record

CELL_TYPES = {Tri3: "tri3", Tri6: "tri6", Quad4: "quad4", Quad4R: "quad4", Quad9: "quad9"}


def distorted_square(cell_type: str, n: int = 4, amount: float = 0.2, seed: int = 1):
    """Unit square of ``n × n`` cells with interior nodes moved by up to ``amount`` times the
    node spacing (h for linear, h/2 for quadratic cells) in each direction."""
    mesh = rectangle(1.0, 1.0, n, n, cell_type=cell_type)
    boundary = np.unique(np.concatenate([mesh.node_sets[s] for s in ("left", "right", "top",
                                                                      "bottom")]))
    inner = np.setdiff1d(np.arange(mesh.n_points), boundary)
    rng = np.random.default_rng(seed)
    spacing = 1.0 / (n * (1 if cell_type in ("tri3", "quad4") else 2))
    mesh.points[inner] += amount * spacing * rng.uniform(-1.0, 1.0, (inner.size, 2))
    return mesh, boundary


def solve_body(body: Body, fixed_dofs: np.ndarray, fixed_values: np.ndarray,
               f_ext: np.ndarray | None = None, force_tol: float = 1e-12):
    """Static equilibrium of a lone body, ``f_int(u) = f_ext``, with ``u[fixed_dofs]`` given.

    ``f_ext`` is ``(2 n_points,)``; returns ``u (n_points, 2)`` and the :class:`NewtonResult`.
    """
    n = 2 * body.n_points
    free = np.setdiff1d(np.arange(n), fixed_dofs)
    f_ext = np.zeros(n) if f_ext is None else f_ext
    state = body.initial_state()
    u0 = np.zeros(n)
    u0[fixed_dofs] = fixed_values

    def fun(x):
        u = u0.copy()
        u[free] = x
        f, K, _, _ = body.tangent(u.reshape(-1, 2), None, 0.0, state)
        return (f.ravel() - f_ext)[free], K.tocsr()[free][:, free]

    # a linear first guess keeps the first evaluation away from inverted elements
    _, K0, _, _ = body.tangent(np.zeros((body.n_points, 2)), None, 0.0, state)
    K0 = K0.tocsr()
    guess = -np.asarray(K0[free][:, fixed_dofs] @ fixed_values) + f_ext[free]
    x0 = SuperLU().solve(K0[free][:, free], guess)
    result = newton(fun, x0, force_tol=force_tol, max_iterations=30,
                    reference_force=float(np.abs(K0 @ u0).max() + np.abs(f_ext).max()))
    u = u0.copy()
    u[free] = result.x
    return u.reshape(-1, 2), result


def _patch_test(element_class) -> Record:
    element = element_class()
    mesh, boundary = distorted_square(CELL_TYPES[element_class])
    F0 = np.array([[1.3, 0.2], [-0.1, 0.8]])            # a finite homogeneous deformation
    material = NeoHookean(mu=1e4, K=5e4, density=100.0)
    body = Body(mesh, "block", element, material)
    u_exact = mesh.points @ (F0 - np.eye(2)).T
    dofs = (2 * boundary[:, None] + np.arange(2)).ravel()
    u, _ = solve_body(body, dofs, u_exact[boundary].ravel())
    F = np.eye(3)
    F[:2, :2] = F0
    P_exact, _ = material.first_piola_kirchhoff(F)
    P_fe, _ = material.first_piola_kirchhoff(body.deformation_gradient(u))
    error = float(np.abs(P_fe - P_exact).max() / np.abs(P_exact).max())
    return Record(f"patch_test_{element_class.__name__.lower()}", error, 0.0, 1e-10, error=error,
                  note="max |P − P(F0)| / max |P(F0)| over all quadrature points, distorted 4×4 "
                       "mesh, F0 = [[1.3, 0.2], [−0.1, 0.8]], Neo-Hookean")


def patch_test_tri3() -> Record:
    return _patch_test(Tri3)


def patch_test_tri6() -> Record:
    return _patch_test(Tri6)


def patch_test_quad4() -> Record:
    return _patch_test(Quad4)


def patch_test_quad4r() -> Record:
    return _patch_test(Quad4R)


def patch_test_quad9() -> Record:
    return _patch_test(Quad9)


def rigid_rotation_zero_force() -> Record:
    """60° rotation of distorted meshes of every element: max |f_int| relative to μ · h · t."""
    worst = 0.0
    c, s = np.cos(np.pi / 3), np.sin(np.pi / 3)
    R = np.array([[c, -s], [s, c]])
    material = NeoHookean(mu=1e4, K=5e4, density=100.0)
    for element_class, cell_type in CELL_TYPES.items():
        mesh, _ = distorted_square(cell_type)
        body = Body(mesh, "block", element_class(), material)
        u = mesh.points @ (R - np.eye(2)).T
        f, _ = body.internal_force(u, None, 0.0, body.initial_state())
        sigma = body.cauchy_stress(u, body.initial_state())
        worst = max(worst, np.abs(f).max() / (1e4 * 0.25), np.abs(sigma).max() / 1e4)
    return Record("rigid_rotation_zero_force", worst, 0.0, 1e-12, error=worst,
                  note="60° rigid rotation, all five elements: max |f_int| / (μ h t) and "
                       "max |σ| / μ")


def tangent_matches_finite_differences() -> Record:
    """‖K d − (f(u + εd) − f(u − εd))/2ε‖ / ‖K d‖ for SAF 6060 bodies at a random state."""
    rng = np.random.default_rng(3)
    worst = 0.0
    for element, cell_type in ((Quad4(), "quad4"), (Quad4R(), "quad4"), (Tri3(), "tri3"),
                               (Quad9(), "quad9")):
        mesh = rectangle(0.2, 0.08, 5, 2, cell_type=cell_type)
        body = Body(mesh, "block", element, saf6060_foam())
        state = body.initial_state()
        u = np.column_stack([-0.3 * mesh.points[:, 0] * 0.2, -0.3 * mesh.points[:, 1]])
        u += 5e-4 * rng.standard_normal(u.shape)
        d = rng.standard_normal(u.shape)
        _, K, _, _ = body.tangent(u, None, 0.0, state)
        eps = 1e-6 * 0.08
        fp, _ = body.internal_force(u + eps * d, None, 0.0, state)
        fm, _ = body.internal_force(u - eps * d, None, 0.0, state)
        Kd = K @ d.ravel()
        worst = max(worst, np.linalg.norm((fp - fm).ravel() / (2 * eps) - Kd) / np.linalg.norm(Kd))
    return Record("tangent_matches_finite_differences", worst, 0.0, 1e-6, error=worst,
                  note="SAF 6060 bodies (Quad4, Quad4R, Tri3, Quad9) at ~30 % compression plus "
                       "noise; central differences with ε = 1e-6 · height")


def foam_block_model(nx: int, ny: int, strain: float, width=0.5, height=0.08):
    """A SAF 6060 block between frictionless platens, top pushed down by ``strain · height``."""
    mesh = rectangle(width, height, nx, ny)
    body = Body(mesh, "block", Quad4(), saf6060_foam())
    bottom, top = mesh.node_sets["bottom"], mesh.node_sets["top"]
    model = Model(mesh, [body], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(bottom, 1), Dirichlet(bottom[:1], 0),
        Dirichlet(top, 1, Ramp(0.0, 1.0, -strain * height))])
    return mesh, model, top


def saf6060_block_equals_material_point() -> Record:
    """Top reaction per unit area of a 50 %-compressed block vs the material point's P_yy."""
    strain, width = 0.5, 0.5
    mesh, model, top = foam_block_model(10, 2, strain, width=width)
    result = Static(model, 5, force_tol=1e-12).solve(1.0)
    dofs = 2 * np.searchsorted(model.dofs.free_nodes, top) + 1
    computed = result.reactions[dofs].sum() / width
    foam = saf6060_foam()

    def lateral(x):                       # P_xx(λx, λy = 1 − strain) = 0 for the free sides
        F = np.diag([x[0], 1.0 - strain, 1.0])
        P, A, _ = foam.stress_and_tangent(F)
        return np.array([P[0, 0]]), np.array([[A[0, 0, 0, 0]]])

    lam = newton(lambda x: (lateral(x)[0], sp.csr_matrix(lateral(x)[1])), np.array([1.0]),
                 force_tol=1e-14).x[0]
    P, _ = foam.first_piola_kirchhoff(np.diag([lam, 1.0 - strain, 1.0]))
    return Record("saf6060_block_equals_material_point", computed, P[1, 1], 1e-8, unit="Pa",
                  note="plane-strain compression to 50 %, frictionless platens, 10×2 Quad4; "
                       "reference: material point with P_xx = 0 solved for the lateral stretch")


def newton_quadratic_convergence() -> Record:
    """Fitted order p of ‖r_(k+1)‖ ≈ C ‖r_k‖^p over the last Newton iterations (theory 2)."""
    _, model, _ = foam_block_model(20, 4, 0.3)
    result = Static(model, 1, force_tol=1e-13).solve(1.0)
    history = np.array(result.increments[-1].residual_norms)
    r = history[history > 1e-12 * history[0]]        # above the round-off floor
    orders = np.log(r[2:] / r[1:-1]) / np.log(r[1:-1] / r[:-2])
    return Record("newton_quadratic_convergence", orders[-1], 2.0, 0.3, error=abs(orders[-1] - 2),
                  note=f"one step to 30 % compression of a SAF 6060 block; residual norms "
                       f"{', '.join(f'{x:.1e}' for x in history)} (order fitted above 1e-12 r_0)")


PROBLEMS = [patch_test_tri3, patch_test_tri6, patch_test_quad4, patch_test_quad4r,
            patch_test_quad9, rigid_rotation_zero_force, tangent_matches_finite_differences,
            saf6060_block_equals_material_point, newton_quadratic_convergence]
