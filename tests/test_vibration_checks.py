"""The vibration's guard against a body that fell through the cushion."""

import numpy as np
import pytest

from seatfem.errors import NumericalFailure
from seatfem.integrators.solution import SolutionState
from seatfem.scene import PaperScene
from seatfem.study.vibration import check_it_above_base


def _state(time=15.5, increment=120):
    return SolutionState(time, np.zeros(3), np.zeros(3), np.zeros(3), None, increment, 1e-3)


def test_a_settled_it_passes_and_one_below_the_base_stops_with_time_and_step():
    scene = PaperScene()
    x_it, y_it = scene.it_centre
    check_it_above_base(scene, -0.064, _state())          # the settled SAF 6060 sink
    floor = scene.cushion_bottom_y_m - scene.base_amplitude_m
    through = floor - (y_it - scene.it_radius_m) - 1e-4    # lowest point 0.1 mm below the floor
    with pytest.raises(NumericalFailure) as caught:
        check_it_above_base(scene, through, _state())
    message = str(caught.value)
    assert "passed through the cushion" in message
    assert "15.5" in message and "120" in message
