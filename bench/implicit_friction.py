"""Newton on the seat with friction: iterations and wall time per vibration cycle, old and new.

From a settled seat (a checkpoint of ``seatfem run --cycles 0``, made here when missing) it
runs one cycle of base vibration on HHT (α = −0.05, ``--increments`` per cycle, the step
capped at T/N as the study does) for each cushion and frequency, twice:

* ``before``: Newton starts from the constant-acceleration extrapolation and the friction
  tangent is the consistent one in every slip (``start_from="extrapolated"``,
  ``slip_tangent="consistent"``);
* ``after``: the defaults (start from the last converged displacements; secant tangent for
  pairs slipping against their start-of-increment friction force).

Both solve the same equations to the same tolerance; only the Newton path differs (the step
regrowth after a cut is in both). Where ``before`` had to cut, its increments and hence its
HHT answer differ a little. Printed per
case: wall time per cycle (median of ``--repeats``), increments tried and failed, Newton
iterations per accepted increment, the smallest increment, and the pressure at B at the end
of the cycle under both settings (equal where the increments were). Figures of a run:
``bench/results/implicit_friction.json``.

Run: ``python bench/implicit_friction.py [--mesh-size 0.02] [--frequencies 1 10]
[--cushions saf6060 elastic20000] [--repeats 1] [--cache DIR]``. Last line: JSON.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import pickle  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from seatfem.analysis import Analysis, Step  # noqa: E402
from seatfem.integrators.newmark import HHT  # noqa: E402
from seatfem.integrators.step_control import StepControl  # noqa: E402
from seatfem.scene import PaperScene  # noqa: E402
from seatfem.study.run import run_case  # noqa: E402
from seatfem.study.seat_model import build_seat_model  # noqa: E402


@dataclass
class CountingHHT(HHT):
    """HHT that records every increment it tries: (dt, iterations or None when it failed)."""

    def __post_init__(self):
        super().__post_init__()
        self.tries = []

    def increment(self, system, start, dt, mass, f_old):
        attempt = super().increment(system, start, dt, mass, f_old)
        self.tries.append((dt, None if attempt is None else attempt[2]))
        return attempt


def settled(cushion: str, mesh_size: float, cache: Path):
    """The settled checkpoint of ``cushion`` at ``mesh_size`` (settled once, then cached)."""
    out = cache / f"settled_{cushion}_{mesh_size:g}"
    if not (out / "checkpoint.pkl").exists():
        run_case(cushion=cushion, frequency_hz=1.0, cycles=0, mesh_size=mesh_size,
                 integrator="implicit", out_dir=str(out), progress=False)
    with open(out / "checkpoint.pkl", "rb") as handle:
        return pickle.load(handle)


def one_cycle(checkpoint, cushion, frequency, mesh_size, increments, new: bool):
    seat = build_seat_model(PaperScene(), cushion, frequency_hz=frequency, mesh_size=mesh_size)
    seat.contact.slip_tangent = "reversed" if new else "consistent"
    dt = 1.0 / frequency / increments
    integrator = CountingHHT(step_control=StepControl(initial=dt, maximum=dt),
                             start_from="previous" if new else "extrapolated")
    t0 = time.perf_counter()
    end = Analysis(seat.model, [Step("cycle", 1.0 / frequency, integrator)],
                   quiet=True).run(start=checkpoint.solution).final
    wall = time.perf_counter() - t0
    its = [n for _, n in integrator.tries if n is not None]
    report = seat.contact.report(seat.model.current_positions(end.q),
                                 end.system_state.contacts[0])
    return dict(wall_s=wall, tries=len(integrator.tries), failed=len(integrator.tries) - len(its),
                iterations_per_increment=float(np.mean(its)),
                smallest_increment_s=min(h for h, _ in integrator.tries),
                peak_pressure_Pa=float(report.pressure.max()))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh-size", type=float, default=0.02)
    parser.add_argument("--frequencies", type=float, nargs="+", default=[1.0, 10.0])
    parser.add_argument("--cushions", nargs="+", default=["saf6060", "elastic20000"])
    parser.add_argument("--increments", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--cache", default="/tmp/seatfem_bench_implicit_friction")
    args = parser.parse_args()
    cache = Path(args.cache)
    cache.mkdir(parents=True, exist_ok=True)
    figures = {}
    for cushion in args.cushions:
        checkpoint = settled(cushion, args.mesh_size, cache)
        for frequency in args.frequencies:
            for label, new in (("before", False), ("after", True)):
                runs = [one_cycle(checkpoint, cushion, frequency, args.mesh_size, args.increments,
                                  new) for _ in range(args.repeats)]
                row = dict(runs[-1], wall_s=statistics.median(r["wall_s"] for r in runs))
                key = f"{cushion}_{frequency:g}Hz_{label}"
                figures[key] = row
                print(f"{key:28s} {row['wall_s']:7.2f} s/cycle  tries {row['tries']:3d}  failed "
                      f"{row['failed']:2d}  it/incr {row['iterations_per_increment']:5.2f}  "
                      f"min dt {row['smallest_increment_s']:.2e} s  p_max "
                      f"{row['peak_pressure_Pa']:.1f} Pa", flush=True)
    print(json.dumps({k: {n: round(v, 6) if isinstance(v, float) else v for n, v in row.items()}
                      for k, row in figures.items()}))


if __name__ == "__main__":
    main()
