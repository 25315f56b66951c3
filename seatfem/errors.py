"""Exceptions shared by the whole package.

Two kinds of failure are kept apart:

* :class:`InputError` — the user asked for something invalid (a negative thickness, an unknown
  cushion). It is a :class:`ValueError`, its message is one line that names the parameter and the
  allowed range, and the command line turns it into exit code 2.
* :class:`NumericalFailure` — a valid model failed while it ran (NaN, an inverted element,
  divergence). It carries *where* it happened: simulated time, step number, and the element or
  node. The command line turns it into exit code 3.
"""

from __future__ import annotations


class InputError(ValueError):
    """Invalid user input; the message names the parameter, the value and what is allowed."""


def check_range(name: str, value: float, low: float | None = None, high: float | None = None,
                *, low_open: bool = False, high_open: bool = False) -> float:
    """Return ``value`` as float or raise :class:`InputError` naming ``name`` and the range.

    >>> check_range("thickness", 1.0, 0.0, low_open=True)
    1.0
    >>> check_range("thickness", -1.0, 0.0, low_open=True)
    Traceback (most recent call last):
    ...
    seatfem.errors.InputError: thickness = -1.0 is not allowed: must be > 0.0
    """
    v = float(value)
    bad = v != v  # NaN
    if low is not None:
        bad |= v <= low if low_open else v < low
    if high is not None:
        bad |= v >= high if high_open else v > high
    if bad:
        parts = []
        if low is not None:
            parts.append(f"{'>' if low_open else '>='} {low}")
        if high is not None:
            parts.append(f"{'<' if high_open else '<='} {high}")
        raise InputError(f"{name} = {value!r} is not allowed: must be {' and '.join(parts)}")
    return v


class NumericalFailure(RuntimeError):
    """A run stopped because the numbers went bad.

    Parameters
    ----------
    reason : str
        What went wrong, e.g. ``"inverted element (det F = -0.02)"``.
    time : float, optional
        Simulated time in s at which it was detected.
    step : int, optional
        Increment number.
    element : int, optional
        Global element index, where one is to blame.
    node : int, optional
        Global node index, where one is to blame.
    """

    def __init__(self, reason: str, *, time: float | None = None, step: int | None = None,
                 element: int | None = None, node: int | None = None):
        self.reason, self.time, self.step = reason, time, step
        self.element, self.node = element, node
        where = []
        if time is not None:
            where.append(f"t = {time:.6g} s")
        if step is not None:
            where.append(f"step {step}")
        if element is not None:
            where.append(f"element {element}")
        if node is not None:
            where.append(f"node {node}")
        super().__init__(reason + (f" at {', '.join(where)}" if where else ""))
