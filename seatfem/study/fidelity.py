"""Choose the integrator, mesh and step of a run from an accuracy target and measured costs.

The rule, in one sentence: **of the settings measured on the cushion at the nearest study
frequency at or above the drive's, take the cheapest whose error on the B amplitude is within
the target — or within the reference's own uncertainty there when that is larger — pricing
central differences by simulated time over the stable step (mass-scaled: its own step) and HHT-α
by its measured cost per cycle.**

Why two prices. Central differences must resolve the fastest wave in the smallest element, so
one cycle costs ``(1/f)/Δt_stable`` increments whatever the drive does; HHT-α is unconditionally
stable and needs only the ``N`` increments a cycle that resolve the *response*. For ``n`` cycles

.. math::

    \\frac{\\text{explicit}}{\\text{implicit}}
      = \\frac{(n/f)\\,c_e/\\Delta t_{\\text{stable}}}{n\\,N\\,c_i}
      = \\frac{c_e}{f\\,N\\,c_i\\,\\Delta t_{\\text{stable}}},

(``c_e``, ``c_i``: CPU time of one explicit and one HHT increment, Newton iterations and
cut-backs included), so explicit wins above ``f* = c_e/(N c_i Δt_stable)``. Measured on SAF 6060
on the 12 mm mesh (``Δt_stable ≈ 2.7e-5 s``, ``c_e ≈ 1.9 ms``): an explicit cycle costs ``≈ 71 s/f``
(f in Hz); an HHT cycle with ``N = 20`` costs 2.8 s at 1 Hz, 2.7 s at 10 Hz and 3.0 s at 20 Hz.
So ``f* ≈ 24 Hz`` there (≈ 21 Hz on the 30 mm mesh), and at 0.1 Hz (500 s of simulated time for
50 cycles, 1.9e7 explicit increments) implicit is cheaper by three orders of magnitude. Which
setting is cheapest *at the accuracy asked* depends on the cushion too: from about 9 Hz the
base acceleration ``A(2πf)²`` exceeds g, and under the IT the elastic cushions' pressure then
falls nearly to zero each cycle (Elastic 20000 loses contact there at 10 Hz), where HHT's
Newton iterations cost more than on the foam, which stays well in contact. Both prices grow with the cycles alike, so the choice is made for the study's 50
cycles and does not depend on the ``cycles`` a run asks for (only the expected wall time
does). An HHT cycle measured at the band's frequency prices the lower frequencies of its band
from above.

Mass scaling is the third lever of an explicit setting. The step of the seat's explicit runs
is set by a few small muscle elements at the IT's edge (on the 12 mm mesh the smallest element
step is 2.9e-5 s, the median 1.0e-4 s); scaling the density of every element whose step is below
``k`` times the smallest by ``(Δt_target/Δt_e)²`` (:class:`~seatfem.integrators.MassScaling`)
raises the step by nearly ``k`` for an added mass that the run's summary reports (at ``k = 1.5``
0.03–0.05 kg on the 12 mm mesh and 0.16 kg on the 30 mm one, of a 96 kg seat model), most of it
next to the 27 kg IT. A mass-scaled setting is measured like the others (its own error against
the reference) and priced by its own step; where the added inertia moves the B amplitude too far
(Elastic 15000 at 50 Hz: 7.3 % against the 7.1 % its reference allows) the unscaled setting
stays the cheapest that meets the target. The tables offer ``k = 1.5`` only: ``k = 2`` halves
the increments, but over the study's 50 cycles it moved the B amplitude of SAF 6060 at 50 Hz by
2.7 %, which its 6-cycle point had not shown (``bench/speed_accuracy_tables.py``).

The numbers live in :mod:`seatfem.study.fidelity_tables`, one table per cushion: ``python bench/speed_accuracy_reference.py --set all --cushion all`` runs the
points (6 cycles each; the B amplitude over the last 3), ``python bench/speed_accuracy.py``
compares them with each cushion's reference (Richardson over the three finest meshes where the
observed order is credible, else the finest mesh) and writes
``bench/results/speed_accuracy.json``; ``python bench/speed_accuracy.py --fidelity-table``
prints the tables from it (``--scale-from CODE`` rescales the costs to a later code by the
CPU-time ratio of its control points). Costs are CPU seconds of one core. Where a reference's
mesh sequence does not converge (the B amplitude is the largest nodal pressure in a ±10 mm
window, and the pressure peak under the IT sharpens as the mesh is refined) its uncertainty is
the spread of its meshes, often above 2 %; the chooser then holds a setting to that
uncertainty, not to a target it could not check.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from seatfem.errors import InputError, check_range
from seatfem.study.cushions import Cushion
from seatfem.study.fidelity_measurements import CushionTable, Setting
from seatfem.study.run_inputs import STUDY_CYCLES     # the cycles a choice is priced for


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
        Relative error on the pressure at B (the B amplitude), measured at the band's frequency.
    expected_wall_s : float, optional
        Expected time of the run (settle + ``cycles`` cycles) on one core, s.
    mass_scaling : float
        Explicit: the multiple of the smallest element step that the masses are scaled up to
        (1: none).
    """

    integrator: str
    mesh_size_m: float
    increments_per_cycle: int | None
    reason: str
    expected_error: float | None = None
    expected_wall_s: float | None = None
    mass_scaling: float = 1.0


def table(cushion: str) -> CushionTable:
    """The measured table of ``cushion`` (``"saf6060"``, ``"elastic15000"``, ``"elastic20000"``)."""
    from seatfem.study.fidelity_tables import TABLES     # data, kept beside the rule
    return TABLES[Cushion.parse(cushion)]


def choose_fidelity(frequency_hz: float, *, cushion: str = "saf6060", target: float = 0.02,
                    quick: bool = False, cycles: int = STUDY_CYCLES) -> Fidelity:
    """The cheapest measured setting whose error on the B amplitude is within ``target``.

    Parameters
    ----------
    frequency_hz : float
        Drive frequency f > 0, Hz.
    cushion : str
        ``"saf6060"``, ``"elastic15000"`` or ``"elastic20000"``: whose measured table is used.
    target : float
        Accepted relative error on the B amplitude, in (0, 1). Where the band's reference is
        itself less certain than that, its uncertainty is the target (a closer one cannot be
        checked), and the reason says so.
    quick : bool
        The cheapest setting on the coarsest mesh, whatever its error.
    cycles : int
        Cycles the expected wall time is for.

    Returns
    -------
    Fidelity

    Raises
    ------
    InputError
        Bad ``frequency_hz``, ``cushion``, ``target`` or ``cycles``, or a target no measured
        setting reaches.

    Examples
    --------
    >>> choose_fidelity(0.1).integrator
    'implicit'
    >>> choose_fidelity(50.0).integrator
    'explicit'
    """
    check_range("frequency_hz", frequency_hz, 0.0, low_open=True)
    measured = table(cushion)
    check_range("target", target, 0.0, 1.0, low_open=True, high_open=True)
    check_range("cycles", cycles, 0)
    f = float(frequency_hz)
    measured_at, settings, uncertainty = measured.band(f)
    price = lambda s: measured.run_cost_s(s, f, STUDY_CYCLES)  # noqa: E731
    if quick:
        coarsest = max(s.mesh_size_m for s in settings)
        chosen = min((s for s in settings if s.mesh_size_m == coarsest), key=price)
        why = "quick run: the cheapest measured setting on the coarsest mesh"
    else:
        checkable = max(target, uncertainty)
        within = [s for s in settings if s.error <= checkable]
        if not within:
            best = min(s.error for s in settings)
            raise InputError(f"target = {target!r} is not allowed: the best setting measured at "
                             f"{measured_at:g} Hz reaches {best:.2%}; must be >= {best:.4g}")
        chosen = min(within, key=price)
        why = (f"the cheapest setting measured at {measured_at:g} Hz within {checkable:.1%} on "
               f"the B amplitude ({chosen.error:.1%})")
        if checkable > target:
            why += (f", the target {target:.1%} being below the {uncertainty:.1%} uncertainty of "
                    "the reference there")
    return _fidelity(measured, chosen, f, cycles, why)


def _fidelity(measured: CushionTable, s: Setting, f: float, cycles: int, why: str) -> Fidelity:
    mesh = measured.mesh_cost(s.mesh_size_m)
    own = measured.cycle_s(s, f)
    if s.integrator == "explicit":
        method = f"explicit central differences on the {1e3 * s.mesh_size_m:g} mm mesh"
        if s.mass_scaling > 1.0:
            method += (f" with mass scaling (every element's step at least {s.mass_scaling:g} "
                       "times the smallest)")
        hht = [h for h in measured.band(f).settings if h.integrator == "implicit"
               and h.mesh_size_m == s.mesh_size_m]
        if hht:
            best = min(hht, key=lambda h: h.cycle_s)
            versus = f"{best.cycle_s:.3g} s with {best.increments_per_cycle} HHT increments"
        elif math.isfinite(mesh.implicit_increment_s):
            versus = f"{mesh.cycle_s('implicit', f, 20):.3g} s with 20 HHT increments"
        else:
            versus = "HHT, not measured on this mesh"
    else:
        n = s.increments_per_cycle
        method = f"HHT with {n} increments a cycle on the {1e3 * s.mesh_size_m:g} mm mesh"
        other = mesh.cycle_s("explicit", f, None)
        versus = f"{other:.3g} s explicit"
    reason = f"{method}: {why}, one {f:g} Hz cycle costing {own:.3g} s against {versus}."
    return Fidelity(s.integrator, s.mesh_size_m, s.increments_per_cycle, reason, s.error,
                    measured.run_cost_s(s, f, cycles), s.mass_scaling)
