"""The run summary's energy check: the balance error against the 1 % limit."""

from seatfem.study.run_summary import ENERGY_ERROR_LIMIT, energy_check


def _rows(errors, scale=10.0):
    return [{"energy_error_J": e, "energy_scale_J": scale} for e in errors]


def test_energy_check_reports_the_largest_error_against_the_peak_and_the_limit():
    check = energy_check(_rows([0.0, -0.05, 0.02]))
    assert check["max_abs_error_J"] == 0.05 and check["peak_energy_J"] == 10.0
    assert check["error_fraction"] == 0.005 and check["within_limit"]
    assert check["limit_fraction"] == ENERGY_ERROR_LIMIT == 0.01
    assert not energy_check(_rows([0.0, 0.37]))["within_limit"]      # 3.7 % of the peak
