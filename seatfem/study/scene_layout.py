"""The layout of a scene file: its tables, their keys and types, and how a value is written.

Each key lives in one table. ``[scene]`` holds the fields of
:class:`~seatfem.scene.PaperScene` but the three in :data:`MOVED`; the other tables hold the
options of :func:`~seatfem.study.run.run_case` (:data:`TABLE_KEYS`). Reading and writing whole
files is :mod:`seatfem.study.scene_file`.
"""

from __future__ import annotations

import json
from dataclasses import fields

from seatfem.errors import InputError
from seatfem.scene import PaperScene

#: PaperScene fields that live in another table: field -> table.
MOVED = {"moduli": "materials", "settle_time_s": "run", "mesh_size_m": "run"}
#: Keys of each table other than [scene], with their types (optional ones may be left out).
TABLE_KEYS = {
    "materials": {"cushion": str, "prony": bool, "moduli": str},
    "contact": {"penalty_scale": float},
    "run": {"frequency_hz": float, "cycles": int, "settle_time_s": float, "mesh_size_m": float,
            "element": str, "integrator": str, "increments_per_cycle": int,
            "accuracy_target": float, "quick": bool, "mass_scaling": float, "precision": str},
    "outputs": {"outputs_per_cycle": int, "frames_per_cycle": int, "chunks_per_cycle": int},
}
TYPES = {"float": float, "int": int, "bool": bool, "str": str, "tuple[float, ...]": tuple}
SCENE_KEYS = {f.name: TYPES[f.type] for f in fields(PaperScene) if f.name not in MOVED}
TABLES = {"scene": SCENE_KEYS, **TABLE_KEYS}

#: The [scene] keys in groups, each with the comment written above it.
SCENE_GROUPS = (
    ("Body: muscle region with the IT (circle) and femur (bar) cut out; x from the body rear",
     ("body_length_m", "body_rear_x_m", "buttock_height_m", "knee_height_m", "buttock_radius_m",
      "it_x_m", "it_radius_m", "it_tissue_m", "femur_start_x_m", "femur_end_x_m",
      "femur_thickness_m", "femur_axis_height_m", "femur_reference_fraction")),
    ("Cushion: a rectangle below the body, its bottom is the moving base",
     ("cushion_thickness_m", "cushion_length_m", "cushion_start_x_m", "cushion_bottom_y_m",
      "gap_m")),
    ("Loads and contact: point masses on the IT and femur reference points, Coulomb friction",
     ("it_mass_kg", "femur_mass_kg", "gravity_m_s2", "thickness_m", "friction")),
    ("Study: base amplitude A of u_y = A sin 2 pi f (t - t_settle), the study's frequencies and\n"
     "cycles (elastic_cushion_prony is recorded only: [materials] prony switches the series)",
     ("elastic_cushion_prony", "base_amplitude_m", "frequencies_hz", "extra_frequencies_hz",
      "n_cycles", "n_amplitude_cycles")),
    ("Sensors: x offsets of A, B, C from the IT centre, their window, the von Mises radius",
     ("sensor_a_offset_m", "sensor_b_offset_m", "sensor_c_offset_m", "sensor_window_m",
      "mises_radius_m")),
    ("Mesh: sizes near the IT and along the contact zone = mesh_size_m / refinement",
     ("it_refinement", "contact_refinement", "contact_zone_depth_m")),
)


def typed_value(where: str, key: str, value, kind):
    """``value`` as ``kind`` (ints pass as floats; a tuple is a list of numbers); InputError
    naming ``where``, the key, the value and the expected type otherwise.

    >>> typed_value("[run]", "frequency_hz", 2, float)
    2.0
    """
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind is float and number:
        return float(value)
    if kind is tuple and isinstance(value, list) and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        return tuple(float(v) for v in value)
    if kind is not float and kind is not tuple and type(value) is kind:
        return value
    expected = {float: "a number", int: "an integer", bool: "true or false", str: "a string",
                tuple: "a list of numbers"}[kind]
    raise InputError(f"{where} {key} = {value!r} is not allowed: must be {expected}")


def toml_value(value) -> str:
    """One TOML value: floats by repr (they read back to the same bits), strings quoted.

    >>> toml_value(0.1 + 0.2), toml_value((1.0, 2.5)), toml_value("tri"), toml_value(False)
    ('0.30000000000000004', '[1.0, 2.5]', '"tri"', 'false')
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, str):
        return json.dumps(value)
    return repr(value)
