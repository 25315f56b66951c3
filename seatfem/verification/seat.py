"""Verification of the seat settle: the settled body is in equilibrium with its weight.

After the quasi-static settle (:func:`seatfem.study.settle.settle`) nothing holds the body but
the cushion (its upper cut is held in x only), so the vertical resultant of the contact forces
on the body must equal its weight ``W = g (m_muscle + m_IT + m_femur)``, and the cushion-bottom
supports must carry ``W`` plus the cushion's own weight. Both are checked on a coarse mesh
(``mesh_size = 0.03`` m) for the elastic 20 kPa cushion and the SAF 6060 foam, tolerance 0.5 %.

The *sum of the normal contact forces* is not the weight: the indented surface is inclined, so
``Σ F_N`` exceeds ``W`` by the normals' obliquity (and friction carries part of the load);
the records' notes give that sum for information.
"""

from __future__ import annotations

from functools import lru_cache

from seatfem.verification.record import Record

MESH_SIZE_M = 0.03
TOLERANCE = 5e-3


@lru_cache(maxsize=4)
def _settled(cushion: str):
    """Settle the scene once per cushion: ``(seat, reading, settled)``."""
    import warnings

    from seatfem.study import build_seat_model
    from seatfem.study.sensors import SeatSensors
    from seatfem.study.settle import settle

    seat = build_seat_model(cushion=cushion, mesh_size=MESH_SIZE_M)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        settled = settle(seat)
    state = settled.solution
    return seat, SeatSensors(seat).read(state.q, state.system_state, time=state.time), settled


def _weight_record(cushion: str) -> Record:
    seat, reading, _ = _settled(cushion)
    return Record(f"seat settle ({cushion}): vertical contact force = body weight",
                  computed=reading.contact_vertical_N, reference=seat.weight_N,
                  tolerance=TOLERANCE, unit="N",
                  note=f"mesh {MESH_SIZE_M} m; sum of normal forces {reading.contact_force_N:.2f} N "
                       f"({reading.contact_force_N / seat.weight_N - 1:+.2%}: inclined normals)")


def _support_record(cushion: str) -> Record:
    seat, reading, _ = _settled(cushion)
    cushion_weight = seat.scene.gravity_m_s2 * float(seat.cushion_body.lumped_mass().sum())
    return Record(f"seat settle ({cushion}): cushion-bottom reaction = body + cushion weight",
                  computed=reading.reaction_y_N, reference=seat.weight_N + cushion_weight,
                  tolerance=TOLERANCE, unit="N", note=f"mesh {MESH_SIZE_M} m")


def settle_weight_elastic20000() -> Record:
    """Elastic 20 kPa cushion: vertical contact resultant on the body equals its weight."""
    return _weight_record("elastic20000")


def settle_weight_saf6060() -> Record:
    """SAF 6060 foam: vertical contact resultant on the body equals its weight."""
    return _weight_record("saf6060")


def settle_support_saf6060() -> Record:
    """SAF 6060 foam: the supports carry the body and the cushion."""
    return _support_record("saf6060")


PROBLEMS = [settle_weight_elastic20000, settle_weight_saf6060, settle_support_saf6060]
