"""The argument parser of the command line: one line and exit code 2 on a usage error."""

from __future__ import annotations

import argparse
import sys


class Parser(argparse.ArgumentParser):
    """An :class:`argparse.ArgumentParser` whose errors print one line (no usage dump) and exit
    with code 2."""

    def error(self, message: str):
        print(f"seatfem: error: {message}", file=sys.stderr)
        raise SystemExit(2)
