"""The history a :class:`~seatfem.model.body.Body` passes from one force call to the next."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from seatfem.materials.blocks import state_as


@dataclass(frozen=True)
class BodyState:
    """History of a body after a force call.

    Attributes
    ----------
    material : Any
        The material's state (leading shape ``(n_el, n_qp)``) or None.
    volumetric_rate : (n_el,)
        Element-mean ``ε̇_vol`` (1/s) of the call, for the bulk-viscosity step reduction.
    hourglass_energy : float
        Energy stored in the hourglass springs (stiffness form), J.
    hourglass_power : float
        Power dissipated by the viscous hourglass form, W.
    bulk_viscosity_power : float
        Power dissipated by bulk viscosity, W.
    wave_speed : (n_qp, n_el) or None
        Dilatational wave speed (m/s) the bulk viscosity used, kept for the next calls.
    element_length : (n_el,) or None
        Current element length (m) the bulk viscosity used, kept likewise.
    wave_speed_age : int
        Force calls since both were evaluated (see :class:`~seatfem.model.bulk_viscosity.BulkViscosity`).
    """

    material: Any
    volumetric_rate: np.ndarray
    hourglass_energy: float = 0.0
    hourglass_power: float = 0.0
    bulk_viscosity_power: float = 0.0
    wave_speed: np.ndarray | None = None
    element_length: np.ndarray | None = None
    wave_speed_age: int = 0

    def astype(self, dtype) -> BodyState:
        """This state with its arrays of floating-point type ``dtype`` (to hand a state to a body
        of another ``dtype``; arrays that already have it are kept)."""
        def cast(a):
            return None if a is None else a.astype(dtype, copy=False)
        return replace(self, material=state_as(self.material, dtype),
                       volumetric_rate=cast(self.volumetric_rate), wave_speed=cast(self.wave_speed),
                       element_length=cast(self.element_length))
