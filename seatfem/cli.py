"""The ``seatfem`` command line.

    seatfem verify [--json]        run every verification problem and print a table
    seatfem figures [--quick]      regenerate the figures in figures/
    seatfem run [--cushion C] [--frequency HZ] [--cycles N] [--settle S] [--mesh-size M]
                [--integrator explicit|implicit] [--quick] [--resume] --out DIR
                                   one case: settle, then N cycles of base motion

Errors in the input exit with code 2 and one line on stderr; a numerical failure exits with
code 3 and names the time, step and element or node where it happened.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path

from seatfem.errors import InputError, NumericalFailure


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit code 2, no usage dump
        print(f"seatfem: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def _verify(args) -> int:
    from seatfem.verification import all_problems

    records = []
    for problem in all_problems():
        records.append(problem())
        if not args.json:
            r = records[-1]
            print(f"{'PASS' if r.passed else 'FAIL'}  {r.name:<48s} computed {r.computed:<13.6g} "
                  f"reference {r.reference:<13.6g} error {r.error:<10.3g} tol {r.tolerance:<8.3g} {r.unit}",
                  flush=True)
    failed = sum(not r.passed for r in records)
    if args.json:
        print(json.dumps([r.as_dict() for r in records], indent=1))
    else:
        print(f"{len(records) - failed} passed, {failed} failed")
    return 1 if failed else 0


def _figures(args) -> int:
    from seatfem.figures import make_all

    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"--out {out}: cannot create the directory ({exc.strerror})") from None
    for path in make_all(out, quick=args.quick):
        print(f"wrote {path}", flush=True)
    return 0


#: Cycles of a ``run`` without ``--cycles``: the study's 50, or 2 with ``--quick``.
RUN_CYCLES, QUICK_CYCLES = 50, 2


def _terminated(signum, frame):
    """SIGTERM handler: stop like Ctrl-C, so the run writes its outputs on the way out."""
    raise KeyboardInterrupt


def _run(args) -> int:
    from seatfem.study.run import run_case

    if args.integrator == "auto":
        raise InputError("--integrator = 'auto' is not available yet: use explicit or implicit")
    cycles = args.cycles if args.cycles is not None else (QUICK_CYCLES if args.quick else RUN_CYCLES)
    previous = signal.signal(signal.SIGTERM, _terminated)   # a kill writes the rows so far too
    try:
        result = run_case(cushion=args.cushion, frequency_hz=args.frequency, cycles=cycles,
                          settle_time=args.settle, mesh_size=args.mesh_size,
                          integrator=args.integrator, out_dir=args.out, quick=args.quick,
                          resume=args.resume, progress=not args.no_progress)
    except KeyboardInterrupt:
        print(f"seatfem: interrupted: run again with --resume to go on from the last checkpoint "
              f"in {args.out}", file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
    s = result.summary
    print(f"{'resumed' if result.resumed else 'ran'} {s['inputs']['cushion']} at "
          f"{s['inputs']['frequency_hz']:g} Hz, {s['inputs']['cycles']} cycles in "
          f"{s['wall_s']['total']:.1f} s: settled B {s['settled']['pressure_B_Pa']:.4g} Pa, "
          f"B amplitude {s['pressure_B']['amplitude_Pa']:.4g} Pa; outputs in {result.out_dir}",
          flush=True)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="seatfem", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    verify = sub.add_parser("verify", help="run every verification problem")
    verify.add_argument("--json", action="store_true", help="print the records as one JSON list")
    verify.set_defaults(func=_verify)
    figures = sub.add_parser("figures", help="regenerate the figures")
    figures.add_argument("--quick", action="store_true", help="coarse, fast versions (for tests)")
    figures.add_argument("--out", default="figures", help="output directory (default: figures)")
    figures.set_defaults(func=_figures)
    run = sub.add_parser("run", help="one case: settle, then cycles of base motion")
    run.add_argument("--cushion", default="saf6060",
                     help="saf6060 (default), elastic15000 or elastic20000")
    run.add_argument("--frequency", type=float, default=20.0, help="base frequency, Hz (20)")
    run.add_argument("--cycles", type=int, default=None,
                     help=f"cycles after the settle ({RUN_CYCLES}; {QUICK_CYCLES} with --quick; "
                          "0: settle only)")
    run.add_argument("--settle", type=float, default=None, help="settle time, s (15)")
    run.add_argument("--mesh-size", type=float, default=None,
                     help="far-field element size, m (0.012; 0.03 with --quick)")
    run.add_argument("--integrator", default="explicit", choices=("auto", "explicit", "implicit"),
                     help="explicit: central differences (default); implicit: HHT-alpha; "
                          "auto: not available yet")
    run.add_argument("--quick", action="store_true", help="coarse mesh, few cycles and outputs")
    run.add_argument("--resume", action="store_true", help="go on from the checkpoint in --out")
    run.add_argument("--no-progress", action="store_true", help="no progress bars")
    run.add_argument("--out", required=True, help="output directory")
    run.set_defaults(func=_run)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"seatfem: error: {exc}", file=sys.stderr)
        return 2
    except NumericalFailure as exc:
        print(f"seatfem: numerical failure: {exc}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("seatfem: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
