"""``seatfem figures``: regenerate every figure of ``figures/`` and its index ``figures/README.md``.

Each entry of :data:`FIGURES` is a plain function ``make(out_dir, quick) -> Path``
together with one line on what it shows. Renders that need OpenGL are skipped with one clear
message where the machine has none; the other figures are still written.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable


@dataclass(frozen=True)
class Figure:
    """One figure: the file it writes, what it shows, and the function that makes it."""

    file: str
    shows: str
    make: Callable[[Path, bool], Path]


def _model_geometry(out: Path, quick: bool) -> Path:
    from seatfem.viz.model_figures import model_geometry_figure

    return model_geometry_figure(out / "model_geometry.png")


def _model_mesh(out: Path, quick: bool) -> Path:
    from seatfem.viz.model_figures import model_mesh_figure

    return model_mesh_figure(out / "model_mesh.png")


def _compression(out: Path, quick: bool) -> Path:
    from seatfem.viz.material_plots import plot_compression

    return plot_compression(out)


def _relaxation(out: Path, quick: bool) -> Path:
    from seatfem.viz.material_plots import plot_relaxation

    return plot_relaxation(out)


def _drucker(out: Path, quick: bool) -> Path:
    from seatfem.viz.material_plots import plot_drucker_ranges

    return plot_drucker_ranges(out)


FIGURES = (
    Figure("model_geometry.png", "the seat scene: outline, rigid bones, point masses, boundary "
           "conditions, gap, sensors A/B/C and dimensions (matplotlib)", _model_geometry),
    Figure("model_mesh.png", "the default gmsh mesh of the scene, parts coloured, bones and "
           "reference points drawn, counts and sizes (pyvista, off-screen)", _model_mesh),
    Figure("material_compression.png", "SAF 6060, Elastic 15000/20000 and muscle at a material "
           "point: stress (kPa) against strain in uniaxial and confined compression", _compression),
    Figure("material_relaxation.png", "Prony relaxation functions g_R(t) of the cushions and the "
           "muscle", _relaxation),
    Figure("material_drucker.png", "Drucker-stable nominal-strain ranges of each material in "
           "uniaxial, equibiaxial and planar modes", _drucker),
)


def write_index(out: Path, quick: bool) -> Path:
    """Write ``out/README.md``: one line per figure, with the command and fidelity that made it."""
    command = "seatfem figures" + (" --quick" if quick else "")
    fidelity = "quick" if quick else "default"
    lines = ["# Figures", "", f"Made by `{command}` ({fidelity} fidelity). One line per figure.", ""]
    for figure in FIGURES:
        lines.append(f"- `{figure.file}` — {figure.shows}.")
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
    for figure in FIGURES:
        try:
            written.append(Path(figure.make(out, quick)))
        except RenderUnavailable as exc:
            print(f"seatfem: skipped {figure.file}: {exc}", file=sys.stderr)
    written.append(write_index(out, quick))
    return written
