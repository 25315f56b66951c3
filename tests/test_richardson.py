"""Richardson extrapolation on manufactured sequences with a known order and limit."""

import math

import pytest

from seatfem.errors import InputError
from seatfem.study.richardson import observed_order, richardson


@pytest.mark.parametrize("p", [0.6, 1.0, 2.0, 3.7])
@pytest.mark.parametrize("sizes", [(0.01, 0.02, 0.04), (0.008, 0.012, 0.02)])
def test_known_order_and_limit_are_recovered(p, sizes):
    limit, c = 3.5, -40.0
    values = [limit + c * h ** p for h in sizes]
    r = richardson(sizes, values)
    assert r.behaviour == "monotone"
    assert r.order == pytest.approx(p, rel=1e-8)
    assert r.extrapolated == pytest.approx(limit, rel=1e-10)


def test_order_of_unequal_ratios_is_not_the_equal_ratio_formula():
    """For h = 0.008/0.012/0.02 the naive ln(ε32/ε21)/ln(r) is off; the solved p is exact."""
    sizes = (0.008, 0.012, 0.02)
    values = [1.0 + h ** 2 for h in sizes]
    naive = math.log((values[2] - values[1]) / (values[1] - values[0])) / math.log(1.5)
    assert abs(naive - 2.0) > 0.2
    assert observed_order(sizes, values) == pytest.approx(2.0, rel=1e-9)


def test_gci_bounds_the_fine_error_when_a_higher_order_term_is_present():
    sizes = (0.01, 0.02, 0.04)
    values = [1.0 + h ** 2 + 10 * h ** 3 for h in sizes]
    r = richardson(sizes, values)
    assert 2.0 < r.order < 3.0
    true_error = abs(values[0] - 1.0) / values[0]
    assert true_error <= r.uncertainty
    assert r.relative_error(1.0) < true_error        # the extrapolation improves on the fine value


def test_the_sizes_may_come_in_any_order():
    a = richardson((0.04, 0.01, 0.02), (1.0016, 1.0001, 1.0004))
    b = richardson((0.01, 0.02, 0.04), (1.0001, 1.0004, 1.0016))
    assert a == b


def test_oscillatory_values_keep_the_finest_with_the_fine_difference():
    r = richardson((0.01, 0.02, 0.04), (1.00, 1.04, 0.90))
    assert r.behaviour == "oscillatory" and math.isnan(r.order)
    assert r.extrapolated == 1.00
    assert r.uncertainty == pytest.approx(1.25 * 0.04) and r.spread == pytest.approx(0.10)


def test_differences_that_do_not_shrink_are_not_extrapolated():
    """Differences that grow as h shrinks: a negative order, no extrapolation."""
    sizes = (0.01, 0.02, 0.04)
    values = [2.0, 1.8, 1.7]                  # |ε21| > |ε32|
    r = richardson(sizes, values)
    assert r.behaviour == "not converging" and r.order < 0
    assert r.extrapolated == 2.0 and r.uncertainty == pytest.approx(1.25 * 0.1)
    assert r.spread == pytest.approx(0.15)


@pytest.mark.parametrize("p", [0.2, 6.5])
def test_orders_outside_the_credible_band_are_not_extrapolated(p):
    sizes = (0.008, 0.012, 0.02)
    values = [1.0 - 0.1 * (h / 0.02) ** p for h in sizes]
    r = richardson(sizes, values)
    assert r.behaviour == "not asymptotic" and r.order == pytest.approx(p, rel=1e-8)
    assert r.extrapolated == values[0]
    assert r.uncertainty == pytest.approx(1.25 * abs(values[1] - values[0]) / values[0])
    assert richardson(sizes, values, orders=(0.1, 10.0)).behaviour == "monotone"


def test_constant_values_are_exact():
    r = richardson((1.0, 2.0, 3.0), (5.0, 5.0, 5.0))
    assert r.behaviour == "constant" and r.uncertainty == 0.0


@pytest.mark.parametrize("sizes, values, name", [
    ((0.01, 0.02), (1.0, 1.0), "sizes"),
    ((0.01, 0.01, 0.02), (1.0, 1.1, 1.2), "sizes"),
    ((0.0, 0.01, 0.02), (1.0, 1.1, 1.2), "sizes"),
    ((0.01, 0.02, 0.04), (1.0, float("nan"), 1.2), "values"),
    ((0.01, 0.02, 0.04), (1.0, 1.1), "values")])
def test_bad_input_names_the_parameter(sizes, values, name):
    with pytest.raises(InputError, match=f"^{name} = "):
        richardson(sizes, values)


@pytest.mark.parametrize("values, behaviour", [((1.0, 1.0, 1.1), "a pair equal"),
                                               ((1.0, 1.1, 1.1), "a pair equal"),
                                               ((1.0, 1.1, 1.0), "oscillatory")])
def test_no_order_says_why(values, behaviour):
    r = richardson((0.01, 0.02, 0.04), values)
    assert r.behaviour == behaviour and r.extrapolated == values[0]
