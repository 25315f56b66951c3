"""Assemble the paper's scene into a :class:`~seatfem.model.Model`.

The pieces, all from :class:`~seatfem.scene.PaperScene`:

* two deformable bodies, ``cushion`` (the chosen cushion material) and ``muscle`` (polynomial +
  Prony), meshed by gmsh; Quad4R elements on quadrilaterals, Tri3 on triangles;
* two rigid bodies whose nodes are the muscle nodes on the bone boundaries — the IT with the
  upper-body point mass at its centre and the femur with the lower-leg mass at its reference
  point — so the muscle is tied to the bones;
* penalty contact with Coulomb friction: cushion-top nodes (slave) against the body skin (master);
* the cushion bottom fixed in x and driven in y by ``u_y = A sin 2πf(t − t_settle)``; the body's
  upper cut held in x (u_x = 0) and free in y;
* gravity −y on all the mass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.contact import PenaltyContact
from seatfem.contact.stiffness import default_penalty
from seatfem.elements import Quad4R, Tri3
from seatfem.errors import check_range
from seatfem.materials import muscle
from seatfem.model import Body, Constant, Dirichlet, Harmonic, Model, RigidBody
from seatfem.scene import PaperScene
from seatfem.study.cushions import Cushion


@dataclass
class SeatModel:
    """The assembled scene and handles to its parts (for sensors and outputs)."""

    scene: PaperScene
    cushion: Cushion
    mesh: object
    model: Model
    cushion_body: Body
    muscle_body: Body
    contact: PenaltyContact
    it: RigidBody
    femur: RigidBody
    frequency_hz: float | None
    dirichlet: tuple = ()

    @property
    def body_mass_kg(self) -> float:
        """Mass of the body side: muscle tissue plus the two point masses, kg."""
        muscle_mass = float(self.muscle_body.lumped_mass().sum())
        return muscle_mass + self.scene.it_mass_kg + self.scene.femur_mass_kg

    def variant(self, extra_dirichlet=(), loads=()) -> Model:
        """The same scene with more conditions: a :class:`Model` that shares this one's bodies,
        rigid bodies and contacts (so their states and dof numbering are interchangeable) and adds
        ``extra_dirichlet`` (Dirichlet/RigidDirichlet, they win over the scene's) and ``loads``."""
        return Model(self.mesh, self.model.bodies, rigid_bodies=self.model.rigid_bodies,
                     contacts=self.model.contacts,
                     dirichlet=list(self.dirichlet) + list(extra_dirichlet), loads=list(loads),
                     gravity=tuple(self.model.gravity))

    @property
    def weight_N(self) -> float:
        """Total weight of the body side (muscle + point masses), N."""
        return self.scene.gravity_m_s2 * self.body_mass_kg


def _element_for(mesh, part: str):
    return Quad4R() if mesh.block(part).cell_type == "quad4" else Tri3()


def build_seat_model(scene: PaperScene | None = None, cushion: Cushion | str = Cushion.SAF6060, *,
                     frequency_hz: float | None = None, mesh=None, mesh_size: float | None = None,
                     element: str = "quad", penalty_scale: float = 10.0, prony: bool = True,
                     moduli: str = "long-term", dtype=np.float64) -> SeatModel:
    """Build the seat model.

    Parameters
    ----------
    scene : PaperScene, optional
        Default ``PaperScene()``.
    cushion : Cushion or str
        Which cushion: ``"saf6060"``, ``"elastic15000"`` or ``"elastic20000"``.
    frequency_hz : float, optional
        Base-vibration frequency; the drive starts at ``scene.settle_time_s``. None: no drive.
    mesh : Mesh, optional
        A mesh of the scene; built with ``scene.build_mesh(mesh_size, element)`` when omitted.
    penalty_scale : float
        Contact penalty ε = scale · M/h of the cushion elements under the slave nodes.
    prony, moduli
        Passed to the materials (Prony series on/off; long-term or instantaneous constants).
    dtype : numpy.float64 (default) or numpy.float32
        Floating-point type of the bodies' force path (:class:`~seatfem.model.Body`);
        float32 is for explicit steps only (no tangents).
    """
    scene = PaperScene() if scene is None else scene
    cushion = Cushion.parse(cushion) if isinstance(cushion, str) else cushion
    if frequency_hz is not None:
        check_range("frequency_hz", frequency_hz, 0.0, low_open=True)
    mesh = scene.build_mesh(mesh_size=mesh_size, element=element) if mesh is None else mesh
    h = scene.thickness_m
    cushion_material = cushion.material(prony=prony, moduli=moduli)
    cushion_body = Body(mesh, "cushion", _element_for(mesh, "cushion"), cushion_material, thickness=h,
                        dtype=dtype)
    muscle_body = Body(mesh, "muscle", _element_for(mesh, "muscle"), muscle(prony=prony, moduli=moduli),
                       thickness=h, dtype=dtype)

    it = RigidBody("IT", mesh.node_sets["it_boundary"], point_mass_kg=scene.it_mass_kg,
                   point_mass_position=scene.it_centre)
    femur = RigidBody("femur", mesh.node_sets["femur_boundary"], point_mass_kg=scene.femur_mass_kg,
                      point_mass_position=scene.femur_reference_point)

    top_edges = mesh.side_sets["cushion_top"]
    edge_length = np.linalg.norm(np.diff(mesh.points[top_edges], axis=1)[:, 0], axis=1)
    modulus = float(cushion_material.dilatational_modulus(np.eye(3)))
    penalty = default_penalty(modulus, float(np.median(edge_length)), scale=penalty_scale)
    contact = PenaltyContact(mesh.node_sets["cushion_top"], mesh.side_sets["body_skin"], mesh.points,
                             thickness=h, penalty=penalty, friction=scene.friction,
                             slave_edges=top_edges)

    drive = (Constant(0.0) if frequency_hz is None else
             Harmonic(scene.base_amplitude_m, frequency_hz, start_time=scene.settle_time_s))
    bottom = mesh.node_sets["cushion_bottom"]
    dirichlet = [Dirichlet(bottom, 0, name="cushion_bottom_x"),
                 Dirichlet(bottom, 1, drive, name="cushion_bottom_y"),
                 Dirichlet(mesh.node_sets["body_top"], 0, name="body_top_x")]
    model = Model(mesh, [cushion_body, muscle_body], rigid_bodies=[it, femur], contacts=[contact],
                  dirichlet=dirichlet, gravity=(0.0, -scene.gravity_m_s2))
    return SeatModel(scene, cushion, mesh, model, cushion_body, muscle_body, contact, it, femur,
                     frequency_hz, tuple(dirichlet))
