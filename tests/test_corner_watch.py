"""The corner watch: a body skips its quadrilaterals' corner check only where no corner can have
turned, and an inversion still stops the very call that makes it."""

import numpy as np
import pytest

from seatfem.elements import Quad4R
from seatfem.errors import NumericalFailure
from seatfem.materials import saf6060_foam
from seatfem.mesh import rectangle
from seatfem.model.body import Body
from seatfem.model.corner_watch import CornerWatch
from seatfem.model.element_kernels import corner_areas, polygon_edges


def smallest_corner(mesh, body, u):
    """The smallest corner area of the body at ``u``, computed directly."""
    x = mesh.points + u
    x_t = np.moveaxis(x[body.cells], (0, 1, 2), (2, 1, 0))          # (2, 4, n_el)
    return float(corner_areas(polygon_edges(x_t)).min())


def test_the_check_is_skipped_for_small_moves_and_the_skip_is_safe():
    """Random small increments of a wobbling block: the watch skips most calls, and at every
    skipped call the corners really are positive (at least the half of the last checked
    smallest area that the bound keeps)."""
    mesh = rectangle(0.1, 0.05, 6, 3)
    body = Body(mesh, "block", Quad4R(), saf6060_foam())
    watch = body.force_path.corner_watch
    rng = np.random.default_rng(3)
    u = np.zeros((mesh.n_points, 2))
    skipped = 0
    for _ in range(300):
        u += 2e-6 * rng.standard_normal(u.shape)
        before = watch.full_checks
        body.internal_force(u, None, 1e-5, body.initial_state())
        if watch.full_checks == before:
            skipped += 1
            assert smallest_corner(mesh, body, u) >= 0.5 * watch._checked.smallest
    assert skipped > 250


def test_an_inversion_stops_the_call_that_makes_it():
    """A node pushed down through its element step by step: the call raises exactly when a
    corner area first stops being positive, although most calls before it skip the check."""
    mesh = rectangle(0.1, 0.1, 2, 2)
    body = Body(mesh, "block", Quad4R(), saf6060_foam())
    watch = body.force_path.corner_watch
    centre = int(np.argmin(np.linalg.norm(mesh.points - (0.05, 0.05), axis=1)))
    u = np.zeros((mesh.n_points, 2))
    for step in range(1, 10_000):
        u[centre, 1] = -1e-5 * step
        if smallest_corner(mesh, body, u) <= 0.0:
            with pytest.raises(NumericalFailure, match="inverted element"):
                body.internal_force(u, None, 1e-5, body.initial_state())
            break
        body.internal_force(u, None, 1e-5, body.initial_state())
    else:
        pytest.fail("the element never inverted")
    assert u[centre, 1] == pytest.approx(-0.05, abs=1e-4)           # it reaches the bottom row
    assert watch.full_checks < step / 2


def test_the_bound_asks_again_once_a_move_could_close_the_smallest_corner():
    """With smallest area C and longest edge L, a move δ is let through while 4δ(L + δ) < C/2
    (δ the largest component move times √2)."""
    watch = CornerWatch()
    u = np.zeros((3, 2))
    watch.record(u, smallest=1e-4, longest=0.01)
    limit = (-0.01 + np.sqrt(0.01**2 + 0.5e-4)) / 2 / np.sqrt(2.0)    # 4δ(L+δ) = C/2
    moved = u.copy()
    moved[1, 0] = 0.99 * limit
    assert not watch.may_have_turned(moved)
    moved[1, 0] = -1.01 * limit
    assert watch.may_have_turned(moved)
