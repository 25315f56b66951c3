"""A deformable body: one mesh block, one element type, one material (total Lagrangian).

Arrays over ALL mesh points (``u``, ``v``: ``(n_points, 2)``) go in and out, so bodies that share
a mesh simply add. Per element ``e`` and quadrature point ``q`` (see :mod:`.kinematics`)

    F = I + Σ_a u_a ⊗ ∇₀N_a                               (n_el, n_qp, 3, 3), F_zz = 1
    f_int,a = Σ_q P ∇₀N_a dV                               first Piola–Kirchhoff P
    K_(ai)(bk) = Σ_q ∇₀N_aJ A_iJkL ∇₀N_bL dV,  A = ∂P/∂F   (material + geometric stiffness)

plus, for ``Quad4R``, the hourglass forces of :mod:`.hourglass`, and, when the body moves, the
bulk viscosity of :mod:`.bulk_viscosity` (its kernels in :mod:`.bulk_viscosity_kernels`). The
force path is the body's :class:`~seatfem.model.force_path.ForcePath` (of one section; a model
joins those of bodies that can share one), which keeps its arrays component-major, element
index last (see :mod:`.element_kernels`), and sums nodal forces through a precomputed
:class:`~seatfem.model.scatter.Scatter`; the tangent is one batched product
``K_e = Σ_q dV Bᵀ A B``.
The lumped mass is HRZ (diagonal of the consistent mass, scaled per element to its mass
``ρ A_e t``), so it sums to ``ρ · A · thickness`` and stays positive for quadratic elements.

**Precision.** ``dtype=np.float32`` runs the force path — gather, F, material, bulk viscosity,
hourglass, element forces — in single precision, as explicit codes offer for large models: half
the memory traffic of each array operation, and numpy's vectorised single-precision exp and
log. Nodal forces come back as float64, and the integrator's u, v, a and energies stay float64.
On the explicit throughput model an increment took 0.6–0.8× as long at 10k elements and
0.5–0.65× at 50k (``bench/precision_check.py``); the presets' stresses agree with float64 to
5e-6 at every point, a vibration cycle's contact-force amplitude to 1e-5–2e-4
(:mod:`seatfem.verification.precision`). The tangent (implicit integrators) needs float64.
"""

from __future__ import annotations

import numpy as np

from seatfem.elements import Element, Quad4R
from seatfem.errors import InputError, check_range
from seatfem.materials.blocks import state_as
from seatfem.model.body_state import BodyState
from seatfem.model.bulk_viscosity import BulkViscosity
from seatfem.model.force_path import ForcePath, Section
from seatfem.model.hourglass import HourglassControl
from seatfem.model.element_kernels import force_path_dtype
from seatfem.model.kinematics import gradient_operator, hrz_mass, inv2, reference_geometry
from seatfem.model.time_step import (eigenvalue_time_steps, quad_time_steps,
                                     triangle_time_steps, viscous_reduction)

class Body:
    """Mesh block + element + material → internal force, tangent, mass, stable step.

    Parameters
    ----------
    mesh : seatfem.mesh.Mesh
    part : str
        Which block of ``mesh``.
    element : seatfem.elements.Element
        Must fit the block's cell type.
    material : seatfem.materials.Material
    thickness : float
        Out-of-plane depth in m (> 0).
    bulk_viscosity : BulkViscosity or None
        Default ``BulkViscosity()`` (b₁ = 0.06, b₂ = 1.2, wave speed and element length
        re-evaluated every 10 calls and kept in the state in between); None switches it off.
        It only acts when the velocity is nonzero, so static solutions are unaffected.
    dtype : numpy.float64 (default) or numpy.float32
        Floating-point type of the force path (see "Precision" in the module docstring);
        float32 is for explicit runs only: :meth:`tangent` refuses it.
    """

    def __init__(self, mesh, part: str, element: Element, material, thickness: float = 1.0,
                 bulk_viscosity: BulkViscosity | None = BulkViscosity(), *, dtype=np.float64):
        block = mesh.block(part)
        element.check_cells(block.cell_type, block.cells)
        self.part, self.element, self.material = part, element, material
        self.thickness = check_range("thickness", thickness, 0.0, low_open=True)
        self.bulk_viscosity = bulk_viscosity
        self.dtype = force_path_dtype(dtype)
        self.cells = np.asarray(block.cells, dtype=np.int64)
        self.n_points = mesh.n_points
        self.nodes = np.unique(self.cells)
        self.first_element = 0
        for other in mesh.blocks:
            if other is block:
                break
            self.first_element += len(other.cells)
        self.reference = mesh.points[self.cells]                          # (n_el, n_en, 2)
        rule = element.quadrature_points, element.quadrature_weights
        geometry = reference_geometry(self.reference, element.shape_gradients(rule[0]), rule[1],
                                      self.thickness, first_element=self.first_element, part=part)
        self.gradients, self.volumes = geometry.gradients, geometry.volumes
        self.density = float(material.density)
        self.element_mass = hrz_mass(element, self.reference, self.density, self.thickness,
                                     self.part)                           # (n_el, n_en)
        self.hourglass = self._hourglass() if isinstance(element, Quad4R) else None
        self._operator = None                                             # B, built on first use
        #: the explicit force path (F, stress, bulk viscosity, hourglass, nodal sum)
        self.force_path = ForcePath(
            element, (Section(material, slice(0, self.n_elements), part, self.first_element,
                              self.density),),
            self.cells, self.reference, self.gradients, self.volumes,
            self.volumes.sum(axis=1) / self.thickness, self.hourglass, bulk_viscosity,
            self.n_points, self.dtype)
        self.scatter = self.force_path.scatter

    @property
    def n_elements(self) -> int:
        return len(self.cells)

    def _hourglass(self) -> HourglassControl:
        b = self.gradients[:, 0]                                          # (n_el, 4, 2)
        m = self.material
        wave_speed = np.sqrt((m.bulk_modulus + 4.0 * m.shear_modulus / 3.0) / self.density)
        return HourglassControl.for_material(
            self.element.hourglass_vectors(self.reference, b), b, self.volumes[:, 0],
            self.element.hourglass, self.element.coefficient, m.shear_modulus, self.density,
            wave_speed, self.dtype)

    # ----------------------------------------------------------------------------- interface
    def initial_state(self) -> BodyState:
        shape = self.volumes.shape
        return BodyState(state_as(self.material.initial_state(shape), self.dtype),
                         np.zeros(self.n_elements, dtype=self.dtype))

    def internal_force(self, u: np.ndarray, v: np.ndarray | None, dt: float, state: BodyState
                       ) -> tuple[np.ndarray, BodyState]:
        """``f_int (n_points, 2)`` in N and the trial state; ``u``, ``v`` are ``(n_points, 2)``.

        A call that refreshes the bulk viscosity's wave speeds asks the material for the stress
        and the dilatational modulus together (:meth:`~seatfem.materials.Material.stress_and_modulus`:
        one kinematics and one principal response for both)."""
        f, (trial,) = self.force_path.internal_force(u, v, dt, (state,))
        return f, trial

    def tangent(self, u: np.ndarray, v: np.ndarray | None, dt: float, state: BodyState):
        """``(f_int (n_points, 2), K, C or None, trial_state)``; ``K = ∂f/∂u`` and ``C = ∂f/∂v``
        are CSR ``(2 n_points, 2 n_points)``.

        ``K`` is exact at rest; with motion it leaves out the dependence of the bulk-viscous
        pressure on ``u`` (its velocity dependence is ``C``). Needs ``dtype`` float64.
        """
        if self.dtype != np.float64:
            raise InputError(f"dtype = {self.dtype.name} is not allowed for a tangent (body "
                             f"{self.part!r}): must be float64; float32 is for explicit runs only")
        path = self.force_path
        u_t, F, F2, J = path.kinematics(u)
        v_t = path.gather(v)
        P, A, mat_state = self.material.stress_and_tangent(F, state.material, dt)
        fe, Ce, (trial,) = path.forces(u_t, v_t, F, F2, J, (P,), (mat_state,), (state,),
                                       with_damping=True, moving=path.moving(v_t))
        if self._operator is None:            # B and Bᵀ with (q, m) merged: (n_el, 4 n_qp, 2 n_en)
            B = gradient_operator(self.gradients)
            self._operator = (B, np.ascontiguousarray(np.swapaxes(
                B.reshape(self.n_elements, -1, B.shape[-1]), 1, 2)))
        B, Bt = self._operator
        A4 = A[..., :2, :2, :2, :2].reshape(A.shape[:-4] + (4, 4)) * self.volumes[..., None, None]
        Ke = Bt @ (A4 @ B).reshape(Bt.shape[0], -1, Bt.shape[1])            # Σ_q dV Bᵀ A B
        if self.hourglass is not None and self.hourglass.form == "stiffness":
            Ke = Ke + self.hourglass.matrix()
        C = None if Ce is None else self.scatter.matrix(Ce)
        return self.scatter.vector(fe), self.scatter.matrix(Ke), C, trial

    def lumped_mass(self) -> np.ndarray:
        """Nodal masses ``(n_points,)`` in kg (zero off the body); sum = ρ · A · thickness."""
        return np.bincount(self.cells.ravel(), weights=self.element_mass.ravel(),
                           minlength=self.n_points)

    def gravity_force(self, g: tuple[float, float] = (0.0, -9.81)) -> np.ndarray:
        """Weight of the lumped masses, ``(n_points, 2)`` in N."""
        return self.lumped_mass()[:, None] * np.asarray(g, dtype=float)

    def element_time_steps(self, u: np.ndarray, state: BodyState) -> np.ndarray:
        """Stable central-difference step of each element ``(n_el,)`` in s (no safety factor),
        with the current dilatational speed and the bulk-viscosity reduction."""
        u_t, F, _, J = self.force_path.kinematics(u)
        J = J.T
        modulus = self.material.dilatational_modulus(F, state.material).max(axis=1)
        wave = np.sqrt(modulus / self.density)
        x_t = self.force_path.reference_t + u_t
        formula = self.element.time_step_formula
        if formula == "quad4":
            dt = quad_time_steps(x_t, wave)
        elif formula == "tri3":
            dt = triangle_time_steps(x_t, wave)
        else:
            Finv, _ = inv2(F[..., :2, :2])
            current = self.gradients @ Finv
            shear = np.minimum(self.material.shear_modulus, modulus / 2.0)
            dt = eigenvalue_time_steps(current, J * self.volumes, self.element_mass, modulus,
                                       shear)
        if self.bulk_viscosity is not None:
            xi = self.bulk_viscosity.damping_fraction(state.volumetric_rate, wave, dt * wave)
            dt = dt * viscous_reduction(xi)
        return dt

    def stable_time_step(self, u: np.ndarray, state: BodyState) -> float:
        """``min`` of :meth:`element_time_steps`, in s."""
        return float(self.element_time_steps(u, state).min())

    def deformation_gradient(self, u: np.ndarray) -> np.ndarray:
        """``F (n_el, n_qp, 3, 3)`` at the quadrature points (``F_zz = 1``)."""
        return self.force_path.kinematics(u)[1].copy()   # the path's work array is reused next call

    def cauchy_stress(self, u: np.ndarray, state: BodyState) -> np.ndarray:
        """Cauchy stress ``(n_el, n_qp, 3, 3)`` in Pa at the quadrature points."""
        _, F, _, _ = self.force_path.kinematics(u)
        return self.material.cauchy_stress(F, state.material)

    def von_mises(self, u: np.ndarray, state: BodyState) -> np.ndarray:
        """von Mises stress ``(n_el,)`` in Pa of the volume-averaged element stress,
        ``√(½[(σ₁₁−σ₂₂)² + (σ₂₂−σ₃₃)² + (σ₃₃−σ₁₁)²] + 3(σ₁₂² + σ₂₃² + σ₃₁²))``."""
        w = self.volumes / self.volumes.sum(axis=1, keepdims=True)
        s = np.einsum("eq,eqij->eij", w, self.cauchy_stress(u, state))
        d = s - np.trace(s, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3.0
        return np.sqrt(1.5 * np.einsum("eij,eij->e", d, d))

