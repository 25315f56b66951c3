"""``seatfem figures``: regenerate every figure of ``figures/`` and its index ``figures/README.md``.

Each entry of :data:`FIGURES` is a :class:`FigureGroup`: the files one plain function
``make(out_dir, quick) -> list[Path]`` writes, each with one line on what it shows. Renders that
need OpenGL are skipped with one clear message where the machine has none; the other figures
are still written.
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
)


def write_index(out: Path, quick: bool) -> Path:
    """Write ``out/README.md``: one line per figure, with the command and fidelity that made it."""
    command = "seatfem figures" + (" --quick" if quick else "")
    fidelity = "quick (coarse mesh)" if quick else "default"
    lines = ["# Figures", "", f"Made by `{command}` ({fidelity} fidelity). One line per figure.", ""]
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
