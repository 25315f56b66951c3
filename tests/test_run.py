"""``run_case``: one quick case end to end, its outputs, its checks, and resume after an interrupt."""

import json
import math
import xml.etree.ElementTree as ElementTree
from dataclasses import replace

import meshio
import numpy as np
import pytest

from seatfem.errors import InputError, NumericalFailure
from seatfem.scene import PaperScene
from seatfem.study.checkpoint import CHECKPOINT_NAME, load_checkpoint
from seatfem.study.outputs import HISTORY_COLUMNS, SENSOR_COLUMNS, read_history
from seatfem.study.run import run_case
from seatfem.study.run_inputs import Sampling

#: A quick case: coarse mesh, 20 outputs and 4 chunks a cycle, 2 cycles at 50 Hz.
CASE = dict(cushion="saf6060", frequency_hz=50.0, cycles=2, quick=True, progress=False)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("uninterrupted")
    return run_case(out_dir=out, **CASE)


def _stop_after(k):
    seen = []

    def hook(row):
        seen.append(row)
        if len(seen) == k:
            raise KeyboardInterrupt
    return hook, seen


def test_history_has_every_column_finite(reference):
    history = read_history(reference.out_dir / "history.csv")
    assert set(HISTORY_COLUMNS) <= set(history)
    n = 1 + CASE["cycles"] * Sampling.for_mode(True).outputs_per_cycle
    assert len(history["time_s"]) == n
    assert list(history["step"][:2]) == ["settle", "vibration"]
    for name in HISTORY_COLUMNS:
        if name not in ("step", "time_step_s"):
            assert np.all(np.isfinite(history[name])), name
    t_end = 15.0 + CASE["cycles"] / CASE["frequency_hz"]
    assert history["time_s"][-1] == pytest.approx(t_end, abs=1e-12)
    assert np.all(np.diff(history["time_s"]) > 0.0)


def test_summary_keys_and_values(reference):
    summary = json.loads((reference.out_dir / "summary.json").read_text())
    for key in ("inputs", "scene", "moduli", "mesh", "body_mass_kg", "weight_N", "step_sizes",
                "wall_s", "settled", "peaks", "pressure_B", "energy", "versions"):
        assert key in summary, key
    assert summary["inputs"]["cycles"] == 2 and summary["inputs"]["mesh_size_m"] == 0.03
    assert summary["moduli"]["convention"] == "long-term"
    assert set(summary["peaks"]) == {"settle", "vibration"}
    assert set(summary["settled"]) == set(SENSOR_COLUMNS)
    assert all(math.isfinite(v) for v in summary["settled"].values())
    # tissue + point masses; the weight is g times it
    assert summary["body_mass_kg"] > 27.3 + 4.5
    assert summary["weight_N"] == pytest.approx(9.81 * summary["body_mass_kg"], rel=1e-12)
    vibration = summary["step_sizes"]["vibration"]
    assert 0.0 < vibration["min_s"] <= vibration["max_s"] < 1.0 / (20 * CASE["frequency_hz"])
    b = summary["pressure_B"]
    assert b["n_cycles"] == 2 and b["peak_to_peak_Pa"] == pytest.approx(2 * b["amplitude_Pa"])
    history = read_history(reference.out_dir / "history.csv")
    vib = history["pressure_B_Pa"][1:]
    assert b["peak_to_peak_Pa"] == pytest.approx(vib.max() - vib.min(), rel=1e-12)
    assert summary["peaks"]["vibration"]["pressure_B_Pa"]["max"] == pytest.approx(vib.max())


def test_settled_contact_carries_the_weight(reference):
    # equilibrium of the settled body: the cushion's vertical push equals the weight (0.5 %);
    # the supports under the cushion carry the weight plus the cushion's own
    s = reference.summary
    assert s["settled"]["contact_vertical_N"] == pytest.approx(s["weight_N"], rel=5e-3)
    assert s["settled"]["reaction_y_N"] - s["cushion_weight_N"] == pytest.approx(
        s["weight_N"], rel=5e-3)


def test_energy_balance_within_one_percent_of_the_peak(reference):
    history = read_history(reference.out_dir / "history.csv")
    peak = history["energy_scale_J"].max()
    assert peak > 0.0
    assert np.abs(history["energy_error_J"]).max() < 0.01 * peak
    assert reference.summary["energy"]["error_fraction"] < 0.01


def test_fields_open_with_meshio(reference):
    out = reference.out_dir
    datasets = ElementTree.parse(out / "fields.pvd").getroot().iter("DataSet")
    files = [(float(d.get("timestep")), d.get("file")) for d in datasets]
    # the settled frame and 2 per cycle
    assert len(files) == 1 + 2 * CASE["cycles"]
    assert files[0][0] == pytest.approx(15.0)
    for _, name in (files[0], files[-1]):
        mesh = meshio.read(out / name)
        assert mesh.point_data["displacement"].shape == (len(mesh.points), 3)
        assert "contact_pressure_Pa" in mesh.point_data
        assert "von_mises_Pa" in mesh.cell_data
    assert not list(out.glob("**/.tmp*")) and not list(out.glob("**/*.tmp"))


def _numbers(summary):
    """The summary without what may differ between sessions (wall times, versions)."""
    return {k: v for k, v in summary.items() if k not in ("wall_s", "versions", "step_sizes")} | {
        "step_sizes": summary["step_sizes"]["vibration"]}


@pytest.mark.parametrize("stop_after, wall_s, chunks", [(27, 1e9, 4), (7, 0.0, 1)],
                         ids=["cycle-checkpoint", "wall-time-checkpoint"])
def test_resume_after_interrupt_gives_the_same_result(reference, tmp_path, stop_after, wall_s,
                                                      chunks):
    hook, _ = _stop_after(stop_after)
    with pytest.raises(KeyboardInterrupt):
        run_case(out_dir=tmp_path, checkpoint_wall_s=wall_s, on_output=hook, **CASE)
    # the rows done so far are on disk; the checkpoint is at the last chunk end before the stop
    assert len(read_history(tmp_path / "history.csv")["time_s"]) == stop_after + 1
    inputs = reference.summary["inputs"] | {"scene": reference.summary["scene"]}
    assert load_checkpoint(tmp_path, inputs).chunks_done == chunks
    _, seen = _stop_after(None)
    resumed = run_case(out_dir=tmp_path, resume=True, on_output=seen.append, **CASE)
    assert resumed.resumed
    assert len(seen) == 40 - 5 * chunks        # only the outputs after the checkpoint ran again
    assert (tmp_path / "history.csv").read_text() == (reference.out_dir / "history.csv").read_text()
    assert _numbers(resumed.summary) == _numbers(reference.summary)
    np.testing.assert_array_equal(resumed.final.q, reference.final.q)


def test_resume_with_other_inputs_is_refused(reference):
    with pytest.raises(InputError, match="cycles = 3 .*cycles = 2"):
        run_case(out_dir=reference.out_dir, resume=True, **(CASE | {"cycles": 3}))
    assert (reference.out_dir / CHECKPOINT_NAME).exists()


def test_resume_of_a_finished_run_rewrites_the_same_outputs(reference, tmp_path):
    again = run_case(out_dir=reference.out_dir, resume=True, **CASE)
    assert again.resumed and _numbers(again.summary) == _numbers(reference.summary)


def test_settle_only(tmp_path):
    # what a killed run may leave behind is cleared
    (tmp_path / "fields").mkdir()
    stale = [tmp_path / ".history.csv.x1y2.tmp", tmp_path / "fields" / ".tmp_fields_0003.vtu"]
    for path in stale:
        path.write_text("half a file")
    result = run_case(out_dir=tmp_path, **(CASE | {"cycles": 0, "cushion": "elastic20000"}))
    history = read_history(tmp_path / "history.csv")
    assert list(history["step"]) == ["settle"]
    assert result.summary["pressure_B"]["n_cycles"] == 0
    assert result.summary["frames"] == 1
    assert not any(path.exists() for path in stale)
    assert result.summary["settled"]["contact_vertical_N"] == pytest.approx(
        result.summary["weight_N"], rel=5e-3)


def test_implicit_matches_explicit_amplitude(tmp_path):
    # HHT-α at 20 increments a cycle against central differences at ~60 steps an output
    # interval: the B amplitude of one 20 Hz cycle agrees within 2 %; the HHT's numerical
    # damping (α = −0.05) keeps its balance error under 1 % of the peak energy
    case = CASE | {"frequency_hz": 20.0, "cycles": 1}
    implicit = run_case(out_dir=tmp_path / "implicit", integrator="implicit", **case).summary
    explicit = run_case(out_dir=tmp_path / "explicit", **case).summary
    assert implicit["pressure_B"]["amplitude_Pa"] == pytest.approx(
        explicit["pressure_B"]["amplitude_Pa"], rel=0.02)
    assert implicit["energy"]["error_fraction"] < 0.01


@pytest.mark.parametrize("change, words", [
    ({"cushion": "foam"}, "cushion"), ({"frequency_hz": -1.0}, "frequency_hz"),
    ({"cycles": -1}, "cycles"), ({"cycles": 1.5}, "cycles"), ({"settle_time": 0.0}, "settle_time"),
    ({"mesh_size": 1.0}, "mesh_size"), ({"integrator": "rk4"}, "integrator"),
])
def test_bad_input(tmp_path, change, words):
    with pytest.raises(InputError, match=words):
        run_case(out_dir=tmp_path, **(CASE | change))


def test_unwritable_directory(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(InputError, match="out_dir"):
        run_case(out_dir=blocker / "run", **CASE)


def test_numerical_failure_names_the_time(tmp_path):
    # ten times Earth's gravity drives the body through the cushion: the settle stops
    scene = replace(PaperScene(), gravity_m_s2=100.0)
    with pytest.raises(NumericalFailure, match=r"t = "):
        run_case(scene=scene, out_dir=tmp_path, **CASE)


def test_atomic_write_replaces_whole_files_with_ordinary_permissions(tmp_path):
    import os

    from seatfem.study.outputs import atomic_write_text

    path = atomic_write_text(tmp_path / "a.txt", "first")
    atomic_write_text(path, "second")
    assert path.read_text() == "second"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]          # no temporary left
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask
