"""choose_fidelity: the rule's frequency bands, targets, quick runs and bad input."""

import pytest

from seatfem.errors import InputError
from seatfem.study.fidelity import (MEASURED, STUDY_CYCLES, Fidelity, band, choose_fidelity,
                                    run_cost_s)

FREQUENCIES = (0.1, 1.0, 10.0, 20.0, 30.0, 50.0)


def test_slow_drives_are_implicit_and_fast_ones_explicit():
    assert choose_fidelity(0.1).integrator == "implicit"
    assert choose_fidelity(1.0).integrator == "implicit"
    assert choose_fidelity(50.0).integrator == "explicit"


def test_increments_only_for_implicit():
    for f in FREQUENCIES:
        chosen = choose_fidelity(f)
        assert (chosen.increments_per_cycle is None) == (chosen.integrator == "explicit")


def test_a_frequency_uses_the_nearest_measured_band_at_or_above_it():
    assert band(0.1)[0] == 1.0 and band(1.0)[0] == 1.0
    assert band(10.0)[0] == 20.0 and band(20.0)[0] == 20.0
    assert band(30.0)[0] == 50.0 and band(500.0)[0] == 50.0


@pytest.mark.parametrize("target", [0.02, 0.05, 0.2])
def test_the_choice_is_the_cheapest_measured_setting_within_the_target(target):
    for f in FREQUENCIES:
        chosen = choose_fidelity(f, target=target)
        _, settings = band(f)
        within = [s for s in settings if s.error <= target]
        cheapest = min(run_cost_s(s, f, STUDY_CYCLES) for s in within)
        assert chosen.expected_error <= target
        assert chosen.expected_wall_s == pytest.approx(cheapest)


def test_the_reason_is_one_sentence_naming_the_method():
    for f in FREQUENCIES:
        chosen = choose_fidelity(f)
        assert chosen.reason.endswith(".") and ". " not in chosen.reason
        assert chosen.reason.startswith("HHT") == (chosen.integrator == "implicit")


def test_a_looser_target_never_costs_more():
    for f in FREQUENCIES:
        tight, loose = choose_fidelity(f, target=0.02), choose_fidelity(f, target=0.5)
        assert loose.expected_wall_s <= tight.expected_wall_s


def test_quick_uses_the_coarsest_measured_mesh_whatever_the_target():
    for f in FREQUENCIES:
        chosen = choose_fidelity(f, quick=True, target=1e-9)
        coarsest = max(s.mesh_size_m for s in band(f)[1])
        assert chosen.mesh_size_m == coarsest and "quick" in chosen.reason


def test_expected_wall_time_grows_with_cycles_and_the_choice_does_not_change():
    few, many = choose_fidelity(20.0, cycles=2), choose_fidelity(20.0, cycles=50)
    assert (few.integrator, few.mesh_size_m) == (many.integrator, many.mesh_size_m)
    assert few.expected_wall_s < many.expected_wall_s


def test_every_cushion_is_accepted_and_fidelity_is_frozen():
    for cushion in ("saf6060", "elastic15000", "ELASTIC20000"):
        assert isinstance(choose_fidelity(1.0, cushion=cushion), Fidelity)
    with pytest.raises(AttributeError):
        choose_fidelity(1.0).integrator = "explicit"


@pytest.mark.parametrize("kwargs, name", [
    ({"frequency_hz": 0.0}, "frequency_hz"), ({"frequency_hz": -1.0}, "frequency_hz"),
    ({"frequency_hz": float("nan")}, "frequency_hz"),
    ({"frequency_hz": 1.0, "target": 0.0}, "target"),
    ({"frequency_hz": 1.0, "target": 1.5}, "target"),
    ({"frequency_hz": 1.0, "cushion": "memory foam"}, "cushion"),
    ({"frequency_hz": 1.0, "cycles": -1}, "cycles"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    with pytest.raises(InputError, match=f"^{name} = "):
        choose_fidelity(**kwargs)


def test_a_target_below_every_measured_setting_is_refused():
    best = min(s.error for s in MEASURED[20.0][1])
    with pytest.raises(InputError, match="^target = .*best setting measured at 20 Hz"):
        choose_fidelity(20.0, target=best / 2)


def test_no_measured_setting_claims_to_be_exact():
    """The reference runs are not offered: their error is not measured."""
    assert all(s.error > 0 for _, settings in MEASURED.values() for s in settings)
