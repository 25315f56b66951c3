"""The study figures (paper Figs. 4–7) on a tiny study directory laid out like ``run_study``'s.

The directory holds quick runs (mesh 0.03 m, one cycle) of the three cushions at 20 Hz and of
SAF 6060 at 1 Hz; ``study.json`` also lists Elastic 15000 at 1 Hz as failed, so every figure
meets a missing case.
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

from seatfem.errors import InputError
from seatfem.study import run_case
from seatfem.study.cushions import Cushion
from seatfem.viz.fields import ABOVE_COLOUR
from seatfem.viz.study_fields import mises_fields
from seatfem.viz.study_figures import max_pressure_bars, max_pressure_vs_frequency, pressure_b_time
from seatfem.viz.study_runs import load_study, missing_text

#: (cushion, frequency Hz, integrator) of the cases the fixture runs.
TINY_CASES = (("saf6060", 20.0, "explicit"), ("elastic15000", 20.0, "explicit"),
              ("elastic20000", 20.0, "explicit"), ("saf6060", 1.0, "implicit"))
FAILED = ("elastic15000", 1.0)
_BUILT: dict[str, Path] = {}


def build_tiny_study(tmp_path_factory) -> Path:
    """Run the tiny study once per session (≈ 15–25 s) and return its directory."""
    if "dir" in _BUILT:
        return _BUILT["dir"]
    out = tmp_path_factory.mktemp("tiny_study")
    cases = []
    for cushion, frequency, integrator in TINY_CASES:
        name = f"{cushion}_{frequency:g}hz"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run_case(cushion=cushion, frequency_hz=frequency, cycles=1, quick=True,
                     mesh_size=0.03, integrator=integrator, out_dir=out / name, progress=False)
        cases.append({"name": name, "cushion": cushion, "frequency_hz": frequency,
                      "status": "finished", "error": None, "dir": name, "wall_s": 0.0})
    name = f"{FAILED[0]}_{FAILED[1]:g}hz"
    cases.append({"name": name, "cushion": FAILED[0], "frequency_hz": FAILED[1],
                  "status": "failed", "error": "listed as failed by the test", "dir": name,
                  "wall_s": 0.0})
    (out / "study.json").write_text(json.dumps({"inputs": {"quick": True}, "cases": cases,
                                                "claims": []}))
    (out / "claims.md").write_text("| # | claim | holds |\n|---|---|---|\n")
    _BUILT["dir"] = out
    return out


@pytest.fixture(scope="session")
def tiny_study(tmp_path_factory):
    return load_study(build_tiny_study(tmp_path_factory))


def read_png(path) -> np.ndarray:
    """(height, width, 3) floats in [0, 1]."""
    return matplotlib.image.imread(path)[..., :3]


def assert_picture(path, size_px) -> np.ndarray:
    """The PNG has ``size_px`` (width, height) and is not blank (≥ 2 % non-white pixels)."""
    image = read_png(path)
    assert image.shape[:2] == (size_px[1], size_px[0])
    assert np.mean(np.any(image < 0.95, axis=-1)) > 0.02
    return image


def summary(study, cushion, frequency):
    return study.get(Cushion(cushion), frequency).summary


def test_load_study_needs_study_json(tmp_path):
    with pytest.raises(InputError, match="study.json"):
        load_study(tmp_path)


def test_load_study_reads_statuses(tiny_study):
    assert tiny_study.get(Cushion.ELASTIC15000, 1.0) is None
    assert tiny_study.get(Cushion.SAF6060, 1.0) is not None
    assert tiny_study.frequencies == (1.0, 20.0)
    assert tiny_study.missing(tuple(Cushion), [1.0]) == ["elastic15000_1hz (failed)",
                                                         "elastic20000_1hz (not in the study)"]


def test_missing_text_groups_by_reason_and_frequency():
    text = missing_text(["saf6060_10hz (failed)", "saf6060_50hz (not in the study)",
                         "elastic15000_50hz (not in the study)",
                         "elastic20000_50hz (not in the study)"])
    assert text == (" Gaps — failed: 10 Hz (saf6060). not in the study: 50 Hz (all cushions).")
    assert missing_text([]) == ""


def test_fig4_bars_are_the_summary_maxima(tiny_study, tmp_path):
    result = max_pressure_bars(tiny_study, tmp_path / "fig4.png", size_px=(900, 500))
    assert_picture(result.path, (900, 500))
    for cushion in Cushion:
        peaks = summary(tiny_study, cushion.value, 20.0)["peaks"]["vibration"]
        expected = [1e-3 * peaks[f"pressure_{s}_Pa"]["max"] for s in "ABC"]
        np.testing.assert_allclose(result.data["bar_heights_kPa"][cushion.value], expected,
                                   rtol=1e-12)
    assert result.missing == []


def test_fig4_draws_a_failed_case_as_a_gap(tiny_study, tmp_path):
    index = json.loads((tiny_study.directory / "study.json").read_text())
    for case in index["cases"]:
        case["dir"] = str(tiny_study.directory / case["dir"])
        if case["name"] == "saf6060_20hz":
            case["status"] = "failed"
    (tmp_path / "study.json").write_text(json.dumps(index))
    study = load_study(tmp_path)
    result = max_pressure_bars(study, tmp_path / "fig4.png", size_px=(900, 500))
    assert_picture(result.path, (900, 500))
    assert result.missing == ["saf6060_20hz (failed)"]
    assert np.all(np.isnan(result.data["max_kPa"]["saf6060"]))
    assert "saf6060" not in result.data["bar_heights_kPa"]
    fields = mises_fields(study, tmp_path / "fig5.png", size_px=(1200, 750))
    assert_picture(fields.path, (1200, 750))
    assert "saf6060" not in fields.data and "elastic20000" in fields.data


def test_fig6_values_and_gaps(tiny_study, tmp_path):
    result = max_pressure_vs_frequency(tiny_study, tmp_path / "fig6.png", frequencies=(1, 10, 20),
                                       size_px=(1200, 480))
    assert_picture(result.path, (1200, 480))
    saf = result.data["B_max_kPa"]["saf6060"]
    assert math.isnan(saf[1])                                   # 10 Hz: not in the study
    assert saf[0] == pytest.approx(
        1e-3 * summary(tiny_study, "saf6060", 1.0)["peaks"]["vibration"]["pressure_B_Pa"]["max"])
    assert math.isnan(result.data["ABC_max_kPa"]["elastic15000"][0])   # 1 Hz failed
    e20 = summary(tiny_study, "elastic20000", 20.0)
    assert result.data["B_amplitude_kPa"]["elastic20000"][2] == pytest.approx(
        1e-3 * e20["pressure_B"]["amplitude_Pa"])
    assert "elastic15000_1hz (failed)" in result.missing
    assert "saf6060_10hz (not in the study)" in result.missing


def test_fig7_shows_the_last_cycles_of_each_frequency(tiny_study, tmp_path):
    result = pressure_b_time(tiny_study, tmp_path / "fig7.png", frequencies=(1, 20, 50),
                             size_px=(1200, 500))
    assert_picture(result.path, (1200, 500))
    assert set(result.data) == {("saf6060", 1.0), ("saf6060", 20.0), ("elastic15000", 20.0),
                                ("elastic20000", 20.0)}
    t, p = result.data[("saf6060", 20.0)]
    assert t.min() > 0.0 and t.max() == pytest.approx(1.0 / 20.0)
    peaks = summary(tiny_study, "saf6060", 20.0)["peaks"]["vibration"]["pressure_B_Pa"]
    assert p.max() == pytest.approx(1e-3 * peaks["max"])
    assert any("50hz" in name for name in result.missing)


def test_fig5_hottest_pixels_lie_at_the_it(tiny_study, tmp_path):
    """The cells above the shared range (pink) in each IT panel lie at the IT: the median pink
    pixel within 8 mm of the IT surface, every one within 25 mm."""
    result = mises_fields(tiny_study, tmp_path / "fig5.png", size_px=(1500, 900))
    image = assert_picture(result.path, (1500, 900))
    pink = np.array(matplotlib.colors.to_rgb(ABOVE_COLOUR))
    found = 0
    for cushion in Cushion:
        panel = result.data[cushion.value]
        left, top, right, bottom = (int(round(v)) for v in panel["zoom_box_px"])
        box = image[top + 2: bottom - 2, left + 2: right - 2]
        rows, cols = np.nonzero(np.all(np.abs(box - pink) < 0.04, axis=-1))
        if rows.size == 0:
            continue
        found += 1
        (x0, x1), (y0, y1) = panel["zoom_limits_m"]
        x = x0 + (cols + left + 2 + 0.5 - left) / (right - left) * (x1 - x0)
        y = y1 - (rows + top + 2 + 0.5 - top) / (bottom - top) * (y1 - y0)
        gap = np.hypot(x - panel["it_centre_m"][0], y - panel["it_centre_m"][1]) - 0.01
        assert np.median(gap) < 0.008, cushion
        assert gap.max() < 0.025, cushion
    assert found >= 1


def test_the_fidelity_caption_names_the_cushions_only_where_they_differ():
    from seatfem.study.cushions import Cushion
    from seatfem.viz.study_runs import StudyCase, fidelity_caption

    def case(cushion, f, mesh, integrator="explicit"):
        inputs = {"integrator": integrator, "mesh_size_m": mesh, "cycles": 50,
                  "outputs_per_cycle": 20}
        return StudyCase(f"{cushion.value}_{f:g}hz", cushion, f, "finished", None, {"inputs": inputs})

    cases = [case(c, 50.0, 0.012) for c in Cushion]
    cases += [case(Cushion.SAF6060, 20.0, 0.012), case(Cushion.ELASTIC15000, 20.0, 0.03),
              case(Cushion.ELASTIC20000, 20.0, 0.03, "implicit")]
    assert fidelity_caption(cases) == (
        "Fidelity: explicit, 12 mm mesh, 50 cycles (20 Hz SAF 6060, 50 Hz); "
        "explicit, 30 mm mesh, 50 cycles (20 Hz Elastic 15000); "
        "implicit HHT, 20 increments/cycle, 30 mm mesh, 50 cycles (20 Hz Elastic 20000).")
