"""Figures of single runs (energies and step size, settled pressure profile) and the
``seatfem figures`` study group, on the tiny study of ``test_study_figures``."""

from __future__ import annotations

import numpy as np
import pytest

from seatfem import figures
from seatfem.errors import InputError
from seatfem.scene import PaperScene
from seatfem.study.cushions import Cushion
from seatfem.viz.run_figures import chunk_ends, run_energies, settled_pressure_profile
from seatfem.viz.study_runs import load_study
from test_study_figures import assert_picture, build_tiny_study


@pytest.fixture(scope="session")
def tiny_study(tmp_path_factory):
    return load_study(build_tiny_study(tmp_path_factory))


def test_chunk_ends_marks_quarter_periods():
    t = np.array([0.0, 0.0125, 0.02, 0.025, 0.05 - 1e-15, 0.051])
    inputs = {"frequency_hz": 20.0, "chunks_per_cycle": 4}
    assert chunk_ends(t, inputs).tolist() == [False, True, False, True, True, False]


def test_run_energies(tiny_study, tmp_path):
    case = tiny_study.get(Cushion.SAF6060, 20.0)
    result = run_energies(case.directory, tmp_path / "energies.png", size_px=(1000, 700))
    assert_picture(result.path, (1000, 700))
    summary = case.summary
    assert result.data["error_fraction"] == summary["energy"]["error_fraction"]
    assert np.max(np.abs(result.data["energy_error_J"])) == pytest.approx(
        summary["energy"]["max_abs_error_J"])
    inputs = summary["inputs"]
    assert result.data["chunk_end"].sum() == inputs["cycles"] * inputs["chunks_per_cycle"]
    steps = result.data["time_step_s"][1:][~result.data["chunk_end"][1:]]
    sizes = summary["step_sizes"]["vibration"]
    assert steps.min() >= sizes["min_s"] * (1 - 1e-12)
    assert steps.max() <= sizes["max_s"] * (1 + 1e-12)


def test_run_energies_needs_a_summary(tmp_path):
    with pytest.raises(InputError, match="summary.json"):
        run_energies(tmp_path, tmp_path / "x.png")


def test_settled_profile_reads_what_the_sensors_read(tiny_study, tmp_path):
    """The largest nodal pressure in each sensor window of the settled frame is the settled
    sensor reading of the summary (same nodes, same positions)."""
    cases = [tiny_study.get(c, 20.0) for c in Cushion]
    result = settled_pressure_profile(cases, tmp_path / "profile.png", size_px=(1000, 500))
    assert_picture(result.path, (1000, 500))
    scene = PaperScene(**cases[0].summary["scene"])
    for case in cases:
        x, p = result.data[case.cushion.value]
        assert np.all(np.diff(x) >= 0.0) and np.all(p >= 0.0)
        for sensor in scene.sensor_x:
            settled = case.summary["settled"][f"pressure_{sensor}_Pa"]
            drawn = result.data.get((case.cushion.value, sensor), (None, 0.0))[1]
            assert drawn == pytest.approx(1e-3 * settled, rel=1e-9, abs=1e-12)


def test_settled_profile_without_cases(tmp_path):
    result = settled_pressure_profile([], tmp_path / "empty.png", missing=["saf6060_20hz (failed)"],
                                      size_px=(800, 400))
    assert_picture(result.path, (800, 400))
    assert result.missing == ["saf6060_20hz (failed)"]


def test_draw_study_writes_every_entry(tiny_study, tmp_path):
    paths = figures.draw_study(tiny_study.directory, tmp_path)
    names = [p.name for p in paths]
    assert names == [name for name, _ in figures.STUDY_ENTRIES]
    assert (tmp_path / "claims.md").read_text() == (tiny_study.directory / "claims.md").read_text()
    index = figures.write_index(tmp_path, quick=True).read_text()
    assert all(f"`{name}`" in index for name in names)
