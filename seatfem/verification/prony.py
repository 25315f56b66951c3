"""Verification of the finite-strain Prony series against linear viscoelastic theory.

The relaxation function ``g_R(t) = 1 − Σ g_i (1 − e^(−t/τ_i))``, the complex modulus ratio
``1 − Σ g_i/(1 + iωτ_i)`` and the order of accuracy of the recursive update.
"""

from __future__ import annotations

import numpy as np

from seatfem.materials import NeoHookean, Viscoelastic, driver, muscle, saf6060
from seatfem.verification.record import Record

def prony_step_relaxation():
    """Step strain (confined compression to λ = 0.5) on SAF 6060: σ(t)/σ(0⁺) follows g_R(t)."""
    m = saf6060()
    times = np.concatenate([np.linspace(0.0, 0.05, 51)[1:], np.linspace(0.05, 1.0, 40)[1:]])
    h = driver.step_relaxation(m, np.diag([1.0, 0.5, 1.0]), np.concatenate([[0.0], times]))
    ratio = h.cauchy[1:, 1, 1] / h.cauchy[0, 1, 1]
    expected = m.relaxation(h.times[1:])
    error = float(np.abs(ratio - expected).max())
    return Record("prony_step_relaxation", error, 0.0, 1e-6, error=error,
                  note="max |σ_yy(t)/σ_yy(0+) − g_R(t)|, t ≤ 1 s, finite strain (k_i = g_i)")


def prony_complex_modulus():
    """Harmonic simple shear: ``G*(ω)/G₀ = 1 − Σ g_i/(1 + iωτ_i)`` at four frequencies."""
    m = Viscoelastic(NeoHookean(1e3, 1e4, 1.0), g=[0.3003, 0.1997], tau=[0.010014, 0.1002],
                     moduli="instantaneous")
    frequencies = np.array([0.5, 1.6, 5.0, 16.0])
    storage, loss = driver.frequency_sweep(m, frequencies, steps_per_cycle=100)
    expected = m.complex_modulus_ratio(2 * np.pi * frequencies)
    error = float((np.abs((storage + 1j * loss) / m.shear_modulus - expected) / np.abs(expected)).max())
    return Record("prony_complex_modulus", error, 0.0, 5e-3, error=error,
                  note="max relative |G*/G0 − (1 − Σ g_i/(1 + iωτ_i))| at 0.5, 1.6, 5, 16 Hz, γ0 = 1e-5")


def prony_second_order_rate():
    """Observed order of accuracy in Δt of the recursive update for a smooth confined history."""
    m = muscle()
    period = 1.0

    def final_stress(steps):
        t = np.linspace(0.0, period, steps + 1)
        h = driver.confined(m, 1.0 - 0.2 * np.sin(np.pi * t / period) ** 2, t)
        return h.cauchy[-1, 1, 1], h.cauchy[steps // 2, 1, 1]

    reference = np.array(final_stress(2560))
    errors = [np.abs(np.array(final_stress(n)) - reference).max() for n in (20, 40, 80)]
    rate = float(np.log2(errors[1] / errors[2]))
    return Record("prony_second_order_rate", rate, 2.0, 0.1, error=abs(rate - 2.0),
                  note=f"errors at Δt = T/20, T/40, T/80: {errors[0]:.3g}, {errors[1]:.3g}, {errors[2]:.3g} Pa "
                       "vs T/2560; rate from the last two")



PROBLEMS = [prony_step_relaxation, prony_complex_modulus, prony_second_order_rate]
