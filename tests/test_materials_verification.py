"""Every material verification problem passes (the same functions `seatfem verify` runs)."""

import pytest

from seatfem.materials import muscle, muscle_polynomial
from seatfem.materials.stability import stable_ranges
from seatfem.verification import drucker, prony
from seatfem.verification.drucker import incompressible_limits, nearly_incompressible_muscle
from seatfem.verification.materials import PROBLEMS as MATERIAL_PROBLEMS

PROBLEMS = MATERIAL_PROBLEMS + prony.PROBLEMS + drucker.PROBLEMS


@pytest.mark.parametrize("problem", PROBLEMS, ids=lambda p: p.__name__)
def test_problem_passes(problem):
    record = problem()
    assert record.passed, f"{record.name}: error {record.error:.3g} > {record.tolerance:g} ({record.note})"


def test_muscle_drucker_ranges_match_incompressible_calculation_in_the_limit():
    """Cross-check: with D1 → 0 the compressible check of every mode converges to the J = 1
    calculation written from the energy alone; the limits move by O(D1), 1e-3 is ~3× the shift
    observed at K0/μ0 = 10⁶."""
    ranges = {r.mode: r for r in stable_ranges(nearly_incompressible_muscle())}
    for mode in ("uniaxial", "equibiaxial", "planar"):
        low, high = incompressible_limits(muscle_polynomial(), mode)
        assert ranges[mode].lower == pytest.approx(low, abs=1e-3)
        assert ranges[mode].upper == pytest.approx(high, abs=1e-3)


def test_muscle_drucker_band_is_reported_and_within_the_expected_band():
    """The real (compressible, ν0 ≈ 0.45) muscle is stable only in a band; in planar tension and
    compression the band edges lie in the 25–33 % quoted for this material."""
    ranges = {r.mode: r for r in stable_ranges(muscle())}
    for r in ranges.values():
        print(r.describe())
        assert r.lower_found and r.upper_found
    assert 0.25 <= -ranges["planar"].lower <= 0.33
    assert 0.25 <= ranges["planar"].upper <= 0.33
