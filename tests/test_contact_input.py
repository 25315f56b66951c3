"""Bad input to contacts and ties: one-line InputErrors naming the set or parameter."""

import warnings

import numpy as np
import pytest

from seatfem.contact import MasterSurface, PenaltyContact, PenetrationWarning
from seatfem.contact.stiffness import default_penalty, penalty_time_step
from seatfem.contact.tie import PenaltyTie
from seatfem.errors import InputError
from seatfem.verification.contact import flat_master

POINTS = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.5, 0.1], [1.5, 0.1]])
EDGES = [[2, 1], [1, 0]]


@pytest.mark.parametrize("kwargs, name", [
    (dict(slave_nodes=[]), "slave_nodes"),
    (dict(master_edges=np.zeros((0, 2), dtype=int)), "master_edges"),
    (dict(penalty=-1.0), "penalty"),
    (dict(penalty=0.0), "penalty"),
    (dict(friction=-0.1), "friction"),
    (dict(thickness=0.0), "thickness"),
    (dict(tangential_penalty=-5.0), "tangential_penalty"),
    (dict(slave_nodes=[3, 3]), "slave_nodes"),
    (dict(slave_nodes=[3, 99]), "slave_nodes"),
])
def test_contact_bad_input_names_the_parameter(kwargs, name):
    args = dict(slave_nodes=[3, 4], master_edges=EDGES, reference_points=POINTS, thickness=1.0,
                penalty=1e6, friction=0.5)
    args.update(kwargs)
    with pytest.raises(InputError, match=name) as info:
        PenaltyContact(**args)
    assert "\n" not in str(info.value)


def test_master_that_is_not_a_chain_is_rejected():
    with pytest.raises(InputError, match="node 1 starts or ends more than one edge"):
        MasterSurface([[0, 1], [1, 2], [1, 3]], "skin")       # a branch at node 1
    with pytest.raises(InputError, match="skin"):
        MasterSurface([[0, 1], [2, 1]], "skin")               # orientations disagree


def test_closed_chain_required():
    MasterSurface([[0, 1], [1, 2], [2, 0]], "outline", closed=True)
    with pytest.raises(InputError, match="outline: chain 0 is open"):
        MasterSurface([[0, 1], [1, 2]], "outline", closed=True)


def test_tie_bad_input():
    with pytest.raises(InputError, match="slave_nodes"):
        PenaltyTie([], EDGES, POINTS, 1.0, 1e6)
    with pytest.raises(InputError, match="penalty"):
        PenaltyTie([3, 4], EDGES, POINTS, 1.0, -1.0)
    with pytest.raises(InputError, match="node 3 is"):
        PenaltyTie([3, 4], EDGES, POINTS, 1.0, 1e6, tolerance=0.01)   # 0.1 m off the surface


def test_helpers_bad_input():
    with pytest.raises(InputError, match="scale"):
        default_penalty(1e4, 1e-3, scale=-1.0)
    with pytest.raises(InputError, match="element_size"):
        default_penalty(1e4, 0.0)
    with pytest.raises(InputError, match="slave_mass"):
        penalty_time_step(1e-4, [1.0], [0.0])


def test_deep_penetration_warns_once_with_node_time_and_step():
    contact, points = flat_master()
    x = points.copy()
    node = int(contact.slave_nodes[2])
    x[node, 1] -= 0.6 * contact.element_size[2]
    with pytest.warns(PenetrationWarning, match=rf"slave node {node} .* at t = 1.5 s, step 7"):
        _, trial = contact.force(x, 0.0, contact.initial_state(), time=1.5, step=7)
    assert trial.warned == {node}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _, later = contact.force(x, 0.0, trial, time=1.6, step=8)   # not repeated along a history
    assert later.warned == {node}
    # a history that dropped that trial state (a Newton iterate, say) has not reported it yet
    with pytest.warns(PenetrationWarning, match=rf"slave node {node} .* step 9"):
        contact.force(x, 0.0, contact.initial_state(), time=1.7, step=9)


def test_penetration_warning_takes_time_and_step_from_the_state_clock():
    import dataclasses

    contact, points = flat_master()
    x = points.copy()
    node = int(contact.slave_nodes[1])
    x[node, 1] -= 0.6 * contact.element_size[1]
    start = dataclasses.replace(contact.initial_state(), time=1.0, increment=3)
    with pytest.warns(PenetrationWarning, match=rf"slave node {node} .* at t = 1.25 s, step 4"):
        _, trial = contact.force(x, 0.25, start)
    assert (trial.time, trial.increment) == (1.25, 4)
    assert (start.time, start.increment) == (1.0, 3)   # the given state is not changed
