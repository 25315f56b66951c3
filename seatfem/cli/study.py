"""``seatfem study``: the cushion × frequency study, on local processes or a Dask cluster.

Exit codes: 0 every case finished (or was finished before), 2 bad input, 3 some case failed
(after the others have run; one stderr line per failure), 130 interrupted (a rerun goes on).
"""

from __future__ import annotations

import signal
import sys
from contextlib import contextmanager

from seatfem.cli.parser import terminated
from seatfem.errors import InputError


def add_parser(sub) -> None:
    """Declare ``study`` on the subparsers ``sub``."""
    study = sub.add_parser("study", help="every cushion x every frequency, and the claims table")
    study.add_argument("--quick", action="store_true",
                       help="coarse mesh, 2 cycles and few outputs per case")
    study.add_argument("--cushions", nargs="+", default=None, metavar="C",
                       help="saf6060, elastic15000, elastic20000 (default: all three)")
    study.add_argument("--frequencies", nargs="+", type=float, default=None, metavar="F",
                       help="base frequencies, Hz (default: 0.1 1 10 20 30 50)")
    study.add_argument("--cycles", type=int, default=None, metavar="N",
                       help="cycles per case (50; 2 with --quick)")
    study.add_argument("--mesh-size", type=float, default=None, metavar="M",
                       help="far-field element size, m (default: each case's own)")
    study.add_argument("--integrator", default="auto", choices=("auto", "explicit", "implicit"),
                       help="auto (default): the cheapest that meets the accuracy target")
    study.add_argument("--accuracy", type=float, default=0.02, metavar="E",
                       help="accuracy target of auto: relative error on the pressure at B (0.02)")
    study.add_argument("--precision", default="float64", choices=("float64", "float32"),
                       help="explicit cases: floating-point type of the force path in the cycles "
                            "(float64, default; float32 pays off on fine meshes, see --mesh-size; "
                            "the settles and the HHT cases run float64)")
    where = study.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="local worker processes (default 2)")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="a Dask scheduler, e.g. tcp://host:8786, whose workers see --out "
                            "(pip install seatfem[dask])")
    study.add_argument("--quiet", action="store_true", help="no line per case on stderr")
    study.add_argument("--out", required=True, metavar="DIR", help="the study's directory")
    study.set_defaults(func=run_study_command)


@contextmanager
def dask_executor(address: str, timeout_s: float = 10.0):
    """The executor of a Dask cluster's client (``distributed.Client(address)``), closed on exit.

    Raises
    ------
    InputError
        Without dask.distributed, or when no scheduler answers at ``address``.
    """
    try:
        import distributed
    except ImportError:
        raise InputError(f"--scheduler = {address!r} is not allowed: dask.distributed is not "
                         f"installed (pip install seatfem[dask])") from None
    try:
        client = distributed.Client(address, timeout=timeout_s)
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"--scheduler = {address!r} is not allowed: no Dask scheduler "
                         f"answered there ({' '.join(str(exc).split())})") from None
    try:
        yield client.get_executor()
    finally:
        client.close()


def run_study_command(args) -> int:
    """Run the study; print the claims table; exit code as in the module docstring."""
    from seatfem.study.claims import claims_markdown
    from seatfem.study.cushions import Cushion
    from seatfem.study.cases import STUDY_FREQUENCIES_HZ, study_cases
    from seatfem.study.sweep import run_study

    cases = study_cases(args.cushions or tuple(Cushion), args.frequencies or STUDY_FREQUENCIES_HZ)
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers = {args.workers} is not allowed: must be >= 1")
    options = dict(quick=args.quick, cycles=args.cycles, integrator=args.integrator,
                   mesh_size=args.mesh_size, accuracy_target=args.accuracy,
                   precision=args.precision, progress=not args.quiet)
    previous = signal.signal(signal.SIGTERM, terminated)
    try:
        if args.scheduler is not None:
            with dask_executor(args.scheduler) as executor:
                result = run_study(args.out, cases, executor=executor, **options)
        else:
            result = run_study(args.out, cases, workers=args.workers, **options)
    except KeyboardInterrupt:
        print(f"seatfem: interrupted: run the same command again to go on (finished cases are "
              f"skipped, started ones resume from their checkpoints in {args.out})",
              file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
    print(claims_markdown(result.claims), end="", flush=True)
    counts = {s: sum(o.status == s for o in result.outcomes)
              for s in ("finished", "skipped", "failed")}
    print(f"{counts['finished']} finished, {counts['skipped']} skipped, {counts['failed']} "
          f"failed; study.json and claims.md in {result.out_dir}", flush=True)
    for outcome in result.failed:
        print(f"seatfem: case {outcome.case.name} failed: {outcome.error}", file=sys.stderr)
    return 3 if result.failed else 0
