"""``seatfem figures [--quick] [--out DIR]``: regenerate every figure (the README's main job)."""

from __future__ import annotations

from pathlib import Path

from seatfem.errors import InputError


def add_parser(sub) -> None:
    """Declare ``figures`` on the subparsers ``sub``."""
    figures = sub.add_parser("figures", help="regenerate the figures")
    figures.add_argument("--quick", action="store_true", help="coarse, fast versions (for tests)")
    figures.add_argument("--out", default="figures", help="output directory (default: figures)")
    figures.set_defaults(func=run_figures)


def run_figures(args) -> int:
    """Make every figure in ``--out``, printing each path as it is written."""
    from seatfem.figures import make_all

    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"--out {out}: cannot create the directory ({exc.strerror})") from None
    for path in make_all(out, quick=args.quick):
        print(f"wrote {path}", flush=True)
    return 0
