"""The seat scene's sensors: what the study records at every output time.

* ``pressure_A_Pa``, ``pressure_B_Pa``, ``pressure_C_Pa`` — the largest contact pressure over
  the cushion-top (slave) nodes whose CURRENT x lies within ``±scene.sensor_window_m`` of
  ``x_A = x_IT − 0.05 m``, ``x_B = x_IT``, ``x_C = x_IT + 0.20 m`` (offsets are scene parameters);
* ``mises_IT_Pa`` — the largest element von Mises stress in the muscle among elements whose
  current centroid lies within ``scene.mises_radius_m`` of the IT surface,
  ``|x_c − x_IT| − r_IT ≤ radius``;
* ``contact_force_N`` — the sum of the normal contact forces; ``contact_vertical_N`` — the
  vertical resultant the cushion exerts on the body (normal and friction forces together);
* ``reaction_y_N`` — the vertical reaction of the cushion-bottom supports,
  ``Σ_bottom (M q̈ + f_int − f_ext)_y`` (positive up);
* ``it_displacement_m`` — the IT reference point's displacement ``(u_x, u_y)``;
* ``compression_B`` — cushion compression under the IT, ``1 − h/H`` with ``h`` the smallest
  current height of the cushion-top nodes in the B window above the (moving) bottom, and
  ``compression_max`` the largest over the whole top.

Every sensor is a reduction over precomputed index arrays: no loop over nodes or elements.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class SensorReading:
    """All sensors at one instant (SI units; compressions are fractions of the thickness)."""

    pressure_A_Pa: float
    pressure_B_Pa: float
    pressure_C_Pa: float
    pressure_max_Pa: float
    mises_IT_Pa: float
    contact_force_N: float
    contact_vertical_N: float
    reaction_y_N: float
    it_displacement_x_m: float
    it_displacement_y_m: float
    compression_B: float
    compression_max: float

    def as_dict(self) -> dict[str, float]:
        """The reading as a flat ``{name: value}`` dict (for CSV rows and JSON)."""
        return asdict(self)


def window_max(values: np.ndarray, x: np.ndarray, centre: float, half_width: float) -> float:
    """Largest of ``values (k,)`` whose positions ``x (k,)`` lie in ``[centre ± half_width]``;
    0 when none does.

    >>> window_max(np.array([1.0, 5.0, 3.0]), np.array([0.0, 0.02, 0.005]), 0.0, 0.01)
    3.0
    """
    inside = np.abs(np.asarray(x) - centre) <= half_width
    return float(np.max(values[inside])) if np.any(inside) else 0.0


class SeatSensors:
    """Read the sensors of a :class:`~seatfem.study.seat_model.SeatModel`.

    Parameters
    ----------
    seat : SeatModel
        The assembled scene; the sensor positions and radii come from ``seat.scene``.
    """

    def __init__(self, seat):
        self.seat = seat
        scene, model = seat.scene, seat.model
        x_it = scene.it_centre[0]
        self.x_sensors = tuple(x_it + off for off in (scene.sensor_a_offset_m, scene.sensor_b_offset_m,
                                                      scene.sensor_c_offset_m))
        self.window = scene.sensor_window_m
        self.slave = np.asarray(seat.contact.slave_nodes)
        self.contact_index = model.contacts.index(seat.contact)
        self.muscle_index = model.bodies.index(seat.muscle_body)
        self.it_index = model.rigid_bodies.index(seat.it)
        self.it_dofs = np.array([model.dofs.rigid_dof(self.it_index, c) for c in (0, 1)])
        bottom = seat.mesh.node_sets["cushion_bottom"]
        self.bottom_y_dofs = model.dofs.node_dofs(bottom, 1)
        self.bottom_node = int(bottom[0])
        self.muscle_cells = np.asarray(seat.muscle_body.cells)
        self.thickness = scene.cushion_thickness_m

    def read(self, q: np.ndarray, system_state, qddot: np.ndarray | None = None,
             time: float = 0.0) -> SensorReading:
        """Sensors at generalised displacements ``q (n_dof,)`` and ``time`` (s) with the model
        state that the last force call at ``q`` returned (``qddot (n_dof,)`` adds the supports'
        inertia term to the reaction)."""
        model, seat = self.seat.model, self.seat
        x = model.current_positions(q)
        report = seat.contact.report(x, system_state.contacts[self.contact_index])
        xs = x[self.slave, 0]
        pa, pb, pc = (window_max(report.pressure, xs, c, self.window) for c in self.x_sensors)
        u = model.nodal_displacement(q)
        mises = seat.muscle_body.von_mises(u, system_state.bodies[self.muscle_index])
        it_u = q[self.it_dofs]
        it_centre = np.asarray(seat.scene.it_centre) + it_u
        centroids = x[self.muscle_cells].mean(axis=1)
        distance = np.linalg.norm(centroids - it_centre, axis=1) - seat.scene.it_radius_m
        near = distance <= seat.scene.mises_radius_m
        f_int, _ = model.internal_force(q, np.zeros_like(q), 0.0, system_state)
        residual = f_int - model.external_force(q, time)
        if qddot is not None:
            residual = residual + model.mass() * qddot
        base = x[self.bottom_node, 1]
        height = x[self.slave, 1] - base
        compression = 1.0 - height / self.thickness
        return SensorReading(
            pressure_A_Pa=pa, pressure_B_Pa=pb, pressure_C_Pa=pc,
            pressure_max_Pa=float(report.pressure.max()),
            mises_IT_Pa=float(mises[near].max()) if np.any(near) else 0.0,
            contact_force_N=float(report.total_normal_force),
            contact_vertical_N=float(-report.resultant[1]),
            reaction_y_N=float(residual[self.bottom_y_dofs].sum()),
            it_displacement_x_m=float(it_u[0]), it_displacement_y_m=float(it_u[1]),
            compression_B=window_max(compression, xs, self.x_sensors[1], self.window),
            compression_max=float(compression.max()))
