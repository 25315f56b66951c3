"""``seatfem verify [--json]``: run every verification problem and print a table."""

from __future__ import annotations

import json


def add_parser(sub) -> None:
    """Declare ``verify`` on the subparsers ``sub``."""
    verify = sub.add_parser("verify", help="run every verification problem")
    verify.add_argument("--json", action="store_true", help="print the records as one JSON list")
    verify.set_defaults(func=run_verify)


def run_verify(args) -> int:
    """Print one line per record (or the JSON list); exit code 1 if any failed."""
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
