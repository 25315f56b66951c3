"""Convergence rates, volumetric locking and hourglass modes of the elements.

The discretisation is isolated from material nonlinearity with the small-strain elastic law
``P = λ tr(ε) I + 2μ ε``, ``ε = sym(F − I)``, for which linear elasticity is exact and the
Body's equations are linear (one Newton correction).

* Rates: the Lamé field of a thick cylinder, ``u = (A + B/r²) x`` (``u_r = A r + B/r``), is
  imposed on the whole boundary of a quarter annulus ``1 ≤ r ≤ 2``; the relative errors
  ``‖u_h − u‖_L2 / ‖u‖_L2`` and ``|u_h − u|_H1 / |u|_H1`` are fitted against ``h`` on three
  meshes. Theory: ``h^(p+1)`` and ``h^p`` (p = 1 for Tri3 / Quad4, p = 2 for Tri6 / Quad9).
* Locking: the same cylinder under internal pressure ``p`` with ν = 0.4999 (symmetry on the cut
  faces). Exact: ``u_r(a) = (1 + ν) p a² [(1 − 2ν) a + b²/a] / (E (b² − a²))``. Fully
  integrated Quad4 locks (a small fraction of it); Quad4R does not.
* Hourglass: without control a Quad4R patch has zero-energy modes beyond the three rigid ones;
  the stiffness control removes them, and under a point load it stores < 1 % of the energy.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from seatfem.elements import Quad4, Quad4R, Quad9, Tri3, Tri6
from seatfem.materials.base import Material
from seatfem.mesh import rectangle
from seatfem.model.body import Body
from seatfem.model.kinematics import reference_geometry
from seatfem.verification.elements import solve_body
from seatfem.verification.record import Record

INNER, OUTER, A_LAME, B_LAME = 1.0, 2.0, 1e-3, 2e-3


class SmallStrainElastic(Material):
    """Linear elasticity ``P = λ tr(ε) I + 2μ ε`` with ``ε = sym(F − I)`` (verification only)."""

    def __init__(self, E: float, nu: float, density: float = 1.0):
        super().__init__(density)
        self.mu, self.lam = E / (2 * (1 + nu)), E * nu / ((1 + nu) * (1 - 2 * nu))
        I = np.eye(3)
        self._A = (self.lam * np.einsum("ij,kl->ijkl", I, I)
                   + self.mu * (np.einsum("ik,jl->ijkl", I, I) + np.einsum("il,jk->ijkl", I, I)))

    def first_piola_kirchhoff(self, F, state=None, dt=0.0):
        eps = 0.5 * (F + np.swapaxes(F, -1, -2)) - np.eye(3)
        tr = np.trace(eps, axis1=-2, axis2=-1)[..., None, None]
        return self.lam * tr * np.eye(3) + 2 * self.mu * eps, None

    def stress_and_tangent(self, F, state=None, dt=0.0):
        P, _ = self.first_piola_kirchhoff(F)
        return P, np.broadcast_to(self._A, F.shape[:-2] + (3, 3, 3, 3)), None

    def dilatational_modulus(self, F, state=None):
        return np.full(F.shape[:-2], self.lam + 2 * self.mu)

    @property
    def shear_modulus(self):
        return self.mu

    @property
    def bulk_modulus(self):
        return self.lam + 2 * self.mu / 3


def quarter_annulus(cell_type: str, n_radial: int, n_hoop: int):
    """Mesh of ``INNER ≤ r ≤ OUTER``, ``0 ≤ θ ≤ π/2``: a rectangle in (r, θ) mapped to x–y.

    Node sets keep the rectangle's names: "left" r = INNER, "right" r = OUTER,
    "bottom" θ = 0 (the x axis), "top" θ = π/2 (the y axis).
    """
    mesh = rectangle(OUTER - INNER, np.pi / 2, n_radial, n_hoop, cell_type=cell_type)
    r, theta = INNER + mesh.points[:, 0], mesh.points[:, 1]
    mesh.points[:] = np.column_stack([r * np.cos(theta), r * np.sin(theta)])
    return mesh


def lame_displacement(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exact ``u (..., 2)`` and ``∂u_i/∂x_j (..., 2, 2)`` at points ``x (..., 2)``."""
    r2 = (x * x).sum(axis=-1)[..., None]
    u = (A_LAME + B_LAME / r2) * x
    grad = ((A_LAME + B_LAME / r2)[..., None] * np.eye(2)
            - 2 * B_LAME / r2[..., None] ** 2 * x[..., :, None] * x[..., None, :])
    return u, grad


def relative_errors(body: Body, u: np.ndarray) -> tuple[float, float]:
    """Relative L2 and H1-seminorm errors of ``u (n_points, 2)`` against the Lamé field."""
    points, weights = body.element.error_quadrature
    N = body.element.shape_functions(points)                               # (n_qp, n_en)
    geo = reference_geometry(body.reference, body.element.shape_gradients(points), weights, 1.0)
    u_cells = u[body.cells]
    x = np.einsum("qa,eai->eqi", N, body.reference)
    u_h = np.einsum("qa,eai->eqi", N, u_cells)
    grad_h = np.einsum("eai,eqaj->eqij", u_cells, geo.gradients)
    u_ex, grad_ex = lame_displacement(x)
    dV = geo.volumes
    l2 = np.sqrt(np.sum(dV * ((u_h - u_ex) ** 2).sum(-1)) / np.sum(dV * (u_ex**2).sum(-1)))
    h1 = np.sqrt(np.sum(dV * ((grad_h - grad_ex) ** 2).sum((-1, -2)))
                 / np.sum(dV * (grad_ex**2).sum((-1, -2))))
    return float(l2), float(h1)


def lame_rates(element_class, cell_type: str, sizes: tuple[int, ...]) -> tuple[float, float]:
    """Fitted L2 and H1 rates on quarter-annulus meshes of ``n × n`` cells, ``n`` in ``sizes``."""
    errors = []
    for n in sizes:
        mesh = quarter_annulus(cell_type, n, n)
        body = Body(mesh, "block", element_class(), SmallStrainElastic(1.0, 0.3))
        edge = np.unique(np.concatenate([mesh.node_sets[s]
                                         for s in ("left", "right", "bottom", "top")]))
        u_edge, _ = lame_displacement(mesh.points[edge])
        u, _ = solve_body(body, (2 * edge[:, None] + np.arange(2)).ravel(), u_edge.ravel())
        errors.append(relative_errors(body, u))
    logs = np.log(np.array(errors))
    log_h = np.log(1.0 / np.array(sizes, dtype=float))
    return float(np.polyfit(log_h, logs[:, 0], 1)[0]), float(np.polyfit(log_h, logs[:, 1], 1)[0])


_ELEMENTS = {"tri3": (Tri3, (4, 8, 16), 1), "quad4": (Quad4, (4, 8, 16), 1),
             "tri6": (Tri6, (2, 4, 8), 2), "quad9": (Quad9, (2, 4, 8), 2)}


@lru_cache(maxsize=None)
def _rates(cell_type: str) -> tuple[float, float]:
    element_class, sizes, _ = _ELEMENTS[cell_type]
    return lame_rates(element_class, cell_type, sizes)


def _rate_record(cell_type: str, norm: str) -> Record:
    _, sizes, p = _ELEMENTS[cell_type]
    rate = _rates(cell_type)[0 if norm == "l2" else 1]
    theory = p + 1 if norm == "l2" else p
    return Record(f"lame_rate_{norm}_{cell_type}", rate, theory, 0.1, error=abs(rate - theory),
                  note=f"fitted {norm.upper()} error rate, Lamé field on quarter annuli of "
                       f"n × n cells, n = {sizes}; theory h^{theory}, band ±0.1")


def lame_rate_l2_tri3() -> Record:
    return _rate_record("tri3", "l2")


def lame_rate_h1_tri3() -> Record:
    return _rate_record("tri3", "h1")


def lame_rate_l2_quad4() -> Record:
    return _rate_record("quad4", "l2")


def lame_rate_h1_quad4() -> Record:
    return _rate_record("quad4", "h1")


def lame_rate_l2_tri6() -> Record:
    return _rate_record("tri6", "l2")


def lame_rate_h1_tri6() -> Record:
    return _rate_record("tri6", "h1")


def lame_rate_l2_quad9() -> Record:
    return _rate_record("quad9", "l2")


def lame_rate_h1_quad9() -> Record:
    return _rate_record("quad9", "h1")


def pressurised_cylinder(element, nu: float = 0.4999, n_radial: int = 4, n_hoop: int = 8,
                         pressure: float = 1e-4) -> float:
    """Inner radial displacement of a quarter cylinder under internal pressure over the exact
    Lamé value (E = 1 Pa, symmetry on the cut faces, consistent nodal pressure forces)."""
    mesh = quarter_annulus("quad4", n_radial, n_hoop)
    body = Body(mesh, "block", element, SmallStrainElastic(1.0, nu))
    edges = mesh.side_sets["left"]                                  # r = INNER, body on the left
    t = mesh.points[edges[:, 1]] - mesh.points[edges[:, 0]]
    edge_force = -pressure * np.column_stack([t[:, 1], -t[:, 0]])   # −p n |t|, thickness 1
    f = np.zeros((mesh.n_points, 2))
    np.add.at(f, edges[:, 0], 0.5 * edge_force)
    np.add.at(f, edges[:, 1], 0.5 * edge_force)
    fixed = np.concatenate([2 * mesh.node_sets["bottom"] + 1, 2 * mesh.node_sets["top"]])
    u, _ = solve_body(body, fixed, np.zeros(fixed.size), f.ravel())
    inner = mesh.node_sets["left"]
    u_r = np.mean(np.linalg.norm(u[inner], axis=1))
    exact = ((1 + nu) * pressure * INNER**2 * ((1 - 2 * nu) * INNER + OUTER**2 / INNER)
             / (OUTER**2 - INNER**2))
    return float(u_r / exact)


def locking_quad4() -> Record:
    ratio = pressurised_cylinder(Quad4())
    return Record("locking_quad4_displacement_ratio", ratio, 0.5, 0.0, error=max(0.0, ratio - 0.5),
                  note="ν = 0.4999 pressurised cylinder, 4 × 8 Quad4 (2 × 2 Gauss): u_r(a) / exact; "
                       "passes when below 0.5, i.e. the element locks as theory says")


def no_locking_quad4r() -> Record:
    ratio = pressurised_cylinder(Quad4R())
    return Record("no_locking_quad4r_displacement_ratio", ratio, 1.0, 0.01,
                  note="ν = 0.4999 pressurised cylinder, 4 × 8 Quad4R (stiffness hourglass "
                       "control 0.05): u_r(a) / exact Lamé value, within 1 %")


def zero_energy_modes(element, nx: int = 4, ny: int = 4) -> int:
    """Zero eigenvalues (below 1e-10 of the largest) of an unsupported ``nx × ny`` patch's
    stiffness at rest, minus the three rigid-body modes."""
    mesh = rectangle(1.0, 0.5, nx, ny)
    body = Body(mesh, "block", element, SmallStrainElastic(1.0, 0.3))
    _, K, _, _ = body.tangent(np.zeros((mesh.n_points, 2)), None, 0.0, body.initial_state())
    eig = np.linalg.eigvalsh(K.toarray())
    return int(np.sum(np.abs(eig) < 1e-10 * eig.max())) - 3


def hourglass_modes_without_control() -> Record:
    modes = zero_energy_modes(Quad4R(hourglass=None))
    return Record("quad4r_hourglass_modes_without_control", modes, 3, 0.0, error=abs(modes - 3),
                  note="4 × 4 Quad4R patch of squares, no control: zero-energy modes besides the "
                       "3 rigid ones; theory 3 on a regular grid: the x and y checkerboards "
                       "u = ±(1, 0), ±(0, 1) node by node, and the checkerboard times the position "
                       "u = ±(x − x_c) (each element sees h ∘ x, and b · (h ∘ x) = 0 on rectangles)")


def hourglass_modes_with_control() -> Record:
    modes = zero_energy_modes(Quad4R(hourglass="stiffness"))
    return Record("quad4r_hourglass_modes_with_control", modes, 0, 0.0, error=abs(modes),
                  note="4 × 4 Quad4R patch with stiffness control 0.05: no spurious modes")


def hourglass_energy_fraction() -> Record:
    """Cantilever 1 × 0.2 of 20 × 4 Quad4R, tip point load on one corner node:
    hourglass energy ½ κ q·q over the strain energy ½ f·u (linear regime)."""
    mesh = rectangle(1.0, 0.2, 20, 4)
    body = Body(mesh, "block", Quad4R(hourglass="stiffness"), SmallStrainElastic(1.0, 0.3))
    left = mesh.node_sets["left"]
    tip = int(np.intersect1d(mesh.node_sets["right"], mesh.node_sets["top"])[0])
    f = np.zeros((mesh.n_points, 2))
    f[tip, 1] = -1e-6
    u, _ = solve_body(body, (2 * left[:, None] + np.arange(2)).ravel(), np.zeros(2 * left.size),
                      f.ravel())
    _, state = body.internal_force(u, None, 0.0, body.initial_state())
    fraction = state.hourglass_energy / (0.5 * float(f.ravel() @ u.ravel()))
    return Record("quad4r_hourglass_energy_fraction", fraction, 0.0, 0.01, error=fraction,
                  note="tip point load on a 20 × 4 Quad4R cantilever (stiffness control 0.05): "
                       "hourglass / strain energy, must stay below 1 % (10 × 2 gives 2 %: the "
                       "point load excites the modes, finer meshes share it out)")


PROBLEMS = [lame_rate_l2_tri3, lame_rate_h1_tri3, lame_rate_l2_quad4, lame_rate_h1_quad4,
            lame_rate_l2_tri6, lame_rate_h1_tri6, lame_rate_l2_quad9, lame_rate_h1_quad9,
            locking_quad4, no_locking_quad4r, hourglass_modes_without_control,
            hourglass_modes_with_control, hourglass_energy_fraction]
