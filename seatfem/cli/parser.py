"""The command line's shared parts: the argument parser (one line and exit code 2 on a usage
error) and the SIGTERM handler."""

from __future__ import annotations

import argparse
import sys


class Parser(argparse.ArgumentParser):
    """An :class:`argparse.ArgumentParser` whose errors print one line (no usage dump) and exit
    with code 2."""

    def error(self, message: str):
        print(f"seatfem: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def terminated(signum, frame):
    """SIGTERM handler: stop like Ctrl-C, so a run or a study writes what it has done on the
    way out (a kill then resumes like an interrupt)."""
    raise KeyboardInterrupt
