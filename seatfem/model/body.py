"""A deformable body: one mesh block, one element type, one material (total Lagrangian).

Arrays over ALL mesh points (``u``, ``v``: ``(n_points, 2)``) go in and out, so bodies that share
a mesh simply add. Per element ``e`` and quadrature point ``q`` (see :mod:`.kinematics`)

    F = I + Σ_a u_a ⊗ ∇₀N_a                               (n_el, n_qp, 3, 3), F_zz = 1
    f_int,a = Σ_q P ∇₀N_a dV                               first Piola–Kirchhoff P
    K_(ai)(bk) = Σ_q ∇₀N_aJ A_iJkL ∇₀N_bL dV,  A = ∂P/∂F   (material + geometric stiffness)

plus, for ``Quad4R``, the hourglass forces of :mod:`.hourglass`, and, when the body moves, the
bulk viscosity of :mod:`.bulk_viscosity` (its kernels in :mod:`.bulk_viscosity_kernels`). Nodal
sums go through a precomputed :class:`Scatter`; the force path keeps its arrays component-major,
element index last (see :mod:`.element_kernels`), while the tangent is one batched product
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
from seatfem.model.bulk_viscosity_kernels import (add_pressure_stress, damping_matrices,
                                                  volumetric_rate)
from seatfem.model.hourglass import HourglassControl
from seatfem.model.element_kernels import (component_major, corner_areas, element_major,
                                           force_path_dtype, gather, gather_index, nodal_forces,
                                           nodal_gradient, plane_strain_identity,
                                           weighted_stress)
from seatfem.model.kinematics import (check_orientation, gradient_operator, hrz_mass, inv2,
                                      reference_geometry)
from seatfem.model.scatter import Scatter
from seatfem.model.time_step import (eigenvalue_time_steps, element_lengths, quad_time_steps,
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
        self._areas = self.volumes.sum(axis=1) / self.thickness          # reference A_e (n_el,)
        # component-major copies for the hot path (see element_kernels)
        self._gather_index = gather_index(np.ascontiguousarray(self.cells.T))  # (2, n_en, n_el)
        self._gradients_t, self._volumes_t, self._reference_t = (
            component_major(a).astype(self.dtype, copy=False)           # (2, n_qp, n_en, n_el),
            for a in (self.gradients, self.volumes, self.reference))     # (n_qp, n_el), (2, n_en, n_el)
        self._operator = None                                             # B, built on first use
        # work arrays of the force path, reused from call to call (they never leave the body)
        n_qp, n_en = self.volumes.shape[1], self.cells.shape[1]
        self._grad_buffer, self._rate_buffer, self._stress_buffer = (      # F then Ḟ, Ḟ, dV P
            np.empty((2, 2, n_qp, self.n_elements), dtype=self.dtype) for _ in range(3))
        self._F_buffer = plane_strain_identity(n_qp, self.n_elements, self.dtype)  # element-major F
        self._force_buffer = np.empty((2, n_en, self.n_elements), dtype=self.dtype)  # element forces
        self._zero_rate = np.zeros(len(self.cells), dtype=self.dtype)
        self._bv_coefficients = (None, None)      # (c_d, L_e, their pressure coefficients)
        self.scatter = Scatter(self.cells, self.n_points, self.dtype)
        self.density = float(material.density)
        self.element_mass = hrz_mass(element, self.reference, self.density, self.thickness,
                                     self.part)                           # (n_el, n_en)
        self.hourglass = self._hourglass() if isinstance(element, Quad4R) else None

    @property
    def n_elements(self) -> int:
        return len(self.cells)

    def _hourglass(self) -> HourglassControl:
        b = self.gradients[:, 0]                                          # (n_el, 4, 2)
        m = self.material
        wave_speed = np.sqrt((m.bulk_modulus + 4.0 * m.shear_modulus / 3.0) / self.density)
        return HourglassControl(self.element.hourglass_vectors(self.reference, b),
                                b, self.volumes[:, 0], self.element.hourglass,
                                self.element.coefficient, m.shear_modulus, self.density,
                                wave_speed, self.dtype)

    # ----------------------------------------------------------------------------- kinematics
    def _kinematics(self, u: np.ndarray):
        """``u_t (2, n_en, n_el)``, ``F (n_el, n_qp, 3, 3)``, its in-plane block component-major
        ``F2 (2, 2, n_qp, n_el)`` (a work array of the body: do not keep it) and ``J (n_qp,
        n_el)``; NumericalFailure if an element is inverted."""
        u_t = gather(u, self._gather_index, self.dtype)
        F2 = nodal_gradient(self._gradients_t, u_t, out=self._grad_buffer)
        F2[0, 0] += 1.0
        F2[1, 1] += 1.0
        J = F2[0, 0] * F2[1, 1] - F2[0, 1] * F2[1, 0]
        if self.element.cell_type != "quad4":
            check_orientation(J.T, self.first_element, self.part)
        else:       # a quad's det J is linear in ξ and η: positive corners make it positive inside
            corner = corner_areas(self._reference_t + u_t)
            if not corner.min() > 0.0:                  # (NaN too) name what failed
                check_orientation(J.T, self.first_element, self.part)
                check_orientation(corner.T, self.first_element, self.part, "corner area")
        return u_t, element_major(F2, out=self._F_buffer), F2, J

    def _moving(self, v_t: np.ndarray | None) -> bool:
        """Whether the bulk viscosity acts: it is on and some node of the body moves (a moving
        body's first value is almost always nonzero, which answers without a pass over v)."""
        if self.bulk_viscosity is None or v_t is None:
            return False
        return bool(v_t.flat[0]) or bool(v_t.any())

    def _wave_speed(self, u_t, F, mat_state, state: BodyState, modulus=None
                    ) -> tuple[np.ndarray, np.ndarray, int]:
        """``c_d (n_qp, n_el)`` and ``L_e (n_el,)`` for the bulk viscosity and their age: the
        state's, or freshly evaluated every ``wave_speed_interval`` calls (from ``modulus (n_el,
        n_qp)``, the material's dilatational modulus at F, when the caller has it)."""
        if not self.bulk_viscosity.scales_due(state.wave_speed, state.wave_speed_age):
            return state.wave_speed, state.element_length, state.wave_speed_age + 1
        if modulus is None:
            modulus = self.material.dilatational_modulus(F, mat_state)
        lengths = element_lengths(self.element.time_step_formula, self._reference_t + u_t,
                                  self._areas)
        return np.sqrt(modulus.T / self.density), lengths, 0

    def _bulk_viscous(self, stress_volume, u_t, v_t, F, F2, J, mat_state, state, with_damping,
                      modulus=None):
        """Add the bulk-viscous ``dV · P = dV · p cof F`` into ``stress_volume (2, 2, n_qp,
        n_el)``; return the element-mean rate ``(n_el,)``, the power (W), with_damping the
        element damping matrices, and the wave speed and length with their age (formulas in
        :mod:`.bulk_viscosity_kernels`)."""
        Fd = nodal_gradient(self._gradients_t, v_t, out=self._rate_buffer)   # Ḟ (2, 2, q, e)
        rate = volumetric_rate(Fd, F2, J)                                  # (n_qp, n_el)
        wave, length, age = self._wave_speed(u_t, F, mat_state, state, modulus)
        bv = self.bulk_viscosity
        if self._bv_coefficients[0] is not wave or self._bv_coefficients[1] is not length:
            self._bv_coefficients = (wave, length) + bv.coefficients(self.density, wave, length)
        pdV = bv.pressure_from(rate, *self._bv_coefficients[2:])
        pdV *= self._volumes_t
        add_pressure_stress(stress_volume, pdV, F2)
        power = float(np.einsum("qe,qe,qe->", pdV, rate, J))   # no BLAS call on the hot path
        C = None
        if with_damping:
            slope = bv.pressure_slope(rate, self.density, wave, length) * (J * self._volumes_t)
            C = damping_matrices(self.gradients, F2, J, slope.T)
        if rate.shape[0] == 1:                                           # one point: itself
            mean_rate = rate[0]
        else:
            mean_rate = np.add.reduce(rate, axis=0)                      # mean over the points
            mean_rate /= rate.shape[0]
        return mean_rate, power, C, (wave, length, age)

    def _forces(self, u_t, v_t, F, F2, J, P, mat_state, state, with_damping=False,
                moving=False, modulus=None):
        """Component-major element forces ``(2, n_en, n_el)`` (a work array of the body),
        optional damping matrices ``(n_el, 2 n_en, 2 n_en)`` and the trial state; ``moving``
        is :meth:`_moving`, ``modulus`` as in :meth:`_wave_speed`."""
        stress_volume = weighted_stress(P, self._volumes_t, out=self._stress_buffer)  # (2, 2, q, e)
        rate, power_bv, C = self._zero_rate, 0.0, None
        scales = state.wave_speed, state.element_length, state.wave_speed_age
        if moving:
            rate, power_bv, C, scales = self._bulk_viscous(
                stress_volume, u_t, v_t, F, F2, J, mat_state, state, with_damping, modulus)
        fe = nodal_forces(stress_volume, self._gradients_t, out=self._force_buffer)
        energy_hg = power_hg = 0.0
        if self.hourglass is not None and self.hourglass.active:
            _, energy_hg, power_hg = self.hourglass.force(u_t, v_t, add_to=fe)
            if with_damping and self.hourglass.form == "viscous":
                C = self.hourglass.matrix() if C is None else C + self.hourglass.matrix()
        trial = BodyState(mat_state, rate, energy_hg, power_hg, power_bv, *scales)
        return fe, C, trial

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
        u_t, F, F2, J = self._kinematics(u)
        v_t = None if v is None else gather(v, self._gather_index, self.dtype)
        moving, modulus = self._moving(v_t), None
        if moving and self.bulk_viscosity.scales_due(state.wave_speed, state.wave_speed_age):
            P, mat_state, modulus = self.material.stress_and_modulus(F, state.material, dt)
        else:
            P, mat_state = self.material.first_piola_kirchhoff(F, state.material, dt)
        fe, _, trial = self._forces(u_t, v_t, F, F2, J, P, mat_state, state, moving=moving,
                                    modulus=modulus)
        return self.scatter.vector(fe), trial

    def tangent(self, u: np.ndarray, v: np.ndarray | None, dt: float, state: BodyState):
        """``(f_int (n_points, 2), K, C or None, trial_state)``; ``K = ∂f/∂u`` and ``C = ∂f/∂v``
        are CSR ``(2 n_points, 2 n_points)``.

        ``K`` is exact at rest; with motion it leaves out the dependence of the bulk-viscous
        pressure on ``u`` (its velocity dependence is ``C``). Needs ``dtype`` float64.
        """
        if self.dtype != np.float64:
            raise InputError(f"dtype = {self.dtype.name} is not allowed for a tangent (body "
                             f"{self.part!r}): must be float64; float32 is for explicit runs only")
        u_t, F, F2, J = self._kinematics(u)
        v_t = None if v is None else gather(v, self._gather_index, self.dtype)
        P, A, mat_state = self.material.stress_and_tangent(F, state.material, dt)
        fe, Ce, trial = self._forces(u_t, v_t, F, F2, J, P, mat_state, state, with_damping=True,
                                     moving=self._moving(v_t))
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
        u_t, F, _, J = self._kinematics(u)
        J = J.T
        modulus = self.material.dilatational_modulus(F, state.material).max(axis=1)
        wave = np.sqrt(modulus / self.density)
        x_t = self._reference_t + u_t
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
        return self._kinematics(u)[1].copy()        # the body's work array is reused next call

    def cauchy_stress(self, u: np.ndarray, state: BodyState) -> np.ndarray:
        """Cauchy stress ``(n_el, n_qp, 3, 3)`` in Pa at the quadrature points."""
        _, F, _, _ = self._kinematics(u)
        return self.material.cauchy_stress(F, state.material)

    def von_mises(self, u: np.ndarray, state: BodyState) -> np.ndarray:
        """von Mises stress ``(n_el,)`` in Pa of the volume-averaged element stress,
        ``√(½[(σ₁₁−σ₂₂)² + (σ₂₂−σ₃₃)² + (σ₃₃−σ₁₁)²] + 3(σ₁₂² + σ₂₃² + σ₃₁²))``."""
        w = self.volumes / self.volumes.sum(axis=1, keepdims=True)
        s = np.einsum("eq,eqij->eij", w, self.cauchy_stress(u, state))
        d = s - np.trace(s, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3.0
        return np.sqrt(1.5 * np.einsum("eij,eij->e", d, d))

