"""Material-point plots: the study's cushions against the muscle.

* :func:`plot_compression` — confined and uniaxial compression curves (kPa vs nominal strain);
* :func:`plot_relaxation` — Prony relaxation functions and the complex modulus over the
  study's frequencies;
* :func:`plot_drucker_ranges` — Drucker-stable nominal strain ranges per mode;
* :func:`material_figures` — all three.

Each function takes an output directory, writes one PNG (``material_*.png``) and returns its path.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seatfem.materials import (SaintVenantKirchhoff, elastic15000, elastic20000, muscle,  # noqa: E402
                               saf6060)
from seatfem.materials.modes import mode_stretches, nominal_stress  # noqa: E402
from seatfem.materials.stability import stable_ranges  # noqa: E402

#: (label, preset, colour) of the study's materials
STUDY_MATERIALS = (("SAF 6060 foam", saf6060, "tab:green"), ("Elastic 15000", elastic15000, "tab:orange"),
                   ("Elastic 20000", elastic20000, "tab:red"), ("Muscle", muscle, "tab:blue"))


def _output(out_dir, name: str) -> Path:
    path = Path(out_dir)
    path.mkdir(parents=True, exist_ok=True)
    return path / name


def _compressive_stress_kpa(material, mode: str, strain: np.ndarray) -> np.ndarray:
    """Nominal compressive stress (kPa, positive) at compressive nominal strains ``strain`` (> 0)."""
    if mode == "confined":
        lam = mode_stretches(material, "confined", -strain)
        return -material.base.principal_kirchhoff(lam)[:, 0] / lam[:, 0] / 1e3
    return -nominal_stress(material, "uniaxial", -strain) / 1e3


def plot_compression(out_dir) -> Path:
    """Confined (lateral strain zero) and uniaxial (lateral stress zero) compression, long-term."""
    strain = np.linspace(0.005, 0.8, 160)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, mode, title in zip(axes, ("confined", "uniaxial"),
                               ("Confined compression (cushion under a wide load)",
                                "Uniaxial compression (free lateral faces)")):
        for label, preset, colour in STUDY_MATERIALS:
            material = preset()
            stress = _compressive_stress_kpa(material, mode, strain)
            ax.semilogy(strain * 100, stress, color=colour, label=label)
            if label == "Muscle":
                limit = -next(r for r in stable_ranges(material) if r.mode == "uniaxial").lower
                if mode == "uniaxial" and limit < strain[-1]:
                    ax.axvline(limit * 100, color=colour, ls=":", lw=1)
                    ax.text(limit * 100 - 1, 3e3, "muscle Drucker limit", color=colour, fontsize=8,
                            ha="right")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("nominal compressive strain (%)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("nominal compressive stress (kPa)")
    axes[0].legend(loc="upper left", fontsize=9)
    fig.suptitle("Long-term (relaxed) response; the instantaneous one is 1/(1 − Σg) = 2× stiffer", fontsize=10)
    fig.tight_layout()
    path = _output(out_dir, "material_compression.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_relaxation(out_dir) -> Path:
    """g_R(t) and ``G*(ω)/G0`` (magnitude and loss angle) over 0.1–50 Hz."""
    t = np.geomspace(1e-4, 10.0, 300)
    f = np.geomspace(0.1, 50.0, 300)
    cushion, tissue = saf6060(), muscle()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    axes[0].semilogx(t, cushion.relaxation(t), color="tab:green", label="cushions (SAF 6060, Elastic)")
    axes[0].semilogx(t, tissue.relaxation(t), color="tab:blue", label="muscle")
    axes[0].set_xlabel("time after a step strain (s)")
    axes[0].set_ylabel("relaxation function g_R(t)")
    axes[0].set_ylim(0.0, 1.05)
    axes[0].set_title("Prony relaxation functions", fontsize=10)
    axes[0].legend(fontsize=9)
    for material, colour, name in ((cushion, "tab:green", "cushions"), (tissue, "tab:blue", "muscle")):
        ratio = material.complex_modulus_ratio(2 * np.pi * f)
        axes[1].semilogx(f, np.abs(ratio), color=colour, label=f"|G*|/G0, {name}")
        axes[1].semilogx(f, np.angle(ratio) / (np.pi / 2), color=colour, ls="--",
                         label=f"loss angle / 90°, {name}")
    for frequency in (0.1, 1, 10, 20, 50):
        axes[1].axvline(frequency, color="grey", lw=0.6, alpha=0.5)
    axes[1].set_xlabel("frequency (Hz); grey lines: the study's frequencies")
    axes[1].set_ylim(0.0, 1.05)
    axes[1].set_title("Complex modulus 1 − Σ g_i/(1 + iωτ_i)", fontsize=10)
    axes[1].legend(fontsize=8, loc="center right")
    fig.tight_layout()
    path = _output(out_dir, "material_relaxation.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_drucker_ranges(out_dir) -> Path:
    """Horizontal bars: Drucker-stable nominal strain per material and mode (−0.9 … +9)."""
    rows = [(label, preset()) for label, preset, _ in STUDY_MATERIALS]
    rows.append(("Saint Venant–Kirchhoff\n(teaching, E = 20 kPa)", SaintVenantKirchhoff(20e3, 0.3, 60.0)))
    colours = {"uniaxial": "tab:blue", "equibiaxial": "tab:orange", "planar": "tab:green"}
    fig, ax = plt.subplots(figsize=(10, 5.5))
    labels = []
    for i, (label, material) in enumerate(rows):
        for j, r in enumerate(stable_ranges(material)):
            y = i * 4 + j
            ax.plot([r.lower, r.upper], [y, y], color=colours[r.mode], lw=6, solid_capstyle="butt",
                    label=r.mode if i == 0 else None)
            for value, found in ((r.lower, r.lower_found), (r.upper, r.upper_found)):
                if found:
                    ax.text(value, y + 0.45, f"{value:+.2f}", ha="center", fontsize=7)
        labels.append((i * 4 + 1, label))
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlim(-1.0, 10.0)
    ticks = [-0.9, -0.5, 0.0, 0.5, 1.0, 2.0, 5.0, 9.0]
    ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
    ax.set_yticks([y for y, _ in labels], [label for _, label in labels], fontsize=9)
    ax.invert_yaxis()
    ax.axvline(0.0, color="black", lw=0.8)
    ax.set_xlabel("nominal strain (compression < 0 < tension), examined −0.9 … +9")
    ax.set_title("Drucker-stable ranges of the hyperelastic laws (bars end where the material becomes "
                 "unstable);\nwith k = g the Prony series scales the whole stress, so instantaneous and "
                 "long-term ranges coincide", fontsize=10)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=9)
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    path = _output(out_dir, "material_drucker.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def material_figures(out_dir) -> list[Path]:
    """Write every material figure into ``out_dir``; return their paths."""
    return [plot_compression(out_dir), plot_relaxation(out_dir), plot_drucker_ranges(out_dir)]
