"""Bad scene parameters raise one-line ValueErrors that name the parameter and the allowed range."""

import pytest

from seatfem.errors import InputError
from seatfem.scene import PaperScene

CASES = [
    (dict(thickness_m=-1.0), r"thickness_m = -1.0 is not allowed: must be > 0"),
    (dict(thickness_m=0.0), r"thickness_m = 0.0 is not allowed: must be > 0"),
    (dict(it_x_m=0.7), r"it_x_m = 0.7 is not allowed: must be > 0.0 and < 0.6"),
    (dict(it_x_m=-0.01), r"it_x_m = -0.01 is not allowed"),
    (dict(it_tissue_m=0.2), r"it_tissue_m = 0.2 is not allowed: must be > 0.0 and < 0.13"),
    (dict(it_tissue_m=0.0), r"it_tissue_m = 0.0 is not allowed"),
    (dict(gap_m=-0.01), r"gap_m = -0.01 is not allowed: must be >= 0"),
    (dict(cushion_thickness_m=-0.08), r"cushion_thickness_m = -0.08 is not allowed: must be > 0"),
    (dict(cushion_thickness_m=0.0), r"cushion_thickness_m = 0.0 is not allowed: must be > 0"),
    (dict(mesh_size_m=0.1), r"mesh_size_m = 0.1 is not allowed: must be > 0.0 and <= 0.08"),
    (dict(mesh_size_m=0.0), r"mesh_size_m = 0.0 is not allowed: must be > 0"),
    (dict(femur_end_x_m=0.65), r"femur_end_x_m = 0.65 is not allowed"),
    (dict(femur_start_x_m=0.10), r"femur_start_x_m = 0.1 is not allowed: must be > 0.13"),
    (dict(femur_axis_height_m=0.2), r"femur_axis_height_m = 0.2 is not allowed"),
    (dict(knee_height_m=0.2), r"knee_height_m = 0.2 is not allowed: must be > 0.0 and <= 0.15"),
    (dict(sensor_c_offset_m=0.5), r"sensor_c_offset_m = 0.5 is not allowed: must be >= -0.12 and <= 0.38"),
    (dict(friction=-0.1), r"friction = -0.1 is not allowed: must be >= 0"),
    (dict(it_mass_kg=-1.0), r"it_mass_kg = -1.0 is not allowed: must be >= 0"),
    (dict(n_cycles=0), r"n_cycles = 0 is not allowed: must be an integer >= 1"),
    (dict(n_amplitude_cycles=60), r"n_amplitude_cycles = 60 is not allowed: must be <= n_cycles = 50"),
    (dict(frequencies_hz=(10.0, -1.0)), r"frequencies_hz = -1.0 is not allowed: must be > 0"),
    (dict(moduli="relaxed"), r"moduli = 'relaxed' is not allowed: must be 'long-term' or 'instantaneous'"),
    (dict(it_refinement=0.5), r"it_refinement = 0.5 is not allowed: must be >= 1"),
]


@pytest.mark.parametrize("kwargs, message", CASES, ids=[next(iter(k)) + "=" + str(next(iter(k.values())))
                                                       for k, _ in CASES])
def test_bad_parameter_is_named_with_its_range(kwargs, message):
    with pytest.raises(ValueError, match=message) as info:
        PaperScene(**kwargs)
    assert isinstance(info.value, InputError)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("kwargs, message", [
    (dict(mesh_size=0.09), r"mesh_size = 0.09 is not allowed: must be > 0.0 and <= 0.08"),
    (dict(mesh_size=-0.01), r"mesh_size = -0.01 is not allowed"),
    (dict(element="hex"), r"element = 'hex' is not allowed: must be 'quad' or 'tri'"),
    (dict(order=3), r"order = 3 is not allowed: must be 1 or 2"),
])
def test_bad_build_argument(kwargs, message):
    with pytest.raises(InputError, match=message):
        PaperScene().build_mesh(**kwargs)


def test_scene_is_frozen():
    with pytest.raises(AttributeError):
        PaperScene().gap_m = 0.02
