"""The world-to-pixel mapping of a field render, units of display, and chart/animation inputs."""

import numpy as np
import pytest

from seatfem.errors import InputError
from seatfem.viz.charts import PressureHistory
from seatfem.viz.fields import View, display_unit


def test_view_maps_centre_to_viewport_middle_and_edges_to_its_border():
    view = View(centre=(0.3, 0.1), half_height=0.2, viewport=(100, 50, 800, 400), colour_bar=(0, 0, 0, 0))
    pixels = view.to_pixel(np.array([[0.3, 0.1], [0.3, 0.3], [0.3, -0.1], [0.7, 0.1]]))
    # middle; top edge (row 50); bottom edge (row 450); 0.4 m right = 400 px at 1 mm/px
    assert pixels == pytest.approx(np.array([[500, 250], [500, 50], [500, 450], [900, 250]]))
    assert view.metres_per_pixel() == pytest.approx(1e-3)


def test_display_units():
    assert display_unit("von_mises_Pa") == (1e-3, "kPa")
    assert display_unit("displacement_m") == (1e3, "mm")
    assert display_unit("ratio") == (1.0, "")


def test_pressure_history_checks_and_interpolates():
    history = PressureHistory([0.0, 1.0, 2.0], {"B": [0.0, 10.0, 30.0]})
    assert history.at(1.5) == {"B": pytest.approx(20.0)}
    assert history.peak == 30.0
    with pytest.raises(InputError, match="series 'B' shape"):
        PressureHistory([0.0, 1.0], {"B": [1.0, 2.0, 3.0]})
    with pytest.raises(InputError, match="time is not allowed to decrease"):
        PressureHistory([1.0, 0.0], {"B": [1.0, 2.0]})


def test_animation_rejects_unknown_suffix(tmp_path):
    from seatfem.viz.animation import write_animation

    history = PressureHistory([0.0, 1.0], {"B": [1.0, 2.0]})
    with pytest.raises(InputError, match="path suffix = '.avi'"):
        write_animation([], history, tmp_path / "a.avi")
