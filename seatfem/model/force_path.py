"""The explicit force path of a block of one element type: F, material stress, bulk viscosity,
hourglass, element forces and their nodal sum, for one body or several at once.

Per element ``e`` and quadrature point ``q`` (kernels in :mod:`.element_kernels`):

    F = I + Σ_a u_a ⊗ ∇₀N_a,     f_int,a = Σ_q (P + P_bv) ∇₀N_a dV  (+ hourglass forces)

A :class:`ForcePath` holds the block's component-major arrays and work buffers, and a
:class:`Section` per material: the elements it covers and the body they belong to. A
:class:`~seatfem.model.Body` has a path of one section. Bodies with the same element, floating
point type and bulk viscosity can share one (:meth:`ForcePath.joined`, which the model does for
its explicit force calls): the gather, F, bulk viscosity, hourglass, element forces and nodal sum
then run once over all their elements, and only the material is called per section, on a view
of the joined F. Every value is elementwise, so each body's forces and state are the ones its
own path gives: bit for bit where the bodies share no node (a shared node sums its element
forces in one pass instead of two), and the energies to the rounding of their sums. When
joining pays, and when it does not: :mod:`.joined_bodies`.

Each section keeps its own :class:`~seatfem.model.body_state.BodyState`: the material's state,
and views of the path's per-element arrays (volumetric rate, wave speed, element length; the
bulk viscosity's scales are kept and refreshed by :mod:`.viscosity_scales`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from seatfem.model.body_state import BodyState
from seatfem.model.bulk_viscosity import BulkViscosity
from seatfem.model.bulk_viscosity_kernels import (add_pressure_stress, damping_matrices,
                                                  volumetric_rate)
from seatfem.model.corner_watch import CornerWatch, longest_edge
from seatfem.model.element_kernels import (component_major, corner_areas, element_major, gather,
                                           gather_index, nodal_forces, nodal_gradient,
                                           plane_strain_identity, polygon_edges, weighted_stress)
from seatfem.model.hourglass import HourglassControl
from seatfem.model.kinematics import check_orientation
from seatfem.model.scatter import Scatter
from seatfem.model.viscosity_scales import ViscosityScales


@dataclass(frozen=True)
class Section:
    """One material's share of a force path.

    Attributes
    ----------
    material : seatfem.materials.Material
    elements : slice of the path's elements that the material covers
    part : str, the mesh part (named in error messages)
    first_element : int, mesh index of the section's first element (for error messages)
    density : float, kg/m³
    """

    material: Any
    elements: slice
    part: str
    first_element: int
    density: float

    @property
    def n_elements(self) -> int:
        return self.elements.stop - self.elements.start


class ForcePath:
    """Internal forces of a block of cells of one element type, by sections of one material.

    Parameters
    ----------
    element : seatfem.elements.Element
    sections : sequence of Section, covering the elements in order
    cells : (n_el, n_en) int, global node ids
    reference : (n_el, n_en, 2) reference coordinates, m
    gradients : (n_el, n_qp, n_en, 2) reference shape-function gradients ``∂N_a/∂X_J``
    volumes : (n_el, n_qp) quadrature weights × det J × thickness, m³
    areas : (n_el,) reference element areas, m²
    hourglass : HourglassControl or None (one-point quads)
    bulk_viscosity : BulkViscosity or None
    n_points : int, number of mesh points
    dtype : floating-point type of the path (see "Precision" in :mod:`.body`)

    Attributes
    ----------
    corner_watch : CornerWatch, when a quadrilateral block's corners are checked in full
    """

    def __init__(self, element, sections: Sequence[Section], cells, reference, gradients,
                 volumes, areas, hourglass: HourglassControl | None,
                 bulk_viscosity: BulkViscosity | None, n_points: int, dtype):
        self.element, self.sections = element, tuple(sections)
        self.cells, self.reference, self.gradients = cells, reference, gradients
        self.volumes, self.areas, self.hourglass = volumes, areas, hourglass
        self.bulk_viscosity, self.n_points, self.dtype = bulk_viscosity, n_points, dtype
        self.n_elements = len(cells)
        self._gather_index = gather_index(np.ascontiguousarray(cells.T))   # (2, n_en, n_el)
        self._gradients_t, self._volumes_t, self.reference_t = (
            component_major(a).astype(dtype, copy=False)               # (2, n_qp, n_en, n_el),
            for a in (gradients, volumes, reference))                   # (n_qp, n_el), (2, n_en, n_el)
        self._parts = [s.elements for s in self.sections]             # for the hourglass sums
        # work arrays, reused from call to call (they never leave the path)
        n_qp, n_en = volumes.shape[1], cells.shape[1]
        self._grad_buffer, self._rate_buffer, self._stress_buffer = (      # F then Ḟ, Ḟ, dV P
            np.empty((2, 2, n_qp, self.n_elements), dtype=dtype) for _ in range(3))
        self._F_buffer = plane_strain_identity(n_qp, self.n_elements, dtype)  # element-major F
        self._force_buffer = np.empty((2, n_en, self.n_elements), dtype=dtype)
        self._zero_rate = np.zeros(self.n_elements, dtype=dtype)
        self._viscosity_scales = None if bulk_viscosity is None else ViscosityScales(
            bulk_viscosity, self.sections, self._share, element.time_step_formula,
            self.reference_t, areas, self._volumes_t.shape, dtype)
        self.corner_watch = CornerWatch()             # when the corners need a new look
        self.scatter = Scatter(cells, n_points, dtype)

    @classmethod
    def joined(cls, paths: Sequence[ForcePath]) -> ForcePath:
        """One path over the elements of ``paths`` in order (same element type, dtype and bulk
        viscosity; see :func:`seatfem.model.joined_bodies.joinable`), with all their sections."""
        sections, start = [], 0
        for path in paths:
            for s in path.sections:
                sections.append(Section(s.material, slice(start, start + s.n_elements), s.part,
                                        s.first_element, s.density))
                start += s.n_elements
        first = paths[0]
        hourglass = None if first.hourglass is None else HourglassControl.joined(
            [p.hourglass for p in paths])
        return cls(first.element, sections,
                   *(np.concatenate([getattr(p, name) for p in paths]) for name in
                     ("cells", "reference", "gradients", "volumes", "areas")),
                   hourglass, first.bulk_viscosity, first.n_points, first.dtype)

    # ------------------------------------------------------------------------------ kinematics
    def gather(self, w: np.ndarray | None) -> np.ndarray | None:
        """Nodal vectors ``w (n_points, 2)`` at the elements' nodes, ``(2, n_en, n_el)``."""
        return None if w is None else gather(w, self._gather_index, self.dtype)

    def kinematics(self, u: np.ndarray):
        """``u_t (2, n_en, n_el)``, ``F (n_el, n_qp, 3, 3)``, its in-plane block component-major
        ``F2 (2, 2, n_qp, n_el)`` (work arrays of the path: do not keep them) and ``J (n_qp,
        n_el)``; NumericalFailure naming the part and element if an element is inverted (a
        quadrilateral's corners are computed only where they may have turned since the last
        look: :mod:`.corner_watch`)."""
        u_t = self.gather(u)
        F2 = nodal_gradient(self._gradients_t, u_t, out=self._grad_buffer)
        F2[0, 0] += 1.0
        F2[1, 1] += 1.0
        J = F2[0, 0] * F2[1, 1] - F2[0, 1] * F2[1, 0]
        if self.element.cell_type != "quad4":
            self._check_positive(J, "det F")
        elif self.corner_watch.may_have_turned(u):      # positive corners: det J > 0 inside a quad
            edges = polygon_edges(self.reference_t + u_t)
            corner = corner_areas(edges)
            smallest = corner.min()
            if not smallest > 0.0:                      # (NaN too) name what failed
                self._check_positive(J, "det F")
                self._check_positive(corner, "corner area")
            self.corner_watch.record(u, smallest, longest_edge(edges))
        return u_t, element_major(F2, out=self._F_buffer), F2, J

    def _check_positive(self, values: np.ndarray, what: str) -> None:
        """:func:`check_orientation` of each section's share of ``values (k, n_el)``."""
        if values.min() > 0.0:
            return
        for s in self.sections:
            check_orientation(values.T[s.elements], s.first_element, s.part, what)

    def moving(self, v_t: np.ndarray | None) -> bool:
        """Whether the bulk viscosity acts: it is on and some node moves. In a moving block the
        first, middle or last value is almost always nonzero, which answers without a pass over
        v (a held node can make one of them 0: the cushion's first element starts at its held
        base)."""
        if self.bulk_viscosity is None or v_t is None:
            return False
        flat = v_t.flat
        return bool(flat[0]) or bool(flat[-1]) or bool(flat[v_t.size // 2]) or bool(v_t.any())

    def in_step(self, states: Sequence[BodyState]) -> bool:
        """Whether the sections' states keep bulk-viscosity scales of one age (always, for
        bodies that have been called together), so that one call serves them all."""
        first = states[0]
        return all((s.wave_speed is None) == (first.wave_speed is None)
                   and s.wave_speed_age == first.wave_speed_age for s in states[1:])

    # ----------------------------------------------------------------------------- the forces
    def internal_force(self, u: np.ndarray, v: np.ndarray | None, dt: float,
                       states: Sequence[BodyState]) -> tuple[np.ndarray, tuple[BodyState, ...]]:
        """``f_int (n_points, 2)`` in N and a trial state per section (``states`` in
        :meth:`in_step`). A call that refreshes the bulk viscosity's wave speeds asks each
        material for its stress and dilatational modulus together
        (:meth:`~seatfem.materials.Material.stress_and_modulus`)."""
        u_t, F, F2, J = self.kinematics(u)
        v_t = self.gather(v)
        moving = self.moving(v_t)
        refresh = moving and self.bulk_viscosity.scales_due(states[0].wave_speed,
                                                            states[0].wave_speed_age)
        stresses, material_states, moduli = [], [], []
        for section, state in zip(self.sections, states):
            Fs = self._share(F, section)
            if refresh:
                P, material_state, modulus = section.material.stress_and_modulus(
                    Fs, state.material, dt)
                moduli.append(modulus)
            else:
                P, material_state = section.material.first_piola_kirchhoff(Fs, state.material, dt)
            stresses.append(P)
            material_states.append(material_state)
        fe, _, trials = self.forces(u_t, v_t, F, F2, J, stresses, material_states, states,
                                    moving=moving, moduli=moduli if refresh else None)
        return self.scatter.vector(fe), trials

    def _share(self, a: np.ndarray, section: Section, axis: int = 0) -> np.ndarray:
        """``section``'s part of ``a`` along its element ``axis`` (``a`` itself for one section)."""
        if len(self.sections) == 1:
            return a
        return a[(slice(None),) * axis + (section.elements,)]

    def forces(self, u_t, v_t, F, F2, J, stresses, material_states, states,
               with_damping: bool = False, moving: bool = False, moduli=None):
        """Component-major element forces ``(2, n_en, n_el)`` (a work array of the path),
        optional damping matrices ``(n_el, 2 n_en, 2 n_en)`` and a trial state per section,
        from the sections' stresses ``P (n_k, n_qp, 3, 3)``; ``moduli``: the sections'
        dilatational moduli at F, when the caller has them (see :mod:`.viscosity_scales`)."""
        stress_volume = self._stress_buffer                              # dV P (2, 2, q, e)
        for section, P in zip(self.sections, stresses):
            weighted_stress(P, self._share(self._volumes_t, section, 1),
                            out=self._share(stress_volume, section, 3))
        n = len(self.sections)
        rate, power_bv, C = self._zero_rate, (0.0,) * n, None
        scales = [(s.wave_speed, s.element_length, s.wave_speed_age) for s in states]
        if moving:
            rate, power_bv, C, scales = self._bulk_viscous(
                stress_volume, u_t, v_t, F, F2, J, material_states, states, with_damping, moduli)
        fe = nodal_forces(stress_volume, self._gradients_t, out=self._force_buffer)
        energy_hg = power_hg = (0.0,) * n
        if self.hourglass is not None and self.hourglass.active:
            _, energy_hg, power_hg = self.hourglass.force(
                u_t, v_t, add_to=fe, parts=self._parts)
            if with_damping and self.hourglass.form == "viscous":
                C = self.hourglass.matrix() if C is None else C + self.hourglass.matrix()
        trials = tuple(BodyState(m, self._share(rate, s), e, p, b, *scale) for s, m, e, p, b, scale
                       in zip(self.sections, material_states, energy_hg, power_hg, power_bv, scales))
        return fe, C, trials

    def _bulk_viscous(self, stress_volume, u_t, v_t, F, F2, J, material_states, states,
                      with_damping, moduli=None):
        """Add the bulk-viscous ``dV · P = dV · p cof F`` into ``stress_volume (2, 2, n_qp,
        n_el)``; return the element-mean rate ``(n_el,)``, each section's power (W),
        with_damping the element damping matrices, and each section's wave speed and length
        with their age (formulas in :mod:`.bulk_viscosity_kernels`)."""
        Fd = nodal_gradient(self._gradients_t, v_t, out=self._rate_buffer)   # Ḟ (2, 2, q, e)
        rate = volumetric_rate(Fd, F2, J)                                  # (n_qp, n_el)
        wave, length, coefficients, scales = self._viscosity_scales.evaluate(
            u_t, F, material_states, states, moduli)
        bv = self.bulk_viscosity
        pdV = bv.pressure_from(rate, *coefficients)
        pdV *= self._volumes_t
        add_pressure_stress(stress_volume, pdV, F2)
        power = tuple(float(np.einsum("qe,qe,qe->", *(self._share(a, s, 1) for a in (pdV, rate, J))))
                      for s in self.sections)              # (einsum: no BLAS call on the hot path)
        C = None
        if with_damping:
            density = self.sections[0].density if len(self.sections) == 1 else np.concatenate(
                [np.full(s.n_elements, s.density) for s in self.sections])     # ρ per element
            slope = bv.pressure_slope(rate, density, wave, length) * (J * self._volumes_t)
            C = damping_matrices(self.gradients, F2, J, slope.T)
        if rate.shape[0] == 1:                                           # one point: itself
            mean_rate = rate[0]
        else:
            mean_rate = np.add.reduce(rate, axis=0)                      # mean over the points
            mean_rate /= rate.shape[0]
        return mean_rate, power, C, scales

