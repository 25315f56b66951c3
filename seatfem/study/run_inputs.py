"""The inputs of one run: their checks, the sampling of the outputs, the flat inputs dict.

The inputs dict carries units in its names; the summary shows it and a resumed run must match
it (:func:`~seatfem.study.checkpoint.load_checkpoint`).
"""

from __future__ import annotations

import numbers
from dataclasses import asdict, dataclass, replace

from seatfem.errors import InputError, check_range
from seatfem.scene import PaperScene
from seatfem.scene.validation import check_mesh_size
from seatfem.study.cushions import Cushion

INTEGRATORS = ("explicit", "implicit")
#: Far-field element size of ``quick`` runs, m.
QUICK_MESH_SIZE = 0.03


@dataclass(frozen=True)
class Sampling:
    """How often a run records: sensor outputs, field frames and chunks per cycle (the outputs
    must be a multiple of both others)."""

    outputs_per_cycle: int = 40
    frames_per_cycle: int = 8
    chunks_per_cycle: int = 4

    def __post_init__(self):
        check_range("outputs_per_cycle", self.outputs_per_cycle, 1)
        for name in ("frames_per_cycle", "chunks_per_cycle"):
            value = getattr(self, name)
            check_range(name, value, 1, self.outputs_per_cycle)
            if self.outputs_per_cycle % value:
                raise InputError(f"{name} = {value} is not allowed: must divide "
                                 f"outputs_per_cycle = {self.outputs_per_cycle}")

    @classmethod
    def for_mode(cls, quick: bool) -> "Sampling":
        """20 outputs and 2 frames a cycle when ``quick``, else 40 and 8."""
        return cls(20, 2, 4) if quick else cls()


def prepare_inputs(scene, cushion, frequency_hz, cycles, settle_time, mesh_size, integrator,
                   quick, sampling) -> tuple[PaperScene, dict]:
    """Check the inputs; return the scene (with ``settle_time``) and the inputs as a flat dict
    with units in the names (what the summary shows and a resume must match)."""
    scene = PaperScene() if scene is None else scene
    cushion = Cushion.parse(cushion) if isinstance(cushion, str) else Cushion(cushion)
    check_range("frequency_hz", frequency_hz, 0.0, low_open=True)
    if (isinstance(cycles, bool) or not isinstance(cycles, numbers.Real)
            or not float(cycles).is_integer()):
        raise InputError(f"cycles = {cycles!r} is not allowed: must be an integer >= 0")
    cycles = int(check_range("cycles", cycles, 0))
    if settle_time is not None:
        scene = replace(scene, settle_time_s=check_range("settle_time", settle_time, 0.0,
                                                         low_open=True))
    if mesh_size is None:
        mesh_size = QUICK_MESH_SIZE if quick else scene.mesh_size_m
    mesh_size = check_mesh_size(scene, mesh_size)
    if integrator not in INTEGRATORS:
        raise InputError(f"integrator = {integrator!r} is not allowed: must be one of "
                         f"{', '.join(INTEGRATORS)}")
    inputs = {"cushion": cushion.value, "frequency_hz": float(frequency_hz), "cycles": cycles,
              "settle_time_s": float(scene.settle_time_s), "mesh_size_m": float(mesh_size),
              "integrator": integrator, "quick": bool(quick),
              "base_amplitude_m": float(scene.base_amplitude_m), **asdict(sampling),
              "scene": asdict(scene)}
    return scene, inputs
