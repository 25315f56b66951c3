"""The bulk viscosity's scales of a force path: wave speed and element length, evaluated every
``wave_speed_interval`` calls and kept in between.

The pressure of :class:`~seatfem.model.bulk_viscosity.BulkViscosity` needs each point's
dilatational wave speed ``c_d = √(M/ρ)`` (``M`` the material's dilatational modulus at the
current F) and each element's current length ``L_e``. Both change slowly, so a path evaluates
them every ``wave_speed_interval`` calls and each section's
:class:`~seatfem.model.body_state.BodyState` carries them (with their age) to the next calls.
:class:`ViscosityScales` does that bookkeeping for a path of one or more sections: it joins the
sections' kept arrays into the path's ``(n_qp, n_el)`` and ``(n_el,)`` ones, and keeps them with
their two pressure coefficients for as long as the states hand back the same arrays, so that a
call with kept scales costs no pass over them.
"""

from __future__ import annotations

from typing import Callable, NamedTuple, Sequence

import numpy as np

from seatfem.model.body_state import BodyState
from seatfem.model.bulk_viscosity import BulkViscosity
from seatfem.model.time_step import element_lengths


class _InUse(NamedTuple):
    """The scales a path used last: each section's ``(c_d, L_e)`` (the arrays its state keeps),
    the joined ``c_d (n_qp, n_el)`` and ``L_e (n_el,)``, and their two coefficients (kept while
    the states keep those scales)."""

    per_section: tuple
    wave: np.ndarray
    length: np.ndarray
    coefficients: tuple


class ViscosityScales:
    """Wave speeds, element lengths and pressure coefficients of a force path's bulk viscosity.

    Parameters
    ----------
    bulk_viscosity : BulkViscosity
    sections : the path's sections (:class:`~seatfem.model.force_path.Section`), in order
    share : ``share(a, section, axis)``, a section's part of a path array along its element axis
    time_step_formula : the element's (:func:`~seatfem.model.time_step.element_lengths`)
    reference_t : (2, n_en, n_el) reference coordinates, component-major, m
    areas : (n_el,) reference element areas, m²
    shape : ``(n_qp, n_el)``, the shape of the wave speeds
    dtype : floating-point type of the path
    """

    def __init__(self, bulk_viscosity: BulkViscosity, sections: Sequence, share: Callable,
                 time_step_formula: str, reference_t: np.ndarray, areas: np.ndarray,
                 shape: tuple[int, int], dtype):
        self.bulk_viscosity, self.sections, self._share = bulk_viscosity, tuple(sections), share
        self._formula, self._reference_t, self._areas = time_step_formula, reference_t, areas
        self._shape, self._dtype = shape, dtype
        self._in_use: _InUse | None = None

    def evaluate(self, u_t: np.ndarray, F: np.ndarray, material_states, states: Sequence[BodyState],
                 moduli=None):
        """Joined ``c_d (n_qp, n_el)`` and ``L_e (n_el,)``, their coefficients, and each
        section's ``(c_d, L_e, age)``: the states', or freshly evaluated every
        ``wave_speed_interval`` calls at the displacements ``u_t (2, n_en, n_el)`` and the
        deformation gradients ``F`` (from ``moduli``, the sections' dilatational moduli
        ``(n_k, n_qp)`` at F, when the caller has them)."""
        first = states[0]
        if not self.bulk_viscosity.scales_due(first.wave_speed, first.wave_speed_age):
            kept = tuple((s.wave_speed, s.element_length) for s in states)
            used = self._in_use
            if used is None or any(w is not uw or L is not uL for (w, L), (uw, uL)
                                   in zip(kept, used.per_section)):
                wave = kept[0][0] if len(kept) == 1 else np.concatenate([w for w, _ in kept], axis=1)
                length = kept[0][1] if len(kept) == 1 else np.concatenate([L for _, L in kept])
                used = self._use(kept, wave, length)
            age = first.wave_speed_age + 1
            return used.wave, used.length, used.coefficients, [(w, L, age) for w, L in kept]
        wave = np.empty(self._shape, dtype=self._dtype)
        for k, s in enumerate(self.sections):
            modulus = (s.material.dilatational_modulus(self._share(F, s), material_states[k])
                       if moduli is None else moduli[k])
            share = self._share(wave, s, 1)
            np.divide(modulus.T, s.density, out=share)
            np.sqrt(share, out=share)
        length = element_lengths(self._formula, self._reference_t + u_t, self._areas)
        shares = tuple((self._share(wave, s, 1), self._share(length, s)) for s in self.sections)
        used = self._use(shares, wave, length)
        return wave, length, used.coefficients, [(w, L, 0) for w, L in shares]

    def _use(self, per_section, wave, length) -> _InUse:
        """Keep ``wave`` and ``length`` (joined) and their coefficients as the scales in use."""
        self._in_use = _InUse(per_section, wave, length, self._coefficients(wave, length))
        return self._in_use

    def _coefficients(self, wave: np.ndarray, length: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`~seatfem.model.bulk_viscosity.BulkViscosity.coefficients` of each section
        (its own ρ, a float: so that a float32 path rounds as a body's own path does), joined:
        ``(n_qp, n_el)`` and ``(n_el,)``."""
        bv = self.bulk_viscosity
        if len(self.sections) == 1:
            return bv.coefficients(self.sections[0].density, wave, length)
        joined = np.empty_like(wave), np.empty_like(length)
        for s in self.sections:
            linear, quadratic = bv.coefficients(s.density, self._share(wave, s, 1),
                                                self._share(length, s))
            self._share(joined[0], s, 1)[...] = linear
            self._share(joined[1], s)[...] = quadratic
        return joined
