"""The five claim checks on synthetic summaries that make each claim hold, fail and be missing."""

import pytest

from seatfem.study import claims
from seatfem.study.claims import ClaimCheck, check_claims, claims_markdown

CUSHIONS = ("saf6060", "elastic15000", "elastic20000")


def summary(a=1000.0, b=2000.0, mises=5000.0, amplitude=500.0, peak_to_peak=None):
    """A summary dict with just the fields the claims read (Pa)."""
    return {"peaks": {"vibration": {"pressure_A_Pa": {"max": a, "min": 0.0},
                                    "pressure_B_Pa": {"max": b, "min": 0.0},
                                    "mises_IT_Pa": {"max": mises, "min": 0.0}}},
            "pressure_B": {"amplitude_Pa": amplitude,
                           "peak_to_peak_Pa": 2 * amplitude if peak_to_peak is None
                           else peak_to_peak}}


def study(frequency, **per_cushion):
    """``{(cushion, frequency): summary(**kwargs)}`` for the three cushions."""
    return {(c, float(frequency)): summary(**per_cushion[c]) for c in CUSHIONS}


# ---- claim 1: lowest pressure at A and B at 20 Hz
def test_claim1_holds_fails_and_is_not_run():
    good = study(20, saf6060=dict(a=900, b=1900), elastic15000=dict(a=1000, b=2000),
                 elastic20000=dict(a=1100, b=2100))
    check = claims.lowest_pressure_at_20hz(good)
    assert check.holds is True and check.number == 1 and check.note == ""
    assert "0.9 kPa" in check.ours and "2.1 kPa" in check.ours
    bad = study(20, saf6060=dict(a=1050, b=1900), elastic15000=dict(a=1000, b=2000),
                elastic20000=dict(a=1100, b=2100))
    check = claims.lowest_pressure_at_20hz(bad)
    assert check.holds is False and "at A SAF 6060 is not below Elastic 15000" in check.note
    del good["elastic20000", 20.0]
    check = claims.lowest_pressure_at_20hz(good)
    assert check.holds is None and check.ours == "not run: elastic20000_20hz"


# ---- claim 2: von Mises near the IT 30–37 % lower (band 25–42 %)
def test_claim2_band_edges():
    def at(saf):
        return claims.mises_reduction_at_20hz(
            study(20, saf6060=dict(mises=saf), elastic15000=dict(mises=10000.0),
                  elastic20000=dict(mises=10000.0)))
    assert at(6700.0).holds is True            # 33 % lower
    assert at(5810.0).holds is True            # 41.9 %: just inside the band
    assert at(5700.0).holds is False           # 43 %
    assert at(7600.0).holds is False and "24.0 %" in at(7600.0).note
    assert "33.0 % (Elastic 15000)" in at(6700.0).ours
    check = claims.mises_reduction_at_20hz({})
    assert check.holds is None and "saf6060_20hz" in check.ours


# ---- claim 3: 1 Hz peak-to-peak of B in [0.01, 0.08] kPa for every cushion
def test_claim3_holds_fails_and_is_not_run():
    ok = dict(amplitude=15.0)                  # peak-to-peak 30 Pa
    good = study(1, saf6060=ok, elastic15000=ok, elastic20000=dict(amplitude=30.0))
    assert claims.small_variation_at_1hz(good).holds is True
    bad = study(1, saf6060=ok, elastic15000=ok, elastic20000=dict(amplitude=45.0))   # 90 Pa
    check = claims.small_variation_at_1hz(bad)
    assert check.holds is False and "Elastic 20000 0.09 kPa" in check.note
    good["saf6060", 1.0]["pressure_B"]["peak_to_peak_Pa"] = None      # no cycles: JSON null
    assert claims.small_variation_at_1hz(good).holds is None


# ---- claim 4: 10 and 20 Hz SAF amplitude ~0.15 kPa and 58–90 % below the elastic ones
def test_claim4_needs_both_frequencies_and_both_conditions():
    def pair(saf, elastic=1000.0):
        out = {}
        for f in (10, 20):
            out |= study(f, saf6060=dict(amplitude=saf), elastic15000=dict(amplitude=elastic),
                         elastic20000=dict(amplitude=elastic))
        return out
    assert claims.low_amplitude_at_10_and_20hz(pair(150.0)).holds is True       # 85 % lower
    too_large = claims.low_amplitude_at_10_and_20hz(pair(350.0, elastic=3000.0))
    assert too_large.holds is False and "0.35 kPa at 10 Hz" in too_large.note
    not_lower = claims.low_amplitude_at_10_and_20hz(pair(150.0, elastic=200.0))   # 25 % lower
    assert not_lower.holds is False and "25.0 % against Elastic 15000" in not_lower.note
    one_missing = pair(150.0)
    del one_missing["saf6060", 10.0]
    check = claims.low_amplitude_at_10_and_20hz(one_missing)
    assert check.holds is None and check.ours == "not run: saf6060_10hz"


# ---- claim 5: 50 Hz SAF amplitude ~1.2 kPa and above both elastic ones
def test_claim5_holds_fails_and_is_not_run():
    def at(saf, elastic):
        return claims.high_amplitude_at_50hz(
            study(50, saf6060=dict(amplitude=saf), elastic15000=dict(amplitude=elastic),
                  elastic20000=dict(amplitude=elastic)))
    assert at(1200.0, 800.0).holds is True
    assert at(1200.0, 1300.0).holds is False
    assert "outside the band" in at(3000.0, 800.0).note
    assert claims.high_amplitude_at_50hz({}).holds is None


def test_a_nan_amplitude_counts_as_not_run():
    nan = study(50, saf6060=dict(amplitude=float("nan")), elastic15000={}, elastic20000={})
    check = claims.high_amplitude_at_50hz(nan)
    assert check.holds is None and check.ours == "not run: saf6060_50hz"


def test_a_case_without_vibration_counts_as_not_run():
    settled_only = study(20, saf6060={}, elastic15000={}, elastic20000={})
    settled_only["saf6060", 20.0]["peaks"] = {"settle": {}}
    check = claims.lowest_pressure_at_20hz(settled_only)
    assert check.holds is None and check.ours == "not run: saf6060_20hz"


def test_check_claims_in_order_and_markdown():
    checks = check_claims({})
    assert [c.number for c in checks] == [1, 2, 3, 4, 5]
    assert all(c.holds is None for c in checks)
    text = claims_markdown(checks + [ClaimCheck(6, "a | b", "k", "x", False, "why")])
    lines = text.strip().splitlines()
    assert len(lines) == 2 + 6 and lines[0].startswith("| # | claim")
    assert lines[-1] == "| 6 | a \\| b | k | x | does not hold: why |"


@pytest.mark.parametrize("check", claims.CLAIMS)
def test_every_claim_states_its_criterion(check):
    result = check({})
    assert result.claim and result.criterion and result.claim != result.criterion


def test_cases_on_different_meshes_are_named_and_flag_the_off_target_claim():
    runs = study(20, saf6060=dict(mises=6700.0), elastic15000=dict(mises=10000.0),
                 elastic20000=dict(mises=10000.0))
    for (cushion, _), s in runs.items():
        s["inputs"] = {"mesh_size_m": 0.012, "integrator": "explicit", "increments_per_cycle": None}
    alike = {c.number: c for c in check_claims(runs)}
    assert "runs:" not in alike[1].ours and alike[2].note == ""
    runs["elastic20000", 20.0]["inputs"] = {"mesh_size_m": 0.03, "integrator": "implicit",
                                            "increments_per_cycle": 20}
    mixed = {c.number: c for c in check_claims(runs)}
    assert ("(runs: 20 Hz: SAF 6060 12 mm explicit, Elastic 15000 12 mm explicit, "
            "Elastic 20000 30 mm HHT/20)") in mixed[1].ours
    assert "different meshes" not in mixed[1].note and mixed[2].holds is True
    assert "different meshes" in mixed[2].note and "not under the accuracy target" in mixed[2].note
    assert "runs:" not in mixed[3].ours                  # claim 3 compares 1 Hz runs: not run here
