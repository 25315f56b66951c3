"""The speed-accuracy charts on a small synthetic results folder in the per-cushion layout of
``bench/speed_accuracy.py``: which PNGs are written, at what size, and which panels they hold."""

import json

import matplotlib.image as mpimg
import pytest

from seatfem.study.cushions import Cushion
from seatfem.viz.speed_accuracy_panels import pick_text
from seatfem.viz.speed_accuracy_plots import (SIZE_PX, case_caption, case_panels,
                                              speed_accuracy_figures)

AMPLITUDE, SETTLED = "steady_amplitude_B_Pa", "settled_pressure_B_Pa"
COMMAND = "python bench/speed_accuracy_reference.py --set all --cushion all && python bench/x.py"


def _point(label, integrator, h, cost, error, n=None, figure=AMPLITUDE, element="quad"):
    return {"label": label, "code": "abc1234", "integrator": integrator, "mesh_size_m": h,
            "element": element, "increments_per_cycle": n, "penalty_scale": 10.0,
            "cost_s": cost, "errors": {figure: error} if error is not None else {}}


def _reference(value):
    return {"value": value, "behaviour": "monotone", "sizes": [0.008, 0.012, 0.02],
            "uncertainty": 0.004}


def _cushion(cases: dict, fits: bool) -> dict:
    """One cushion's entry: ``cases`` maps a case to its points (errors on its figure)."""
    entry = {"references": {}, "points": {}, "fronts": {}, "goals": {}, "fits": {}}
    for case, points in cases.items():
        figure = SETTLED if case == "settle" else AMPLITUDE
        entry["points"][case] = points
        entry["fronts"][case] = [points[0]["label"]] if points else []
        if any(figure in p["errors"] for p in points):
            entry["references"][case] = {figure: _reference(1500.0)}
        if case != "settle" and points:
            entry["goals"][case] = {"chosen_measured": {"label": points[-1]["label"]},
                                    "cost_ratio": 1.2, "chosen_meets_target": True}
    if fits:
        entry["fits"] = {"explicit": {"exponent": -3.0, "coefficient": 1e-5,
                                      "mesh_size_m": [0.03, 0.012], "cycle_cost_s": [0.4, 6.0]},
                         "settle": {"exponent": -2.0, "coefficient": 1e-3,
                                    "mesh_size_m": [0.03, 0.012], "cost_s": [1.0, 7.0]}}
    return entry


@pytest.fixture
def data():
    vibration = [_point("HHT/10 30 mm", "implicit", 0.03, 5.0, 0.0, 10),   # error 0: at the floor
                 _point("explicit 30 mm", "explicit", 0.03, 10.0, 0.10),
                 _point("explicit 12 mm tri @def5678", "explicit", 0.012, 60.0, 0.01,
                        element="tri"),
                 _point("HHT/20 12 mm", "implicit", 0.012, 30.0, 0.015, 20)]
    settle = [_point("settle 30 mm", "explicit", 0.03, 2.0, 0.03, figure=SETTLED),
              _point("settle 12 mm", "explicit", 0.012, 7.0, 0.01, figure=SETTLED)]
    no_reference = [_point("explicit 30 mm", "explicit", 0.03, 10.0, None)]
    return {"target": 0.02, "cycles": 6, "main_code": "abc1234", "command": COMMAND,
            "code_speed": {"def5678: saf6060 20 Hz explicit 12 mm": 1.4},
            "cushions": {
                "saf6060": _cushion({"settle": settle, "1": vibration, "20": vibration,
                                     "50": no_reference}, fits=True),
                "elastic15000": _cushion({"settle": [], "20": vibration[1:]}, fits=True),
                "elastic20000": _cushion({"settle": [], "20": no_reference}, fits=False)}}


@pytest.fixture
def results(tmp_path, data):
    folder = tmp_path / "results"
    folder.mkdir()
    (folder / "speed_accuracy.json").write_text(json.dumps(data))
    throughput = {"growth_exponent": 0.85, "us_per_element_cycle_n1000": 1.2,
                  "us_per_element_cycle_n10000": 0.4, "s_per_increment_n1000": 1.2e-3,
                  "s_per_increment_n10000": 4e-3,
                  "repeat_runs": {"us_per_element_cycle": {"1000": [1.1, 1.3], "10000": [0.38, 0.45]}}}
    (folder / "explicit_throughput.json").write_text(json.dumps(throughput))
    return folder


def test_every_chart_is_written_at_its_size(results, tmp_path):
    """Cases with data get a chart; 10 Hz (absent) and 50 Hz (no reference) get none."""
    paths = speed_accuracy_figures(tmp_path / "figures", quick=True, results_dir=results)
    names = sorted(p.name for p in paths)
    assert names == ["explicit_cost.png", "run_cost.png", "speed_accuracy_1hz.png",
                     "speed_accuracy_20hz.png", "speed_accuracy_settle.png"]
    for path in paths:
        height, width = mpimg.imread(path).shape[:2]
        assert (width, height) == SIZE_PX


def test_a_cushion_without_data_gets_no_panel(data):
    """At 20 Hz Elastic 20000 has a point but no reference (no error): two panels, in the
    study's cushion order; the settle has SAF 6060 only."""
    panels = case_panels(data, "20", AMPLITUDE)
    assert [p.cushion for p in panels] == [Cushion.SAF6060, Cushion.ELASTIC15000]
    assert panels[0].chosen == "HHT/20 12 mm" and panels[0].front == ["HHT/10 30 mm"]
    assert [p.cushion for p in case_panels(data, "settle", SETTLED)] == [Cushion.SAF6060]
    assert case_panels(data, "10", AMPLITUDE) == []


def test_caption_names_the_command_and_every_reference(data):
    data["cushions"]["elastic15000"]["references"]["20"][AMPLITUDE]["value"] = 2500.0
    caption = case_caption(data, f"Data: `{COMMAND}`", "B amplitude",
                           case_panels(data, "20", AMPLITUDE), settle=False)
    assert COMMAND in caption
    assert "SAF 6060 1500 Pa, monotone over 8/12/20 mm, uncertainty 0.4%" in caption
    assert "Elastic 15000 2500 Pa" in caption and "Elastic 20000" not in caption
    assert "def5678, 1.40× the CPU time" in caption      # the drawn point of another code


def test_the_pick_note_says_when_the_pick_was_not_measured_or_misses():
    measured = {"chosen_measured": {"label": "explicit 12 mm"}, "cost_ratio": 1.25,
                "chosen_meets_target": False}
    assert pick_text(measured, 0.02) == ("choose_fidelity: explicit 12 mm,\n1.25× the cheapest "
                                         "offered within 2%,\nmisses the target")
    unmeasured = {"chosen": {"integrator": "implicit", "mesh_size_m": 0.02,
                             "increments_per_cycle": 20},
                  "note": "the chosen setting was not measured"}
    assert pick_text(unmeasured, 0.02) == ("choose_fidelity: HHT/20 20 mm\n"
                                           "(the chosen setting was not measured)")
    assert pick_text({}, 0.02) == ""


def test_missing_results_skip_their_charts(tmp_path):
    assert speed_accuracy_figures(tmp_path / "figures", results_dir=tmp_path) == []


def test_the_explicit_cost_chart_draws_a_float32_record_beside_the_float64_one(tmp_path, monkeypatch):
    """Two precisions: a line of each in µs per element-cycle and in ms per increment, each
    labelled with its precision and the exponent fitted to its medians."""
    import matplotlib.axes
    import numpy as np

    from seatfem.viz import speed_accuracy_plots as plots

    record = {"repeat_runs": {"us_per_element_cycle": {"1000": [1.4, 1.6], "10000": [0.4, 0.42]}}}
    record["float32"] = {"repeat_runs": {"us_per_element_cycle": {"1000": [1.3], "10000": [0.3]}}}
    drawn = []
    original = matplotlib.axes.Axes.loglog

    def spy(self, *args, **kwargs):
        drawn.append(kwargs.get("label", ""))
        return original(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.axes.Axes, "loglog", spy)
    assert plots.explicit_cost_figure(record, tmp_path / "cost.png").exists()
    assert drawn[0] == "µs per element-cycle, float64, median of 2 runs"
    assert drawn[2] == "µs per element-cycle, float32, median of 1 runs"
    exponent_32 = float(np.polyfit(np.log([1000, 10000]), np.log([1.3e-3, 3e-3]), 1)[0])
    assert drawn[3] == f"ms per increment, float32 (∝ n^{exponent_32:.2f})"
