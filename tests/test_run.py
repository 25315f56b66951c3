"""``run_case``: one quick case end to end, its outputs, its checks, and resume after an interrupt."""

import json
import math
import sys
import types
import warnings
import xml.etree.ElementTree as ElementTree
from dataclasses import replace

import meshio
import numpy as np
import pytest

from seatfem.elements import Quad4R
from seatfem.errors import InputError, NumericalFailure
from seatfem.materials import muscle, saf6060
from seatfem.materials.stability import DruckerWarning
from seatfem.mesh import CellBlock, Mesh, rectangle
from seatfem.model import Body
from seatfem.scene import PaperScene
from seatfem.study.checkpoint import CHECKPOINT_NAME, load_checkpoint
from seatfem.study.fidelity import Fidelity
from seatfem.study.outputs import HISTORY_COLUMNS, SENSOR_COLUMNS, read_history
from seatfem.study.run import run_case
from seatfem.study.run_inputs import Options, Sampling, prepare_inputs, sampling_of
from seatfem.study.scene_file import load_scene_file
from seatfem.study.strain_watch import StrainRangeWatch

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
    scene_file = (reference.out_dir / "scene.toml").read_text()
    with pytest.raises(InputError, match="cycles = 3 .*cycles = 2"):
        run_case(out_dir=reference.out_dir, resume=True, **(CASE | {"cycles": 3}))
    assert (reference.out_dir / CHECKPOINT_NAME).exists()
    assert (reference.out_dir / "scene.toml").read_text() == scene_file     # left as it was


def test_resume_of_a_finished_run_rewrites_the_same_outputs(reference, tmp_path):
    again = run_case(out_dir=reference.out_dir, resume=True, **CASE)
    assert again.resumed and _numbers(again.summary) == _numbers(reference.summary)


@pytest.fixture(scope="module")
def mass_scaled(tmp_path_factory):
    return run_case(out_dir=tmp_path_factory.mktemp("mass_scaled"), mass_scaling=2.0, **CASE)


def test_mass_scaling_raises_the_step_and_reports_the_added_mass(reference, mass_scaled):
    """Every element's step brought up to twice the smallest: the step grows by 2 at the
    drive's start (the scaled step is then fixed, while the unscaled one drifts by a few per
    cent over the run), the added mass is reported (on this coarse mesh about 1 kg, where a
    fifth of the muscle's elements are within twice the smallest step), and the B amplitude of
    this quick case moves by less than 1 %."""
    plain, scaled = (r.summary["step_sizes"]["vibration"] for r in (reference, mass_scaled))
    seat_mass = reference.summary["body_mass_kg"]
    assert mass_scaled.summary["inputs"]["mass_scaling"] == 2.0
    assert scaled["mass_scaling_target_s"] > plain["max_s"] / 0.9     # above the stable step
    assert 1.9 < scaled["min_s"] / plain["min_s"] < 2.1
    assert scaled["increments"] < plain["increments"] / 1.2
    assert 0.0 < scaled["added_mass_kg"] < 0.02 * seat_mass      # 1.04 kg of 96 kg here
    amplitude = [r.summary["pressure_B"]["amplitude_Pa"] for r in (reference, mass_scaled)]
    assert amplitude[1] == pytest.approx(amplitude[0], rel=0.01)
    assert "mass_scaling = 2.0" in (mass_scaled.out_dir / "scene.toml").read_text()


def test_a_mass_scaled_run_resumes_to_the_same_numbers(mass_scaled, tmp_path):
    """The scaling target is kept in the checkpoint: a resumed run scales to the same one."""
    hook, _ = _stop_after(27)
    with pytest.raises(KeyboardInterrupt):
        run_case(out_dir=tmp_path, mass_scaling=2.0, on_output=hook, **CASE)
    resumed = run_case(out_dir=tmp_path, resume=True, mass_scaling=2.0, **CASE)
    assert _numbers(resumed.summary) == _numbers(mass_scaled.summary)
    np.testing.assert_array_equal(resumed.final.q, mass_scaled.final.q)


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
    # by default one HHT increment per output: 20 a cycle, each a 20th of the period (more
    # increments only where the step control cuts one that converged badly)
    assert implicit["inputs"]["increments_per_cycle"] == 20
    vibration = implicit["step_sizes"]["vibration"]
    assert 20 <= vibration["increments"] <= 22
    assert vibration["max_s"] == pytest.approx(1.0 / (20.0 * 20), rel=1e-12)


def test_scene_file_of_the_run_gives_its_inputs(reference):
    # scene.toml in the run's directory reads back to exactly the inputs the run recorded
    written = load_scene_file(reference.out_dir / "scene.toml")
    run = written.run_kwargs()
    options = Options(**{k: run.pop(k) for k in ("integrator", "increments_per_cycle",
                                                 "element", "penalty_scale", "prony",
                                                 "moduli", "accuracy_target")})
    _, inputs, _ = prepare_inputs(run["scene"], run["cushion"], run["frequency_hz"],
                                  run["cycles"], None, run["mesh_size"], options, run["quick"],
                                  run["sampling"])
    assert inputs == reference.summary["inputs"] | {"scene": reference.summary["scene"]}


def test_options_are_recorded(reference):
    s = reference.summary
    assert {k: s["inputs"][k] for k in ("integrator", "integrator_requested",
                                        "increments_per_cycle", "accuracy_target", "element",
                                        "penalty_scale", "prony", "moduli")} == {
        "integrator": "explicit", "integrator_requested": "explicit",
        "increments_per_cycle": None, "accuracy_target": None, "element": "quad",
        "penalty_scale": 10.0, "prony": True, "moduli": "long-term"}
    assert s["fidelity"] == {"requested": "explicit", "integrator": "explicit",
                             "mesh_size_m": 0.03, "increments_per_cycle": None,
                             "reason": "requested", "expected_error": None,
                             "expected_wall_s": None, "mass_scaling": 1.0, "overridden": []}
    assert s["inputs"]["mass_scaling"] == 1.0
    assert "mass_scaling_target_s" not in s["step_sizes"]["vibration"]
    # the paper's muscle stays within ~2 % strain here, well inside its Drucker band
    assert s["warnings"] == []


@pytest.mark.parametrize("change, key", [
    ({"element": "tri"}, "element"), ({"penalty_scale": 5.0}, "penalty_scale"),
    ({"prony": False}, "prony"), ({"moduli": "instantaneous"}, "moduli"),
    ({"integrator": "implicit"}, "increments_per_cycle"),   # the first differing key, sorted
    ({"mass_scaling": 1.5}, "mass_scaling"),
])
def test_resume_with_other_options_is_refused(reference, change, key):
    with pytest.raises(InputError, match=f"{key} = .*{key} = "):
        run_case(out_dir=reference.out_dir, resume=True, **(CASE | change))


@pytest.mark.parametrize("change, words", [
    ({"cushion": "foam"}, "cushion"), ({"frequency_hz": -1.0}, "frequency_hz"),
    ({"cycles": -1}, "cycles"), ({"cycles": 1.5}, "cycles"), ({"settle_time": 0.0}, "settle_time"),
    ({"mesh_size": 1.0}, "mesh_size"), ({"integrator": "rk4"}, "integrator"),
    ({"element": "hex"}, "element"), ({"penalty_scale": 0.0}, "penalty_scale"),
    ({"prony": "yes"}, "prony"), ({"moduli": "short-term"}, "moduli"),
    ({"integrator": "implicit", "increments_per_cycle": 0}, "increments_per_cycle"),
    ({"integrator": "implicit", "increments_per_cycle": 2.5}, "increments_per_cycle"),
    ({"increments_per_cycle": 20}, "increments_per_cycle .*explicit"),
    ({"integrator": "auto", "accuracy_target": 1.5}, "accuracy_target"),
    ({"mass_scaling": 0.5}, "mass_scaling"), ({"mass_scaling": float("nan")}, "mass_scaling"),
    ({"integrator": "implicit", "mass_scaling": 2.0}, "mass_scaling .*implicit"),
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


@pytest.fixture
def chooser(monkeypatch):
    """``seatfem.study.fidelity`` replaced by a fixed chooser that records its calls."""
    calls = []

    def choose_fidelity(frequency_hz, *, cushion="saf6060", target=0.02, quick=False, cycles=50):
        calls.append((frequency_hz, cushion, target, quick, cycles))
        return Fidelity("implicit", 0.03, 10, "a test choice", 0.01, 3.0)

    monkeypatch.setitem(sys.modules, "seatfem.study.fidelity",
                        types.SimpleNamespace(choose_fidelity=choose_fidelity))
    return calls


def test_auto_takes_the_choosers_integrator_mesh_and_increments(chooser):
    sampling = Sampling.for_mode(True)
    _, inputs, fidelity = prepare_inputs(None, "elastic15000", 0.1, 2, None, None,
                                         Options("auto", accuracy_target=0.05), True, sampling)
    assert chooser == [(0.1, "elastic15000", 0.05, True, 2)]     # priced for the run's 2 cycles
    assert fidelity == {"requested": "auto", "integrator": "implicit", "mesh_size_m": 0.03,
                        "increments_per_cycle": 10, "reason": "a test choice",
                        "expected_error": 0.01, "expected_wall_s": 3.0, "mass_scaling": 1.0,
                        "overridden": []}
    assert inputs["mass_scaling"] == 1.0                      # implicit: none
    # 10 increments a cycle, fewer than the 20 outputs: one output per increment
    assert (inputs["integrator"], inputs["integrator_requested"], inputs["mesh_size_m"],
            inputs["increments_per_cycle"], inputs["accuracy_target"]) == (
        "implicit", "auto", 0.03, 10, 0.05)
    assert sampling_of(inputs) == Sampling(10, 2, 2)
    # what the caller gives wins over the chooser
    _, inputs, fidelity = prepare_inputs(None, "saf6060", 1.0, 2, None, 0.02,
                                         Options("auto", increments_per_cycle=50), True, sampling)
    # 50 increments, more than the outputs: rounded up to a multiple of the 20 outputs
    assert (inputs["mesh_size_m"], inputs["increments_per_cycle"]) == (0.02, 60)
    assert sampling_of(inputs) == sampling
    assert fidelity["overridden"] == ["mesh_size_m", "increments_per_cycle"]


def test_auto_takes_the_choosers_mass_scaling_unless_given(monkeypatch):
    chosen = Fidelity("explicit", 0.03, None, "a test choice", 0.01, 3.0, 1.5)
    monkeypatch.setitem(sys.modules, "seatfem.study.fidelity",
                        types.SimpleNamespace(choose_fidelity=lambda *a, **k: chosen))
    sampling = Sampling.for_mode(True)
    _, inputs, fidelity = prepare_inputs(None, "saf6060", 50.0, 2, None, None,
                                         Options("auto"), True, sampling)
    assert inputs["mass_scaling"] == fidelity["mass_scaling"] == 1.5
    _, inputs, fidelity = prepare_inputs(None, "saf6060", 50.0, 2, None, None,
                                         Options("auto", mass_scaling=1.0), True, sampling)
    assert inputs["mass_scaling"] == 1.0 and fidelity["overridden"] == ["mass_scaling"]


def test_auto_run_records_the_choice(chooser, tmp_path):
    # one 50 Hz cycle with the chooser's 10 HHT increments: 10 rows, 2 frames
    result = run_case(out_dir=tmp_path, integrator="auto", **(CASE | {"cycles": 1}))
    assert len(result.rows) == 1 + 10 and result.summary["frames"] == 1 + 2
    assert result.summary["step_sizes"]["vibration"]["max_s"] == pytest.approx(1.0 / 500.0)
    assert result.summary["fidelity"]["requested"] == "auto"
    assert result.summary["fidelity"]["reason"] == "a test choice"
    assert result.summary["inputs"]["integrator"] == "implicit"
    assert json.loads((tmp_path / "summary.json").read_text())["fidelity"] == (
        result.summary["fidelity"])


def _stretched_pair(stretch):
    """Two real bodies (foam and muscle) on a 2×1 block, and ``q`` for a plane-strain stretch
    ``diag(stretch, 1/stretch)`` of every node (volume kept)."""
    mesh = rectangle(0.02, 0.01, 2, 1, part="cushion")
    second = rectangle(0.02, 0.01, 2, 1, origin=(0.0, 0.02), part="muscle")
    offset = mesh.n_points
    mesh = Mesh(np.vstack([mesh.points, second.points]),
                mesh.blocks + [CellBlock("quad4", second.blocks[0].cells + offset, "muscle")])
    seat = types.SimpleNamespace(
        model=types.SimpleNamespace(nodal_displacement=lambda q: q.reshape(-1, 2)),
        cushion_body=Body(mesh, "cushion", Quad4R(), saf6060()),
        muscle_body=Body(mesh, "muscle", Quad4R(), muscle()))
    u = mesh.points * np.array([stretch - 1.0, 1.0 / stretch - 1.0])
    return seat, u.ravel()


def test_strain_watch_warns_once_per_material_and_step():
    # the muscle's planar band ends at +0.306 nominal strain: 10 % is inside, 50 % outside
    # (the foam is stable in this mode at both)
    seat, q = _stretched_pair(1.1)
    watch = StrainRangeWatch(seat)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        watch.check(q, "settle", 15.0)
    assert watch.records == []
    seat, q = _stretched_pair(1.5)
    watch = StrainRangeWatch(seat)
    with pytest.warns(DruckerWarning, match=r"in the muscle: 2 material points .* t = 15 s "
                                            r"\(settle\), in mesh cells 2, 3$"):
        watch.check(q, "settle", 15.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        watch.check(q, "settle", 15.5)          # the same material and step: counted only
    with pytest.warns(DruckerWarning, match="vibration"):
        watch.check(q, "vibration", 16.0)
    assert [(r["body"], r["step"], r["checks_failed"], r["cells"]) for r in watch.records] == [
        ("muscle", "settle", 2, [2, 3]), ("muscle", "vibration", 1, [2, 3])]
    assert watch.records[0]["last_time_s"] == 15.5


def test_run_checks_the_strain_range_at_the_settle_and_each_cycle(tmp_path, monkeypatch):
    # the wiring: the real check runs on each body's current F at the settled state and at each
    # cycle's end; here every muscle point is then declared outside its band to see the reports
    import seatfem.study.strain_watch as watch_module

    real, seen = watch_module.check_strain_range, []

    def every_muscle_point_unstable(material, F, where=""):
        assert np.all(np.isfinite(F)) and F.shape[-2:] == (3, 3)
        seen.append(real(material, F).shape)
        return np.full(F.shape[:-2], "Polynomial" in material.name)

    monkeypatch.setattr(watch_module, "check_strain_range", every_muscle_point_unstable)
    with pytest.warns(DruckerWarning) as caught:
        result = run_case(out_dir=tmp_path, **CASE)
    assert len(seen) == 2 * (1 + CASE["cycles"])          # 2 bodies, the settle and 2 cycles
    assert [str(w.message).split(" at t = ")[1].split(" s")[0] for w in caught] == ["15", "15.02"]
    records = result.summary["warnings"]
    assert [(r["body"], r["step"], r["checks_failed"]) for r in records] == [
        ("muscle", "settle", 1), ("muscle", "vibration", 2)]
    assert records[1]["last_time_s"] == pytest.approx(15.04)
    assert json.loads((tmp_path / "summary.json").read_text())["warnings"] == records


@pytest.fixture(scope="module")
def single_precision(tmp_path_factory):
    return run_case(out_dir=tmp_path_factory.mktemp("float32"), precision="float32", **CASE)


def test_float32_runs_the_cycles_in_single_precision(reference, single_precision):
    """``precision="float32"``: the settle in float64, the cycles on float32 bodies (the
    final state's body arrays are float32), the B amplitude within 1e-3 of the float64 run
    (measured 7e-5 here and 1.8e-4 at 20 Hz: float32 rounding feeds the contact's penalty chatter, which
    a cycle's amplitude averages), every history value finite."""
    result = single_precision
    assert result.summary["inputs"]["precision"] == "float32"
    assert reference.summary["inputs"]["precision"] == "float64"
    for state in result.final.system_state.bodies:
        assert state.volumetric_rate.dtype == np.float32
    assert result.summary["settled"] == reference.summary["settled"]     # the same settle
    amplitude = [r.summary["pressure_B"]["amplitude_Pa"] for r in (reference, result)]
    assert amplitude[1] == pytest.approx(amplitude[0], rel=1e-3)
    assert amplitude[1] != amplitude[0]                                 # it did run float32
    history = read_history(result.out_dir / "history.csv")
    for name in HISTORY_COLUMNS:
        if name not in ("step", "time_step_s"):
            assert np.all(np.isfinite(history[name])), name
    assert 'precision = "float32"' in (result.out_dir / "scene.toml").read_text()


def test_a_float32_run_resumes_to_the_same_numbers(single_precision, tmp_path):
    """A resume casts the checkpoint's state to the float32 twin again: same numbers."""
    hook, _ = _stop_after(27)
    with pytest.raises(KeyboardInterrupt):
        run_case(out_dir=tmp_path, precision="float32", on_output=hook, **CASE)
    with pytest.raises(InputError, match="precision = 'float64' is not allowed"):
        run_case(out_dir=tmp_path, resume=True, **CASE)        # other inputs: refused
    resumed = run_case(out_dir=tmp_path, resume=True, precision="float32", **CASE)
    assert _numbers(resumed.summary) == _numbers(single_precision.summary)
    np.testing.assert_array_equal(resumed.final.q, single_precision.final.q)


@pytest.mark.parametrize("options, words", [
    (dict(precision="float16"), "precision = 'float16' is not allowed: must be one of float64, float32"),
    (dict(integrator="implicit", precision="float32"), "HHT-alpha needs float64 tangents"),
])
def test_bad_precision_is_refused(options, words):
    with pytest.raises(InputError, match=words):
        Options(**options)


def test_auto_runs_hht_in_float64_whatever_the_precision(monkeypatch):
    chosen = Fidelity("implicit", 0.03, 10, "a test choice", 0.01, 3.0, 1.0)
    monkeypatch.setitem(sys.modules, "seatfem.study.fidelity",
                        types.SimpleNamespace(choose_fidelity=lambda *a, **k: chosen))
    sampling = Sampling.for_mode(True)
    _, inputs, _ = prepare_inputs(None, "saf6060", 1.0, 2, None, None,
                                  Options("auto", precision="float32"), True, sampling)
    assert (inputs["integrator"], inputs["precision"]) == ("implicit", "float64")
    chosen = replace(chosen, integrator="explicit", increments_per_cycle=None)
    _, inputs, _ = prepare_inputs(None, "saf6060", 50.0, 2, None, None,
                                  Options("auto", precision="float32"), True, sampling)
    assert (inputs["integrator"], inputs["precision"]) == ("explicit", "float32")
