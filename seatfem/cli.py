"""The ``seatfem`` command line.

    seatfem verify [--json]        run every verification problem and print a table
    seatfem figures [--quick]      regenerate the figures in figures/

Errors in the input exit with code 2 and one line on stderr; a numerical failure exits with
code 3 and names the time, step and element or node where it happened.
"""

from __future__ import annotations

import argparse
import json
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
