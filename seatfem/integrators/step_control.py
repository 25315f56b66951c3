"""Step-size control for the implicit integrators, driven by the Newton iteration count.

An increment that converges in at most ``easy_iterations`` lets the next one grow by ``grow``;
one that needs more than ``hard_iterations`` makes the next one shrink by ``cut``; one that does
not converge (or meets an inverted element) is retried with the step times ``cut``. Below
``minimum`` the run stops with :class:`~seatfem.errors.NumericalFailure`.

A cut is a local retreat, not a new normal: after a failure the integrator remembers the
increment that failed first (``ceiling``, the size the run had before the retreat), and every
increment that converges in at most ``hard_iterations`` (not only the easy ones) grows the next
one by ``grow``, back up to it. Without this, a run whose increments typically need a few more
than ``easy_iterations`` would stay at the cut size for good.

>>> control = StepControl(initial=0.1, maximum=0.2)
>>> control.after_success(0.1, iterations=2), control.after_failure(0.1)
(0.15000000000000002, 0.05)
>>> control.after_success(0.05, iterations=7, ceiling=0.1)   # regrows after the cut
0.07500000000000001
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from seatfem.errors import InputError, check_range


@dataclass(frozen=True)
class StepControl:
    """Automatic increment size.

    Parameters
    ----------
    initial : float or None
        First increment in s; ``None`` takes a tenth of the step duration.
    minimum : float
        Smallest increment before giving up, s.
    maximum : float
        Largest increment, s (``inf``: limited by the duration only).
    grow, cut : float
        Factors applied after an easy increment (> 1) and after a failure (in (0, 1)).
    easy_iterations, hard_iterations : int
        Newton iteration counts that make the step grow (≤ easy) or shrink (> hard).
    fixed : bool
        Keep the step at ``initial`` (cut only on failure, then grow back to it).
    """

    initial: float | None = None
    minimum: float = 1e-9
    maximum: float = math.inf
    grow: float = 1.5
    cut: float = 0.5
    easy_iterations: int = 4
    hard_iterations: int = 10
    fixed: bool = False

    def __post_init__(self):
        if self.initial is not None:
            check_range("initial", self.initial, 0.0, low_open=True)
        check_range("minimum", self.minimum, 0.0, low_open=True)
        check_range("maximum", self.maximum, self.minimum)
        check_range("grow", self.grow, 1.0)
        check_range("cut", self.cut, 0.0, 1.0, low_open=True, high_open=True)
        check_range("easy_iterations", self.easy_iterations, 1)
        check_range("hard_iterations", self.hard_iterations, self.easy_iterations)
        if self.fixed and self.initial is None:
            raise InputError("fixed = True is not allowed without an initial step")

    def first(self, duration: float) -> float:
        """The first increment of a step of ``duration`` s."""
        dt = 0.1 * duration if self.initial is None else self.initial
        return min(dt, self.maximum, duration)

    def after_success(self, dt: float, iterations: int, ceiling: float = math.inf) -> float:
        """Next increment after one of ``dt`` s that converged in ``iterations``.

        ``ceiling`` is the size before the current retreat (s; ``inf`` outside one): an increment
        below it that converged in at most ``hard_iterations`` grows by ``grow``, up to it.
        """
        if self.fixed:
            return min(dt * self.grow, self.initial)
        if dt < ceiling < math.inf and self.easy_iterations < iterations <= self.hard_iterations:
            return min(max(dt * self.grow, self.minimum), ceiling, self.maximum)
        if iterations <= self.easy_iterations:
            dt *= self.grow
        elif iterations > self.hard_iterations:
            dt *= self.cut
        return min(max(dt, self.minimum), self.maximum)

    def after_failure(self, dt: float) -> float:
        """Retry size after an increment of ``dt`` s failed (may fall below ``minimum``)."""
        return dt * self.cut
