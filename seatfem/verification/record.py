"""The record that every verification problem returns."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np


def relative_error(computed: float, reference: float) -> float:
    """|computed − reference| / |reference| (absolute error when the reference is 0)."""
    scale = abs(reference)
    return abs(computed - reference) / scale if scale > 0 else abs(computed - reference)


@dataclass(frozen=True)
class Record:
    """One verification result.

    Parameters
    ----------
    name : str
        Short identifier, e.g. ``"hyperfoam_small_strain_shear_modulus"``.
    computed, reference : float
        The number seatfem produced and the number theory or a benchmark gives.
    tolerance : float
        Largest allowed ``error``.
    error : float, optional
        Defaults to the relative error; problems that check a rate or an absolute quantity pass
        their own.
    unit : str
        Unit of ``computed`` and ``reference`` ("" for dimensionless).
    note : str
        One line on what is compared and where the reference comes from.
    """

    name: str
    computed: float
    reference: float
    tolerance: float
    error: float | None = None
    unit: str = ""
    note: str = ""
    passed: bool = field(init=False)

    def __post_init__(self):
        err = relative_error(self.computed, self.reference) if self.error is None else self.error
        object.__setattr__(self, "error", float(err))
        object.__setattr__(self, "computed", float(self.computed))
        object.__setattr__(self, "reference", float(self.reference))
        ok = bool(np.isfinite(err) and err <= self.tolerance)
        object.__setattr__(self, "passed", ok)

    def as_dict(self) -> dict:
        return asdict(self)
