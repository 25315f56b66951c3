"""The seated buttock–thigh scene as one frozen dataclass of named parameters.

The scene is a 2D plane-strain cut through one half of a seated body: a muscle region (buttock
and thigh) with two rigid bones cut out — the ischial tuberosity (IT, a circle) and the femur (a
bar with rounded ends) — hovering a small gap above a rectangular seat cushion. Axes: x runs
posterior → anterior (buttock → knee), y up, gravity −y; all values SI, the unit in each name.

Geometry at the defaults (m)::

    y = 0.24  ┌──────────────────────── flat upper cut ─────────────────────────┐
              ╲        femur bar (0.18 → 0.57)                                  │ knee end,
               ╲  ◯ IT (0.12, 0.14), r = 0.01                                   │ 0.11 high
                ╰──╮ buttock arc r = 0.10 ......... thigh lower skin ...........┘
    y = 0.09         lowest skin point under the IT        ↕ gap 0.01
    y = 0.08  ┌──────────── cushion top (0 → 0.50) ────────────┐
    y = 0     └──────────── cushion bottom (base motion) ──────┘

How the parameters build the outline is documented in :mod:`seatfem.scene.outline`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.scene import gmsh_build
from seatfem.scene.outline import body_outline
from seatfem.scene.validation import validate_scene


@dataclass(frozen=True)
class PaperScene:
    """Every parameter of the seated buttock–thigh model on a cushion (SI units).

    Body (muscle with the bones cut out)
        body_length_m : rear-to-knee length, 0.60 (50th-percentile male).
        body_rear_x_m : x of the body's rear end (its upper rear corner), 0.
        buttock_height_m : body height at the IT, lowest skin point to the upper cut, 0.15.
        knee_height_m : body height at the knee end, 0.11 (the thigh tapers linearly).
        buttock_radius_m : radius of the buttock's lower curve, centred above the IT, 0.10.
        it_x_m : x of the IT centre measured from the body rear, 0.12.
        it_radius_m : IT circle radius, 0.01.
        it_tissue_m : tissue between the IT's lowest point and the skin below it, 0.04.
        femur_start_x_m, femur_end_x_m : x extent of the femur bar from the body rear, 0.18–0.57.
        femur_thickness_m : femur bar thickness (= diameter of its rounded ends), 0.03.
        femur_axis_height_m : height of the femur axis above the thigh's lower skin, 0.05.
        femur_reference_fraction : where along the femur axis (0 rear … 1 front) its reference
            point and point mass sit, 0.5.
    Cushion
        cushion_thickness_m : 0.08. cushion_length_m : 0.50. cushion_start_x_m : rear edge, 0.
        cushion_bottom_y_m : y of the cushion bottom (the moving base), 0.
        gap_m : initial gap between the cushion top and the lowest skin point, 0.01.
    Loads and contact
        it_mass_kg : upper-body mass on the IT reference point (IT centre), 27.3 (half body).
        femur_mass_kg : lower-leg mass on the femur reference point, 4.5.
        gravity_m_s2 : 9.81, acting in −y.
        thickness_m : out-of-plane depth of the plane-strain slice, 1.0.
        friction : Coulomb coefficient skin ↔ cushion, 0.5 (penalty contact, body skin = master,
            cushion top = slave; pressure is read on the cushion nodes).
    Boundary conditions (fixed by the model, recorded here for reference)
        The cushion bottom is held in x and follows the base motion in y. The body's upper cut
        (node set ``body_top``) has u_x = 0 and moves freely in y: our reading of the study's
        "limited to move in the X-direction only", which would otherwise forbid the settling.
    Material conventions
        moduli : ``"long-term"`` (default) or ``"instantaneous"`` — how the hyperelastic constants
            are read when a Prony series is attached (instantaneous = long-term / (1 − Σg)).
        elastic_cushion_prony : give the linear elastic cushions the foam's Prony series, True.
    Steps
        settle_time_s : gravity settling step, 15.
        base_amplitude_m : amplitude A of u_y(t) = A sin(2πf(t − t_settle)) at the cushion bottom, 0.003.
        frequencies_hz : the study's frequencies, (0.1, 1, 10, 20, 50).
        extra_frequencies_hz : also run, (30,) — the frequency the abstract names.
        n_cycles : vibration cycles per run, 50. n_amplitude_cycles : last cycles used for the
            amplitude of the varying maximum contact pressure, 10.
    Sensors
        sensor_a_offset_m, sensor_b_offset_m, sensor_c_offset_m : sensor x relative to the IT
            centre: A posterior buttock −0.05, B under the IT 0, C under the thigh +0.20.
        sensor_window_m : a sensor reads the max contact pressure within ± this of its x, 0.01.
        mises_radius_m : max von Mises stress is taken in muscle within this of the IT surface, 0.02.
    Mesh
        mesh_size_m : element size far from the IT and the contact zone, 0.012.
        it_refinement : size near the IT = mesh_size_m / it_refinement, 4.
        contact_refinement : size along the contact zone = mesh_size_m / contact_refinement, 2.
        contact_zone_depth_m : depth over which the contact-zone size grows to mesh_size_m, 0.03.

    Examples
    --------
    >>> scene = PaperScene()
    >>> [round(v, 6) for v in scene.it_centre]
    [0.12, 0.14]
    >>> {k: round(v, 3) for k, v in scene.sensor_x.items()}
    {'A': 0.07, 'B': 0.12, 'C': 0.32}
    >>> PaperScene(gap_m=-0.01)
    Traceback (most recent call last):
    ...
    seatfem.errors.InputError: gap_m = -0.01 is not allowed: must be >= 0.0
    """

    body_length_m: float = 0.60
    body_rear_x_m: float = 0.0
    buttock_height_m: float = 0.15
    knee_height_m: float = 0.11
    buttock_radius_m: float = 0.10
    it_x_m: float = 0.12
    it_radius_m: float = 0.01
    it_tissue_m: float = 0.04
    femur_start_x_m: float = 0.18
    femur_end_x_m: float = 0.57
    femur_thickness_m: float = 0.03
    femur_axis_height_m: float = 0.05
    femur_reference_fraction: float = 0.5
    cushion_thickness_m: float = 0.08
    cushion_length_m: float = 0.50
    cushion_start_x_m: float = 0.0
    cushion_bottom_y_m: float = 0.0
    gap_m: float = 0.01
    it_mass_kg: float = 27.3
    femur_mass_kg: float = 4.5
    gravity_m_s2: float = 9.81
    thickness_m: float = 1.0
    friction: float = 0.5
    moduli: str = "long-term"
    elastic_cushion_prony: bool = True
    settle_time_s: float = 15.0
    base_amplitude_m: float = 0.003
    frequencies_hz: tuple[float, ...] = (0.1, 1.0, 10.0, 20.0, 50.0)
    extra_frequencies_hz: tuple[float, ...] = (30.0,)
    n_cycles: int = 50
    n_amplitude_cycles: int = 10
    sensor_a_offset_m: float = -0.05
    sensor_b_offset_m: float = 0.0
    sensor_c_offset_m: float = 0.20
    sensor_window_m: float = 0.01
    mises_radius_m: float = 0.02
    mesh_size_m: float = 0.012
    it_refinement: float = 4.0
    contact_refinement: float = 2.0
    contact_zone_depth_m: float = 0.03

    def __post_init__(self):
        validate_scene(self)

    # ---- heights -----------------------------------------------------------------------------
    @property
    def cushion_top_y(self) -> float:
        """y of the undeformed cushion top, m."""
        return self.cushion_bottom_y_m + self.cushion_thickness_m

    @property
    def skin_lowest_y(self) -> float:
        """y of the body's lowest skin point (directly under the IT centre), m."""
        return self.cushion_top_y + self.gap_m

    @property
    def body_top_y(self) -> float:
        """y of the flat upper cut of the body, m."""
        return self.skin_lowest_y + self.buttock_height_m

    @property
    def knee_x(self) -> float:
        """x of the body's front (knee) end, m."""
        return self.body_rear_x_m + self.body_length_m

    # ---- bones and reference points ----------------------------------------------------------
    @property
    def it_centre(self) -> tuple[float, float]:
        """(x, y) of the IT centre, its rigid-body reference point and where ``it_mass_kg`` sits."""
        return (self.body_rear_x_m + self.it_x_m,
                self.skin_lowest_y + self.it_tissue_m + self.it_radius_m)

    @property
    def skin_lowest_point(self) -> tuple[float, float]:
        """(x, y) of the lowest skin point, right under the IT."""
        return (self.it_centre[0], self.skin_lowest_y)

    @property
    def buttock_centre(self) -> tuple[float, float]:
        """Centre (x, y) of the buttock arc: above the lowest skin point by ``buttock_radius_m``."""
        return (self.it_centre[0], self.skin_lowest_y + self.buttock_radius_m)

    def lower_skin_y(self, x: np.ndarray | float) -> np.ndarray:
        """y of the body's lower skin at ``x`` (any shape), m; see :mod:`seatfem.scene.outline`."""
        return body_outline(self).lower_skin_y(x)

    @property
    def femur_axis(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """Rear and front end points ((x, y), (x, y)) of the femur axis (tips of the rounded ends)."""
        x = np.array([self.femur_start_x_m, self.femur_end_x_m]) + self.body_rear_x_m
        y = self.lower_skin_y(x) + self.femur_axis_height_m
        return ((float(x[0]), float(y[0])), (float(x[1]), float(y[1])))

    @property
    def femur_reference_point(self) -> tuple[float, float]:
        """(x, y) of the femur's reference point, where ``femur_mass_kg`` sits."""
        (x0, y0), (x1, y1) = self.femur_axis
        s = self.femur_reference_fraction
        return (x0 + s * (x1 - x0), y0 + s * (y1 - y0))

    # ---- sensors -----------------------------------------------------------------------------
    @property
    def sensor_x(self) -> dict[str, float]:
        """x of the pressure sensors {"A", "B", "C"} on the cushion top, m."""
        x_it = self.it_centre[0]
        return {"A": x_it + self.sensor_a_offset_m, "B": x_it + self.sensor_b_offset_m,
                "C": x_it + self.sensor_c_offset_m}

    # ---- sizes -------------------------------------------------------------------------------
    def mesh_sizes(self, mesh_size: float | None = None) -> dict[str, float]:
        """Target element sizes {"far", "contact", "it"} in m for a far-field ``mesh_size``."""
        h = self.mesh_size_m if mesh_size is None else float(mesh_size)
        return {"far": h, "contact": h / self.contact_refinement, "it": h / self.it_refinement}

    @property
    def total_bone_mass_kg(self) -> float:
        """Mass carried by the two bones' reference points, kg."""
        return self.it_mass_kg + self.femur_mass_kg

    def build_mesh(self, mesh_size: float | None = None, element: str = "quad", order: int = 1):
        """Mesh the scene with gmsh's OCC kernel; see :func:`seatfem.scene.gmsh_build.build_mesh`."""
        return gmsh_build.build_mesh(self, mesh_size=mesh_size, element=element, order=order)
