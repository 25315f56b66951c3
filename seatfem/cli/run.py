"""``seatfem run``: one case of the study — settle, then N cycles of base motion."""

from __future__ import annotations

import signal
import sys
import warnings

#: Cycles of a ``run`` without ``--cycles``: the study's 50, or 2 with ``--quick``.
RUN_CYCLES, QUICK_CYCLES = 50, 2


def add_parser(sub) -> None:
    """Declare ``run`` on the subparsers ``sub``."""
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
                          "auto: the integrator, mesh size and increments that reach --accuracy "
                          "at the least cost")
    run.add_argument("--increments-per-cycle", type=int, default=None,
                     help="implicit: HHT increments per period (default: one per output); "
                          "more than the outputs are rounded up to a multiple of them, fewer "
                          "record one output per increment")
    run.add_argument("--element", default="quad", choices=("quad", "tri"),
                     help="quad: Quad4R on quadrilaterals (default); tri: Tri3 on triangles")
    run.add_argument("--accuracy", type=float, default=0.02,
                     help="auto: relative error on the pressure at B to aim at (0.02)")
    run.add_argument("--quick", action="store_true", help="coarse mesh, few cycles and outputs")
    run.add_argument("--resume", action="store_true", help="go on from the checkpoint in --out")
    run.add_argument("--no-progress", action="store_true", help="no progress bars")
    run.add_argument("--out", required=True, help="output directory")
    run.set_defaults(func=run_one)


def terminated(signum, frame):
    """SIGTERM handler: stop like Ctrl-C, so the run writes its outputs on the way out."""
    raise KeyboardInterrupt


def one_line_warning(message, category, filename, lineno, file=None, line=None):
    """Show a warning as one line ``seatfem: warning: ...`` on stderr (no source line)."""
    print(f"seatfem: warning: {message}", file=sys.stderr, flush=True)


def run_one(args) -> int:
    """Run the case; print one line with the settled and vibrating pressure at B."""
    from seatfem.study.run import run_case

    cycles = args.cycles if args.cycles is not None else (QUICK_CYCLES if args.quick else RUN_CYCLES)
    shown = warnings.showwarning
    previous = signal.signal(signal.SIGTERM, terminated)   # a kill writes the rows so far too
    try:
        warnings.showwarning = one_line_warning
        result = run_case(cushion=args.cushion, frequency_hz=args.frequency, cycles=cycles,
                          settle_time=args.settle, mesh_size=args.mesh_size,
                          integrator=args.integrator, out_dir=args.out, quick=args.quick,
                          resume=args.resume, progress=not args.no_progress,
                          increments_per_cycle=args.increments_per_cycle, element=args.element,
                          accuracy_target=args.accuracy)
    except KeyboardInterrupt:
        print(f"seatfem: interrupted: run again with --resume to go on from the last checkpoint "
              f"in {args.out}", file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
        warnings.showwarning = shown
    s = result.summary
    print(f"{'resumed' if result.resumed else 'ran'} {s['inputs']['cushion']} at "
          f"{s['inputs']['frequency_hz']:g} Hz, {s['inputs']['cycles']} cycles in "
          f"{s['wall_s']['total']:.1f} s: settled B {s['settled']['pressure_B_Pa']:.4g} Pa, "
          f"B amplitude {s['pressure_B']['amplitude_Pa']:.4g} Pa ({s['inputs']['integrator']}, "
          f"mesh {s['inputs']['mesh_size_m']:g} m); outputs in {result.out_dir}", flush=True)
    return 0
