"""choose_fidelity: per-cushion tables, frequency bands, targets, quick runs and bad input."""

import pytest

from seatfem.errors import InputError
from seatfem.study.cushions import Cushion
from seatfem.study.fidelity import STUDY_CYCLES, Fidelity, choose_fidelity, table
from seatfem.study.fidelity_tables import TABLES

FREQUENCIES = (0.1, 1.0, 5.0, 10.0, 20.0, 30.0, 50.0)
CUSHIONS = [c.value for c in Cushion]


def test_every_cushion_has_its_own_table():
    assert set(TABLES) == set(Cushion)
    for cushion in CUSHIONS:
        assert table(cushion) is TABLES[Cushion(cushion)]


@pytest.mark.parametrize("cushion", CUSHIONS)
def test_slow_drives_are_implicit_and_fast_ones_explicit(cushion):
    assert choose_fidelity(0.1, cushion=cushion).integrator == "implicit"
    assert choose_fidelity(1.0, cushion=cushion).integrator == "implicit"
    assert choose_fidelity(50.0, cushion=cushion).integrator == "explicit"


@pytest.mark.parametrize("cushion", CUSHIONS)
def test_increments_only_for_implicit(cushion):
    for f in FREQUENCIES:
        chosen = choose_fidelity(f, cushion=cushion)
        assert (chosen.increments_per_cycle is None) == (chosen.integrator == "explicit")


def test_a_frequency_uses_the_nearest_measured_band_at_or_above_it():
    measured = table("saf6060")
    assert measured.band(0.1)[0] == 1.0 and measured.band(1.0)[0] == 1.0
    assert measured.band(5.0)[0] == 10.0 and measured.band(10.0)[0] == 10.0
    assert measured.band(15.0)[0] == 20.0 and measured.band(20.0)[0] == 20.0
    assert measured.band(30.0)[0] == 50.0 and measured.band(500.0)[0] == 50.0


@pytest.mark.parametrize("cushion", CUSHIONS)
@pytest.mark.parametrize("target", [0.02, 0.05, 0.2])
def test_the_choice_is_the_cheapest_measured_setting_within_the_target(cushion, target):
    measured = table(cushion)
    for f in FREQUENCIES:
        chosen = choose_fidelity(f, cushion=cushion, target=target)
        band = measured.band(f)
        checkable = max(target, band.reference_uncertainty)
        within = [s for s in band.settings if s.error <= checkable]
        cheapest = min(measured.run_cost_s(s, f, STUDY_CYCLES) for s in within)
        assert chosen.expected_error <= checkable
        assert chosen.expected_wall_s == pytest.approx(cheapest)
        assert ("uncertainty of the reference" in chosen.reason) == (checkable > target)


@pytest.mark.parametrize("cushion", CUSHIONS)
def test_explicit_cycles_are_priced_by_the_stable_step_and_hht_cycles_as_measured(cushion):
    """An explicit cycle costs (1/f)/Δt increments of the mesh's cost; a mass-scaled setting
    has its own, longer step (by less than its factor: the contact penalty and the elements next
    above the smallest bind too); HHT cycles are as measured."""
    measured = table(cushion)
    for band in measured.bands.values():
        for s in band.settings:
            mesh = measured.mesh_cost(s.mesh_size_m)
            if s.integrator == "explicit":
                assert s.cycle_s is None
                step = mesh.stable_step_s if s.stable_step_s is None else s.stable_step_s
                assert (s.stable_step_s is None) == (s.mass_scaling == 1.0)
                assert 1.0 <= step / mesh.stable_step_s <= 1.05 * s.mass_scaling
                assert measured.cycle_s(s, 20.0) == pytest.approx(
                    mesh.explicit_increment_s / (20.0 * step))
            else:
                assert s.mass_scaling == 1.0 and s.stable_step_s is None
                assert measured.cycle_s(s, 20.0) == s.cycle_s > 0.0


def test_a_mass_scaled_choice_says_so():
    """Wherever the chooser takes a mass-scaled setting its reason names the scaling, and the
    fidelity carries the factor a run then uses."""
    chosen = [choose_fidelity(f, cushion=c) for c in CUSHIONS for f in FREQUENCIES]
    for fidelity in chosen:
        assert ("mass scaling" in fidelity.reason) == (fidelity.mass_scaling > 1.0)
        assert fidelity.mass_scaling == 1.0 or fidelity.integrator == "explicit"


def test_the_reason_is_one_sentence_naming_the_method():
    for cushion in CUSHIONS:
        for f in FREQUENCIES:
            chosen = choose_fidelity(f, cushion=cushion)
            assert chosen.reason.endswith(".") and ". " not in chosen.reason
            assert chosen.reason.startswith("HHT") == (chosen.integrator == "implicit")
            assert "nan" not in chosen.reason


def test_a_looser_target_never_costs_more():
    for cushion in CUSHIONS:
        for f in FREQUENCIES:
            tight = choose_fidelity(f, cushion=cushion, target=0.02)
            loose = choose_fidelity(f, cushion=cushion, target=0.5)
            assert loose.expected_wall_s <= tight.expected_wall_s


def test_quick_uses_the_coarsest_measured_mesh_whatever_the_target():
    for cushion in CUSHIONS:
        for f in FREQUENCIES:
            chosen = choose_fidelity(f, cushion=cushion, quick=True, target=1e-9)
            coarsest = max(s.mesh_size_m for s in table(cushion).band(f).settings)
            assert chosen.mesh_size_m == coarsest and "quick" in chosen.reason


def test_expected_wall_time_grows_with_cycles_and_the_choice_does_not_change():
    few, many = choose_fidelity(20.0, cycles=2), choose_fidelity(20.0, cycles=50)
    assert (few.integrator, few.mesh_size_m) == (many.integrator, many.mesh_size_m)
    assert few.expected_wall_s < many.expected_wall_s


def test_the_cushion_name_is_case_insensitive_and_fidelity_is_frozen():
    assert choose_fidelity(1.0, cushion="ELASTIC20000") == choose_fidelity(1.0, cushion="elastic20000")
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


def test_an_unmeasured_mesh_is_refused_naming_the_measured_ones():
    with pytest.raises(InputError, match="^mesh_size = 0.5 is not allowed: must be one of"):
        table("saf6060").mesh_cost(0.5)


def test_a_target_below_every_checkable_setting_is_refused(monkeypatch):
    import seatfem.study.fidelity_tables as tables
    from seatfem.study.fidelity_measurements import Band, CushionTable, MeshCost, Setting
    strict = CushionTable((MeshCost(0.03, 6e-5, 2e-3, 0.05, 1.5),),
                          {float("inf"): Band(20.0, (Setting("explicit", 0.03, None, 0.04),), 0.01)})
    monkeypatch.setitem(tables.TABLES, Cushion.SAF6060, strict)
    assert choose_fidelity(20.0, target=0.05).expected_error == 0.04
    with pytest.raises(InputError, match="^target = 0.02 is not allowed: the best setting measured "
                                         "at 20 Hz reaches 4.00%"):
        choose_fidelity(20.0, target=0.02)


def test_a_target_below_the_references_uncertainty_is_held_at_it():
    """SAF 6060 at 20 Hz: the reference is uncertain by more than 1 %, so a 1 % target picks
    the cheapest setting within that uncertainty and says so."""
    band = table("saf6060").band(20.0)
    assert band.reference_uncertainty > 0.01
    chosen = choose_fidelity(20.0, target=0.01)
    assert chosen.expected_error <= band.reference_uncertainty
    assert f"{band.reference_uncertainty:.1%} uncertainty of the reference" in chosen.reason


def test_no_measured_setting_claims_to_be_exact():
    """The reference runs are not offered: their error is not measured."""
    assert all(s.error > 0 for t in TABLES.values() for band in t.bands.values()
               for s in band.settings)


def test_the_tables_offer_no_mass_scaling_but_1_5():
    """Factor 2 was measured but moved a 50-cycle result by 2.7 % (bench/speed_accuracy_tables.py,
    OFFERED_MASS_SCALING): the tables offer 1 and 1.5 only, and 1.5 only to explicit settings."""
    offered = {(s.integrator, s.mass_scaling) for t in TABLES.values()
               for band in t.bands.values() for s in band.settings}
    assert {k for _, k in offered} == {1.0, 1.5}
    assert ("implicit", 1.5) not in offered
