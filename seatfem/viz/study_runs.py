"""A study directory read back: its cases by cushion and frequency, how each was computed,
and which are missing.

A study directory (:func:`~seatfem.study.sweep.run_study`) holds ``study.json`` (its cases with
their status) and one directory per case with the outputs of :func:`~seatfem.study.run_case`
(``summary.json``, ``history.csv``, ``fields.pvd``). :func:`load_study` reads it into a
:class:`StudyRuns`, which the study figures draw from.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from seatfem.errors import InputError
from seatfem.study.claims import case_name
from seatfem.study.cushions import Cushion
from seatfem.study.study_files import read_summary


@dataclass(frozen=True)
class StudyCase:
    """One case of a study directory; ``summary`` is its ``summary.json`` (None when the case
    failed or has no summary)."""

    name: str
    cushion: Cushion
    frequency_hz: float
    status: str
    directory: Path
    summary: dict | None
    error: str | None = None


class StudyRuns:
    """The cases of a study directory, found by cushion and frequency."""

    def __init__(self, directory: Path, cases: list[StudyCase]):
        self.directory = Path(directory)
        self.cases = list(cases)

    def get(self, cushion: Cushion, frequency_hz: float) -> StudyCase | None:
        """The case of ``cushion`` at ``frequency_hz`` that has a summary, else None."""
        for case in self.cases:
            if (case.cushion is cushion and math.isclose(case.frequency_hz, frequency_hz)
                    and case.summary is not None):
                return case
        return None

    @property
    def frequencies(self) -> tuple[float, ...]:
        """The study's frequencies (Hz, sorted), with every case of study.json counted."""
        return tuple(sorted({case.frequency_hz for case in self.cases}))

    def missing(self, cushions, frequencies) -> list[str]:
        """``"<name> (<why>)"`` for each pair that has no summary: failed, not run, or absent."""
        out = []
        for f in frequencies:
            for cushion in cushions:
                if self.get(cushion, f) is not None:
                    continue
                listed = [c for c in self.cases
                          if c.cushion is cushion and math.isclose(c.frequency_hz, f)]
                why = listed[0].status if listed else "not in the study"
                out.append(f"{case_name(cushion.value, f)} ({why})")
        return out


def load_study(study_dir: str | Path) -> StudyRuns:
    """Read ``study_dir/study.json`` and the summaries of its cases."""
    directory = Path(study_dir)
    index = directory / "study.json"
    if not index.is_file():
        raise InputError(f"study_dir = {str(directory)!r} is not allowed: it has no study.json")
    cases = []
    for entry in json.loads(index.read_text())["cases"]:
        case_dir = directory / entry.get("dir", entry["name"])
        summary = read_summary(case_dir) if entry["status"] != "failed" else None
        cases.append(StudyCase(entry["name"], Cushion.parse(entry["cushion"]),
                               float(entry["frequency_hz"]), entry["status"], case_dir, summary,
                               entry.get("error")))
    return StudyRuns(directory, cases)


def case_fidelity(summary: dict) -> str:
    """How a case was computed, in words: integrator (with HHT increments a cycle), mesh size,
    cycles, e.g. ``"explicit, 30 mm mesh, 2 cycles"``."""
    inputs = summary["inputs"]
    chosen = summary.get("fidelity") or {}
    integrator = chosen.get("integrator", inputs["integrator"])
    if integrator == "implicit":
        per_cycle = chosen.get("increments_per_cycle") or inputs.get("outputs_per_cycle")
        integrator = f"implicit HHT, {per_cycle} increments/cycle"
    mesh_mm = 1e3 * chosen.get("mesh_size_m", inputs["mesh_size_m"])
    return f"{integrator}, {mesh_mm:g} mm mesh, {inputs['cycles']} cycles"


def fidelity_caption(cases) -> str:
    """The fidelities of ``cases``, each with the frequencies (and, where not every cushion
    at a frequency used it, the cushions) that used it."""
    groups: dict[str, dict[float, list[Cushion]]] = {}
    at: dict[float, set[Cushion]] = {}          # the cushions each frequency was run for
    for case in cases:
        groups.setdefault(case_fidelity(case.summary), {}).setdefault(
            case.frequency_hz, []).append(case.cushion)
        at.setdefault(case.frequency_hz, set()).add(case.cushion)
    parts = []
    for text, by_frequency in groups.items():
        items = [f"{f:g} Hz" + ("" if set(c) == at[f] else
                                " " + "/".join(x.label for x in c))
                 for f, c in sorted(by_frequency.items())]
        parts.append(f"{text} ({', '.join(items)})")
    return "Fidelity: " + ("; ".join(parts) if parts else "no finished case") + "."


def missing_text(missing: list[str]) -> str:
    """The missing cases grouped by reason and frequency, as a sentence (empty when none)."""
    groups: dict[str, dict[str, list[str]]] = {}
    for item in missing:
        name, why = item[:-1].split(" (", 1)
        cushion, frequency = name.rsplit("_", 1)
        groups.setdefault(why, {}).setdefault(frequency.replace("hz", " Hz"), []).append(cushion)
    n_all = len(Cushion)
    parts = []
    for why, by_frequency in groups.items():
        items = [f"{f} ({'all cushions' if len(c) == n_all else ', '.join(c)})"
                 for f, c in by_frequency.items()]
        parts.append(f"{why}: {'; '.join(items)}")
    return (" Gaps — " + ". ".join(parts) + ".") if parts else ""
