"""Choose the integrator, mesh and step of a run from an accuracy target and measured costs.

The rule, in one sentence: **take the coarsest measured mesh whose error on the pressure at B is
within the target, then the cheaper of central differences (cost ∝ simulated time / stable
step) and HHT-α (cost ∝ cycles × increments per cycle, with the fewest increments per cycle
that keep the time error within what the mesh leaves of the target).**

Both costs grow linearly with the number of cycles, so the choice does not depend on it; their
ratio for a run of ``n`` cycles at frequency ``f`` is

.. math::

    \\frac{\\text{explicit}}{\\text{implicit}}
      = \\frac{(n/f)\\,c_e/\\Delta t_{\\text{stable}}}{n\\,N\\,c_i}
      = \\frac{c_e}{f\\,N\\,c_i\\,\\Delta t_{\\text{stable}}},

with ``c_e`` the wall time of one explicit increment, ``c_i`` that of one HHT increment (its
Newton iterations included) and ``N`` the HHT increments per cycle. Explicit wins above the
*switch frequency* ``f* = c_e / (N c_i Δt_stable)``: on the default mesh (0.012 m;
``Δt_stable ≈ 2.7e-5 s``, ``c_e ≈ 2.4 ms``, ``c_i ≈ 120 ms``) and ``N = 20`` that is
``f* ≈ 37 Hz``. At 0.1 Hz a 50-cycle run simulates 500 s, 1.9e7 explicit increments against
1,000 HHT increments: implicit by four orders of magnitude.

The numbers in :data:`MESHES` and :data:`TIME_ERRORS` are measurements on the paper scene
(SAF 6060, Quad4R, 2 cores; ``bench/speed_accuracy_reference.py`` runs the points and
``bench/speed_accuracy.py`` reduces them to the front and the errors against the Richardson
extrapolated reference); ``bench/results/speed_accuracy.json`` holds them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from seatfem.errors import InputError, check_range
from seatfem.study.cushions import Cushion


@dataclass(frozen=True)
class Fidelity:
    """What a run uses, and why.

    Attributes
    ----------
    integrator : {"explicit", "implicit"}
        Central differences or HHT-α for the vibration.
    mesh_size_m : float
        Far-field element size for ``scene.build_mesh``, m.
    increments_per_cycle : int or None
        HHT increments per period (None for explicit).
    reason : str
        One sentence: why this choice (shown in the run's summary).
    expected_error : float, optional
        Relative error on the pressure at B (the B amplitude) expected from the measured front.
    expected_wall_s : float, optional
        Expected wall time of the run (settle + ``cycles`` cycles) on the measuring machine, s.
    """

    integrator: str
    mesh_size_m: float
    increments_per_cycle: int | None
    reason: str
    expected_error: float | None = None
    expected_wall_s: float | None = None


@dataclass(frozen=True)
class MeshCost:
    """Measured cost and error of one far-field mesh size on the paper scene.

    Attributes
    ----------
    size_m : float
        Far-field element size, m.
    b_error : float
        Relative error of the B amplitude against the mesh-converged (Richardson) value.
    stable_step_s : float
        Explicit stable step during the vibration (× 0.9 safety), s.
    explicit_increment_s : float
        Wall time of one explicit increment (outputs included), s.
    implicit_increment_s : float
        Wall time of one HHT increment (Newton iterations included), s.
    settle_s : float
        Wall time of the quasi-static settle, s.
    """

    size_m: float
    b_error: float
    stable_step_s: float
    explicit_increment_s: float
    implicit_increment_s: float
    settle_s: float

    def explicit_cycle_s(self, frequency_hz: float) -> float:
        """Wall time of one explicit cycle: ``(1/f) / Δt_stable · c_e``, s."""
        return self.explicit_increment_s / (frequency_hz * self.stable_step_s)

    def implicit_cycle_s(self, increments_per_cycle: int) -> float:
        """Wall time of one HHT cycle: ``N · c_i``, s."""
        return increments_per_cycle * self.implicit_increment_s


#: Measured meshes, coarse to fine (SAF 6060, 20 Hz B amplitude; see the module docstring).
MESHES = (
    MeshCost(0.03, 0.105, 6.3e-5, 1.4e-3, 0.053, 2.4),
    MeshCost(0.02, 0.072, 4.2e-5, 1.6e-3, 0.084, 2.0),
    MeshCost(0.012, 0.028, 2.67e-5, 2.4e-3, 0.120, 5.5),
    MeshCost(0.008, 0.013, 1.8e-5, 5.0e-3, 0.250, 25.0),
)

#: Relative B-amplitude error of HHT-α (α = −0.05) against explicit on the same mesh:
#: ``{frequency band upper edge (Hz): {increments per cycle: error}}``. A frequency uses the
#: first band whose edge is at or above it (the more dynamic neighbour).
TIME_ERRORS = {
    1.0: {10: 0.01, 20: 0.004, 40: 0.002},
    20.0: {10: 0.03, 20: 0.006, 40: 0.003},
    math.inf: {10: 0.08, 20: 0.02, 40: 0.006},
}

#: What ``quick`` runs use: the coarsest mesh and 10 HHT increments a cycle.
QUICK_MESH_SIZE = 0.03
QUICK_INCREMENTS = 10
#: The cycles the expected wall time is given for by default (the study's).
STUDY_CYCLES = 50


def _time_errors(frequency_hz: float) -> dict[int, float]:
    for edge in sorted(TIME_ERRORS):
        if frequency_hz <= edge:
            return TIME_ERRORS[edge]
    raise AssertionError("the last band is unbounded")


def _increments_for(frequency_hz: float, budget: float) -> tuple[int, float] | None:
    """Fewest tabulated HHT increments per cycle whose time error is ≤ ``budget``."""
    for n, error in sorted(_time_errors(frequency_hz).items()):
        if error <= budget:
            return n, error
    return None


def choose_fidelity(frequency_hz: float, *, cushion: str = "saf6060", target: float = 0.02,
                    quick: bool = False, cycles: int = STUDY_CYCLES) -> Fidelity:
    """The cheapest measured integrator, mesh and step whose expected error is within ``target``.

    Parameters
    ----------
    frequency_hz : float
        Drive frequency f > 0, Hz.
    cushion : str
        Cushion name (``"saf6060"``, ``"elastic15000"``, ``"elastic20000"``); the measured
        tables are of SAF 6060 and are used for every cushion.
    target : float
        Accepted relative error on the pressure at B, in (0, 1).
    quick : bool
        The coarsest mesh with HHT or explicit by the same cost comparison, ignoring ``target``.
    cycles : int
        Cycles the expected wall time is for (the choice itself does not depend on it).

    Returns
    -------
    Fidelity

    Raises
    ------
    InputError
        Bad ``frequency_hz``, ``cushion``, ``target`` or ``cycles``.

    Examples
    --------
    >>> choose_fidelity(0.1).integrator
    'implicit'
    >>> choose_fidelity(50.0).integrator
    'explicit'
    """
    check_range("frequency_hz", frequency_hz, 0.0, low_open=True)
    Cushion.parse(cushion)
    check_range("target", target, 0.0, 1.0, low_open=True, high_open=True)
    check_range("cycles", cycles, 0)
    f = float(frequency_hz)
    if quick:
        mesh = next(m for m in MESHES if m.size_m == QUICK_MESH_SIZE)
        return _cheaper(mesh, f, QUICK_INCREMENTS, _time_errors(f)[QUICK_INCREMENTS], cycles,
                        "quick run: the coarsest mesh")
    for mesh in MESHES:                      # coarse to fine: the first that fits is cheapest
        if mesh.b_error > target:
            continue
        hht = _increments_for(f, target - mesh.b_error)
        if hht is None:
            return _explicit(mesh, f, cycles, f"mesh {mesh.size_m:g} m is the coarsest within "
                             f"{target:.1%} on the B pressure and no tabulated HHT step fits "
                             "the rest of the target")
        return _cheaper(mesh, f, hht[0], hht[1], cycles,
                        f"mesh {mesh.size_m:g} m is the coarsest within {target:.1%} on the "
                        "B pressure")
    finest = MESHES[-1]
    raise InputError(f"target = {target!r} is not allowed: the finest measured mesh "
                     f"({finest.size_m:g} m) reaches {finest.b_error:.1%}; must be >= "
                     f"{finest.b_error:g}")


def _explicit(mesh: MeshCost, f: float, cycles: int, why: str) -> Fidelity:
    wall = mesh.settle_s + cycles * mesh.explicit_cycle_s(f)
    return Fidelity("explicit", mesh.size_m, None,
                    f"explicit central differences: {why}.", mesh.b_error, wall)


def _cheaper(mesh: MeshCost, f: float, n: int, time_error: float, cycles: int,
             why: str) -> Fidelity:
    explicit, implicit = mesh.explicit_cycle_s(f), mesh.implicit_cycle_s(n)
    switch = mesh.explicit_increment_s / (n * mesh.implicit_increment_s * mesh.stable_step_s)
    if explicit <= implicit:
        return Fidelity("explicit", mesh.size_m, None,
                        f"explicit central differences: {why}, and at {f:g} Hz a cycle costs "
                        f"{explicit:.3g} s explicit against {implicit:.3g} s with {n} HHT "
                        f"increments (explicit wins above {switch:.3g} Hz).",
                        mesh.b_error, mesh.settle_s + cycles * explicit)
    return Fidelity("implicit", mesh.size_m, n,
                    f"HHT with {n} increments a cycle: {why}, and at {f:g} Hz a cycle costs "
                    f"{implicit:.3g} s against {explicit:.3g} s explicit (implicit wins below "
                    f"{switch:.3g} Hz).",
                    mesh.b_error + time_error, mesh.settle_s + cycles * implicit)
