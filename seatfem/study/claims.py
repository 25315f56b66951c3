"""Our results against the five claims of the published study, one small function per claim.

Each check takes the study's summaries, ``{(cushion_value, frequency_hz): summary}`` (the
``summary.json`` of each case as a dict), and returns a :class:`ClaimCheck`: the claim in our
words, the criterion it is judged by, our numbers, and whether it holds — ``None`` ("not run")
when a case it needs is missing or has no vibration.

The numbers read from a summary:

* the largest value of a sensor during the vibration,
  ``summary["peaks"]["vibration"][sensor]["max"]``;
* the amplitude of the pressure at B (half its peak-to-peak over the last 10 cycles) and its
  peak-to-peak, ``summary["pressure_B"]["amplitude_Pa" | "peak_to_peak_Pa"]``.

Two fixed margins turn the paper's words into criteria, decided before any study was run and
never adjusted to a result:

* an "about X" value is read off a figure of the paper, so it holds within a factor
  :data:`ABOUT_FACTOR` = 2 (X/2 … 2X): the order and rough size, not the digits;
* a percentage range "a–b %" holds within ±:data:`PERCENT_MARGIN` = 5 points: the paper's own
  ranges span 7–22 points, and our peak sensors move by 2–3 % between the two finest meshes run
  (the B amplitude at 20 Hz: 1297 Pa at 12 mm, 1318 Pa at 8 mm).

Nothing here may be tuned to make a claim hold.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

#: An "about X" figure holds within X / ABOUT_FACTOR … X · ABOUT_FACTOR.
ABOUT_FACTOR = 2.0
#: A percentage range a–b % holds within a − PERCENT_MARGIN … b + PERCENT_MARGIN points.
PERCENT_MARGIN = 5.0

SAF = "saf6060"
ELASTIC = ("elastic15000", "elastic20000")
LABELS = {"saf6060": "SAF 6060", "elastic15000": "Elastic 15000", "elastic20000": "Elastic 20000"}

Summaries = dict[tuple[str, float], dict]


@dataclass(frozen=True)
class ClaimCheck:
    """One claim of the paper against our numbers.

    Attributes
    ----------
    number : int
        The claim's number, 1–5, in the paper's order.
    claim : str
        What the paper claims, in our words.
    criterion : str
        The exact test applied to our numbers (with the band used and why).
    ours : str
        Our numbers, with units (or "not run: ..." naming the missing cases).
    holds : bool or None
        Whether the criterion is met; None when the cases it needs were not run.
    note : str
        Which part of the criterion failed, when it does not hold.
    """

    number: int
    claim: str
    criterion: str
    ours: str
    holds: bool | None
    note: str = ""


def case_name(cushion: str, frequency_hz: float) -> str:
    """``"saf6060_20hz"``: the directory name of a case."""
    return f"{cushion}_{frequency_hz:g}hz"


def _vibration_peak(summary: dict, sensor: str) -> float | None:
    """Largest ``sensor`` value during the vibration (None without a vibration)."""
    return summary.get("peaks", {}).get("vibration", {}).get(sensor, {}).get("max")


def _pressure_b(summary: dict, key: str) -> float | None:
    """``summary["pressure_B"][key]`` (None when absent or not a finite number)."""
    value = summary.get("pressure_B", {}).get(key)
    return value if isinstance(value, (int, float)) and math.isfinite(value) else None


def _collect(summaries: Summaries, cushions, frequencies, read) -> tuple[dict, list[str]]:
    """``read(summary)`` for every (cushion, frequency): the values found and the names of the
    cases that are missing or gave no value."""
    values, missing = {}, []
    for f in frequencies:
        for c in cushions:
            summary = summaries.get((c, float(f)))
            value = None if summary is None else read(summary)
            if value is None:
                missing.append(case_name(c, f))
            else:
                values[c, float(f)] = float(value)
    return values, missing


def _not_run(number, claim, criterion, missing) -> ClaimCheck:
    return ClaimCheck(number, claim, criterion, f"not run: {', '.join(missing)}", None)


def _kpa(value: float) -> str:
    return f"{value / 1e3:.3g} kPa"


def _about(x: float) -> tuple[float, float]:
    return x / ABOUT_FACTOR, x * ABOUT_FACTOR


def _percent_band(low: float, high: float) -> tuple[float, float]:
    return low - PERCENT_MARGIN, high + PERCENT_MARGIN


def _reduction(saf: float, elastic: float) -> float:
    """``100 (1 − saf/elastic)``: how much lower SAF 6060 is, in percent."""
    return 100.0 * (1.0 - saf / elastic) if elastic > 0.0 else float("-inf")


def _listing(values: dict, frequency: float, unit=_kpa) -> str:
    return ", ".join(f"{LABELS[c]} {unit(values[c, frequency])}" for c in (SAF, *ELASTIC))


def lowest_pressure_at_20hz(summaries: Summaries) -> ClaimCheck:
    """Claim 1: SAF 6060 gives the lowest contact pressure at A and at B at 20 Hz."""
    claim = "At 20 Hz the SAF 6060 foam gives the lowest contact pressure at A and at B."
    criterion = ("the largest pressure at A and the largest at B during the vibration at 20 Hz "
                 "are each lower with SAF 6060 than with both elastic cushions")
    parts, failed, missing = [], [], []
    for sensor in ("A", "B"):
        values, lost = _collect(summaries, (SAF, *ELASTIC), (20.0,),
                                lambda s, n=sensor: _vibration_peak(s, f"pressure_{n}_Pa"))
        missing += lost
        if lost:
            continue
        parts.append(f"max p_{sensor}: {_listing(values, 20.0)}")
        failed += [f"at {sensor} SAF 6060 is not below {LABELS[c]}" for c in ELASTIC
                   if values[SAF, 20.0] >= values[c, 20.0]]
    if missing:
        return _not_run(1, claim, criterion, sorted(set(missing)))
    return ClaimCheck(1, claim, criterion, "; ".join(parts), not failed, "; ".join(failed))


def mises_reduction_at_20hz(summaries: Summaries) -> ClaimCheck:
    """Claim 2: the largest von Mises stress near the IT is 30–37 % lower with SAF 6060 than
    with the elastic cushions at 20 Hz."""
    low, high = _percent_band(30.0, 37.0)
    claim = ("At 20 Hz the largest von Mises stress in the muscle near the IT is 30–37 % lower "
             "with SAF 6060 than with the elastic cushions.")
    criterion = (f"100 (1 − max σ_vM,SAF / max σ_vM,elastic) during the vibration at 20 Hz "
                 f"lies in [{low:g}, {high:g}] % for both elastic cushions (the paper's range "
                 f"± {PERCENT_MARGIN:g} points)")
    values, missing = _collect(summaries, (SAF, *ELASTIC), (20.0,),
                               lambda s: _vibration_peak(s, "mises_IT_Pa"))
    if missing:
        return _not_run(2, claim, criterion, missing)
    cuts = {c: _reduction(values[SAF, 20.0], values[c, 20.0]) for c in ELASTIC}
    ours = (f"max σ_vM near the IT: {_listing(values, 20.0)}; SAF 6060 lower by "
            + ", ".join(f"{cuts[c]:.1f} % ({LABELS[c]})" for c in ELASTIC))
    failed = [f"{cuts[c]:.1f} % against {LABELS[c]} is outside the band" for c in ELASTIC
              if not low <= cuts[c] <= high]
    return ClaimCheck(2, claim, criterion, ours, not failed, "; ".join(failed))


def small_variation_at_1hz(summaries: Summaries) -> ClaimCheck:
    """Claim 3: at 1 Hz the largest contact pressure changes by only about 0.02–0.04 kPa."""
    low, high = 20.0 / ABOUT_FACTOR, 40.0 * ABOUT_FACTOR
    claim = "At 1 Hz the largest contact pressure at B changes by only about 0.02–0.04 kPa."
    criterion = (f"the peak-to-peak of the pressure at B over the last 10 cycles at 1 Hz lies in "
                 f"[{low / 1e3:g}, {high / 1e3:g}] kPa for every cushion (the paper's range "
                 f"widened by a factor {ABOUT_FACTOR:g}: it is read off a figure)")
    values, missing = _collect(summaries, (SAF, *ELASTIC), (1.0,),
                               lambda s: _pressure_b(s, "peak_to_peak_Pa"))
    if missing:
        return _not_run(3, claim, criterion, missing)
    ours = f"peak-to-peak of p_B: {_listing(values, 1.0)}"
    failed = [f"{LABELS[c]} {_kpa(values[c, 1.0])} is outside the band" for c in (SAF, *ELASTIC)
              if not low <= values[c, 1.0] <= high]
    return ClaimCheck(3, claim, criterion, ours, not failed, "; ".join(failed))


def low_amplitude_at_10_and_20hz(summaries: Summaries) -> ClaimCheck:
    """Claim 4: at 10 and 20 Hz the SAF 6060 amplitude is about 0.15 kPa, 63–85 % below the
    elastic cushions'."""
    a_low, a_high = _about(150.0)
    low, high = _percent_band(63.0, 85.0)
    claim = ("At 10 and 20 Hz the amplitude of the pressure at B with SAF 6060 is about "
             "0.15 kPa, 63–85 % below that of the elastic cushions.")
    criterion = (f"at 10 Hz and at 20 Hz the SAF 6060 amplitude (half the peak-to-peak over the "
                 f"last 10 cycles) lies in [{a_low / 1e3:g}, {a_high / 1e3:g}] kPa (about 0.15 "
                 f"within a factor {ABOUT_FACTOR:g}) and 100 (1 − A_SAF / A_elastic) lies in "
                 f"[{low:g}, {high:g}] % (± {PERCENT_MARGIN:g} points) for both elastic cushions")
    values, missing = _collect(summaries, (SAF, *ELASTIC), (10.0, 20.0),
                               lambda s: _pressure_b(s, "amplitude_Pa"))
    if missing:
        return _not_run(4, claim, criterion, missing)
    parts, failed = [], []
    for f in (10.0, 20.0):
        saf = values[SAF, f]
        cuts = {c: _reduction(saf, values[c, f]) for c in ELASTIC}
        parts.append(f"{f:g} Hz: amplitude {_listing(values, f)}; SAF 6060 lower by "
                     + ", ".join(f"{cuts[c]:.1f} %" for c in ELASTIC))
        if not a_low <= saf <= a_high:
            failed.append(f"SAF 6060 amplitude {_kpa(saf)} at {f:g} Hz is outside the band")
        failed += [f"{cuts[c]:.1f} % against {LABELS[c]} at {f:g} Hz is outside the band"
                   for c in ELASTIC if not low <= cuts[c] <= high]
    return ClaimCheck(4, claim, criterion, "; ".join(parts), not failed, "; ".join(failed))


def high_amplitude_at_50hz(summaries: Summaries) -> ClaimCheck:
    """Claim 5: at 50 Hz the SAF 6060 amplitude rises to about 1.2 kPa, above both elastic
    cushions'."""
    a_low, a_high = _about(1200.0)
    claim = ("At 50 Hz the amplitude of the pressure at B with SAF 6060 rises to about 1.2 kPa, "
             "above that of both elastic cushions.")
    criterion = (f"at 50 Hz the SAF 6060 amplitude lies in [{a_low / 1e3:g}, {a_high / 1e3:g}] "
                 f"kPa (about 1.2 within a factor {ABOUT_FACTOR:g}) and is larger than both "
                 f"elastic cushions' amplitudes")
    values, missing = _collect(summaries, (SAF, *ELASTIC), (50.0,),
                               lambda s: _pressure_b(s, "amplitude_Pa"))
    if missing:
        return _not_run(5, claim, criterion, missing)
    saf = values[SAF, 50.0]
    failed = [] if a_low <= saf <= a_high else [f"SAF 6060 amplitude {_kpa(saf)} is outside "
                                                f"the band"]
    failed += [f"SAF 6060 is not above {LABELS[c]}" for c in ELASTIC if saf <= values[c, 50.0]]
    return ClaimCheck(5, claim, criterion, f"amplitude at 50 Hz: {_listing(values, 50.0)}",
                      not failed, "; ".join(failed))


#: The five checks, in the paper's order.
CLAIMS: tuple[Callable[[Summaries], ClaimCheck], ...] = (
    lowest_pressure_at_20hz, mises_reduction_at_20hz, small_variation_at_1hz,
    low_amplitude_at_10_and_20hz, high_amplitude_at_50hz)


#: The drive frequencies (Hz) each claim compares the cushions at.
CLAIM_FREQUENCIES = {1: (20.0,), 2: (20.0,), 3: (1.0,), 4: (10.0, 20.0), 5: (50.0,)}
#: Claims on a quantity that the accuracy target does not hold (von Mises near the IT).
OFF_TARGET = {2: "the von Mises peak is not under the accuracy target and grows as the mesh "
                 "is refined, so this compares unlike runs"}


def _fidelity(summary: dict) -> str:
    """``"12 mm explicit"``, ``"30 mm HHT/20"``: the mesh and integrator a case ran with."""
    inputs = summary.get("inputs", {})
    size, integrator = inputs.get("mesh_size_m"), inputs.get("integrator")
    method = (f"HHT/{inputs.get('increments_per_cycle')}" if integrator == "implicit"
              else str(integrator))
    return f"{1e3 * size:g} mm {method}" if isinstance(size, (int, float)) else method


def mixed_fidelities(summaries: Summaries, frequencies) -> str:
    """``""`` when the cushions ran alike at every one of ``frequencies``, else the fidelity
    of each, e.g. ``"20 Hz: SAF 6060 12 mm explicit, Elastic 15000 30 mm explicit, ..."``."""
    parts = []
    for f in frequencies:
        ran = {c: _fidelity(summaries[c, f]) for c in (SAF, *ELASTIC) if (c, f) in summaries}
        if len(set(ran.values())) > 1:
            parts.append(f"{f:g} Hz: " + ", ".join(f"{LABELS[c]} {v}" for c, v in ran.items()))
    return "; ".join(parts)


def _with_fidelities(check: ClaimCheck, summaries: Summaries) -> ClaimCheck:
    """``check`` with the cases' fidelities appended to ``ours`` where they differ (and to the
    note of a claim on a quantity off the accuracy target)."""
    mixed = mixed_fidelities(summaries, CLAIM_FREQUENCIES[check.number])
    if not mixed or check.holds is None:
        return check
    note = check.note
    if check.number in OFF_TARGET:
        note = "; ".join(n for n in (note, f"cases on different meshes: "
                                           f"{OFF_TARGET[check.number]}") if n)
    return replace(check, ours=f"{check.ours} (runs: {mixed})", note=note)


def check_claims(summaries: Summaries) -> list[ClaimCheck]:
    """Every claim of :data:`CLAIMS` against ``summaries``, in order 1..5; where the cushions
    compared ran on different meshes or integrators, ``ours`` says which."""
    return [_with_fidelities(check(summaries), summaries) for check in CLAIMS]


def _verdict(holds: bool | None) -> str:
    return {True: "holds", False: "does not hold", None: "not run"}[holds]


def claims_markdown(checks: list[ClaimCheck]) -> str:
    """The checks as a markdown table: number, claim, criterion, ours, verdict (with the note).

    >>> print(claims_markdown([ClaimCheck(9, "c", "k", "not run: x", None)]))
    | # | claim | criterion | ours | verdict |
    |---|---|---|---|---|
    | 9 | c | k | not run: x | not run |
    <BLANKLINE>
    """
    def cell(text: str) -> str:
        return text.replace("|", "\\|").replace("\n", " ")

    lines = ["| # | claim | criterion | ours | verdict |", "|---|---|---|---|---|"]
    for c in checks:
        verdict = _verdict(c.holds) + (f": {c.note}" if c.note else "")
        lines.append(f"| {c.number} | {cell(c.claim)} | {cell(c.criterion)} | {cell(c.ours)} | "
                     f"{cell(verdict)} |")
    return "\n".join(lines) + "\n"
