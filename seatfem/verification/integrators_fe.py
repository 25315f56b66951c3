"""Verification of the time integrators on finite element models (bodies, rigid bodies, gravity).

* a plane wave in a laterally held strip travels at ``c_d = √((λ + 2μ)/ρ)``;
* the stable-step estimate is conservative but within a factor 2 of ``2/ω_max`` from the
  eigenvalues of ``M⁻¹K``, for Tri3 and Quad4R meshes, regular and distorted (interior nodes
  moved at random by up to ±20 % of the cell size; the element-by-element estimate grows more
  conservative with distortion, and at ±25–30 % some meshes fall just below half of
  ``2/ω_max``: ratios 0.41–0.60 for Tri3 and 0.50–0.65 for Quad4R over four random meshes);
* central difference on a small mesh is neutrally stable at ``0.98 · 2/ω_max`` and grows by the
  closed-form root at ``1.02 · 2/ω_max``;
* explicit and implicit runs of a slowly loaded strip end at its static solution;
* a block on a viscoelastic foam layer, settled dynamically (explicitly and implicitly), ends at
  the static solution of the long-term foam.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import scipy.linalg as sla

from seatfem.elements import Quad4R, Tri3
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.newmark import HHT
from seatfem.integrators.solution import initial_state
from seatfem.integrators.static import Static
from seatfem.integrators.step_control import StepControl
from seatfem.materials import LinearElastic, saf6060, saf6060_foam
from seatfem.mesh import rectangle
from seatfem.model import (Body, Dirichlet, Model, NodalLoad, Ramp, RigidBody, RigidDirichlet,
                           SmoothStep)
from seatfem.verification import integrator_theory as theory
from seatfem.verification.record import Record

E, NU, RHO = 1e6, 0.3, 1000.0


def dilatational_speed(E: float = E, nu: float = NU, rho: float = RHO) -> float:
    """``c_d = √(E(1 − ν)/((1 + ν)(1 − 2ν)ρ))`` in m/s (P-wave speed, uniaxial strain)."""
    return math.sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho)


def wave_speed() -> Record:
    """A 1 m strip of 200 Quad4R, held in y everywhere, its left end driven at v0 = 0.01 m/s: the
    front (where v_x = v0/2) advances at c_d (slope of its position over five output times)."""
    length, n, v0 = 1.0, 200, 0.01
    c_d = dilatational_speed()
    mesh = rectangle(length, length / n, n, 1, "quad4", part="strip")
    body = Body(mesh, "strip", Quad4R(), LinearElastic(E, NU, RHO))
    duration = 0.6 * length / c_d
    model = Model(mesh, [body], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(np.arange(mesh.n_points), 1),
        Dirichlet(mesh.node_sets["left"], 0, Ramp(0.0, duration, v0 * duration))])
    bottom = mesh.node_sets["bottom"][np.argsort(mesh.points[mesh.node_sets["bottom"], 0])]
    x = mesh.points[bottom, 0]
    fronts = []

    def front(state):
        v = model.dofs.nodal_velocity(state.q, state.qdot)[bottom, 0]
        i = int(np.flatnonzero(v >= 0.5 * v0).max())
        fronts.append((state.time, x[i] + (x[i + 1] - x[i]) * (v[i] - 0.5 * v0) / (v[i] - v[i + 1])))

    CentralDifference().advance(model, initial_state(model), duration, on_output=front,
                                output_interval=duration / 6)
    times, positions = np.array(fronts[:-1]).T if len(fronts) > 6 else np.array(fronts).T
    speed = float(np.polyfit(times, positions, 1)[0])
    return Record("wave_speed_strip", speed, c_d, 0.02, unit="m/s",
                  note="Quad4R strip, L_e = 5 mm, E = 1 MPa, nu = 0.3, rho = 1000: front speed vs c_d")


def block_model(cell: str, distortion: float = 0.0, seed: int = 1, bulk_viscosity=None):
    """A free 0.1 m square of 4 × 4 cells (or 32 triangles), interior nodes moved at random by up
    to ``distortion`` × the cell size in x and y; linear elastic (E = 1 MPa, ν = 0.3)."""
    mesh = rectangle(0.1, 0.1, 4, 4, cell, part="block")
    if distortion:
        edges = np.concatenate([mesh.node_sets[s] for s in ("left", "right", "top", "bottom")])
        interior = np.setdiff1d(np.arange(mesh.n_points), edges)
        shift = np.random.default_rng(seed).uniform(-distortion, distortion, (interior.size, 2))
        mesh.points[interior] += 0.025 * shift
    element = Tri3() if cell == "tri3" else Quad4R()
    body = Body(mesh, "block", element, LinearElastic(E, NU, RHO), bulk_viscosity=bulk_viscosity)
    return Model(mesh, [body], gravity=(0.0, 0.0))


def highest_mode(model) -> tuple[float, np.ndarray]:
    """``(ω_max, φ (n_dof,))`` of ``K φ = ω² M φ`` at rest (dense; small models only)."""
    q = np.zeros(model.n_dof)
    _, K, _, _ = model.tangent(q, q, 0.0, model.initial_state())
    scale = 1.0 / np.sqrt(model.mass())
    w2, vectors = sla.eigh(scale[:, None] * K.toarray() * scale[None, :])
    return math.sqrt(w2[-1]), scale * vectors[:, -1]


def _step_ratio(cell: str, distortion: float) -> Record:
    model = block_model(cell, distortion)
    omega_max, _ = highest_mode(model)
    estimate = model.stable_time_step(np.zeros(model.n_dof), model.initial_state())
    ratio = estimate / (2.0 / omega_max)
    shape = f"distorted +-{distortion:.0%} h" if distortion else "regular"
    label = "tri3" if cell == "tri3" else "quad4r"
    return Record(f"stable_step_estimate_{label}_{'distorted' if distortion else 'regular'}",
                  ratio, 0.75, 0.0, error=max(0.0, ratio - 1.0, 0.5 - ratio),
                  note=f"{label} 4x4 {shape}: estimate / (2/omega_max) must lie in [0.5, 1]")


def stable_step_tri3_regular() -> Record:
    return _step_ratio("tri3", 0.0)


def stable_step_tri3_distorted() -> Record:
    return _step_ratio("tri3", 0.2)


def stable_step_quad4r_regular() -> Record:
    return _step_ratio("quad4", 0.0)


def stable_step_quad4r_distorted() -> Record:
    return _step_ratio("quad4", 0.2)


def _mesh_roots(factor: float, steps: int) -> tuple[float, float]:
    """Run the Quad4R block from its highest mode (1e-12 m) at ``factor · 2/ω_max``; return the
    measured root magnitude of the modal amplitude and the closed-form one."""
    model = block_model("quad4")
    omega_max, mode = highest_mode(model)
    dt = factor * 2.0 / omega_max
    q0 = 1e-12 * mode / np.abs(mode).max()
    amplitudes = []
    weight = model.mass() * mode
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        cd = CentralDifference(time_step=dt, force=True, max_energy_drift=math.inf,
                               max_energy_growth=math.inf)
        cd.advance(model, initial_state(model, q0), steps * dt,
                   on_output=lambda s: amplitudes.append(float(weight @ s.q)),
                   output_interval=1e-3 * dt)
    measured = float(np.abs(theory.fitted_roots(np.array(amplitudes))).max())
    return measured, theory.central_difference_growth(omega_max * dt)


def mesh_central_difference_stable_below_limit() -> Record:
    measured, expected = _mesh_roots(0.98, 400)
    return Record("mesh_central_difference_stable_below_limit", measured, expected, 1e-6,
                  note="Quad4R 4x4 block, dt = 0.98 * 2/omega_max (eigenvalues): |lambda| = 1")


def mesh_central_difference_diverges_above_limit() -> Record:
    measured, expected = _mesh_roots(1.02, 30)
    return Record("mesh_central_difference_diverges_above_limit", measured, expected, 1e-4,
                  note=f"Quad4R 4x4 block, dt = 1.02 * 2/omega_max: amplitude grows x{expected:.3f}"
                       " per step (closed-form root)")


def loaded_strip():
    """A 0.2 × 0.02 m strip (20 × 2 Quad4R, E = 1 MPa), clamped at the left end, pulled at the
    right end by 200 N (about 1 % strain) that rises as a quintic smooth step over 0.25 s, ten
    periods of its first axial mode (T1 = 4L/c ≈ 24 ms); no gravity."""
    mesh = rectangle(0.2, 0.02, 20, 2, "quad4", part="strip")
    left, right = mesh.node_sets["left"], mesh.node_sets["right"]
    return Model(mesh, [Body(mesh, "strip", Quad4R(), LinearElastic(E, NU, RHO))],
                 gravity=(0.0, 0.0), dirichlet=[Dirichlet(left, 0), Dirichlet(left, 1)],
                 loads=[NodalLoad(right, 0, 200.0 / right.size, SmoothStep(0.0, 0.25))])


def _slow_load(integrator) -> Record:
    model = loaded_strip()
    static = Static(model, steps=4).solve(0.25)
    end = integrator.advance(model, initial_state(model), 0.25)
    tip = model.mesh.node_sets["right"]
    dofs = 2 * tip   # no rigid bodies: generalised dof 2·node is u_x of the node
    name = type(integrator).__name__
    return Record(f"slow_load_{name.lower()}", float(np.mean(end.q[dofs])),
                  float(np.mean(static.q[dofs])), 5e-3, unit="m",
                  note=f"strip, 200 N smooth-stepped over 10 T1: {name} tip u_x at the end vs "
                       "the static solution")


def slow_load_explicit() -> Record:
    """Central difference on the slowly loaded strip ends at the static tip displacement."""
    return _slow_load(CentralDifference())


def slow_load_implicit() -> Record:
    """HHT (α = −0.05, Δt = 2.5 ms ≈ T1/10) on the same load ends at the same place."""
    return _slow_load(HHT(alpha=-0.05, step_control=StepControl(initial=2.5e-3, fixed=True)))


def foam_block(material, mass: float = 10.0, dtype=np.float64):
    """A 0.1 × 0.04 m foam layer (5 × 2 Quad4R) on a fixed base, with a rigid block of ``mass``
    kg made of its top nodes, free to move vertically only; gravity −y. ``dtype`` is the foam
    body's (see :class:`~seatfem.model.Body`)."""
    mesh = rectangle(0.1, 0.04, 5, 2, "quad4", part="foam")
    block = RigidBody("block", mesh.node_sets["top"], point_mass_kg=mass)
    bottom = mesh.node_sets["bottom"]
    return Model(mesh, [Body(mesh, "foam", Quad4R(), material, dtype=dtype)], rigid_bodies=[block],
                 dirichlet=[Dirichlet(bottom, 0), Dirichlet(bottom, 1), RigidDirichlet(block, 0),
                            RigidDirichlet(block, 2)])


def static_settlement() -> float:
    """Block displacement (m) of the static solution with the long-term SAF 6060 foam."""
    model = foam_block(saf6060_foam())
    return float(Static(model, steps=10, ramp_loads=True).solve(1.0).q[-2])


def _settle(integrator, duration: float) -> Record:
    model = foam_block(saf6060())
    end = integrator.advance(model, initial_state(model), duration)
    name = type(integrator).__name__
    return Record(f"foam_settling_{name.lower()}", float(end.q[-2]), static_settlement(), 5e-3,
                  unit="m", note=f"block 10 kg dropped on SAF 6060 + Prony (gravity), {name} over "
                                 f"{duration:g} s vs static long-term solution")


def foam_settling_explicit() -> Record:
    """Released from rest on the foam, the block settles (Prony damping) with central
    difference to the static long-term settlement within 0.5 % after 1 s."""
    return _settle(CentralDifference(), 1.0)


def foam_settling_implicit() -> Record:
    """The same settle with HHT (α = −0.3, automatic increments up to 20 ms) over 2 s."""
    return _settle(HHT(alpha=-0.3, step_control=StepControl(initial=0.005, maximum=0.02)), 2.0)


PROBLEMS = [wave_speed, stable_step_tri3_regular, stable_step_tri3_distorted,
            stable_step_quad4r_regular, stable_step_quad4r_distorted,
            mesh_central_difference_stable_below_limit,
            mesh_central_difference_diverges_above_limit, slow_load_explicit,
            slow_load_implicit, foam_settling_explicit,
            foam_settling_implicit]
