"""The speed-accuracy charts on a small synthetic results folder: PNGs of the right size."""

import json

import matplotlib.image as mpimg
import pytest

from seatfem.viz.speed_accuracy_plots import SIZE_PX, speed_accuracy_figures


def _point(label, integrator, h, cost, error, n=None):
    return {"label": label, "integrator": integrator, "mesh_size_m": h, "element": "quad",
            "increments_per_cycle": n, "penalty_scale": 10.0, "cost_s": cost,
            "errors": {"steady_amplitude_B_Pa": error, "settled_pressure_B_Pa": error}}


@pytest.fixture
def results(tmp_path):
    folder = tmp_path / "results"
    folder.mkdir()
    points = [_point("explicit 30 mm", "explicit", 0.03, 10.0, 0.10),
              _point("explicit 12 mm", "explicit", 0.012, 60.0, 0.01),
              _point("HHT/20 12 mm", "implicit", 0.012, 30.0, 0.015, 20),
              _point("HHT/10 30 mm", "implicit", 0.03, 5.0, 0.0)]       # error 0: drawn at the floor
    reference = {"value": 1500.0, "behaviour": "monotone", "sizes": [0.008, 0.012, 0.02],
                 "uncertainty": 0.004}
    data = {"target": 0.02, "cycles": 6,
            "points": {"settle": points, "20": points},
            "fronts": {"settle": ["HHT/10 30 mm"], "20": ["HHT/10 30 mm"]},
            "references": {"settle": {"settled_pressure_B_Pa": reference},
                           "20": {"steady_amplitude_B_Pa": reference}},
            "goals": {"per_frequency": {"20": {"chosen_measured": {"label": "HHT/20 12 mm"}}}},
            "fits": {"explicit": {"exponent": -3.0, "coefficient": 1e-5,
                                  "mesh_size_m": [0.03, 0.012], "cycle_cost_s": [0.4, 6.0]},
                     "settle": {"exponent": -2.0, "coefficient": 1e-3,
                                "mesh_size_m": [0.03, 0.012], "cost_s": [1.0, 7.0]}}}
    (folder / "speed_accuracy.json").write_text(json.dumps(data))
    throughput = {"growth_exponent": 0.85, "us_per_element_cycle_n1000": 1.2,
                  "us_per_element_cycle_n10000": 0.4, "s_per_increment_n1000": 1.2e-3,
                  "s_per_increment_n10000": 4e-3}
    (folder / "explicit_throughput.json").write_text(json.dumps(throughput))
    return folder


def test_every_chart_is_written_at_its_size(results, tmp_path):
    out = tmp_path / "figures"
    paths = speed_accuracy_figures(out, quick=True, results_dir=results)
    names = sorted(p.name for p in paths)
    assert names == ["explicit_cost.png", "run_cost.png", "speed_accuracy_20hz.png",
                     "speed_accuracy_settle.png"]
    for path in paths:
        height, width = mpimg.imread(path).shape[:2]
        assert (width, height) == SIZE_PX


def test_missing_results_skip_their_charts(tmp_path):
    assert speed_accuracy_figures(tmp_path / "figures", results_dir=tmp_path) == []
