# # Tutorial 2 — Finite elements: shape functions, patch test, locking, hourglassing, convergence
#
# **What you will learn.** How an element interpolates displacements with shape functions; the
# *patch test*, which every element must pass to converge at all; why fully integrated
# four-node quadrilaterals *lock* when the material is nearly incompressible (the muscle!), how
# one-point integration (`Quad4R`) cures it, and the *hourglass* modes that this cure lets in;
# and finally the convergence rates of linear and quadratic elements against an exact solution.
#
# **What you should know already.** Tutorial 1 (materials at a point); the weak form of static
# equilibrium, $\int_\Omega P : \nabla_X \delta u \, dV = \int f \cdot \delta u$; Gauss
# quadrature in one dimension. Everything here is static and, except the patch test, linear:
# the discretisation is studied on its own, with the small-strain elastic law
# $\sigma = \lambda\,\mathrm{tr}\,\varepsilon\, I + 2\mu\,\varepsilon$.

# +
import os

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection

from seatfem.elements import Quad4, Quad4R, Quad9, Tri3, Tri6
from seatfem.mesh import rectangle
from seatfem.model import Body
from seatfem.verification import element_convergence as ec
from seatfem.verification import elements as ev
from seatfem.verification.elements import solve_body

QUICK = os.environ.get("SEATFEM_QUICK") == "1"


def draw_mesh(ax, points, cells, **style):
    """Outline the corner polygons of ``cells (n, ≥3)`` at ``points (n_points, 2)``."""
    corners = cells[:, :4] if cells.shape[1] in (4, 8, 9) else cells[:, :3]
    ax.add_collection(PolyCollection(points[corners], facecolor="none", **style))
    ax.autoscale()
    ax.set_aspect("equal")
# -

# ## 1. Shape functions
#
# An element maps a reference cell (the square $[-1, 1]^2$ or the unit triangle) to its place
# in the mesh. Inside it the displacement is $u(\xi) = \sum_a N_a(\xi)\, u_a$. Two properties
# make this work: $N_a$ is 1 at its own node and 0 at the others (the nodal values *are* the
# unknowns), and $\sum_a N_a = 1$ everywhere (a rigid translation is reproduced exactly).
# For `Quad4`, $N_a = \tfrac14(1 + \xi_a\xi)(1 + \eta_a\eta)$; `Quad9` multiplies 1D quadratic
# Lagrange polynomials.

# +
grid = np.linspace(-1, 1, 41)
xi = np.array([(a, b) for b in grid for a in grid])
fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
for ax, element, node, title in ((axes[0], Quad4(), 0, "Quad4, corner node"),
                                 (axes[1], Quad9(), 0, "Quad9, corner node"),
                                 (axes[2], Quad9(), 8, "Quad9, centre node")):
    N = element.shape_functions(xi)[:, node].reshape(41, 41)
    image = ax.contourf(grid, grid, N, levels=np.linspace(-0.15, 1.0, 24), cmap="viridis")
    ax.set(title=title, xlabel="ξ", ylabel="η", aspect="equal")
fig.colorbar(image, ax=axes, shrink=0.8, label="N_a")
plt.show()

for element in (Tri3(), Quad4(), Tri6(), Quad9()):
    N = element.shape_functions(np.random.default_rng(0).uniform(0.0, 0.5, (50, 2)))  # inside every cell
    print(f"{type(element).__name__:6s}: {element.n_nodes} nodes, "
          f"{len(element.quadrature_weights)} quadrature points, "
          f"max |Σ N_a − 1| = {np.abs(N.sum(axis=1) - 1).max():.1e}")
# -

# Quadratic shape functions go negative between nodes (the dark bands). That is allowed, but
# it makes them awkward for explicit dynamics, which needs a lumped (diagonal) mass: the
# row-sum lumping $m_a = \int \rho N_a\,dV$ of a six-node triangle gives its corner nodes
# *zero* mass. The seat model therefore uses the linear `Tri3` and `Quad4R`.
#
# ## 2. The patch test
#
# Impose on the boundary of an arbitrary (distorted) patch of elements the displacements of a
# *homogeneous* deformation $x = F_0 X$. If the element can represent that state, the solution
# inside must be exactly $F_0$ at every quadrature point — to round-off, even with large strain
# and a nonlinear material. An element that fails the patch test does not converge.
# `seatfem.verification.elements` runs it with $F_0 = [[1.3, 0.2], [-0.1, 0.8]]$ on a
# distorted 4 × 4 patch of each element type.

# +
mesh, _ = ev.distorted_square("quad4")
fig, ax = plt.subplots(figsize=(4, 4))
draw_mesh(ax, mesh.points, mesh.blocks[0].cells, edgecolor="0.5")
F0 = np.array([[1.3, 0.2], [-0.1, 0.8]])
draw_mesh(ax, mesh.points @ F0.T, mesh.blocks[0].cells, edgecolor="C3")
ax.set_title("distorted patch (grey) and x = F0 X (red)")
plt.show()

patch_records = [ev.patch_test_tri3(), ev.patch_test_quad4(), ev.patch_test_quad4r(),
                 ev.patch_test_tri6(), ev.patch_test_quad9()]
for record in patch_records:
    print(f"{record.name:20s} max |P − P(F0)|/|P(F0)| = {record.computed:.1e}  passed: {record.passed}")
# -

# ## 3. Volumetric locking
#
# A thick cylinder (inner radius 1, outer 2) under internal pressure has the exact Lamé
# solution. As $\nu \to 0.5$ the material resists any change of volume. A bilinear
# quadrilateral with 2 × 2 Gauss points has to keep the volume at four points per element, which
# a bilinear field cannot do while it bends: the mesh becomes far too stiff (*locks*). One-point
# integration (`Quad4R`) asks for incompressibility only once per element and does not lock.
# We plot the computed inner displacement over the exact one, on a 4 × 8 quarter-cylinder mesh.

# +
nus = (0.3, 0.45, 0.49, 0.499, 0.4999) if QUICK else (0.3, 0.4, 0.45, 0.49, 0.495, 0.499, 0.4999, 0.49999)
ratios = {name: [ec.pressurised_cylinder(make(), nu=nu) for nu in nus]
          for name, make in (("Quad4 (2 × 2 Gauss)", Quad4), ("Quad4R (1 point)", Quad4R))}
for name, values in ratios.items():
    plt.semilogx([1 / (1 - 2 * nu) for nu in nus], values, "o-", label=name)
plt.xlabel("1/(1 − 2ν)   (∝ K/μ)"); plt.ylabel("u_r(a) computed / exact")
plt.ylim(0, 1.1); plt.grid(alpha=0.3); plt.legend()
plt.title("pressurised cylinder: locking as ν → 0.5")
plt.show()
for nu, locked, free in zip(nus, *ratios.values()):
    print(f"ν = {nu:<8} Quad4 {locked:.4f}   Quad4R {free:.4f}")
# -

# The muscle has $\nu_0 \approx 0.45$, $K_0/\mu_0 \approx 10$: on the edge of the locking range,
# which is one reason the seat model uses one-point quadrilaterals (or triangles, which lock even
# worse but are used only where the mesher needs them).
#
# ## 4. Hourglassing: the price of one-point integration
#
# With one quadrature point a quadrilateral cannot "see" the bilinear mode
# $u \propto \xi\eta$: the strain at the centre is zero, so the mode costs no energy. Across a
# mesh these modes join into *hourglass* patterns. The eigenvalues of the stiffness of a free
# 4 × 4 patch tell: besides the three rigid-body modes (two translations, one rotation) there
# are three more zero-energy modes without control.

# +
def zero_modes(element, nx=4, ny=4):
    """The patch, and the zero-energy modes of its stiffness that are not rigid-body motions."""
    mesh = rectangle(1.0, 0.5, nx, ny)
    body = Body(mesh, "block", element, ec.SmallStrainElastic(1.0, 0.3))
    _, K, _, _ = body.tangent(np.zeros((mesh.n_points, 2)), None, 0.0, body.initial_state())
    eigenvalues, vectors = np.linalg.eigh(K.toarray())
    null = vectors[:, np.abs(eigenvalues) < 1e-10 * eigenvalues.max()]
    x, y = mesh.points.T - mesh.points.mean(axis=0)[:, None]
    rigid = np.stack([np.ravel([np.ones_like(x), 0 * x], "F"), np.ravel([0 * x, np.ones_like(x)], "F"),
                      np.ravel([-y, x], "F")], axis=1)
    spurious = null - rigid @ np.linalg.lstsq(rigid, null, rcond=None)[0]
    u, s, _ = np.linalg.svd(spurious, full_matrices=False)
    return mesh, u[:, s > 1e-6]        # the null vectors have unit length: a real mode has s ≈ 1


mesh, modes = zero_modes(Quad4R(hourglass=None))
_, controlled = zero_modes(Quad4R(hourglass="stiffness"))
print(f"spurious zero-energy modes: without control {modes.shape[1]}, with stiffness control "
      f"{controlled.shape[1]}")
fig, axes = plt.subplots(1, modes.shape[1], figsize=(4 * modes.shape[1], 2.6))
for ax, mode in zip(np.atleast_1d(axes), modes.T):
    draw_mesh(ax, mesh.points, mesh.blocks[0].cells, edgecolor="0.7")
    draw_mesh(ax, mesh.points + 0.08 * mode.reshape(-1, 2) / np.abs(mode).max(),
              mesh.blocks[0].cells, edgecolor="C3")
    ax.set_axis_off()
fig.suptitle("Quad4R without hourglass control: modes that cost no energy")
plt.show()
# -

# The shown modes are mixtures of the x and y checkerboards and the checkerboard times the
# position. Hourglass *control* adds a small stiffness (or, `hourglass="viscous"`, a damping)
# that acts only on these modes. Its stiffness must be small enough not to stiffen the real
# deformation: on a cantilever with a point load at a corner (the load that excites hourglassing
# most) the control stores well under 1 % of the strain energy.

record = ec.hourglass_energy_fraction()
print(f"hourglass / strain energy = {record.computed:.4f} (limit {record.tolerance})  passed: {record.passed}")

# ## 5. Convergence rates
#
# On the same cylinder (now $\nu = 0.3$) the exact displacement $u = (A + B/r^2)\,x$ is imposed
# on the whole boundary and the error is measured inside, on meshes of $n \times n$ cells. For
# elements of polynomial degree $p$ the theory (for smooth solutions) is
#
# $$\frac{\|u_h - u\|_{L^2}}{\|u\|_{L^2}} = O(h^{p+1}), \qquad
#   \frac{|u_h - u|_{H^1}}{|u|_{H^1}} = O(h^{p}).$$

# +
cases = {"Tri3": (Tri3, "tri3", (4, 8, 16)), "Quad4": (Quad4, "quad4", (4, 8, 16)),
         "Tri6": (Tri6, "tri6", (2, 4, 8)), "Quad9": (Quad9, "quad9", (2, 4, 8))}
if not QUICK:
    cases = {name: (cls, cell, sizes + (2 * sizes[-1],)) for name, (cls, cell, sizes) in cases.items()}

fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharex=True)
rates = {}
for name, (cls, cell, sizes) in cases.items():
    errors = []
    for n in sizes:
        mesh = ec.quarter_annulus(cell, n, n)
        body = Body(mesh, "block", cls(), ec.SmallStrainElastic(1.0, 0.3))
        edge = np.unique(np.concatenate([mesh.node_sets[s] for s in ("left", "right", "bottom", "top")]))
        u_edge, _ = ec.lame_displacement(mesh.points[edge])
        u, _ = solve_body(body, (2 * edge[:, None] + np.arange(2)).ravel(), u_edge.ravel())
        errors.append(ec.relative_errors(body, u))
    errors, h = np.array(errors), 1.0 / np.array(sizes)
    rates[name] = [np.polyfit(np.log(h), np.log(errors[:, k]), 1)[0] for k in (0, 1)]
    for ax, k in zip(axes, (0, 1)):
        ax.loglog(h, errors[:, k], "o-", label=f"{name}: slope {rates[name][k]:.2f}")
for ax, norm in zip(axes, ("L2", "H1 seminorm")):
    ax.set(xlabel="h = 1/n", ylabel=f"relative {norm} error", title=norm)
    ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=8)
plt.tight_layout()
plt.show()
# -

# Linear elements converge at $h^2$ in displacement and $h$ in strain, quadratic ones a power
# faster: halving the mesh size of a Quad9 mesh cuts the displacement error eight-fold. Per
# degree of freedom the quadratic elements win here, because the solution is smooth; in contact
# problems (tutorial 5) the solution is not, and linear elements with local refinement are the
# usual choice.
#
# **The checked numbers.** Each fitted rate must lie within ±0.1 of theory (the verification
# records compute them on the quick meshes, the plot above on the same or finer ones), and every
# element must pass the patch test.

records = [ec.lame_rate_l2_tri3(), ec.lame_rate_h1_tri3(), ec.lame_rate_l2_quad4(),
           ec.lame_rate_h1_quad4(), ec.lame_rate_l2_tri6(), ec.lame_rate_h1_tri6(),
           ec.lame_rate_l2_quad9(), ec.lame_rate_h1_quad9(), ec.locking_quad4(),
           ec.no_locking_quad4r(), *patch_records]
for r in records:
    print(f"{r.name:40s} computed {r.computed:9.4g}  reference {r.reference:6.3g}  passed {r.passed}")
for name, (l2, h1) in rates.items():
    p = 2 if name in ("Tri6", "Quad9") else 1
    assert abs(l2 - (p + 1)) < 0.1 and abs(h1 - p) < 0.1, (name, l2, h1)
assert all(r.passed for r in records)
