"""``seatfem figures``: regenerate every figure of ``figures/`` and its index ``figures/README.md``.

Each entry of :data:`FIGURES` is a :class:`FigureGroup`: the files one plain function
``make(out_dir, quick) -> list[Path]`` writes, each with one line on what it shows. Renders that
need OpenGL are skipped with one clear message where the machine has none; the other figures
are still written.

The study figures (paper Figs. 4–7, the energy account, the settled pressure profile) are drawn
from a study run with :func:`~seatfem.study.sweep.run_study` into :func:`study_directory`,
which is kept between calls: a rerun skips the finished cases and only draws again.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable


@dataclass(frozen=True)
class FigureGroup:
    """Figures made together: ``(file name, what it shows)`` pairs and the function that makes them."""

    entries: tuple[tuple[str, str], ...]
    make: Callable[[Path, bool], list]

    @property
    def files(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.entries)


def _model_geometry(out: Path, quick: bool) -> list:
    from seatfem.viz.model_figures import model_geometry_figure

    return [model_geometry_figure(out / "model_geometry.png")]


def _model_mesh(out: Path, quick: bool) -> list:
    from seatfem.viz.model_figures import model_mesh_figure

    return [model_mesh_figure(out / "model_mesh.png")]


def _materials(out: Path, quick: bool) -> list:
    from seatfem.viz.material_plots import material_figures

    return material_figures(out)


def _settled(out: Path, quick: bool) -> list:
    from seatfem.viz.settled_figures import settled_field_figures

    return settled_field_figures(out, quick)


def _cycle(out: Path, quick: bool) -> list:
    from seatfem.viz.cycle import cycle_animation

    return [cycle_animation(out, quick)]


#: Frequencies of the small study ``seatfem figures --quick`` runs (2 cycles each, coarse mesh).
QUICK_STUDY_FREQUENCIES_HZ = (1.0, 20.0)


def study_directory(quick: bool) -> Path:
    """Where ``seatfem figures`` keeps its study runs (kept between calls, so finished cases
    are skipped): the study's ``FIGURES_STUDY_DIR``, with ``_quick`` appended for the quick
    study."""
    from seatfem.study.sweep import FIGURES_STUDY_DIR

    return Path(f"{FIGURES_STUDY_DIR}_quick") if quick else Path(FIGURES_STUDY_DIR)


def draw_study(study_dir: Path, out: Path, frequencies=None) -> list:
    """Every study and run figure from the study directory ``study_dir``, and ``claims.md``
    copied next to them; returns the written paths (in :data:`STUDY_ENTRIES` order).
    ``frequencies`` (Hz) are the panels and points of Figs. 6 and 7 (default: the study's six
    and any other it ran)."""
    import shutil

    from seatfem.study.cushions import Cushion
    from seatfem.viz.run_figures import run_energies, settled_pressure_profile
    from seatfem.viz.study_fields import mises_fields
    from seatfem.viz.study_figures import (max_pressure_bars, max_pressure_vs_frequency,
                                           pressure_b_time)
    from seatfem.viz.study_runs import load_study

    study = load_study(study_dir)
    paths = [max_pressure_bars(study, out / "study_max_pressure_20hz.png").path,
             mises_fields(study, out / "study_mises_20hz.png").path,
             max_pressure_vs_frequency(study, out / "study_pressure_vs_frequency.png",
                                       frequencies).path,
             pressure_b_time(study, out / "study_pressure_B_time.png", frequencies).path]
    saf = study.get(Cushion.SAF6060, 20.0)
    if saf is not None:
        paths.append(run_energies(saf.directory, out / "run_energies_saf6060_20hz.png").path)
    else:
        print("seatfem: skipped run_energies_saf6060_20hz.png: no finished SAF 6060 20 Hz case",
              file=sys.stderr)
    settled = [c for c in (study.get(k, 20.0) for k in Cushion) if c is not None]
    paths.append(settled_pressure_profile(settled, out / "settled_pressure_profile.png",
                                          missing=study.missing(tuple(Cushion), [20.0])).path)
    paths.append(Path(shutil.copyfile(study_dir / "claims.md", out / "claims.md")))
    return paths


def _study(out: Path, quick: bool) -> list:
    from seatfem.study.sweep import (FIGURES_ACCURACY_TARGET, FIGURES_STUDY_FREQUENCIES_HZ,
                                     run_study, study_cases)

    frequencies = QUICK_STUDY_FREQUENCIES_HZ if quick else FIGURES_STUDY_FREQUENCIES_HZ
    run_study(study_directory(quick), study_cases(frequencies=frequencies), quick=quick,
              workers=2, accuracy_target=FIGURES_ACCURACY_TARGET)
    return draw_study(study_directory(quick), out, frequencies)


STUDY_ENTRIES = (
    ("study_max_pressure_20hz.png", "paper Fig. 4: largest contact pressure at A, B, C during the "
     "20 Hz vibration, three cushions as grouped bars, settled levels as ticks (matplotlib; "
     "fidelity in the caption)"),
    ("study_mises_20hz.png", "paper Fig. 5: von Mises stress of the three cushions at 20 Hz, at the "
     "peak of the pressure at B in the last cycle, whole scene and IT zoom on one kPa scale "
     "(99th percentile, cells above in pink)"),
    ("study_pressure_vs_frequency.png", "paper Fig. 6: largest pressure at B, largest over A/B/C "
     "and the amplitude at B against frequency (log axis), three cushions; missing cases are gaps "
     "named in the caption"),
    ("study_pressure_B_time.png", "paper Fig. 7: pressure at B against time over the last 3 cycles, "
     "one panel per frequency, three cushions, settled levels dashed"),
    ("run_energies_saf6060_20hz.png", "energy account (kinetic, internal work, external and base "
     "work), balance error and the time step (log axis) against time, SAF 6060 at 20 Hz"),
    ("settled_pressure_profile.png", "contact pressure along the cushion top at the settled state, "
     "three cushions on one axes, sensor windows A/B/C and the sensor readings marked"),
    ("claims.md", "the paper's five claims checked against the study (copied from the study "
     "directory's claims.md)"),
)

def _speed_accuracy(out: Path, quick: bool) -> list:
    from seatfem.viz.speed_accuracy_plots import speed_accuracy_figures

    return speed_accuracy_figures(out, quick)


_SWEEP = "measured by `python bench/speed_accuracy_reference.py --set all --cushion all && python bench/speed_accuracy.py` (bench/results/)"
SPEED_ACCURACY_ENTRIES = (
    ("speed_accuracy_settle.png", f"error of the settled pressure at B against CPU time, log-log, with "
     f"the Pareto front and the reference's uncertainty, one panel for each cushion; {_SWEEP}"),
    ("speed_accuracy_1hz.png", f"error of the B amplitude against CPU time at 1 Hz with the front and "
     f"what --integrator auto picks, one panel for each cushion; {_SWEEP}"),
    ("speed_accuracy_10hz.png", f"the same at 10 Hz, for each cushion; {_SWEEP}"),
    ("speed_accuracy_20hz.png", f"the same at 20 Hz, for each cushion; {_SWEEP}"),
    ("speed_accuracy_50hz.png", f"the same at 50 Hz, for each cushion; {_SWEEP}"),
    ("run_cost.png", f"CPU time per cycle (explicit, HHT) and of the settle against mesh size, with "
     f"fitted exponents, for each cushion; {_SWEEP}"),
    ("explicit_cost.png", "explicit increment cost per element-cycle against element count, 1k-100k; "
     "the median and range of repeated runs of `taskset -c 1 python bench/explicit_throughput.py "
     "--repeats 5` (bench/results/)"),
)

_CUSHIONS = (("saf6060", "SAF 6060"), ("elastic15000", "Elastic 15000"), ("elastic20000", "Elastic 20000"))

FIGURES = (
    FigureGroup((("model_geometry.png", "the seat scene: outline, rigid bones, point masses, boundary "
                  "conditions, gap, sensors A/B/C and dimensions (matplotlib)"),), _model_geometry),
    FigureGroup((("model_mesh.png", "the default gmsh mesh of the scene, parts coloured, bones and "
                  "reference points drawn, counts and sizes (pyvista, off-screen)"),), _model_mesh),
    FigureGroup((("material_compression.png", "SAF 6060, Elastic 15000/20000 and muscle at a material "
                  "point: stress (kPa) against strain in uniaxial and confined compression"),
                 ("material_relaxation.png", "Prony relaxation functions g_R(t) of the cushions and "
                  "the muscle"),
                 ("material_drucker.png", "Drucker-stable nominal-strain ranges of each material in "
                  "uniaxial, equibiaxial and planar modes")), _materials),
    FigureGroup(tuple((f"settled_mises_{key}.png", f"von Mises stress at the settled state on the {label} "
                       "cushion, whole scene and IT zoom; the three cushions share one kPa scale ending "
                       "at the 99th percentile (cells above it in pink)") for key, label in _CUSHIONS)
                + tuple((f"settled_pressure_{key}.png", f"contact pressure along the cushion top at the "
                         f"settled state on the {label} cushion, sensors A/B/C marked, one scale for the "
                         "three cushions") for key, label in _CUSHIONS), _settled),
    FigureGroup((("vibration_saf6060_20hz.gif", "one 20 Hz vibration cycle from the settled state on "
                  "SAF 6060: von Mises beside the A/B/C pressures with a moving time cursor"),), _cycle),
    FigureGroup(STUDY_ENTRIES, _study),
    FigureGroup(SPEED_ACCURACY_ENTRIES, _speed_accuracy),
)


def write_index(out: Path, quick: bool) -> Path:
    """Write ``out/README.md``: one line per figure, with the command and fidelity that made it."""
    from seatfem.study.sweep import FIGURES_ACCURACY_TARGET, FIGURES_STUDY_FREQUENCIES_HZ

    command = "seatfem figures" + (" --quick" if quick else "")
    if quick:
        hz = " and ".join(f"{f:g}" for f in QUICK_STUDY_FREQUENCIES_HZ)
        fidelity = f"quick fidelity (coarse mesh; the study: three cushions at {hz} Hz, 2 cycles)"
    else:
        hz = ", ".join(f"{f:g}" for f in FIGURES_STUDY_FREQUENCIES_HZ)
        fidelity = (f"default fidelity (default mesh; the study: three cushions at {hz} Hz, 50 "
                    f"cycles a case, `--integrator auto` at a {FIGURES_ACCURACY_TARGET:.0%} "
                    "accuracy target on the pressure at B; each case's fidelity is in its "
                    "summary and in the figure captions)")
    lines = ["# Figures", "", f"Made by `{command}` at {fidelity}. One line per figure.", ""]
    for group in FIGURES:
        lines.extend(f"- `{name}` — {shows}." for name, shows in group.entries)
    path = out / "README.md"
    path.write_text("\n".join(lines) + "\n")
    return path


def make_all(out: Path, quick: bool = False) -> list[Path]:
    """Make every figure in ``out``; return the written paths.

    A render that cannot run on this machine (no OpenGL) is reported on stderr and skipped.
    """
    from seatfem.viz.offscreen import RenderUnavailable

    out = Path(out)
    written = []
    for group in FIGURES:
        try:
            written.extend(Path(p) for p in group.make(out, quick))
        except RenderUnavailable as exc:
            print(f"seatfem: skipped {', '.join(group.files)}: {exc}", file=sys.stderr)
    written.append(write_index(out, quick))
    return written
