"""The seatfem command line: verify the methods, run one case or a study, redraw the figures.

    seatfem verify     run every verification problem and print a table
    seatfem figures    regenerate the figures in figures/
    seatfem run        one case: settle, then cycles of base motion
    seatfem study      every cushion x frequency, and the claims table

``seatfem COMMAND --help`` lists each command's options (they are declared once, in the
command's module). Each subcommand lives in its own module (:mod:`seatfem.cli.verify`,
:mod:`seatfem.cli.figures`, :mod:`seatfem.cli.run`, :mod:`seatfem.cli.study`) with an
``add_parser(subparsers)`` that declares its options and the function that runs it. Errors in
the input exit with code 2 and one line on stderr; a numerical failure exits with code 3 and
names the time, step and element or node where it happened.
"""

from __future__ import annotations

import argparse
import sys

from seatfem.cli import figures, run, study, verify
from seatfem.cli.parser import Parser
from seatfem.errors import InputError, NumericalFailure


#: the exit codes, shown under ``seatfem --help``
EXIT_CODES = ("exit codes: 0 done, 1 a verification failed, 2 bad input (one line naming the "
              "parameter), 3 numerical failure (with the time, step and element or node), "
              "130 interrupted")


def build_parser() -> argparse.ArgumentParser:
    """The parser of every subcommand."""
    parser = Parser(prog="seatfem", description=__doc__.split("\n\n")[0], epilog=EXIT_CODES)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    verify.add_parser(sub)
    figures.add_parser(sub)
    run.add_parser(sub)
    study.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit code (0 ok, 1 a verification failed, 2 bad input,
    3 numerical failure, 130 interrupted)."""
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
