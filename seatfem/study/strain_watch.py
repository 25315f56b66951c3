"""Drucker watch of a run: warn when a body's material leaves its stable strain band.

A hyperelastic law fitted to test data is only meaningful where Drucker's condition holds
(:mod:`seatfem.materials.stability`). A run checks it with
:func:`~seatfem.materials.stability.check_strain_range` on the current deformation gradients of
each body at the settled state and at the end of every vibration cycle — one call on
``F (n_el, n_qp, 3, 3)`` per body, a few ms. The first failure of a material in a step
(``"settle"`` or ``"vibration"``) warns with a :class:`~seatfem.materials.stability.DruckerWarning`
naming the material, the body, the time and the mesh cells, and is recorded for the summary;
later failures of the same material in the same step are counted, not repeated.
"""

from __future__ import annotations

import warnings

import numpy as np

from seatfem.materials.stability import DruckerWarning, check_strain_range

#: Mesh cells listed in a warning before "…".
CELLS_SHOWN = 10


class StrainRangeWatch:
    """Checks the bodies of a seat model against their Drucker-stable range.

    Parameters
    ----------
    seat : SeatModel
    records : list of dict, optional
        Warnings of an earlier session of the run (from its checkpoint); they keep counting.
    """

    def __init__(self, seat, records=()):
        self.model = seat.model
        self.bodies = (seat.cushion_body, seat.muscle_body)
        self.records = [dict(r) for r in records]

    def check(self, q: np.ndarray, step: str, time: float) -> None:
        """Check every body at the generalised displacements ``q`` (step name, time in s)."""
        u = self.model.nodal_displacement(q)
        for body in self.bodies:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", DruckerWarning)   # replaced by the message below
                unstable = check_strain_range(body.material, body.deformation_gradient(u))
            if unstable.any():
                self._report(body, unstable, step, time)

    def _report(self, body, unstable: np.ndarray, step: str, time: float) -> None:
        name = body.material.name
        for record in self.records:
            if record["material"] == name and record["step"] == step:
                record["checks_failed"] += 1
                record["last_time_s"] = float(time)
                return
        cells = np.flatnonzero(unstable.reshape(len(unstable), -1).any(axis=1)) + body.first_element
        shown = ", ".join(str(int(c)) for c in cells[:CELLS_SHOWN])
        message = (f"{name} in the {body.part}: {int(unstable.sum())} material points outside the "
                   f"Drucker-stable range at t = {time:.6g} s ({step}), in mesh cells {shown}"
                   f"{' …' if len(cells) > CELLS_SHOWN else ''}")
        warnings.warn(DruckerWarning(message), stacklevel=3)
        self.records.append({"material": name, "body": body.part, "step": step,
                             "time_s": float(time), "last_time_s": float(time),
                             "cells": [int(c) for c in cells], "points": int(unstable.sum()),
                             "checks_failed": 1, "message": message})
