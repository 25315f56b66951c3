"""Does the B amplitude converge with the mesh when the contact penalty is held fixed?

The seat's penalty is ``ε = s · M / h`` (:func:`seatfem.contact.stiffness.default_penalty`,
``s = 10``, ``h`` the cushion's element size at the contact), so refining the mesh also stiffens
the contact. Where the cushion loses and regains contact under the IT each cycle (base
acceleration ``A(2πf)² > g``: above 9.1 Hz at A = 3 mm) the pressure peak at re-contact depends
on that stiffness, and a mesh sequence with ``ε ∝ 1/h`` mixes two refinements. This bench runs
the explicit 20 Hz points of ``bench/speed_accuracy_reference.py`` again with
``s = 10 · h / h_0`` (the penalty of the ``h_0`` = 12 mm mesh on every mesh) and prints both
sequences of the steady B amplitude side by side, with the Richardson verdict of each.

Results are appended to ``bench/results/fixed_penalty_runs.jsonl`` (a finished point is not run
again). Run: ``python bench/fixed_penalty.py [--cushion saf6060 elastic15000] [--frequency 20]``.
The last line printed is one JSON object.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from seatfem.study.richardson import richardson
from speed_accuracy_reference import RESULTS, load_runs, point, run_missing

OUT = Path(__file__).resolve().parent / "results" / "fixed_penalty_runs.jsonl"
SIZES = (0.03, 0.02, 0.012, 0.008)
#: The mesh whose penalty every mesh keeps, m.
H0 = 0.012


def fixed_penalty_points(cushion: str, frequency_hz: float) -> list[dict]:
    return [point(cushion, frequency_hz, "explicit", h, penalty_scale=round(10.0 * h / H0, 6))
            for h in SIZES]


def _sequence(runs: list[dict], cushion: str, frequency_hz: float, fixed: bool) -> dict:
    figure = "steady_amplitude_B_Pa"
    chosen = {}
    for r in runs:
        want = 10.0 * r.get("mesh_size_m", 0.0) / H0 if fixed else 10.0
        if (r.get("cushion") == cushion and r.get("frequency_hz") == frequency_hz
                and r.get("integrator") == "explicit" and r.get("cycles", 0) > 0
                and r.get("element") == "quad" and figure in r
                and abs(r["penalty_scale"] - want) < 1e-6):
            chosen.setdefault(r["mesh_size_m"], r[figure])
    values = {h: chosen[h] for h in SIZES if h in chosen}
    out = {"values_Pa": {f"{1e3 * h:g} mm": v for h, v in values.items()}}
    if len(values) >= 3:
        fine = sorted(values)[:3]
        out["richardson"] = richardson(fine, [values[h] for h in fine]).as_dict()
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cushion", nargs="+", default=["saf6060", "elastic15000"])
    parser.add_argument("--frequency", type=float, default=20.0)
    args = parser.parse_args()
    for cushion in args.cushion:
        run_missing(fixed_penalty_points(cushion, args.frequency), OUT)
    fixed, standard = load_runs(OUT), load_runs(RESULTS)
    report = {}
    for cushion in args.cushion:
        report[cushion] = {"penalty_10M_over_h": _sequence(standard, cushion, args.frequency, False),
                           "penalty_fixed_at_12mm": _sequence(fixed, cushion, args.frequency, True)}
        for name, seq in report[cushion].items():
            rich = seq.get("richardson", {})
            print(f"{cushion} {args.frequency:g} Hz {name}: {seq['values_Pa']} -> "
                  f"{rich.get('behaviour')}, extrapolated {rich.get('extrapolated')}, "
                  f"uncertainty {rich.get('uncertainty')}")
    print(json.dumps({"frequency_hz": args.frequency, **report}))


if __name__ == "__main__":
    main()
