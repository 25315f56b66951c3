"""The inputs of one run: their checks, the sampling of the outputs, the fidelity, the inputs dict.

The inputs dict carries units in its names; the summary shows it and a resumed run must match
it (:func:`~seatfem.study.checkpoint.load_checkpoint`).

The integrator is chosen here. ``"explicit"`` and ``"implicit"`` are taken as asked;
``"auto"`` asks :func:`seatfem.study.fidelity.choose_fidelity` for the integrator, the mesh
size and the HHT increments that reach ``accuracy_target`` on the pressure at B at the least
cost. A mesh size or an increment count given by the caller wins over the chooser's.

Implicit increments and outputs are kept consistent (:func:`implicit_sampling`): a history row
is only ever taken at the end of an increment, and a chunk ends on one. With ``n`` increments
per cycle requested (default: ``outputs_per_cycle``, one increment per output) and ``m``
outputs per cycle:

* ``n >= m``: the outputs stay, ``n`` is rounded UP to a multiple of ``m``;
* ``n < m``: one output per increment, ``m`` becomes ``n`` and the frames and chunks per cycle
  their greatest common divisors with ``n``.

The HHT increment is then ``period / n``. The sampling used is what the inputs record.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import asdict, dataclass, replace

from seatfem.errors import InputError, check_range
from seatfem.scene import PaperScene
from seatfem.scene.validation import check_mesh_size
from seatfem.study.cushions import Cushion

#: Integrators a run can use, and what a caller may ask for.
INTEGRATORS = ("explicit", "implicit")
REQUESTS = ("auto",) + INTEGRATORS
#: Element families (``quad``: Quad4R on quadrilaterals; ``tri``: Tri3).
ELEMENTS = ("quad", "tri")
#: How the materials read their constants when a Prony series is attached.
MODULI = ("long-term", "instantaneous")
#: Floating-point types of the vibration's explicit force path (see ``Options.precision``).
PRECISIONS = ("float64", "float32")
#: Far-field element size of ``quick`` runs, m.
QUICK_MESH_SIZE = 0.03
#: Cycles of the study (the scene's ``n_cycles``, 50) and of a quick run when none are given.
STUDY_CYCLES, QUICK_CYCLES = PaperScene.n_cycles, 2


@dataclass(frozen=True)
class Sampling:
    """How often a run records: sensor outputs, field frames and chunks per cycle (the outputs
    must be a multiple of both others)."""

    outputs_per_cycle: int = 40
    frames_per_cycle: int = 8
    chunks_per_cycle: int = 4

    def __post_init__(self):
        for name in ("outputs_per_cycle", "frames_per_cycle", "chunks_per_cycle"):
            check_integer(name, getattr(self, name), 1)
        for name in ("frames_per_cycle", "chunks_per_cycle"):
            value = getattr(self, name)
            check_range(name, value, 1, self.outputs_per_cycle)
            if self.outputs_per_cycle % value:
                raise InputError(f"{name} = {value} is not allowed: must divide "
                                 f"outputs_per_cycle = {self.outputs_per_cycle}")

    @classmethod
    def for_mode(cls, quick: bool) -> "Sampling":
        """20 outputs and 2 frames a cycle when ``quick``, else 40 and 8."""
        return cls(20, 2, 4) if quick else cls()


@dataclass(frozen=True)
class Options:
    """The model and solver options of a run besides the case itself (all recorded in the
    inputs, so a resume with other values is refused).

    Parameters
    ----------
    integrator : {"explicit", "implicit", "auto"}
    increments_per_cycle : int or None
        Implicit only: HHT increments per period (see the module docstring); None: the
        chooser's (auto) or ``outputs_per_cycle``.
    element : {"quad", "tri"}
        Quadrilateral (Quad4R) or triangular (Tri3) mesh.
    penalty_scale : float
        Contact penalty ε = scale · M/h, > 0.
    prony : bool
        Prony series on the materials.
    moduli : {"long-term", "instantaneous"}
        How the constants are read when a Prony series is attached.
    accuracy_target : float
        Relative error on the pressure at B that ``"auto"`` aims at, in (0, 1).
    mass_scaling : float or None
        Explicit only: the elements' masses are scaled so that every element's stable step is
        at least this multiple of the smallest one at the drive's start (>= 1; 1: no scaling;
        see :func:`~seatfem.study.vibration.vibration_integrator`). None: the chooser's with
        ``"auto"``, else 1.
    precision : {"float64", "float32"}
        Explicit only: the floating-point type of the bodies' force path in the vibration
        (``float32``: :class:`~seatfem.model.Body` ``dtype``, about 0.6-0.8× the increment's
        time from 10k elements on, little below; the settle always runs float64, since its
        Newton increments need float64 tangents). With ``"auto"`` it applies where central
        differences are chosen; HHT runs float64.
    """

    integrator: str = "explicit"
    increments_per_cycle: int | None = None
    element: str = "quad"
    penalty_scale: float = 10.0
    prony: bool = True
    moduli: str = "long-term"
    accuracy_target: float = 0.02
    mass_scaling: float | None = None
    precision: str = "float64"

    def __post_init__(self):
        check_choice("integrator", self.integrator, REQUESTS)
        if self.increments_per_cycle is not None:
            check_integer("increments_per_cycle", self.increments_per_cycle, 1)
        check_choice("element", self.element, ELEMENTS)
        check_range("penalty_scale", self.penalty_scale, 0.0, low_open=True)
        if not isinstance(self.prony, bool):
            raise InputError(f"prony = {self.prony!r} is not allowed: must be true or false")
        check_choice("moduli", self.moduli, MODULI)
        check_range("accuracy_target", self.accuracy_target, 0.0, 1.0, low_open=True,
                    high_open=True)
        if self.integrator == "explicit" and self.increments_per_cycle is not None:
            raise InputError(f"increments_per_cycle = {self.increments_per_cycle!r} is not "
                             f"allowed with integrator = 'explicit': central differences take "
                             f"the stable step (leave it unset, or use implicit or auto)")
        if self.mass_scaling is not None:
            check_range("mass_scaling", self.mass_scaling, 1.0)
            if self.integrator == "implicit" and self.mass_scaling != 1.0:
                raise InputError(f"mass_scaling = {self.mass_scaling!r} is not allowed with "
                                 f"integrator = 'implicit': HHT-alpha has no stable step to "
                                 f"raise (leave it unset, or use explicit or auto)")
        check_choice("precision", self.precision, PRECISIONS)
        if self.integrator == "implicit" and self.precision != "float64":
            raise InputError(f"precision = {self.precision!r} is not allowed with integrator = "
                             f"'implicit': HHT-alpha needs float64 tangents (float32 is for "
                             f"central differences: use explicit or auto)")


def sampling_of(inputs: dict) -> Sampling:
    """The :class:`Sampling` an inputs dict records."""
    return Sampling(inputs["outputs_per_cycle"], inputs["frames_per_cycle"],
                    inputs["chunks_per_cycle"])


def check_choice(name: str, value, choices) -> str:
    """``value`` if it is one of ``choices``; InputError naming them otherwise."""
    if value not in choices:
        raise InputError(f"{name} = {value!r} is not allowed: must be one of "
                         f"{', '.join(choices)}")
    return value


def check_integer(name: str, value, low: int) -> int:
    """``value`` as int if it is a whole number >= ``low``; InputError otherwise."""
    if (isinstance(value, bool) or not isinstance(value, numbers.Real)
            or not float(value).is_integer()):
        raise InputError(f"{name} = {value!r} is not allowed: must be an integer >= {low}")
    return int(check_range(name, value, low))


def implicit_sampling(requested: int | None, sampling: Sampling) -> tuple[Sampling, int]:
    """The sampling and the HHT increments per cycle of an implicit run (module docstring).

    >>> implicit_sampling(None, Sampling(40, 8, 4))
    (Sampling(outputs_per_cycle=40, frames_per_cycle=8, chunks_per_cycle=4), 40)
    >>> implicit_sampling(50, Sampling(40, 8, 4))[1]
    80
    >>> implicit_sampling(10, Sampling(20, 2, 4))
    (Sampling(outputs_per_cycle=10, frames_per_cycle=2, chunks_per_cycle=2), 10)
    """
    outputs = sampling.outputs_per_cycle
    n = outputs if requested is None else requested
    if n < outputs:
        sampling = Sampling(n, math.gcd(sampling.frames_per_cycle, n),
                            math.gcd(sampling.chunks_per_cycle, n))
        outputs = n
    return sampling, outputs * math.ceil(n / outputs)


def resolve_fidelity(options: Options, frequency_hz: float, cushion: Cushion,
                     mesh_size: float | None, quick: bool, cycles: int = 50) -> dict:
    """The fidelity of the run as a dict: ``requested`` (what was asked), ``integrator``,
    ``mesh_size_m``, ``increments_per_cycle``, ``reason``, ``expected_error``,
    ``expected_wall_s`` and ``overridden`` (the chooser's values the caller replaced).

    With ``"auto"`` these are :func:`~seatfem.study.fidelity.choose_fidelity`'s; otherwise the
    request itself with the reason ``"requested"`` (mesh size None: the default)."""
    if options.integrator != "auto":
        return {"requested": options.integrator, "integrator": options.integrator,
                "mesh_size_m": mesh_size, "increments_per_cycle": options.increments_per_cycle,
                "reason": "requested", "expected_error": None, "expected_wall_s": None,
                "mass_scaling": (1.0 if options.mass_scaling is None
                                 else float(options.mass_scaling)),
                "overridden": []}
    from seatfem.study.fidelity import choose_fidelity    # composes runs: imported when asked

    chosen = choose_fidelity(frequency_hz, cushion=cushion.value,
                             target=options.accuracy_target, quick=quick, cycles=max(cycles, 1))
    check_choice("chosen integrator", chosen.integrator, INTEGRATORS)
    given = {"mesh_size_m": mesh_size, "increments_per_cycle": options.increments_per_cycle,
             "mass_scaling": options.mass_scaling}
    return {"requested": "auto", **asdict(chosen),
            "overridden": [k for k, v in given.items() if v is not None]}


def prepare_inputs(scene, cushion, frequency_hz, cycles, settle_time, mesh_size, options: Options,
                   quick, sampling=None) -> tuple[PaperScene, dict, dict]:
    """Check the inputs; return the scene (with ``settle_time``), the inputs as a flat dict with
    units in the names (what the summary shows and a resume must match) and the fidelity
    (:func:`resolve_fidelity`). ``sampling`` None: :meth:`Sampling.for_mode`; the sampling
    used (:func:`implicit_sampling`) is in the inputs (:func:`sampling_of`)."""
    sampling = Sampling.for_mode(quick) if sampling is None else sampling
    scene = PaperScene() if scene is None else scene
    if not isinstance(scene, PaperScene):
        raise InputError(f"scene = {type(scene).__name__} is not allowed: must be a PaperScene")
    cushion = Cushion.parse(cushion) if isinstance(cushion, str) else Cushion(cushion)
    check_range("frequency_hz", frequency_hz, 0.0, low_open=True)
    cycles = check_integer("cycles", cycles, 0)
    if settle_time is not None:
        scene = replace(scene, settle_time_s=check_range("settle_time", settle_time, 0.0,
                                                         low_open=True))
    scene = replace(scene, moduli=options.moduli)      # the convention the materials use
    if mesh_size is not None:
        mesh_size = check_mesh_size(scene, mesh_size)
    fidelity = resolve_fidelity(options, frequency_hz, cushion, mesh_size, quick, cycles)
    if mesh_size is None:
        mesh_size = fidelity["mesh_size_m"] if options.integrator == "auto" else None
    if mesh_size is None:
        mesh_size = QUICK_MESH_SIZE if quick else scene.mesh_size_m
    mesh_size = check_mesh_size(scene, mesh_size)
    integrator = fidelity["integrator"]
    mass_scaling = (fidelity["mass_scaling"] if options.mass_scaling is None
                    else float(options.mass_scaling))
    if integrator == "implicit":
        mass_scaling = 1.0              # what auto chose, or the request; implicit has none
    precision = options.precision if integrator == "explicit" else "float64"
    increments = None
    if integrator == "implicit":
        requested = (options.increments_per_cycle if options.increments_per_cycle is not None
                     else fidelity["increments_per_cycle"])
        sampling, increments = implicit_sampling(requested, sampling)
    if options.integrator != "auto":
        fidelity |= {"mesh_size_m": float(mesh_size), "increments_per_cycle": increments}
    inputs = {"cushion": cushion.value, "frequency_hz": float(frequency_hz), "cycles": cycles,
              "settle_time_s": float(scene.settle_time_s), "mesh_size_m": float(mesh_size),
              "integrator": integrator, "integrator_requested": options.integrator,
              "increments_per_cycle": increments, "mass_scaling": mass_scaling,
              "precision": precision,
              "accuracy_target": options.accuracy_target if options.integrator == "auto" else None,
              "element": options.element, "penalty_scale": float(options.penalty_scale),
              "prony": options.prony, "moduli": options.moduli, "quick": bool(quick),
              "base_amplitude_m": float(scene.base_amplitude_m), **asdict(sampling),
              "scene": asdict(scene)}
    return scene, inputs, fidelity
