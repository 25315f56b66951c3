"""``seatfem run [SCENE.toml]``: one case of the study — settle, then N cycles of base motion.

Without a scene file the run takes the defaults of :mod:`seatfem.study.scene_file` (the
paper's scene, SAF 6060, 20 Hz, 50 cycles, central differences); options given on the command
line override the file's keys. Every run writes the inputs it resolved to as ``scene.toml``
into ``--out``, so ``seatfem run DIR/scene.toml --out DIR2`` repeats it.
"""

from __future__ import annotations

import signal
import sys
import warnings

from seatfem.cli.parser import terminated

#: Options that set a key of the scene file: (dest, table, key).
FILE_KEYS = (("cushion", "materials", "cushion"), ("frequency", "run", "frequency_hz"),
             ("cycles", "run", "cycles"), ("settle", "run", "settle_time_s"),
             ("mesh_size", "run", "mesh_size_m"), ("integrator", "run", "integrator"),
             ("increments_per_cycle", "run", "increments_per_cycle"),
             ("element", "run", "element"), ("accuracy", "run", "accuracy_target"),
             ("mass_scaling", "run", "mass_scaling"), ("precision", "run", "precision"))


def add_parser(sub) -> None:
    """Declare ``run`` on the subparsers ``sub``."""
    run = sub.add_parser("run", help="one case: settle, then cycles of base motion")
    run.add_argument("scene", nargs="?", default=None,
                     help="scene file (TOML); the options below override its keys")
    run.add_argument("--cushion", help="saf6060 (default), elastic15000 or elastic20000")
    run.add_argument("--frequency", type=float, help="base frequency, Hz (20)")
    run.add_argument("--cycles", type=int,
                     help="cycles after the settle (the scene's n_cycles, 50; 2 with --quick; "
                          "0: settle only)")
    run.add_argument("--settle", type=float, help="settle time, s (15)")
    run.add_argument("--mesh-size", type=float,
                     help="far-field element size, m (0.012; 0.03 with --quick; the chooser's "
                          "with --integrator auto)")
    run.add_argument("--integrator", choices=("auto", "explicit", "implicit"),
                     help="explicit: central differences (default); implicit: HHT-alpha; "
                          "auto: the integrator, mesh size and increments that reach --accuracy "
                          "at the least cost")
    run.add_argument("--increments-per-cycle", type=int,
                     help="implicit: HHT increments per period (default: one per output); "
                          "more than the outputs are rounded up to a multiple of them, fewer "
                          "record one output per increment")
    run.add_argument("--element", choices=("quad", "tri"),
                     help="quad: Quad4R on quadrilaterals (default); tri: Tri3 on triangles")
    run.add_argument("--accuracy", type=float,
                     help="auto: relative error on the pressure at B to aim at (0.02)")
    run.add_argument("--mass-scaling", type=float,
                     help="explicit: scale element masses so that every element's stable step "
                          "is at least this multiple of the smallest (>= 1; default: the "
                          "chooser's with --integrator auto, else 1, none)")
    run.add_argument("--precision", choices=("float64", "float32"),
                     help="explicit: floating-point type of the force path in the cycles "
                          "(float64, default; float32 pays off on fine meshes; the settle "
                          "runs float64)")
    run.add_argument("--quick", action="store_true", help="coarse mesh, few cycles and outputs")
    run.add_argument("--resume", action="store_true", help="go on from the checkpoint in --out")
    run.add_argument("--no-progress", action="store_true", help="no progress bars")
    run.add_argument("--out", required=True, help="output directory")
    run.set_defaults(func=run_one)


def resolve(args):
    """The :class:`~seatfem.study.scene_file.SceneFile` of the file and the options (checked)."""
    from seatfem.study.scene_file import read_scene_tables, scene_file_from

    tables = read_scene_tables(args.scene) if args.scene else {}
    given = [(table, key, getattr(args, dest)) for dest, table, key in FILE_KEYS
             if getattr(args, dest) is not None]
    if args.quick:
        given.append(("run", "quick", True))
    for table, key, value in given:
        tables.setdefault(table, {})[key] = value
    where = args.scene or "command line"
    if args.scene and given:
        where += " with the command-line options"
    return scene_file_from(tables, where)


def one_line_warning(message, category, filename, lineno, file=None, line=None):
    """Show a warning as one line ``seatfem: warning: ...`` on stderr (no source line)."""
    print(f"seatfem: warning: {message}", file=sys.stderr, flush=True)


def run_one(args) -> int:
    """Run the case; print one line with the settled and vibrating pressure at B."""
    from seatfem.study.run import run_case

    scene_file = resolve(args)
    shown = warnings.showwarning
    previous = signal.signal(signal.SIGTERM, terminated)   # a kill writes the rows so far too
    try:
        warnings.showwarning = one_line_warning
        result = run_case(**scene_file.run_kwargs(), out_dir=args.out, resume=args.resume,
                          progress=not args.no_progress)
    except KeyboardInterrupt:
        print(f"seatfem: interrupted: run again with --resume to go on from the last checkpoint "
              f"in {args.out}", file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
        warnings.showwarning = shown
    s = result.summary
    single = ", float32" if s["inputs"]["precision"] == "float32" else ""
    cycles = s["inputs"]["cycles"]
    amplitude = (f"B amplitude {s['pressure_B']['amplitude_Pa']:.4g} Pa" if cycles
                 else "settle only, no vibration")
    print(f"{'resumed' if result.resumed else 'ran'} {s['inputs']['cushion']} at "
          f"{s['inputs']['frequency_hz']:g} Hz, {cycles} cycle{'' if cycles == 1 else 's'} in "
          f"{s['wall_s']['total']:.1f} s: settled B {s['settled']['pressure_B_Pa']:.4g} Pa, "
          f"{amplitude} ({s['inputs']['integrator']}{single}, "
          f"mesh {s['inputs']['mesh_size_m']:g} m); outputs in {result.out_dir}", flush=True)
    return 0
