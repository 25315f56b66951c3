"""Amplitudes: scalar functions of time that scale a boundary condition or a load.

Each amplitude gives its value ``a(t)`` and its first and second time derivatives, so that a
prescribed displacement also prescribes a consistent velocity and acceleration (the implicit
integrators need all three).

>>> import numpy as np
>>> Harmonic(amplitude=0.003, frequency=20.0, start_time=15.0).value(15.0125)  # a quarter period in
0.003
>>> SmoothStep(0.0, 1.0).value(0.5)
0.5
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError, check_range


class Amplitude:
    """Base class: ``value(t)``, ``rate(t)`` = da/dt and ``acceleration(t)`` = d²a/dt²."""

    def value(self, t: float) -> float:
        raise NotImplementedError

    def rate(self, t: float) -> float:
        raise NotImplementedError

    def acceleration(self, t: float) -> float:
        raise NotImplementedError


@dataclass(frozen=True)
class Constant(Amplitude):
    """``a(t) = level`` for all t (the default for a fixed boundary condition is level 0)."""

    level: float = 1.0

    def value(self, t: float) -> float:
        return float(self.level)

    def rate(self, t: float) -> float:
        return 0.0

    def acceleration(self, t: float) -> float:
        return 0.0


@dataclass(frozen=True)
class Ramp(Amplitude):
    """Linear ramp from 0 at ``start_time`` to ``level`` at ``end_time``, constant afterwards."""

    start_time: float
    end_time: float
    level: float = 1.0

    def __post_init__(self):
        if not self.end_time > self.start_time:
            raise InputError(f"Ramp end_time = {self.end_time} must be > start_time = {self.start_time}")

    def value(self, t: float) -> float:
        xi = np.clip((t - self.start_time) / (self.end_time - self.start_time), 0.0, 1.0)
        return float(self.level * xi)

    def rate(self, t: float) -> float:
        inside = self.start_time <= t < self.end_time
        return float(self.level / (self.end_time - self.start_time)) if inside else 0.0

    def acceleration(self, t: float) -> float:
        return 0.0


@dataclass(frozen=True)
class SmoothStep(Amplitude):
    """Quintic smooth step 0 → ``level``: a = level·ξ³(10 − 15ξ + 6ξ²), ξ = (t − t0)/(t1 − t0).

    Value, rate and acceleration are continuous, so a load applied with it excites little
    vibration.
    """

    start_time: float
    end_time: float
    level: float = 1.0

    def __post_init__(self):
        if not self.end_time > self.start_time:
            raise InputError(
                f"SmoothStep end_time = {self.end_time} must be > start_time = {self.start_time}")

    def _xi(self, t: float) -> tuple[float, float]:
        span = self.end_time - self.start_time
        return float(np.clip((t - self.start_time) / span, 0.0, 1.0)), span

    def value(self, t: float) -> float:
        xi, _ = self._xi(t)
        return self.level * xi**3 * (10.0 - 15.0 * xi + 6.0 * xi**2)

    def rate(self, t: float) -> float:
        xi, span = self._xi(t)
        return self.level * 30.0 * xi**2 * (1.0 - xi) ** 2 / span

    def acceleration(self, t: float) -> float:
        xi, span = self._xi(t)
        return self.level * 60.0 * xi * (1.0 - xi) * (1.0 - 2.0 * xi) / span**2


@dataclass(frozen=True)
class Harmonic(Amplitude):
    """Base motion ``a(t) = amplitude · sin(2πf (t − start_time))`` for t ≥ start_time, 0 before.

    The velocity jumps from 0 to 2πf·amplitude at ``start_time``, as a periodic amplitude that
    starts at zero displacement does.
    """

    amplitude: float
    frequency: float
    start_time: float = 0.0

    def __post_init__(self):
        check_range("frequency", self.frequency, 0.0, low_open=True)
        check_range("start_time", self.start_time, 0.0)

    @property
    def omega(self) -> float:
        return 2.0 * np.pi * self.frequency

    def value(self, t: float) -> float:
        if t < self.start_time:
            return 0.0
        return float(self.amplitude * np.sin(self.omega * (t - self.start_time)))

    def rate(self, t: float) -> float:
        if t < self.start_time:
            return 0.0
        return float(self.amplitude * self.omega * np.cos(self.omega * (t - self.start_time)))

    def acceleration(self, t: float) -> float:
        if t < self.start_time:
            return 0.0
        return float(-self.amplitude * self.omega**2 * np.sin(self.omega * (t - self.start_time)))


@dataclass(frozen=True)
class Tabular(Amplitude):
    """Piecewise-linear through ``(times[i], values[i])``, constant outside the table.

    ``times`` must be strictly increasing; shapes ``(n,)`` and ``(n,)``.
    """

    times: tuple
    values: tuple

    def __post_init__(self):
        t, v = np.asarray(self.times, float), np.asarray(self.values, float)
        if t.ndim != 1 or t.shape != v.shape or t.size < 2:
            raise InputError(f"Tabular needs times and values of equal length >= 2, got {t.shape} and {v.shape}")
        if np.any(np.diff(t) <= 0):
            raise InputError("Tabular times must be strictly increasing")
        object.__setattr__(self, "times", tuple(t))
        object.__setattr__(self, "values", tuple(v))

    def value(self, t: float) -> float:
        return float(np.interp(t, self.times, self.values))

    def rate(self, t: float) -> float:
        times = np.asarray(self.times)
        i = np.searchsorted(times, t, side="right") - 1
        if i < 0 or i >= len(times) - 1:
            return 0.0
        return (self.values[i + 1] - self.values[i]) / (times[i + 1] - times[i])

    def acceleration(self, t: float) -> float:
        return 0.0
