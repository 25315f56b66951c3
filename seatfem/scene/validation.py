"""Checks on a :class:`~seatfem.scene.PaperScene`: each failure is one :class:`InputError` line."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from seatfem.errors import InputError, check_range

if TYPE_CHECKING:
    from seatfem.scene.paper_scene import PaperScene

_POSITIVE = ("body_length_m", "buttock_height_m", "knee_height_m", "buttock_radius_m", "it_radius_m",
             "femur_thickness_m", "cushion_thickness_m", "cushion_length_m", "thickness_m",
             "settle_time_s", "sensor_window_m", "mises_radius_m", "mesh_size_m",
             "contact_zone_depth_m")
_NON_NEGATIVE = ("gap_m", "it_mass_kg", "femur_mass_kg", "gravity_m_s2", "friction",
                 "base_amplitude_m", "femur_axis_height_m")


def check_mesh_size(scene: "PaperScene", mesh_size: float, name: str = "mesh_size") -> float:
    """``mesh_size`` as float, in (0, cushion thickness]; a coarser mesh cannot resolve the cushion."""
    return check_range(name, mesh_size, 0.0, scene.cushion_thickness_m, low_open=True)


def _check_geometry(s: "PaperScene") -> None:
    """Relations between parameters: bones inside the body, tangents that exist, sensors on the cushion."""
    check_range("knee_height_m", s.knee_height_m, 0.0, s.buttock_height_m, low_open=True)
    check_range("it_x_m", s.it_x_m, 0.0, s.body_length_m, low_open=True, high_open=True)
    check_range("it_tissue_m", s.it_tissue_m, 0.0, s.buttock_height_m - 2 * s.it_radius_m,
                low_open=True, high_open=True)
    check_range("it_radius_m", s.it_radius_m, 0.0, s.buttock_radius_m - s.it_tissue_m / 2,
                low_open=True, high_open=True)
    # the rear corner and the knee's lower corner must lie outside the buttock circle
    rear_gap = np.hypot(s.it_x_m, s.buttock_height_m - s.buttock_radius_m)
    if rear_gap <= s.buttock_radius_m:
        raise InputError(f"it_x_m = {s.it_x_m!r} is not allowed: must be > "
                         f"{np.sqrt(max(s.buttock_radius_m**2 - (s.buttock_height_m - s.buttock_radius_m)**2, 0)):.4g}"
                         f" so that the rear upper corner lies outside the buttock arc")
    knee_dx = s.body_length_m - s.it_x_m
    knee_dy = s.buttock_height_m - s.knee_height_m - s.buttock_radius_m
    if np.hypot(knee_dx, knee_dy) <= s.buttock_radius_m:
        raise InputError(f"body_length_m = {s.body_length_m!r} is not allowed: must put the knee "
                         f"end outside the buttock arc (> it_x_m + buttock_radius_m)")
    check_range("femur_start_x_m", s.femur_start_x_m, s.it_x_m + s.it_radius_m, s.femur_end_x_m,
                low_open=True, high_open=True)
    check_range("femur_end_x_m", s.femur_end_x_m, s.femur_start_x_m, s.body_length_m,
                low_open=True, high_open=True)
    check_range("femur_end_x_m - femur_start_x_m", s.femur_end_x_m - s.femur_start_x_m,
                s.femur_thickness_m, low_open=True)
    check_range("femur_reference_fraction", s.femur_reference_fraction, 0.0, 1.0)
    x = s.body_rear_x_m + np.array([s.femur_start_x_m, s.femur_end_x_m])
    room = s.body_top_y - s.lower_skin_y(x)               # thigh height at the femur ends
    high = float(np.min(room)) - s.femur_thickness_m / 2
    check_range("femur_axis_height_m", s.femur_axis_height_m, s.femur_thickness_m / 2, high,
                low_open=True, high_open=True)
    check_mesh_size(s, s.mesh_size_m, "mesh_size_m")
    lo, hi = s.cushion_start_x_m, s.cushion_start_x_m + s.cushion_length_m
    for name in ("sensor_a_offset_m", "sensor_b_offset_m", "sensor_c_offset_m"):
        check_range(name, getattr(s, name), lo - s.it_centre[0], hi - s.it_centre[0])


def validate_scene(s: "PaperScene") -> None:
    """Raise :class:`InputError` naming the first bad parameter of ``s`` and its allowed range."""
    for name in _POSITIVE:
        check_range(name, getattr(s, name), 0.0, low_open=True)
    for name in _NON_NEGATIVE:
        check_range(name, getattr(s, name), 0.0)
    if s.moduli not in ("long-term", "instantaneous"):
        raise InputError(f"moduli = {s.moduli!r} is not allowed: must be 'long-term' or 'instantaneous'")
    for name in ("it_refinement", "contact_refinement"):
        check_range(name, getattr(s, name), 1.0)
    for name in ("n_cycles", "n_amplitude_cycles"):
        value = getattr(s, name)
        if int(value) != value or value < 1:
            raise InputError(f"{name} = {value!r} is not allowed: must be an integer >= 1")
    if s.n_amplitude_cycles > s.n_cycles:
        raise InputError(f"n_amplitude_cycles = {s.n_amplitude_cycles!r} is not allowed: "
                         f"must be <= n_cycles = {s.n_cycles}")
    for name in ("frequencies_hz", "extra_frequencies_hz"):
        for f in getattr(s, name):
            check_range(name, f, 0.0, low_open=True)
    _check_geometry(s)
