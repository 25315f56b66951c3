"""Analyses of steps: the whole state passes from an implicit settle to an explicit shake."""

import math

import numpy as np
import pytest

from seatfem.analysis import Analysis, Step
from seatfem.errors import InputError
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.newmark import HHT
from seatfem.integrators.quasi_static import QuasiStatic
from seatfem.integrators.step_control import StepControl
from seatfem.materials import saf6060
from seatfem.model import Harmonic
from seatfem.verification.integrators_fe import foam_block
from seatfem.verification.spring_chain import SpringChain


def test_settle_implicitly_then_shake_explicitly_hands_the_whole_state_on():
    model = foam_block(saf6060())
    seen = []
    steps = [Step("settle", 1.0, HHT(alpha=-0.3, step_control=StepControl(initial=0.01,
                                                                            maximum=0.05)),
                  output_interval=0.25),
             Step("shake", 0.05, CentralDifference(), output_interval=0.01)]
    result = Analysis(model, steps, on_output=lambda step, s: seen.append((step.name, s)),
                      quiet=True).run()
    settled, shaken = result.step_ends
    assert settled.time == pytest.approx(1.0) and shaken.time == pytest.approx(1.05)
    # the shake starts from the settled state: its first output is the settle's end, unchanged
    first_shake = next(s for name, s in seen if name == "shake")
    assert first_shake is settled
    assert first_shake.system_state is settled.system_state
    # the block still moves at 1 s; an implicit continuation from the same handed-over state
    # (small fixed increments) follows the same path as the explicit one
    implicit = Analysis(model, [Step("shake", 0.05, HHT(alpha=0.0, step_control=StepControl(
        initial=1e-3, fixed=True)))], quiet=True).run(start=settled).final
    moved = shaken.q[-2] - settled.q[-2]
    assert abs(moved) > 1e-5
    assert implicit.q[-2] - settled.q[-2] == pytest.approx(moved, rel=0.02)
    # increments and energies accumulate over the steps
    assert shaken.increment > settled.increment
    gravity_work = model.external_force(settled.q, 1.0) @ (shaken.q - settled.q)
    assert shaken.energy.external_work - settled.energy.external_work == pytest.approx(
        gravity_work, rel=1e-9)
    assert shaken.energy.drift < 0.02
    assert {name for name, _ in seen} == {"settle", "shake"}
    times = [s.time for name, s in seen if name == "settle"]
    assert times[0] == 0.0 and times[-1] == pytest.approx(1.0) and len(times) >= 5


def test_outputs_come_at_the_interval():
    chain = SpringChain(stiffness=[100.0], point_mass=[0.0, 1.0], fixed=[0])
    times = []
    Analysis(chain, [Step("free", 1.0, CentralDifference(max_time_step=0.007),
                          output_interval=0.1)],
             on_output=lambda step, s: times.append(s.time), quiet=True).run(q0=[0.0, 0.01])
    assert len(times) == 11  # the start, then the first increment past each 0.1 s, the end
    assert np.allclose(np.diff(times), 0.1, atol=0.007) and times[-1] == pytest.approx(1.0)


def test_a_step_coarser_than_the_output_interval_outputs_each_increment():
    chain = SpringChain(stiffness=[100.0], point_mass=[0.0, 1.0], fixed=[0])
    times = []
    Analysis(chain, [Step("free", 1.0, CentralDifference(), output_interval=0.1)],
             on_output=lambda step, s: times.append(s.time), quiet=True).run(q0=[0.0, 0.01])
    assert np.allclose(np.diff(times)[:-1], 0.18)  # 0.9 × 2/ω, one output per increment


def test_base_motion_through_quasi_static_explicit_and_implicit_steps():
    """A base-driven damped oscillator (ζ = 0.4, r = 0.5): a quasi-static hold, 3 s explicit,
    then one forcing period implicit; the last step's response has the transmissibility gain."""
    omega_n, zeta, r = 2 * math.pi, 0.4, 0.5
    base = Harmonic(amplitude=1e-3, frequency=r, start_time=0.0)
    chain = SpringChain(stiffness=[omega_n ** 2], damping=[2 * zeta * omega_n],
                        point_mass=[0.0, 1.0], driven=[0],
                        motion=lambda t: (base.value(t), base.rate(t), base.acceleration(t)))
    steps = [Step("hold", 0.1, QuasiStatic(step_control=StepControl(initial=0.05))),
             Step("explicit", 2.9, CentralDifference()),
             Step("implicit", 2.0, HHT(alpha=-0.05, step_control=StepControl(initial=0.01,
                                                                                fixed=True)),
                  output_interval=0.01)]
    samples = []
    Analysis(chain, steps, quiet=True,
             on_output=lambda step, s: samples.append((s.time, s.q[1]))
             if step.name == "implicit" else None).run()
    t, x = np.array(samples).T
    w = 2 * math.pi * r
    (a, b), *_ = np.linalg.lstsq(np.stack([np.sin(w * t), np.cos(w * t)], axis=1), x, rcond=None)
    two_zr = 2 * zeta * r
    gain = math.sqrt((1 + two_zr ** 2) / ((1 - r ** 2) ** 2 + two_zr ** 2))
    # transient left after 3 s: e^(−ζ ω_n 3) ≈ 5e-4
    assert math.hypot(a, b) / 1e-3 == pytest.approx(gain, rel=0.01)


def test_bad_steps_are_refused():
    chain = SpringChain(stiffness=[1.0], point_mass=[0.0, 1.0], fixed=[0])
    with pytest.raises(InputError, match="duration"):
        Step("s", 0.0, CentralDifference())
    with pytest.raises(InputError, match="duration"):
        Step("s", -1.0, CentralDifference())
    with pytest.raises(InputError, match="integrator"):
        Step("s", 1.0, "central difference")
    with pytest.raises(InputError, match="unique"):
        Analysis(chain, [Step("a", 1.0, CentralDifference()), Step("a", 1.0, CentralDifference())])
    with pytest.raises(InputError, match="steps"):
        Analysis(chain, [])


def test_energy_components_of_a_foam_settle():
    """The hourglass springs store energy, the balance closes, and the parts add up."""
    from seatfem.analysis import energy_components

    model = foam_block(saf6060())
    result = Analysis(model, [Step("settle", 0.2, CentralDifference())], quiet=True).run()
    parts = energy_components(result.final)
    assert parts["drift"] < 0.02 and parts["energy_growth"] < 2.0
    assert parts["hourglass_stored_J"] >= 0.0
    assert parts["bulk_viscosity_dissipated_J"] > 0.0        # the foam moved: it dissipated
    assert parts["strain_and_prony_J"] == pytest.approx(
        parts["internal_work_J"] - parts["hourglass_stored_J"] - parts["friction_dissipated_J"]
        - parts["contact_damping_work_J"] - parts["bulk_viscosity_dissipated_J"]
        - parts["viscous_hourglass_dissipated_J"])
    # gravity is constant: its work is exactly f_ext · (q − q0), with q0 = 0
    assert parts["external_work_J"] == pytest.approx(
        model.external_force(result.final.q, 0.2) @ result.final.q, rel=1e-9)


def test_progress_bar_shows_simulated_time_and_step(capsys):
    chain = SpringChain(stiffness=[100.0], point_mass=[0.0, 1.0], fixed=[0])
    Analysis(chain, [Step("free", 1.0, CentralDifference())]).run(q0=[0.0, 0.01])
    err = capsys.readouterr().err
    assert "free" in err and "1/1 s" in err


def test_quiet_analysis_prints_nothing(capsys):
    chain = SpringChain(stiffness=[100.0], point_mass=[0.0, 1.0], fixed=[0])
    Analysis(chain, [Step("free", 1.0, CentralDifference())], quiet=True).run(q0=[0.0, 0.01])
    assert capsys.readouterr().err == ""
