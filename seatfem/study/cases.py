"""The cases of the study: a cushion at a base frequency, and the run options they share.

>>> [c.name for c in study_cases(["saf6060"], [0.1, 20])]
['saf6060_0.1hz', 'saf6060_20hz']
"""

from __future__ import annotations

from dataclasses import dataclass

from seatfem.errors import InputError, check_range
from seatfem.study.claims import case_name
from seatfem.study.cushions import Cushion
from seatfem.study.run_inputs import STUDY_CYCLES, Options, Sampling, prepare_inputs

#: The study's frequencies, Hz: the paper's five and the 30 Hz its abstract names.
STUDY_FREQUENCIES_HZ = (0.1, 1.0, 10.0, 20.0, 30.0, 50.0)
@dataclass(frozen=True)
class Case:
    """One case of the study: a cushion at a base frequency (Hz)."""

    cushion: Cushion
    frequency_hz: float

    @property
    def name(self) -> str:
        """``"saf6060_0.1hz"``, ``"elastic20000_20hz"``: the case's directory name."""
        return case_name(self.cushion.value, self.frequency_hz)


def study_cases(cushions=tuple(Cushion), frequencies=STUDY_FREQUENCIES_HZ) -> list[Case]:
    """Every cushion × every frequency, frequency-major (each frequency's cushions together);
    repeats dropped.

    Raises
    ------
    InputError
        An unknown cushion, a frequency ≤ 0, or no case at all.
    """
    parsed = [Cushion.parse(c) if isinstance(c, str) else Cushion(c) for c in cushions]
    hz = [check_range("frequency_hz", f, 0.0, low_open=True) for f in frequencies]
    cases = list(dict.fromkeys(Case(c, f) for f in hz for c in parsed))
    if not cases:
        raise InputError("cases = [] is not allowed: give at least one cushion and one frequency")
    return cases


@dataclass(frozen=True)
class RunSettings:
    """The :func:`~seatfem.study.run.run_case` options every case of a study shares."""

    quick: bool = False
    cycles: int = STUDY_CYCLES
    integrator: str = "auto"
    mesh_size: float | None = None
    accuracy_target: float = 0.02
    precision: str = "float64"

    def run_kwargs(self, case: Case) -> dict:
        """Keyword arguments of ``run_case`` for ``case`` (without ``out_dir`` and ``resume``)."""
        return {"cushion": case.cushion, "frequency_hz": case.frequency_hz,
                "cycles": self.cycles, "mesh_size": self.mesh_size,
                "integrator": self.integrator, "quick": self.quick, "progress": False,
                "accuracy_target": self.accuracy_target, "precision": self.precision}

    def _prepared(self, case: Case) -> tuple[dict, dict]:
        """``(inputs, fidelity)`` of ``prepare_inputs`` for ``case`` (InputError on bad input)."""
        options = Options(integrator=self.integrator, accuracy_target=self.accuracy_target,
                          precision=self.precision)
        _, inputs, fidelity = prepare_inputs(None, case.cushion, case.frequency_hz, self.cycles,
                                             None, self.mesh_size, options, self.quick,
                                             Sampling.for_mode(self.quick))
        return inputs, fidelity

    def inputs(self, case: Case) -> dict:
        """The inputs dict ``run_case`` would record for ``case`` (InputError on bad input)."""
        return self._prepared(case)[0]

    def expected_wall_s(self, case: Case) -> float | None:
        """What ``integrator="auto"`` expects ``case`` to take on one core, s (None otherwise;
        priced in float64, so an estimate from above for ``precision="float32"``)."""
        return self._prepared(case)[1]["expected_wall_s"]
