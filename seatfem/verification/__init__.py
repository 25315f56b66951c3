"""Verification problems: each one compares a computed number with theory or a benchmark.

Every problem is a plain function with no required arguments that returns a :class:`Record`.
Tests, tutorials and ``seatfem verify`` call the same functions, so a number quoted in a
tutorial is the number the test suite checks.

Each topic module (``materials``, ``elements``, ...) lists its problems in ``PROBLEMS``;
:func:`all_problems` gathers them.
"""

from __future__ import annotations

from seatfem.verification.record import Record, relative_error

__all__ = ["Record", "relative_error", "all_problems"]


def all_problems() -> list:
    """Return every verification function of every topic, in a stable order."""
    import importlib
    import pkgutil

    import seatfem.verification as package

    problems = []
    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
        if info.name == "record":
            continue
        module = importlib.import_module(f"{package.__name__}.{info.name}")
        problems.extend(getattr(module, "PROBLEMS", []))
    return problems
