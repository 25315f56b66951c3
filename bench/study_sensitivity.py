"""How far a round-off-sized change moves a finished study's results: the floor under its errors.

Each case of a study (``seatfem study`` or ``seatfem figures``, default ``runs/study``) is run
again from the ``scene.toml`` it wrote, once exactly (``--repeat``: it must give the same B
amplitude, which shows the rerun is the same run) and once with the settle made ``--shift``
seconds longer (default 1 µs: the drive then starts from a settled state that differs by about
round-off; the bench records the relative change of the settled pressure at B, IT displacement
and contact force, 5e-14 to 4e-12 in the figures' study). The relative change of the B
amplitude over the case's cycles is what any change of that size does to that case — float32
arithmetic, another compiler, another summation order.
A difference between two settings that is not larger than it says nothing about which one is
closer to the truth.

It also compares the two histories of the total contact force: the first cycle in which they
differ by more than 1 % of its range, and their largest difference over the last 10 cycles.

Measured on the figures' study (``bench/results/study_sensitivity.json``): the HHT cases and
SAF 6060's explicit ones moved by 1e-10 or less, and their histories never part (≤ 3e-9 of the
range: the foam's Prony series damps a small change away). The elastic cushions' explicit cases
at 10–50 Hz moved by 2e-5 to 2.8e-3, and their histories part: the difference grows
geometrically, by 2.8, 6.6 and 15 times a cycle on Elastic 15000 at 10, 20 and 50 Hz (at 50 Hz:
3e-5 N in cycle 1, 3e-3 N in cycle 3, 1.7 N in cycle 5) and faster on Elastic 20000, until it
passes 1 % of the range in cycle 2 to 20 and stays there (0.8–12 % over the last 10 cycles). Their response is chaotic: instant by instant no run of them can be repeated
under any small change, and only statistics such as the B amplitude over 10 cycles hold, to a
fraction of a percent. Friction is not what amplifies: with ``friction = 0`` in the scene file
Elastic 15000 at 50 Hz still moved by 1.2e-3.

``--against DIR`` puts a second study of the same cases beside it (for instance one run with
``seatfem study --precision float32``): the change from this study to that one, case by case.

Run: ``python bench/study_sensitivity.py [--study runs/study] [--shift 1e-6] [--workers 2]
[--cases saf6060_50hz ...] [--repeat] [--against DIR] [--scratch DIR] [--results FILE]``. It
takes about as long as the study did. The last line printed is one JSON object, also written to
``--results``: by default ``bench/results/study_sensitivity.json`` for a run over every case, and
``bench/results/study_sensitivity_cases.json`` for a run with ``--cases`` (so that a partial
run never replaces the full record).
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from seatfem.study.scene_file import read_scene_tables

RESULTS = Path(__file__).resolve().parent / "results" / "study_sensitivity.json"
#: where a run over some of the cases (``--cases``) writes its record by default
CASES_RESULTS = RESULTS.with_name("study_sensitivity_cases.json")


def b_amplitude(case_dir: Path) -> float:
    """The B amplitude (Pa) in a case directory's ``summary.json``."""
    return json.loads((case_dir / "summary.json").read_text())["pressure_B"]["amplitude_Pa"]


def history(case_dir: Path) -> list[dict]:
    """The rows of ``history.csv`` (the first is the settled state)."""
    with open(case_dir / "history.csv", newline="") as f:
        return list(csv.DictReader(f))


def parting(original: list[dict], shifted: list[dict], frequency_hz: float) -> dict:
    """When and how far two histories of the same case part, by the total contact force: the
    first cycle in which they differ by more than 1 % of its range (None: never), and their
    largest difference over the last 10 cycles over that range. Rows are compared by index
    (both runs sample the same phases of their drives)."""
    n = min(len(original), len(shifted))
    force = np.array([[float(r["contact_force_N"]) for r in rows[:n]] for rows in (original, shifted)])
    time = np.array([float(r["time_s"]) for r in original[:n]])
    cycle = np.floor((time - time[0]) * frequency_hz).astype(int)
    gap, span = np.abs(force[1] - force[0]), np.ptp(force[0])
    parted = np.flatnonzero(gap > 0.01 * span)
    last = cycle >= cycle.max() - 9
    return {"parted_at_cycle": int(cycle[parted[0]]) if parted.size else None,
            "last_cycles_difference": float(gap[last].max() / span)}


def rerun(scene: Path, out: Path, settle_s: float | None) -> tuple[float, float]:
    """``seatfem run scene [--settle settle_s] --out out``; ``(B amplitude, wall s)``."""
    settle = [] if settle_s is None else ["--settle", repr(settle_s)]
    command = [sys.executable, "-m", "seatfem.cli", "run", str(scene), *settle, "--no-progress",
               "--out", str(out)]
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} exited {done.returncode}: {done.stderr.strip()}")
    return b_amplitude(out), time.perf_counter() - started


def case_dirs(study: Path, names: list[str] | None) -> list[Path]:
    """The finished cases of ``study`` (those with a summary and a scene file), or ``names``."""
    found = sorted(d for d in study.iterdir()
                   if (d / "summary.json").exists() and (d / "scene.toml").exists())
    if names:
        missing = sorted(set(names) - {d.name for d in found})
        if missing:
            raise SystemExit(f"--cases: {', '.join(missing)} not finished in {study}")
        found = [d for d in found if d.name in names]
    if not found:
        raise SystemExit(f"--study = {str(study)!r}: no finished case there (run seatfem figures)")
    return found


def measure(case: Path, scratch: Path, shift_s: float, repeat: bool, against: Path | None) -> dict:
    """One case's row: its B amplitude, the rerun's, the shifted rerun's, and ``against``'s."""
    settle_s = read_scene_tables(case / "scene.toml")["run"]["settle_time_s"]
    inputs = json.loads((case / "summary.json").read_text())["inputs"]
    row = {"case": case.name, "integrator": inputs["integrator"],
           "precision": inputs["precision"], "amplitude_Pa": b_amplitude(case)}
    if repeat:
        row["repeat_Pa"], row["repeat_wall_s"] = rerun(case / "scene.toml", scratch / f"{case.name}_repeat", None)
        row["repeat_change"] = row["repeat_Pa"] / row["amplitude_Pa"] - 1.0
    row["shifted_Pa"], row["shifted_wall_s"] = rerun(case / "scene.toml", scratch / f"{case.name}_shifted",
                                                     settle_s + shift_s)
    row["shift_change"] = row["shifted_Pa"] / row["amplitude_Pa"] - 1.0
    # the size of the perturbation itself (the settled state, before the drive), and where
    # the two histories part
    before, after = history(case), history(scratch / f"{case.name}_shifted")
    row["settled_changes"] = {k: float(after[0][k]) / float(before[0][k]) - 1.0
                              for k in ("pressure_B_Pa", "it_displacement_y_m", "contact_force_N")}
    row |= parting(before, after, inputs["frequency_hz"])
    if against is not None:
        other = against / case.name
        row["against_Pa"] = b_amplitude(other)
        row["against_precision"] = json.loads((other / "summary.json").read_text())["inputs"]["precision"]
        row["against_change"] = row["against_Pa"] / row["amplitude_Pa"] - 1.0
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--study", type=Path, default=Path("runs/study"))
    parser.add_argument("--shift", type=float, default=1e-6, help="settle lengthened by, s")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--cases", nargs="+", default=None)
    parser.add_argument("--repeat", action="store_true", help="also rerun each case unchanged")
    parser.add_argument("--against", type=Path, default=None, help="a second study of the cases")
    parser.add_argument("--scratch", type=Path, default=None, help="where the reruns go (a temp dir)")
    parser.add_argument("--results", type=Path, default=None,
                        help="where the JSON record goes (default: see the module docstring)")
    args = parser.parse_args()
    cases = case_dirs(args.study, args.cases)
    with tempfile.TemporaryDirectory() as temp, ThreadPoolExecutor(args.workers) as pool:
        scratch = args.scratch or Path(temp)
        rows = list(pool.map(lambda c: measure(c, scratch, args.shift, args.repeat, args.against), cases))
    header = f"{'case':22s} {'integrator':10s} {'B amplitude':>12s} {'shifted':>12s} {'change':>10s}"
    print(header + ("   against (precision)   change" if args.against else ""))
    for r in rows:
        line = (f"{r['case']:22s} {r['integrator']:10s} {r['amplitude_Pa']:12.4f} "
                f"{r['shifted_Pa']:12.4f} {r['shift_change']:+10.2e}"
                f"  (settled B {r['settled_changes']['pressure_B_Pa']:+.0e}; histories part at "
                f"cycle {r['parted_at_cycle']}, last 10 cycles {r['last_cycles_difference']:.1e})")
        if args.against:
            line += f"   {r['against_Pa']:12.4f} ({r['against_precision']}) {r['against_change']:+10.2e}"
        if "repeat_change" in r:
            line += f"   repeat {r['repeat_change']:+.1e}"
        print(line)
    record = {"study": str(args.study), "shift_s": args.shift, "cases": rows,
              "largest_shift_change": max(abs(r["shift_change"]) for r in rows)}
    if args.against:
        record["against"] = str(args.against)
        record["largest_against_change"] = max(abs(r["against_change"]) for r in rows)
        record["against_within_shift"] = [r["case"] for r in rows
                                          if abs(r["against_change"]) <= abs(r["shift_change"])]
    results = args.results or (RESULTS if args.cases is None else CASES_RESULTS)
    results.parent.mkdir(parents=True, exist_ok=True)
    results.write_text(json.dumps(record, indent=1) + "\n")
    print(json.dumps(record))


if __name__ == "__main__":
    main()
