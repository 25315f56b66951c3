"""Scene files: one run of the study written as TOML, every key checked on reading.

A scene file holds everything :func:`~seatfem.study.run.run_case` needs: the scene's geometry,
masses and sensors, the materials, the contact, the run and its outputs. Each key lives in
exactly one table, with the name and unit it has in the code; a key left out takes its
default. ``seatfem run SCENE.toml`` reads one, and every run writes the ``scene.toml`` it
resolved to into its directory, so any run can be repeated from that file.

Tables and keys
---------------
``[scene]``
    every field of :class:`~seatfem.scene.PaperScene` (same names, SI units in the names)
    except three that live elsewhere: ``moduli`` ([materials]), ``settle_time_s`` and
    ``mesh_size_m`` ([run]). ``friction`` (skin ↔ cushion) is here.
``[materials]``
    ``cushion`` (saf6060 | elastic15000 | elastic20000), ``prony`` (the Prony series of cushion
    and muscle on or off), ``moduli`` (long-term | instantaneous: how the constants are read
    when a Prony series is attached).
``[contact]``
    ``penalty_scale`` (ε = scale · M/h).
``[run]``
    ``frequency_hz``, ``cycles``, ``settle_time_s``, ``mesh_size_m`` (left out: the chooser's
    with ``integrator = "auto"``, else the default), ``element`` (quad | tri), ``integrator``
    (explicit | implicit | auto), ``increments_per_cycle`` (implicit only; left out: one per
    output), ``accuracy_target`` (auto), ``quick``, ``mass_scaling`` (explicit: scale the
    element masses so that every element's stable step is at least this multiple of the
    smallest; left out: the chooser's with ``auto``, else 1), ``precision`` (explicit:
    ``float64`` or ``float32``, the floating-point type of the bodies' force path in the
    cycles; the settle runs float64).
``[outputs]``
    ``outputs_per_cycle``, ``frames_per_cycle``, ``chunks_per_cycle`` (left out:
    :meth:`~seatfem.study.run_inputs.Sampling.for_mode`).

Example (a 1 Hz run of the elastic cushion with HHT, a heavier upper body)::

    [scene]
    it_mass_kg = 30.0
    friction = 0.4

    [materials]
    cushion = "elastic20000"

    [run]
    frequency_hz = 1.0
    cycles = 5
    integrator = "implicit"
    increments_per_cycle = 40

``seatfem/study/scenes/paper.toml`` is the paper's scene with every key at its default.

Errors are one line (:class:`~seatfem.errors.InputError`) that names the file, the table and
the key: an unknown table or key (with the closest allowed name), a value of the wrong type,
a value out of range (the checks of the scene, the run and the sampling), TOML that does not
parse (with its line and column), a file that is not there.
"""

from __future__ import annotations

import difflib
import sys
from dataclasses import asdict, dataclass, fields
from pathlib import Path

from seatfem.errors import InputError, check_range
from seatfem.scene import PaperScene
from seatfem.scene.validation import check_mesh_size
from seatfem.study.cushions import Cushion
from seatfem.study.run_inputs import (QUICK_CYCLES, QUICK_MESH_SIZE, Options, Sampling,
                                     check_integer)
from seatfem.study.scene_layout import (MOVED, SCENE_GROUPS, TABLE_KEYS, TABLES, toml_value,
                                        typed_value)

if sys.version_info >= (3, 11):
    import tomllib
else:                                           # pragma: no cover - Python 3.10
    import tomli as tomllib

#: The paper's scene with every key at its default (package data).
PAPER_SCENE_FILE = Path(__file__).parent / "scenes" / "paper.toml"
OPTION_KEYS = {f.name for f in fields(Options)}


@dataclass(frozen=True)
class SceneFile:
    """A scene file read and checked.

    Attributes
    ----------
    scene : PaperScene
        With ``moduli`` and ``settle_time_s`` from [materials] and [run].
    run : dict
        Keyword arguments of :func:`~seatfem.study.run.run_case`: ``cushion``,
        ``frequency_hz``, ``cycles`` (default: the scene's ``n_cycles``, 2 when quick),
        ``mesh_size`` (None: not given), ``element``,
        ``integrator``, ``increments_per_cycle`` (None: not given), ``accuracy_target``,
        ``quick``, ``prony``, ``moduli``, ``penalty_scale``, ``mass_scaling`` (None: not given),
        ``precision``.
    sampling : Sampling
    """

    scene: PaperScene
    run: dict
    sampling: Sampling

    def run_kwargs(self) -> dict:
        """``run_case(**file.run_kwargs(), out_dir=...)`` runs the file."""
        return {"scene": self.scene, **self.run, "sampling": self.sampling}


def _suggest(name: str, allowed) -> str:
    close = difflib.get_close_matches(name, list(allowed), n=1)
    return f"did you mean {close[0]!r}? " if close else ""


def _tables(path: Path, document: dict) -> dict:
    """Check the tables' and keys' names and the values' types; return {table: {key: value}}."""
    out = {}
    for table, content in document.items():
        if not isinstance(content, dict):
            what = (f"[{table}] must be a table" if table in TABLES
                    else f"key {table!r} is outside any table")
            raise InputError(f"{path}: {what}: allowed tables are {', '.join(TABLES)}")
        if table not in TABLES:
            raise InputError(f"{path}: unknown table [{table}]: {_suggest(table, TABLES)}"
                             f"allowed tables are {', '.join(TABLES)}")
        allowed = TABLES[table]
        for key, value in content.items():
            if key not in allowed:
                hint = (f"{key} lives in [{MOVED[key]}]; " if table == "scene" and key in MOVED
                        else _suggest(key, allowed))
                raise InputError(f"{path}: unknown key {key!r} in [{table}]: {hint}allowed keys "
                                 f"are {', '.join(allowed)}")
            out.setdefault(table, {})[key] = typed_value(f"{path}: [{table}]", key, value,
                                                    allowed[key])
    return out


def _checked(where: str, check):
    """Run ``check()``; an InputError gets ``where`` in front of its message."""
    try:
        return check()
    except InputError as exc:
        raise InputError(f"{where} {exc}") from None


def _options(path, given: dict) -> dict:
    """The run options checked; an error names the table its key is in."""
    try:
        return asdict(Options(**given))
    except InputError as exc:
        key = str(exc).split(" = ")[0]
        table = next((t for t, keys in TABLE_KEYS.items() if key in keys), "run")
        raise InputError(f"{path}: [{table}] {exc}") from None


def scene_file_from(tables: dict, path="scene file") -> SceneFile:
    """A :class:`SceneFile` from checked ``{table: {key: value}}`` (values range-checked)."""
    materials, run = tables.get("materials", {}), tables.get("run", {})
    where = f"{path}: [run]"
    cushion = _checked(f"{path}: [materials]",
                       lambda: Cushion.parse(materials.get("cushion", "saf6060")).value)
    given = {**materials, **tables.get("contact", {}), **run}
    options = _options(path, {k: v for k, v in given.items() if k in OPTION_KEYS})
    moved = {"moduli": options["moduli"],
             "settle_time_s": _checked(where, lambda: check_range(
                 "settle_time_s", run.get("settle_time_s", PaperScene.settle_time_s), 0.0,
                 low_open=True))}
    scene = _checked(f"{path}: [scene]", lambda: PaperScene(**tables.get("scene", {}), **moved))
    quick = run.get("quick", False)
    frequency = _checked(where, lambda: check_range("frequency_hz", run.get("frequency_hz", 20.0),
                                                    0.0, low_open=True))
    cycles = _checked(where, lambda: check_integer(
        "cycles", run.get("cycles", QUICK_CYCLES if quick else scene.n_cycles), 0))
    mesh = run.get("mesh_size_m")
    if mesh is not None:
        mesh = _checked(where, lambda: check_mesh_size(scene, mesh, "mesh_size_m"))
    sampling = _checked(f"{path}: [outputs]", lambda: Sampling(
        **(asdict(Sampling.for_mode(quick)) | tables.get("outputs", {}))))
    return SceneFile(scene, {"cushion": cushion, "frequency_hz": frequency, "cycles": cycles,
                             "mesh_size": mesh, **options, "quick": quick}, sampling)


def read_scene_tables(path: str | Path) -> dict:
    """The scene file at ``path`` as ``{table: {key: value}}``, names and types checked (values
    not yet range-checked: :func:`scene_file_from` does that, after any overrides)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"scene file {str(path)!r} is not there") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"scene file {str(path)!r} cannot be read ({exc})") from None
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: not valid TOML: {exc}") from None
    return _tables(path, document)


def load_scene_file(path: str | Path) -> SceneFile:
    """Read and check the scene file at ``path`` (see the module docstring).

    Raises
    ------
    InputError
        One line naming the file and what is wrong (table, key, value, line and column).
    """
    return scene_file_from(read_scene_tables(path), path)


#: Defaults of the run dict.
RUN_DEFAULTS = {"cushion": "saf6060", "frequency_hz": 20.0, "cycles": 2, "mesh_size": None,
                **asdict(Options()), "quick": False}


def scene_file_text(scene: PaperScene, run: dict, sampling: Sampling, header: str = "") -> str:
    """A complete, commented scene file of ``scene``, the run_case keywords ``run`` (keys of
    :attr:`SceneFile.run`; missing ones take their defaults) and ``sampling``.

    ``load_scene_file`` of the text gives the same scene, run and sampling back. ``header``
    (lines of text) is written as comments at the top.
    """
    unknown = set(run) - set(RUN_DEFAULTS)
    if unknown:
        raise InputError(f"run key {sorted(unknown)[0]!r} is not allowed in a scene file: "
                         f"allowed keys are {', '.join(RUN_DEFAULTS)}")
    cycles = QUICK_CYCLES if run.get("quick", RUN_DEFAULTS["quick"]) else scene.n_cycles
    run = RUN_DEFAULTS | {"moduli": scene.moduli, "cycles": cycles} | run   # as a read fills them
    if run["moduli"] != scene.moduli:
        raise InputError(f"moduli = {run['moduli']!r} is not allowed: the scene says "
                         f"moduli = {scene.moduli!r} (one convention per run)")
    lines = [f"# {line}" for line in header.splitlines()]
    lines += ["# seatfem scene file: run it with  seatfem run FILE --out DIR", ""]

    def table(name, comment, items):
        lines.append(f"[{name}]  # {comment}")
        for key, value, note in items:
            text = f"{key} = {toml_value(value)}" if value is not None else f"# {key} ="
            lines.append(f"{text}  # {note}" if note else text)
        lines.append("")

    lines.append("[scene]  # the paper's scene: SI units, the unit in each name")
    for comment, keys in SCENE_GROUPS:
        lines += [f"# {line}" for line in comment.split("\n")]
        lines += [f"{key} = {toml_value(getattr(scene, key))}" for key in keys]
    lines.append("")
    table("materials", "cushion and muscle", [
        ("cushion", run["cushion"], "saf6060 | elastic15000 | elastic20000"),
        ("prony", run["prony"], "Prony series of cushion and muscle"),
        ("moduli", run["moduli"], "long-term | instantaneous: constants with a Prony series")])
    table("contact", "cushion top (slave) on the body skin (master)", [
        ("penalty_scale", run["penalty_scale"], "penalty = scale * M / h, M the P-wave modulus")])
    table("run", "settle, then cycles of base motion", [
        ("frequency_hz", run["frequency_hz"], ""), ("cycles", run["cycles"], "0: settle only"),
        ("settle_time_s", scene.settle_time_s, "end of the settle, start of the drive"),
        ("mesh_size_m", run["mesh_size"], f"far-field size; unset: the chooser's (auto), "
                                          f"{QUICK_MESH_SIZE} (quick), else {scene.mesh_size_m}"),
        ("element", run["element"], "quad (Quad4R) | tri (Tri3)"),
        ("integrator", run["integrator"], "explicit | implicit | auto"),
        ("increments_per_cycle", run["increments_per_cycle"],
         "implicit: HHT increments per period; unset: one per output"),
        ("accuracy_target", run["accuracy_target"], "auto: relative error on the B pressure"),
        ("mass_scaling", run["mass_scaling"],
         "explicit: element steps at least this times the smallest; unset: auto's, else 1"),
        ("precision", run["precision"],
         "explicit: float64 | float32, the force path of the cycles (the settle: float64)"),
        ("quick", run["quick"], "coarse defaults for tests")])
    table("outputs", "per cycle: history rows, field frames, checkpoint chunks", [
        (key, value, "") for key, value in asdict(sampling).items()])
    return "\n".join(lines)
