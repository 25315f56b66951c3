"""Result frames: validation, the bones carried by their rigid bodies, VTU/PVD files for ParaView."""

import warnings
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest

from seatfem.errors import InputError
from seatfem.mesh import rectangle
from seatfem.viz.frame import FieldFrame, seat_frame, write_pvd, write_vtu


@pytest.fixture(scope="module")
def settled_frame():
    from seatfem.study import build_seat_model
    from seatfem.study.settle import settle

    seat = build_seat_model(cushion="elastic20000", mesh_size=0.03)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        settled = settle(seat)
    return seat, settled, seat_frame(seat, settled)


def block_frame(time=0.0):
    mesh = rectangle(0.2, 0.1, 4, 2)
    u = np.column_stack([0.01 * mesh.points[:, 0], -0.02 * mesh.points[:, 1]])
    top = mesh.node_sets["top"]
    return FieldFrame(mesh, u, cell_fields={"von_mises_Pa": np.arange(mesh.n_cells, dtype=float)},
                      surface_nodes=top, surface_fields={"contact_pressure_Pa": 10.0 * top},
                      time=time, title="block")


def test_shapes_are_checked():
    mesh = rectangle(0.2, 0.1, 4, 2)
    with pytest.raises(InputError, match="displacement shape"):
        FieldFrame(mesh, np.zeros((3, 2)))
    with pytest.raises(InputError, match="cell field 'v'"):
        FieldFrame(mesh, np.zeros((mesh.n_points, 2)), cell_fields={"v": np.zeros(2)})


def test_point_fields():
    frame = block_frame()
    magnitude = frame.point_field("displacement_m")
    assert magnitude == pytest.approx(np.linalg.norm(frame.displacement, axis=1))
    pressure = frame.point_field("contact_pressure_Pa")
    top = frame.surface_nodes
    assert pressure[top] == pytest.approx(10.0 * top)
    assert np.isnan(np.delete(pressure, top)).all()
    with pytest.raises(InputError, match="field = 'nope'"):
        frame.point_field("nope")


def test_vtu_keeps_fields_and_sets(tmp_path):
    frame = block_frame()
    m = meshio.read(write_vtu(frame, tmp_path / "f.vtu"))
    assert m.point_data["displacement"][:, :2] == pytest.approx(frame.displacement)
    quads = [i for i, block in enumerate(m.cells) if block.type == "quad"]
    assert m.cell_data["von_mises_Pa"][quads[0]] == pytest.approx(frame.cell_fields["von_mises_Pa"])
    assert "node_set:top" in m.point_data
    with pytest.raises(InputError, match="suffix"):
        write_vtu(frame, tmp_path / "f.vtk")


def test_pvd_lists_every_frame_with_its_time(tmp_path):
    path = write_pvd([block_frame(0.0), block_frame(0.025)], tmp_path / "run", name="cycle")
    rows = ET.parse(path).getroot().find("Collection").findall("DataSet")
    assert [float(r.get("timestep")) for r in rows] == [0.0, 0.025]
    assert all((path.parent / r.get("file")).exists() for r in rows)


def test_settled_frame_bones_follow_the_rigid_nodes(settled_frame):
    # the IT nodes lie on the IT circle in the reference mesh; carried rigidly, they must lie on
    # the moved circle, within the polygonal mesh's chord error (~1 µm at this size)
    seat, _, frame = settled_frame
    centre = frame.marker("IT")
    nodes = seat.mesh.node_sets["it_boundary"]
    radius = np.linalg.norm(frame.positions()[nodes] - centre, axis=1)
    assert radius == pytest.approx(seat.scene.it_radius_m, abs=1e-4)
    assert np.linalg.norm(frame.bones["it"] - centre, axis=1) == pytest.approx(seat.scene.it_radius_m)
    assert frame.marker("IT")[1] < seat.scene.it_centre[1] - seat.scene.gap_m   # it sank into the cushion
    # a magnified deformation moves the bones by the same factor
    ref = frame.bones_reference["it"]
    assert frame.bone_outlines(2.0)["it"] - ref == pytest.approx(2.0 * (frame.bones["it"] - ref))


def test_settled_frame_fields_match_the_sensors(settled_frame):
    from seatfem.study.sensors import SeatSensors

    seat, settled, frame = settled_frame
    state = settled.solution
    reading = SeatSensors(seat).read(state.q, state.system_state, time=state.time)
    pressure = frame.surface_fields["contact_pressure_Pa"]
    assert pressure.max() == pytest.approx(reading.pressure_max_Pa)
    mises = frame.cell_fields["von_mises_Pa"]
    assert np.isfinite(mises).all() and mises.max() >= reading.mises_IT_Pa > 0.0
    muscle = seat.muscle_body
    assert mises[muscle.first_element: muscle.first_element + muscle.n_elements] == pytest.approx(
        muscle.von_mises(seat.model.nodal_displacement(state.q), state.system_state.bodies[seat.model.bodies.index(muscle)]))
