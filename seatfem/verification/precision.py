"""Single against double precision: the float32 force path of a body (``Body(dtype=np.float32)``).

Double precision is the reference here; what is checked is how far single precision moves the
numbers a run produces, with tolerances from the rounding it adds:

* **stress** of each cushion and tissue preset (Prony series included, after two increments) at
  200 random plane-strain F (principal stretches 0.33–1.65, J 0.33–2.0) agrees with float64 at
  every point to 1e-5 of that point's largest component. Estimate: float32 rounds F and each
  operation to ε₃₂ ≈ 6e-8 relative; the foam's λ^19.8 multiplies the error of a log strain by
  19.8, the muscle's K/μ ≈ 10 the error of J − 1, and some ten dependent operations follow, so
  a few 1e-6 are expected (measured 3.2e-6 foam, 4.9e-6 muscle, 3.3e-6 Hencky);
* **settling**: the 10 kg block dropped on SAF 6060 + Prony, run with central difference in
  float32, ends at the static long-term solution within the 0.5 % that float64 meets
  (:func:`seatfem.verification.integrators_fe.foam_settling_explicit`);
* **vibration with contact**: a muscle strip pressed onto a SAF 6060 cushion (penalty contact
  with friction) whose base moves ±1 mm at 20 Hz. The amplitude (max − min) of the total contact
  force over the second cycle, the kind of number the study reports, agrees with the float64
  run to 1e-4 (a requirement, 1/200 of the study's 2 % accuracy target; measured 7e-6).
  Instant by instant the two histories differ by more, up to 9e-4 of the peak force late in the
  second cycle, alternating in sign from one sample to the next: single precision rounds every
  increment's forces afresh, and that noise feeds the undamped chatter of the penalty springs
  (a smooth perturbation of the load by 1e-7 in a float64 run moves the history by 1.8e-7, in
  proportion). The chatter averages out of the cycle's amplitude and mean (mean: 1e-6).
"""

from __future__ import annotations

import math

import numpy as np

from seatfem.contact import PenaltyContact
from seatfem.elements import Quad4R
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.solution import initial_state
from seatfem.materials import elastic15000, elastic20000, muscle, saf6060
from seatfem.materials.blocks import component_major_zeros, state_as
from seatfem.mesh import CellBlock, Mesh, rectangle
from seatfem.model import Body, Constant, Dirichlet, Harmonic, Model, NodalLoad
from seatfem.verification import integrators_fe
from seatfem.verification.record import Record

SINGLE = np.float32


def random_plane_strain(n: int, seed: int = 0, spread: float = 0.2) -> np.ndarray:
    """``n`` plane-strain F ``(n, 1, 3, 3)`` (component-major, as a body passes them):
    identity plus a random in-plane part of standard deviation ``spread``, det F > 0.3."""
    rng = np.random.default_rng(seed)
    F = component_major_zeros((n, 1), (3, 3))
    F[..., 2, 2] = 1.0
    kept = 0
    while kept < n:
        trial = np.eye(2) + spread * rng.standard_normal((n, 2, 2))
        good = trial[np.linalg.det(trial) > 0.3][: n - kept]
        F[kept: kept + len(good), 0, :2, :2] = good
        kept += len(good)
    return F


def _stress_difference(material, n: int = 200, dt: float = 1e-4) -> tuple[float, float]:
    """At the point where it is largest, ``(max_ij |P₃₂ − P₆₄|, max_ij |P₆₄|)`` in Pa of the
    relative difference point by point, after two increments from rest."""
    F = random_plane_strain(n)
    results = []
    for dtype in (np.float64, SINGLE):
        F_x, state = F.astype(dtype), state_as(material.initial_state((n, 1)), dtype)
        for _ in range(2):
            P, state = material.first_piola_kirchhoff(F_x, state, dt)
        results.append(P.astype(np.float64))
    difference = np.abs(results[1] - results[0]).reshape(n, -1).max(axis=1)
    size = np.abs(results[0]).reshape(n, -1).max(axis=1)
    worst = int(np.argmax(difference / size))
    return float(difference[worst]), float(size[worst])


def _stress_record(name: str, material) -> Record:
    difference, largest = _stress_difference(material)
    return Record(f"single_precision_stress_{name}", difference, largest, 1e-5,
                  error=difference / largest, unit="Pa",
                  note=f"{name}: at the worst of 200 random plane-strain F (two Prony "
                       "increments), computed = max |P(float32) − P(float64)|, reference = max "
                       "|P(float64)|, error their ratio")


def stress_saf6060() -> Record:
    """SAF 6060 hyperfoam + Prony."""
    return _stress_record("saf6060", saf6060())


def stress_elastic15000() -> Record:
    """Elastic 15000 (Hencky) + Prony."""
    return _stress_record("elastic15000", elastic15000())


def stress_elastic20000() -> Record:
    """Elastic 20000 (Hencky) + Prony."""
    return _stress_record("elastic20000", elastic20000())


def stress_muscle() -> Record:
    """Muscle polynomial + Prony."""
    return _stress_record("muscle", muscle())


def foam_settling_explicit_single() -> Record:
    """The block dropped on SAF 6060 + Prony, central difference with a float32 foam, 1 s."""
    model = integrators_fe.foam_block(saf6060(), dtype=SINGLE)
    end = CentralDifference().advance(model, initial_state(model), 1.0)
    return Record("foam_settling_explicit_single", float(end.q[-2]),
                  integrators_fe.static_settlement(), 5e-3, unit="m",
                  note="block 10 kg dropped on SAF 6060 + Prony, float32 foam, central difference "
                       "over 1 s vs static long-term solution (float64)")


def muscle_on_cushion(width: float, heights: tuple[float, float], cells: tuple[int, int, int],
                      dtype=np.float64, base_motion=None, pressure: float = 2000.0) -> Model:
    """A muscle layer (polynomial + Prony) resting on a SAF 6060 + Prony cushion, Quad4R.

    Parameters
    ----------
    width : float, m; both layers span it
    heights : (cushion, muscle) in m
    cells : ``(n_x, n_y cushion, n_y muscle)``
    dtype : floating-point type of both bodies' force path
    base_motion : amplitude (m) of the cushion base's vertical motion; None: held
    pressure : Pa on the muscle's top

    The muscle starts 1 % of a cushion cell height into the cushion, so the penalty contact
    (friction 0.5, penalty 10 × the foam's instantaneous P-wave modulus / the smallest cell's
    size) is on from the start. Node sets ``cushion_bottom``, ``cushion_top``, ``muscle_top``.
    """
    (cushion, tissue), (n_x, n_low, n_high) = heights, cells
    low = rectangle(width, cushion, n_x, n_low, part="cushion")
    high = rectangle(width, tissue, n_x, n_high, origin=(0.0, cushion), part="muscle")
    offset = low.n_points
    points = np.vstack([low.points, high.points - (0.0, 0.01 * cushion / n_low)])
    mesh = Mesh(points, [CellBlock("quad4", low.blocks[0].cells, "cushion"),
                         CellBlock("quad4", high.blocks[0].cells + offset, "muscle")],
                {"cushion_bottom": low.node_sets["bottom"], "cushion_top": low.node_sets["top"],
                 "muscle_top": high.node_sets["top"] + offset},
                {"muscle_bottom": high.side_sets["bottom"] + offset})
    foam = saf6060()
    modulus = foam.bulk_modulus + 4.0 / 3.0 * foam.shear_modulus       # instantaneous
    contact = PenaltyContact(mesh.node_sets["cushion_top"], mesh.side_sets["muscle_bottom"],
                             mesh.points, 1.0, penalty=10.0 * modulus / math.sqrt(mesh.areas().min()),
                             friction=0.5, warn_penetration=False)
    top, base = mesh.node_sets["muscle_top"], mesh.node_sets["cushion_bottom"]
    return Model(mesh, [Body(mesh, "cushion", Quad4R(), foam, dtype=dtype),
                        Body(mesh, "muscle", Quad4R(), muscle(), dtype=dtype)],
                 contacts=[contact],
                 dirichlet=[Dirichlet(base, 0), Dirichlet(base, 1, base_motion or Constant(0.0))],
                 loads=[NodalLoad(top, 1, -pressure * width / top.size)])


def strip_on_cushion(dtype, n_x: int = 20, frequency: float = 20.0) -> Model:
    """A 0.2 × 0.03 m muscle strip on a 0.2 × 0.04 m cushion (:func:`muscle_on_cushion`, ``n_x``
    Quad4R across each), 2 kPa on the strip's top, the cushion's base moved ±1 mm vertically at
    ``frequency`` Hz; both bodies of floating-point type ``dtype``."""
    return muscle_on_cushion(0.2, (0.04, 0.03), (n_x, max(1, n_x // 5), max(1, 3 * n_x // 20)),
                             dtype, Harmonic(1e-3, frequency))


def sampled_contact_force(model, integrator, start, duration: float,
                          interval: float) -> np.ndarray:
    """Total normal force (N) of the model's first contact at the outputs of
    ``integrator.advance(model, start, start.time + duration)`` every ``interval`` s (its first
    and last state included), ``(samples,)``."""
    forces = []

    def sample(state):
        x = model.current_positions(state.q)
        forces.append(model.contacts[0].report(x, state.system_state.contacts[0]).total_normal_force)

    integrator.advance(model, start, start.time + duration, on_output=sample,
                       output_interval=interval)
    return np.array(forces)


def contact_force_history(dtype, cycles: float = 2.0, frequency: float = 20.0,
                          samples_per_cycle: int = 40) -> np.ndarray:
    """Total contact normal force (N) of :func:`strip_on_cushion` at ``samples_per_cycle``
    instants a cycle, ``(samples,)``, central difference from rest."""
    model = strip_on_cushion(dtype, frequency=frequency)
    return sampled_contact_force(model, CentralDifference(), initial_state(model),
                                 cycles / frequency, 1.0 / (frequency * samples_per_cycle))


def vibration_contact_force() -> Record:
    """Amplitude of the total contact force in the second 20 Hz cycle, float32 bodies against
    float64 ones."""
    amplitudes = []
    for dtype in (SINGLE, np.float64):
        second = contact_force_history(dtype, samples_per_cycle=40)[40:]
        amplitudes.append(second.max() - second.min())
    return Record("single_precision_vibration_contact_force", amplitudes[0], amplitudes[1], 1e-4,
                  unit="N", note="muscle strip on SAF 6060, base ±1 mm at 20 Hz: max − min of "
                                 "the total contact force over the second cycle, float32 vs float64")


PROBLEMS = [stress_saf6060, stress_elastic15000, stress_elastic20000, stress_muscle,
            foam_settling_explicit_single, vibration_contact_force]
