"""``seatfem run``: a quick run from the command line, its exit codes and error lines."""

import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

import seatfem.study.run as run_module
from seatfem.cli import main
from seatfem.scene import PaperScene
from seatfem.study.run_inputs import Sampling
from seatfem.study.scene_file import PAPER_SCENE_FILE


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "seatfem.cli", "run", *args],
                          capture_output=True, text=True)


def one_error_line(result, words):
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], result.stderr[-2000:]
    assert "Traceback" not in result.stderr


def test_quick_run_writes_the_outputs(tmp_path):
    result = run_cli("--quick", "--cycles", "1", "--frequency", "50", "--cushion", "elastic20000",
                     "--no-progress", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr[-2000:]
    for name in ("history.csv", "summary.json", "fields.pvd", "checkpoint.pkl"):
        assert (tmp_path / name).exists(), name
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["inputs"]["quick"] is True and summary["inputs"]["mesh_size_m"] == 0.03
    assert summary["inputs"]["cushion"] == "elastic20000" and summary["inputs"]["cycles"] == 1
    assert "B amplitude" in result.stdout
    # the same inputs resume (nothing left to run); other inputs are refused with exit 2
    again = run_cli("--quick", "--cycles", "1", "--frequency", "50", "--cushion", "elastic20000",
                    "--no-progress", "--resume", "--out", str(tmp_path))
    assert again.returncode == 0 and again.stdout.startswith("resumed"), again.stderr[-2000:]
    refused = run_cli("--quick", "--cycles", "1", "--frequency", "30", "--cushion",
                      "elastic20000", "--resume", "--out", str(tmp_path))
    assert refused.returncode == 2
    one_error_line(refused, "frequency_hz")
    # the run's scene.toml repeats it: the same history to the last digit
    again = run_cli(str(tmp_path / "scene.toml"), "--no-progress", "--out", str(tmp_path / "2"))
    assert again.returncode == 0, again.stderr[-2000:]
    assert (tmp_path / "2" / "history.csv").read_text() == (tmp_path / "history.csv").read_text()
    assert (tmp_path / "2" / "scene.toml").read_text() == (tmp_path / "scene.toml").read_text()


def test_command_line_overrides_the_file(tmp_path):
    from argparse import Namespace

    from seatfem.cli.run import resolve

    path = tmp_path / "scene.toml"
    path.write_text('[materials]\ncushion = "elastic15000"\n[run]\nfrequency_hz = 1.0\n'
                    'cycles = 3\n[scene]\nfriction = 0.3\n')
    plain = dict(scene=str(path), cushion=None, frequency=None, cycles=None, settle=None,
                 mesh_size=None, integrator=None, increments_per_cycle=None, element=None,
                 accuracy=None, mass_scaling=None, precision=None, quick=False)
    from_file = resolve(Namespace(**plain))
    assert (from_file.run["cushion"], from_file.run["frequency_hz"], from_file.run["cycles"],
            from_file.scene.friction) == ("elastic15000", 1.0, 3, 0.3)
    changed = resolve(Namespace(**(plain | {"frequency": 5.0, "quick": True})))
    assert changed.run["frequency_hz"] == 5.0 and changed.run["quick"]
    assert changed.run["cycles"] == 3 and changed.scene.friction == 0.3   # the rest: the file's
    assert changed.sampling == Sampling.for_mode(True)


@pytest.mark.parametrize("args, words", [
    (["--cushion", "memoryfoam"], "cushion"),
    (["--frequency", "-1"], "frequency_hz"),
    (["--cycles", "-2"], "cycles"),
    (["--settle", "-1"], "settle_time"),
    (["--mesh-size", "5"], "mesh_size"),
    (["--mesh-size", "0"], "mesh_size"),
    (["--integrator", "rk4"], "--integrator"),
    (["--element", "hex"], "--element"),
    (["--increments-per-cycle", "20"], "increments_per_cycle"),
    (["--integrator", "implicit", "--increments-per-cycle", "0"], "increments_per_cycle"),
    (["--integrator", "auto", "--accuracy", "2"], "accuracy_target"),
    (["--mass-scaling", "0.5"], "mass_scaling"),
    (["--integrator", "implicit", "--mass-scaling", "2"], "mass_scaling"),
    (["--precision", "half"], "--precision"),
    (["--integrator", "implicit", "--precision", "float32"], "precision"),
    (["--frequency", "fast"], "--frequency"),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_bad_input_exits_2_with_one_line(tmp_path, args, words):
    result = run_cli(*args, "--out", str(tmp_path))
    assert result.returncode == 2
    one_error_line(result, words)


def test_mass_scaling_from_the_command_line_reaches_the_run(tmp_path):
    result = run_cli("--quick", "--cycles", "1", "--frequency", "50", "--mass-scaling", "1.5",
                     "--no-progress", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["inputs"]["mass_scaling"] == 1.5
    assert summary["step_sizes"]["vibration"]["added_mass_kg"] > 0.0
    assert "mass_scaling = 1.5" in (tmp_path / "scene.toml").read_text()


def test_precision_from_the_command_line_reaches_the_run(tmp_path):
    result = run_cli("--quick", "--cycles", "1", "--frequency", "50", "--precision", "float32",
                     "--no-progress", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr[-2000:]
    assert "(explicit, float32, mesh 0.03 m)" in result.stdout
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["inputs"]["precision"] == "float32"
    assert 'precision = "float32"' in (tmp_path / "scene.toml").read_text()


def test_auto_runs_the_choosers_fidelity(tmp_path):
    from seatfem.study.fidelity import choose_fidelity

    result = run_cli("--quick", "--cycles", "0", "--frequency", "50", "--integrator", "auto",
                     "--no-progress", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((tmp_path / "summary.json").read_text())
    chosen = choose_fidelity(50.0, cushion="saf6060", target=0.02, quick=True)
    assert summary["fidelity"]["requested"] == "auto"
    assert summary["fidelity"]["reason"] == chosen.reason
    assert summary["inputs"]["integrator"] == chosen.integrator
    assert summary["inputs"]["mesh_size_m"] == chosen.mesh_size_m


@pytest.mark.parametrize("text, words", [
    ("[scene\n", "not valid TOML"),
    ("[scene]\ngap = 0.01\n", "unknown key 'gap' in [scene]"),
    ("[run]\ncycles = -1\n", "[run] cycles = -1"),
], ids=["malformed", "unknown-key", "bad-value"])
def test_bad_scene_file_exits_2_with_one_line(tmp_path, text, words):
    path = tmp_path / "scene.toml"
    path.write_text(text)
    result = run_cli(str(path), "--out", str(tmp_path / "run"))
    assert result.returncode == 2
    one_error_line(result, words)
    assert not (tmp_path / "run").exists()


def test_missing_scene_file_exits_2(tmp_path):
    result = run_cli(str(tmp_path / "nowhere.toml"), "--out", str(tmp_path / "run"))
    assert result.returncode == 2
    one_error_line(result, "nowhere.toml' is not there")


def test_missing_out_exits_2():
    result = run_cli("--quick")
    assert result.returncode == 2
    one_error_line(result, "--out")


def test_unwritable_out_exits_2(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    paper = str(PAPER_SCENE_FILE)
    for args in (["--quick", "--out", "/proc/no_such_dir/run"], [paper, "--out", str(blocker)]):
        result = run_cli(*args)
        assert result.returncode == 2
        one_error_line(result, "out_dir")


def test_numerical_failure_exits_3_naming_time_and_element(tmp_path, monkeypatch, capsys):
    # a real failure: at ten times Earth's gravity the settle inverts a cushion element
    heavy = replace(PaperScene(), gravity_m_s2=100.0)
    real = run_module.run_case
    monkeypatch.setattr(run_module, "run_case", lambda **kw: real(**(kw | {"scene": heavy})))
    code = main(["run", "--quick", "--cycles", "0", "--no-progress", "--out", str(tmp_path)])
    assert code == 3
    line = capsys.readouterr().err.strip()
    assert "\n" not in line and line.startswith("seatfem: numerical failure")
    assert "t = " in line and "element" in line


def _wait_for_checkpoint(process, out, chunks, timeout=120.0):
    """Poll until the run in ``out`` has a checkpoint of at least ``chunks`` chunks; its count."""
    import pickle
    import time

    from seatfem.study.checkpoint import CHECKPOINT_NAME

    start = time.monotonic()
    while time.monotonic() - start < timeout and process.poll() is None:
        try:
            with open(out / CHECKPOINT_NAME, "rb") as stream:
                done = pickle.load(stream).chunks_done
        except (OSError, EOFError, pickle.UnpicklingError):
            done = -1
        if done >= chunks:
            return done
        time.sleep(0.02)
    raise AssertionError("the run ended or stalled before the checkpoint")


@pytest.mark.parametrize("how", ["SIGKILL", "SIGTERM", "SIGINT"])
def test_killed_run_resumes_to_the_same_result(tmp_path, how):
    # 6 cycles at 50 Hz; killed after the first cycle's checkpoint, then resumed
    import signal

    from seatfem.study.run import run_case

    case = ["--quick", "--cycles", "6", "--frequency", "50", "--cushion", "elastic15000",
            "--no-progress"]
    reference = run_case(cushion="elastic15000", frequency_hz=50.0, cycles=6, quick=True,
                         progress=False, out_dir=tmp_path / "reference")
    out = tmp_path / "killed"
    process = subprocess.Popen([sys.executable, "-m", "seatfem.cli", "run", *case, "--out",
                                str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    try:
        done = _wait_for_checkpoint(process, out, 4)
        process.send_signal(getattr(signal, how))
        _, stderr = process.communicate(timeout=60)
    finally:
        process.kill()
    assert done < 24, "the run finished before it was killed"
    if how != "SIGKILL":     # Ctrl-C, or a kill treated like it: exit 130 and the hint
        assert process.returncode == 130 and "--resume" in stderr, stderr[-2000:]
    resumed = run_cli(*case, "--resume", "--out", str(out))
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert resumed.stdout.startswith("resumed")
    assert (out / "history.csv").read_text() == (
        reference.out_dir / "history.csv").read_text()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["pressure_B"] == reference.summary["pressure_B"]
    assert summary["peaks"] == json.loads(json.dumps(reference.summary["peaks"]))


def test_settle_only_run_says_so_and_writes_no_nan(tmp_path, capsys):
    from seatfem.study.outputs import read_history

    assert main(["run", "--quick", "--cycles", "0", "--no-progress", "--out", str(tmp_path)]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert "0 cycles" in line and "settle only, no vibration" in line and "nan" not in line
    text = (tmp_path / "history.csv").read_text()
    assert "nan" not in text.lower()
    header, settled = (row.split(",") for row in text.splitlines()[:2])
    assert settled[header.index("time_step_s")] == ""           # no increment taken yet
    history = read_history(tmp_path / "history.csv")
    assert np.isnan(history["time_step_s"][0])
    assert np.isfinite(history["pressure_B_Pa"][0]) and history["pressure_B_Pa"][0] > 0.0
