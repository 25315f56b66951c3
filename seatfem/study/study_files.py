"""What a study leaves on disk besides its cases: ``study.json`` and ``claims.md``.

Both are rewritten atomically (:func:`~seatfem.study.outputs.atomic_write_text`) after every
case that ends, so a study that is killed keeps the record of every case finished so far:

* ``study.json`` — ``{"inputs": {...}, "cases": [{"name", "cushion", "frequency_hz", "status",
  "error", "dir", "wall_s"}, ...], "claims": [{"number", "claim", "criterion", "ours", "holds",
  "note"}, ...]}``; a case not yet ended has the status ``"pending"``;
* ``claims.md`` — the study's inputs in one line and the claims table
  (:func:`~seatfem.study.claims.claims_markdown`).

A case is *done* when its ``summary.json`` was written with the inputs the study would run it
with now (:func:`finished_summary`).
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

from seatfem.errors import InputError
from seatfem.study.checkpoint import differing_inputs
from seatfem.study.claims import ClaimCheck, claims_markdown
from seatfem.study.outputs import atomic_write_text

STUDY_JSON = "study.json"
CLAIMS_MD = "claims.md"
SUMMARY_JSON = "summary.json"


def open_study_dir(out_dir: str | Path) -> Path:
    """Create ``out_dir`` (and its parents) and check it can be written; InputError if not."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".write_test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise InputError(f"out_dir = {str(out)!r} is not allowed: cannot write there "
                         f"({exc.strerror or exc})") from None
    return out


def read_summary(case_dir: str | Path) -> dict | None:
    """The case's ``summary.json`` as a dict; None when it is absent or unreadable."""
    try:
        return json.loads((Path(case_dir) / SUMMARY_JSON).read_text())
    except (OSError, ValueError):
        return None


def _as_json(value):
    """``value`` as it reads back from JSON (tuples become lists)."""
    return json.loads(json.dumps(value))


def summary_differences(summary: dict, inputs: dict) -> list[str]:
    """Input names whose values differ between a summary and a run's inputs dict
    (:func:`~seatfem.study.run_inputs.prepare_inputs`); the scene's fields as ``scene.NAME``.

    >>> summary_differences({"inputs": {"cycles": 2}, "scene": {"gap_m": 0.01}},
    ...                     {"cycles": 3, "scene": {"gap_m": 0.01}})
    ['cycles']
    """
    wanted = _as_json(inputs)
    scene = wanted.pop("scene", {})
    changed = differing_inputs(summary.get("inputs", {}), wanted)
    changed += [f"scene.{k}" for k in differing_inputs(summary.get("scene", {}), scene)]
    return changed


def finished_summary(case_dir: str | Path, inputs: dict) -> dict | None:
    """The case's summary when it was run with ``inputs``; None when there is none or it was run
    with other inputs."""
    summary = read_summary(case_dir)
    if summary is None or summary_differences(summary, inputs):
        return None
    return summary


def case_rows(cases, outcomes: dict) -> list[dict]:
    """The ``"cases"`` of ``study.json``: one row per case (``outcomes``: case → its
    :class:`~seatfem.study.sweep.CaseOutcome`; a case without one is ``"pending"``)."""
    rows = []
    for case in cases:
        o = outcomes.get(case)
        rows.append({"name": case.name, "cushion": case.cushion.value,
                     "frequency_hz": case.frequency_hz,
                     "status": "pending" if o is None else o.status,
                     "error": None if o is None else o.error, "dir": case.name,
                     "wall_s": None if o is None else o.wall_s})
    return rows


def claim_summaries(outcomes) -> dict[tuple[str, float], dict]:
    """``{(cushion_value, frequency_hz): summary}`` of the outcomes that have a summary: what
    :func:`~seatfem.study.claims.check_claims` reads."""
    return {(o.case.cushion.value, o.case.frequency_hz): o.summary
            for o in outcomes if o.summary is not None}


def study_markdown(inputs: dict, checks: list[ClaimCheck]) -> str:
    """``claims.md``: a title, the study's inputs in one line, the claims table."""
    settings = ", ".join(f"{k} = {v}" for k, v in inputs.items())
    return (f"# The study against the paper's claims\n\nInputs: {settings}.\n\n"
            f"{claims_markdown(checks)}")


def write_study_files(out_dir: str | Path, inputs: dict, cases: list[dict],
                      checks: list[ClaimCheck]) -> None:
    """Write ``study.json`` and ``claims.md`` in ``out_dir`` atomically (see the module
    docstring for the layout; ``cases`` are the rows of ``"cases"``)."""
    out = Path(out_dir)
    record = {"inputs": inputs, "cases": cases, "claims": [asdict(c) for c in checks]}
    atomic_write_text(out / STUDY_JSON, json.dumps(record, indent=1, allow_nan=False) + "\n")
    atomic_write_text(out / CLAIMS_MD, study_markdown(inputs, checks))
