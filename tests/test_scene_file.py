"""Scene files: the shipped paper scene, the round trip through text, and every kind of bad file."""

from dataclasses import fields, replace

import pytest

from seatfem.errors import InputError
from seatfem.scene import PaperScene
from seatfem.study.run_inputs import Sampling
from seatfem.study.scene_file import PAPER_SCENE_FILE, SceneFile, load_scene_file, scene_file_text
from seatfem.study.scene_layout import MOVED, SCENE_GROUPS, SCENE_KEYS

#: The run keywords when a file sets nothing: run_case's defaults and the scene's 50 cycles.
DEFAULT_RUN = {"cushion": "saf6060", "frequency_hz": 20.0, "cycles": 50, "mesh_size": None,
               "integrator": "explicit", "increments_per_cycle": None, "element": "quad",
               "penalty_scale": 10.0, "prony": True, "moduli": "long-term",
               "accuracy_target": 0.02, "mass_scaling": None, "precision": "float64",
               "quick": False}


def write(tmp_path, text, name="scene.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_paper_file_is_the_defaults(tmp_path):
    paper = load_scene_file(PAPER_SCENE_FILE)
    assert paper == SceneFile(PaperScene(), DEFAULT_RUN, Sampling())
    assert load_scene_file(write(tmp_path, "")) == paper          # an empty file: all defaults


def test_every_scene_field_has_one_place():
    grouped = [key for _, keys in SCENE_GROUPS for key in keys]
    assert sorted(grouped) == sorted(SCENE_KEYS) and len(set(grouped)) == len(grouped)
    assert set(SCENE_KEYS) | set(MOVED) == {f.name for f in fields(PaperScene)}
    text = PAPER_SCENE_FILE.read_text()
    for key in list(SCENE_KEYS) + list(MOVED):
        assert f"\n{key} = " in text or f"\n# {key} =" in text, key   # set, or shown unset


def test_round_trip_through_text(tmp_path):
    scene = replace(PaperScene(), it_mass_kg=0.1 + 0.2 + 30.0, friction=0.4, gap_m=1e-3 / 3,
                    frequencies_hz=(0.5, 2.0), elastic_cushion_prony=False, n_cycles=7,
                    n_amplitude_cycles=3, moduli="instantaneous", settle_time_s=12.5)
    run = {"cushion": "elastic15000", "frequency_hz": 1.0 / 3.0, "cycles": 3,
           "mesh_size": 0.02, "integrator": "implicit", "increments_per_cycle": 40,
           "element": "tri", "penalty_scale": 3.5, "prony": False, "moduli": "instantaneous",
           "accuracy_target": 0.05, "mass_scaling": None, "precision": "float64",
           "quick": True}
    sampling = Sampling(20, 4, 2)
    back = load_scene_file(write(tmp_path, scene_file_text(scene, run, sampling, "a header")))
    assert back == SceneFile(scene, run, sampling)
    assert back.run_kwargs() == {"scene": scene, **run, "sampling": sampling}


def test_writing_refuses_what_a_file_cannot_hold():
    with pytest.raises(InputError, match="'out_dir' is not allowed in a scene file"):
        scene_file_text(PaperScene(), {"out_dir": "x"}, Sampling())
    with pytest.raises(InputError, match="moduli = 'instantaneous' .*'long-term'"):
        scene_file_text(PaperScene(), {"moduli": "instantaneous"}, Sampling())


@pytest.mark.parametrize("text, words", [
    ("[sceen]\n", r"unknown table \[sceen\]: did you mean 'scene'\? allowed tables are scene, "),
    ("[scene]\ngap = 0.01\n", r"unknown key 'gap' in \[scene\]: did you mean 'gap_m'\? "
                              r"allowed keys are body_length_m, "),
    ("[run]\nfrequency = 1.0\n", r"unknown key 'frequency' in \[run\]: did you mean "
                                 r"'frequency_hz'\?"),
    ("[scene]\nmesh_size_m = 0.01\n", r"mesh_size_m lives in \[run\]"),
    ("cycles = 3\n", r"key 'cycles' is outside any table"),
    ("scene = 3\n", r"\[scene\] must be a table"),
    ('[scene]\ngap_m = "1 cm"\n', r"\[scene\] gap_m = '1 cm' is not allowed: must be a number"),
    ("[scene]\ngap_m = true\n", r"\[scene\] gap_m = True is not allowed: must be a number"),
    ("[run]\ncycles = 1.5\n", r"\[run\] cycles = 1.5 is not allowed: must be an integer"),
    ('[scene]\nfrequencies_hz = [1, "a"]\n', r"frequencies_hz = .* must be a list of numbers"),
    ("[materials]\nprony = 1\n", r"\[materials\] prony = 1 is not allowed: must be true or false"),
    ("[scene]\ngap_m = -0.01\n", r"\[scene\] gap_m = -0.01 is not allowed: must be >= 0.0"),
    ("[run]\nfrequency_hz = 0\n", r"\[run\] frequency_hz = 0.0 is not allowed: must be > 0.0"),
    ("[run]\nsettle_time_s = 0\n", r"\[run\] settle_time_s = 0.0 is not allowed"),
    ("[run]\nmesh_size_m = 0.5\n", r"\[run\] mesh_size_m = 0.5 is not allowed: .*<= 0.08"),
    ('[run]\nelement = "hex"\n', r"\[run\] element = 'hex' is not allowed: must be one of"),
    ('[materials]\ncushion = "memory"\n', r"\[materials\] cushion = 'memory' is not allowed"),
    ('[materials]\nmoduli = "short"\n', r"\[materials\] moduli = 'short' is not allowed"),
    ("[contact]\npenalty_scale = -1\n", r"\[contact\] penalty_scale = -1.0 is not allowed"),
    ("[outputs]\nframes_per_cycle = 3\n", r"\[outputs\] frames_per_cycle = 3 is not allowed: "
                                          r"must divide outputs_per_cycle = 40"),
    ("[run]\nincrements_per_cycle = 20\n", r"\[run\] increments_per_cycle = 20 is not allowed "
                                           r"with integrator = 'explicit'"),
    ("[scene]\ngap_m = 0.01\ngap_m = 0.02\n", r"not valid TOML: .*\(at line 3, column"),
    ("[scene\n", r"not valid TOML: .*\(at line 1, column 7\)"),
])
def test_bad_file_names_file_table_and_key(tmp_path, text, words):
    path = write(tmp_path, text)
    with pytest.raises(InputError, match=words) as caught:
        load_scene_file(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: ") and "\n" not in message


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match=r"scene file '.*nowhere.toml' is not there"):
        load_scene_file(tmp_path / "nowhere.toml")


def test_written_cycles_default_is_what_a_read_fills_in():
    from seatfem.scene import PaperScene
    from seatfem.study.run_inputs import Sampling
    from seatfem.study.scene_file import scene_file_text

    def cycles_line(run):
        return [line for line in scene_file_text(PaperScene(), run, Sampling()).splitlines()
                if line.startswith("cycles")]
    assert cycles_line({}) == ["cycles = 50  # 0: settle only"]          # the scene's n_cycles
    assert cycles_line({"quick": True}) == ["cycles = 2  # 0: settle only"]
