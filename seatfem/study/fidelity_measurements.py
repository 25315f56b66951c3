"""What the chooser of :mod:`seatfem.study.fidelity` reads: the measured costs of the paper
scene's meshes, and the error and cost of each setting measured at a frequency band.

The numbers themselves are in :mod:`seatfem.study.fidelity_tables`; how they are measured is in
the docstring of :mod:`seatfem.study.fidelity`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from seatfem.errors import InputError


@dataclass(frozen=True)
class MeshCost:
    """Measured costs of one far-field mesh size on the paper scene (CPU s of one core).

    Attributes
    ----------
    size_m : float
        Far-field element size, m.
    stable_step_s : float
        Explicit step during the vibration (stable step × 0.9), s.
    explicit_increment_s, implicit_increment_s : float
        One explicit / one HHT increment (Newton iterations and outputs included), s.
    settle_s : float
        The quasi-static settle, s.
    """

    size_m: float
    stable_step_s: float
    explicit_increment_s: float
    implicit_increment_s: float
    settle_s: float

    def cycle_s(self, integrator: str, frequency_hz: float,
                increments_per_cycle: int | None, stable_step_s: float | None = None) -> float:
        """One cycle: explicit ``(1/f)/Δt_stable · c_e`` (``stable_step_s``: a step other than
        the mesh's, e.g. with mass scaling), implicit ``N · c_i``, s."""
        if integrator == "explicit":
            step = self.stable_step_s if stable_step_s is None else stable_step_s
            return self.explicit_increment_s / (frequency_hz * step)
        return increments_per_cycle * self.implicit_increment_s


@dataclass(frozen=True)
class Setting:
    """One measured setting.

    Attributes
    ----------
    integrator, mesh_size_m, increments_per_cycle
        As in :class:`~seatfem.study.fidelity.Fidelity`.
    error : float
        Relative deviation of the B amplitude from the reference (runs that are the reference
        are not listed: their own error is not measured).
    cycle_s : float, optional
        Measured CPU s of one HHT cycle at the band's frequency (Newton iterations and
        cut-backs included; lower frequencies cost fewer iterations). Explicit cycles are
        priced by :meth:`MeshCost.cycle_s`.
    mass_scaling : float
        Explicit: masses scaled so that every element's stable step is at least this multiple
        of the smallest one (1: none).
    stable_step_s : float, optional
        Explicit with mass scaling: the measured step (stable step × 0.9), s; it prices the
        cycle in place of the mesh's.
    """

    integrator: str
    mesh_size_m: float
    increments_per_cycle: int | None
    error: float
    cycle_s: float | None = None
    mass_scaling: float = 1.0
    stable_step_s: float | None = None


class Band(NamedTuple):
    """The settings measured at one frequency of a cushion.

    Attributes
    ----------
    frequency_hz : float
        Where they were measured, Hz.
    settings : tuple of Setting
        Every measured setting but the reference's own runs.
    reference_uncertainty : float
        Relative uncertainty of the reference there (its Richardson GCI, or the spread of its
        meshes where the sequence does not extrapolate): a target below it cannot be checked.
    """

    frequency_hz: float
    settings: tuple[Setting, ...]
    reference_uncertainty: float = 0.0


@dataclass(frozen=True)
class CushionTable:
    """Everything measured on one cushion.

    Attributes
    ----------
    meshes : tuple of MeshCost
        Coarse to fine.
    bands : dict
        ``{band upper edge (Hz): Band}``: a drive frequency uses the first band whose edge is at
        or above it (the more dynamic neighbour).
    """

    meshes: tuple[MeshCost, ...]
    bands: dict[float, Band]

    def mesh_cost(self, size_m: float) -> MeshCost:
        """The measured costs of mesh ``size_m``."""
        for mesh in self.meshes:
            if math.isclose(mesh.size_m, size_m):
                return mesh
        raise InputError(f"mesh_size = {size_m!r} is not allowed: must be one of the measured "
                         f"{', '.join(f'{m.size_m:g}' for m in self.meshes)}")

    def band(self, frequency_hz: float) -> Band:
        """The measured band that ``frequency_hz`` uses."""
        for edge in sorted(self.bands):
            if frequency_hz <= edge:
                return self.bands[edge]
        raise AssertionError("the last band is unbounded")

    def cycle_s(self, setting: Setting, frequency_hz: float) -> float:
        """One cycle of ``setting`` at ``frequency_hz``, CPU s (HHT: as measured at the band's
        frequency; explicit: :meth:`MeshCost.cycle_s`)."""
        if setting.cycle_s is not None:
            return setting.cycle_s
        return self.mesh_cost(setting.mesh_size_m).cycle_s(setting.integrator, frequency_hz,
                                                           setting.increments_per_cycle,
                                                           setting.stable_step_s)

    def run_cost_s(self, setting: Setting, frequency_hz: float, cycles: int) -> float:
        """Settle plus ``cycles`` cycles of ``setting`` at ``frequency_hz``, CPU s."""
        return (self.mesh_cost(setting.mesh_size_m).settle_s
                + cycles * self.cycle_s(setting, frequency_hz))
