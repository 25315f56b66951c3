"""The contact force, tangent and state on two small frictional sliding problems, call by call,
equal to a saved reference to the last bit.

The reference ``test_contact_reference.npz`` was first written by the implementation before the
explicit force path was rewritten for speed (fewer numpy calls, the same floating-point
operations in the same order), so this test showed that the rewrite changed no result. A change
that reorders the arithmetic on purpose may compare to round-off instead (``rtol`` ~1e-12) and
must then rewrite the file (``python tests/test_contact_reference.py``) and say why. Rewritten
once since: when a segment pair's gap, ξ and length came from the search and its forces from
the closed form of :func:`~seatfem.contact.friction.pair_forces` (against the previous file
every field agreed to 1e-14 of its largest value, statuses, segments and searches exactly).

Scenes (``reference_calls``): a row of slave nodes pressed into a circular master arc, with
friction and normal damping, slid back and forth across several segments (stick, slip, slip
reversal, stick points carried to the next segment, searches reused and redone), every third
call a tangent call; and one node walked round the vertex fan of a V valley (point-to-point
pairs) while a second one rests on an arm.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from seatfem.contact import PenaltyContact

REFERENCE = Path(__file__).with_suffix(".npz")
FIELDS = ("segment", "stick_xi", "slip", "dissipation", "status", "gap", "normal_force",
          "tangential_force", "slave_force", "master_length", "master_arc", "damping_work")


def _arc_scene():
    angle = np.linspace(-0.5 * np.pi - 0.6, -0.5 * np.pi + 0.6, 21)
    master = np.column_stack([np.cos(angle), 1.0 + np.sin(angle)])
    slave = np.column_stack([np.linspace(-0.3, 0.3, 7), np.zeros(7)])
    points = np.vstack([master, slave])
    edges = np.column_stack([np.arange(20), np.arange(1, 21)])
    options = dict(damping=300.0, warn_penetration=False)
    return (np.arange(21, 28), edges, points, 1.0, 1.0e6, 0.3), options, points


def _arc_positions(points, call):
    """Pressed 2 cm up into the arc, slid ±0.12 m along x and wobbled a little."""
    x = points.copy()
    slaves = slice(21, 28)
    x[slaves, 1] += 0.02 + 2.0e-4 * np.sin(0.7 * call)
    x[slaves, 0] += 0.12 * np.sin(0.08 * call) + 1.0e-4 * np.cos(1.3 * call + np.arange(7))
    x[:21, 1] += 1.0e-4 * np.sin(0.5 * call + np.arange(21))
    return x


def _valley_scene():
    points = np.array([[1.0, 1.0], [0.0, 0.0], [-1.0, 1.0], [0.0, -0.001], [0.3, 0.2]])
    options = dict(tributary=1.0, warn_penetration=False)
    return ([3, 4], [[0, 1], [1, 2]], points, 1.0, 1.0e6, 0.2), options, points


def _valley_positions(points, call):
    """Node 3 round the vertex fan 1 mm deep; node 4 slowly into the right arm."""
    x = points.copy()
    a = -0.75 * np.pi + 0.5 * np.pi * call / 40
    x[3] = 1.0e-3 * np.array([np.cos(a), np.sin(a)])
    x[4] = [0.3, 0.2995 - 1.0e-4 * call]
    return x


def reference_calls(contact_class=PenaltyContact) -> dict[str, np.ndarray]:
    """Run both scenes with ``contact_class``; every force, tangent and state field, stacked."""
    out: dict[str, list] = {}
    for name, scene, positions, calls, dt in (("arc", _arc_scene, _arc_positions, 90, 1.0e-4),
                                              ("valley", _valley_scene, _valley_positions, 41,
                                               0.0)):
        args, options, points = scene()
        contact = contact_class(*args, **options)
        state = contact.initial_state()
        for call in range(calls):
            x = positions(points, call)
            if call % 3 == 0:
                f, K, state = contact.tangent(x, dt, state)
                if call % 9 == 0:                  # every third matrix is kept (file size)
                    out.setdefault(f"{name}_K", []).append(K.toarray())
            else:
                f, state = contact.force(x, dt, state)
            out.setdefault(f"{name}_f", []).append(f)
            for field in FIELDS:
                out.setdefault(f"{name}_{field}", []).append(getattr(state, field))
        out[f"{name}_searches"] = [contact.search.n_searches]
    return {key: np.array(value) for key, value in out.items()}


@pytest.fixture(scope="module")
def computed():
    return reference_calls()


@pytest.mark.parametrize("key", sorted(np.load(REFERENCE).files) if REFERENCE.exists() else [])
def test_call_by_call_equal_to_the_reference(computed, key):
    with np.load(REFERENCE) as saved:
        np.testing.assert_array_equal(computed[key], saved[key], err_msg=key)


def test_reference_covers_stick_slip_carry_and_vertex_pairs():
    """The scenes exercise what they are meant to (so a bit-equal pass means something)."""
    with np.load(REFERENCE) as saved:
        status, segment = saved["arc_status"], saved["arc_segment"]
        assert np.any(status == 1) and np.any(status == 2)                  # stick and slip
        moved = (segment[1:] != segment[:-1]) & (segment[:-1] >= 0) & (status[1:] > 0)
        assert np.any(moved)                                                # carried stick points
        slipping = saved["arc_tangential_force"] * (status == 2)
        assert np.any(np.diff(np.sign(slipping[:, 3])) != 0)               # slip reversal
        assert saved["arc_searches"][0] > 1 and np.any(saved["arc_damping_work"] != 0)
        valley_touching = saved["valley_status"][:, 0] > 0
        assert np.all(valley_touching)                                      # the fan node
        assert np.count_nonzero(saved["valley_status"][:, 1]) > 0


if __name__ == "__main__":
    np.savez_compressed(REFERENCE, **reference_calls())
    print(f"wrote {REFERENCE}")
