# # Tutorial 1 — Materials at a single point
#
# **What you will learn.** How the four materials of the seat study (the SAF 6060 foam, the two
# linear elastic cushions and the buttock–thigh muscle) respond to the same deformation; why a
# large-strain model must be chosen with care (Saint Venant–Kirchhoff collapses in compression);
# where a hyperelastic law is *Drucker stable*; how a Prony series makes a material relax and
# stiffen with frequency; and how constants are fitted to test data.
#
# **What you should know already.** Stress and strain in 3D, the deformation gradient
# $F = \partial x/\partial X$, the idea of a strain-energy function $W(F)$, and a little complex
# arithmetic. No finite elements yet: everything here happens at *one material point* under a
# homogeneous deformation.
#
# Set `SEATFEM_QUICK=1` to run this notebook in its quick mode (fewer samples).

# +
import os

import matplotlib.pyplot as plt
import numpy as np

from seatfem.materials import (Hyperfoam, LinearElastic, NeoHookean, SaintVenantKirchhoff, elastic15000,
                               elastic20000, muscle, muscle_polynomial, saf6060, saf6060_foam)
from seatfem.materials import driver
from seatfem.materials.fitting import fit_hyperfoam
from seatfem.materials.modes import nominal_stress
from seatfem.materials.stability import stable_ranges
from seatfem.verification.materials import measured_small_strain_constants

QUICK = os.environ.get("SEATFEM_QUICK") == "1"
SAMPLES = 40 if QUICK else 200
# -

# ## 1. Four materials, their small-strain constants
#
# Each preset is a function that returns a ready material (SI units throughout). With a Prony
# series the hyperelastic constants are the **long-term** (fully relaxed) moduli; the
# instantaneous response is stiffer by $1/(1-\sum g_i)$. At small strain every isotropic law
# reduces to two numbers, the shear modulus $\mu_0$ and the bulk modulus $K_0$, from which
# $E_0 = 9K_0\mu_0/(3K_0+\mu_0)$ and $\nu_0 = (3K_0-2\mu_0)/(2(3K_0+\mu_0))$.
# `measured_small_strain_constants` measures them on the material itself (tangent at $F = I$).

# +
bases = {"SAF 6060 foam": saf6060_foam(), "Elastic 15000": elastic15000(prony=False),
         "Elastic 20000": elastic20000(prony=False), "muscle": muscle_polynomial()}
print(f"{'material':15s} {'mu0 kPa':>8s} {'K0 kPa':>8s} {'E0 kPa':>8s} {'nu0':>6s} {'rho':>6s}")
for name, m in bases.items():
    mu0, K0, E0, nu0 = measured_small_strain_constants(m)
    print(f"{name:15s} {mu0/1e3:8.2f} {K0/1e3:8.2f} {E0/1e3:8.2f} {nu0:6.3f} {m.density:6.0f}")
# -

# The foam's Poisson ratio is almost zero: squeezed, it hardly bulges sideways, because its
# cells collapse instead. The muscle is nearly incompressible ($\nu_0 \approx 0.45$) and about
# ten times stiffer than the cushions.
#
# ## 2. Compression curves
#
# A cushion under a seated person is compressed through its thickness while its neighbours stop
# it from spreading: *confined* compression, $F = \mathrm{diag}(1, \lambda, 1)$. A free cylinder
# of foam in a test machine is in *uniaxial* compression (lateral faces stress free). The
# function `nominal_stress(material, mode, strain)` returns the nominal (first Piola–Kirchhoff)
# stress $P = $ force / undeformed area, of the loaded direction, for a nominal strain
# $\varepsilon = \lambda - 1$.

# +
strain = np.linspace(-0.8, -0.01, SAMPLES)
fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
for ax, mode in zip(axes, ("uniaxial", "confined")):
    for name, m in bases.items():
        ax.plot(-strain, -nominal_stress(m, mode, strain, on_failure="nan") / 1e3, label=name)
    ax.set(title=f"{mode} compression", xlabel="compressive strain  1 − λ", yscale="log",
           ylim=(0.1, 300))
axes[0].set_ylabel("nominal stress −P (kPa)")
axes[0].legend()
plt.tight_layout()
plt.show()
# -

# Read the curves on the log scale. At small strain the three cushions are alike
# ($E_0$ = 15, 17 and 20 kPa). Beyond a few per cent the foam enters a long *plateau* near
# 1 kPa (its cell walls buckle), then stiffens slowly as the cells close; the elastic cushions
# keep climbing and carry about ten times the foam's stress at 50 %. Confinement hardly matters for the foam (ν ≈ 0) but stiffens the
# elastic cushions (ν = 0.3) and, much more, the nearly incompressible muscle.
#
# The material-point driver `seatfem.materials.driver` calls a material exactly as an element
# does (F, state, Δt → P, new state) and finds the stress-free directions by Newton's method.
# Here it shows the lateral stretch in uniaxial compression: the foam keeps its width, the
# elastic cushion bulges.

lam = np.linspace(1.0, 0.5, 11)
for name in ("SAF 6060 foam", "Elastic 15000"):
    history = driver.uniaxial(bases[name], lam)
    print(f"{name:14s} lateral stretch at λ = 0.5: {history.F[-1, 1, 1]:.4f}")

# ## 3. Large strain: why Saint Venant–Kirchhoff fails in compression
#
# The simplest large-strain law keeps Hooke's law but between the Green–Lagrange strain
# $E = \tfrac12(F^TF - I)$ and the second Piola–Kirchhoff stress $S$:
# Saint Venant–Kirchhoff (SVK). In one dimension with $\nu = 0$,
#
# $$P = \lambda S = \frac{E}{2}\,\lambda(\lambda^2 - 1),$$
#
# which is *not monotonic*: the compressive force peaks at $\lambda = 1/\sqrt3$ and falls back to
# zero as $\lambda \to 0$. A bar of SVK material can be crushed to zero length by a finite force.
#
# The same defect hides in volumetric energies. The neo-Hookean law here,
# $W = \tfrac{\mu}{2}(\bar I_1 - 3) + \tfrac{K}{2}(J-1)^2$, costs only the finite energy $K/2$
# to crush a volume to $J = 0$; with the low bulk modulus of $\nu = 0$ it squeezes sideways
# too and its force also turns back. The Hencky law (`LinearElastic`: Hooke's law between
# Kirchhoff stress and logarithmic strain, $\tau = K \ln J\, I + 2\mu\, \mathrm{dev}\ln V$)
# and the hyperfoam ($J^{-\alpha\beta}$) need infinite energy to reach $J = 0$, so their
# resistance grows without bound. This is why the cushions use Hencky and hyperfoam.

# +
E_svk = 20e3
laws = {"Saint Venant–Kirchhoff": SaintVenantKirchhoff(E=E_svk, nu=0.0, density=60.0),
        "Hencky (LinearElastic)": LinearElastic(E=E_svk, nu=0.0, density=60.0),
        "neo-Hookean": NeoHookean(mu=E_svk / 2.0, K=E_svk / 3.0, density=60.0)}
strain = np.linspace(-0.95, 0.3, 5 * SAMPLES)
for name, m in laws.items():
    plt.plot(1.0 + strain, nominal_stress(m, "uniaxial", strain, on_failure="nan") / 1e3, label=name)
plt.axvline(1 / np.sqrt(3), color="grey", ls=":", label="λ = 1/√3")
plt.xlabel("stretch λ"); plt.ylabel("nominal stress P (kPa)"); plt.legend(); plt.grid(alpha=0.3)
plt.ylim(-25.0, 5.0)
plt.title("uniaxial stress, E = 20 kPa, ν = 0 (Hencky runs off the bottom towards −∞)")
plt.show()

P_svk = nominal_stress(laws["Saint Venant–Kirchhoff"], "uniaxial", strain)
lam_peak = 1.0 + strain[np.argmin(P_svk)]
print(f"SVK compressive force peaks at λ = {lam_peak:.4f}; theory 1/√3 = {1/np.sqrt(3):.4f}")
assert abs(lam_peak - 1 / np.sqrt(3)) < 2 * (strain[1] - strain[0])
# -

# ## 4. Drucker stability
#
# Drucker's condition asks that every small strain increment does positive work,
# $d\tau : d\varepsilon > 0$ (Kirchhoff stress, logarithmic strain). Where it fails the material
# softens under increasing strain and a finite element model can localise or refuse to
# converge. `stable_ranges` follows the uniaxial, equibiaxial and planar modes and reports the
# nominal strain interval around zero in which the condition holds.
#
# For SVK with $\nu = 0$, $\tau = \lambda^2 S = \tfrac{E}{2}\lambda^2(\lambda^2-1)$ and
# $d\tau/d\ln\lambda = E\lambda^2(2\lambda^2-1)$, which vanishes at $\lambda = 1/\sqrt2$,
# i.e. at a nominal strain of $1/\sqrt2 - 1 = -0.2929$.

# +
others = {"SVK (ν = 0)": laws["Saint Venant–Kirchhoff"], "neo-Hookean (ν = 0)": laws["neo-Hookean"]}
for name, m in {**bases, **others}.items():
    print(f"--- {name}")
    for r in stable_ranges(m):
        print("   ", r.describe())

# -

# The cushions are stable over the whole range examined, the muscle only within about −70 … +29 %
# in uniaxial stress (a fitted polynomial is trustworthy only near its test data), and both
# laws of section 3 lose stability in compression. The SVK limit has the closed form above:

# +
svk_limit = stable_ranges(laws["Saint Venant–Kirchhoff"])[0].lower
print(f"SVK uniaxial limit {svk_limit:.5f}, theory {1/np.sqrt(2) - 1:.5f}")
assert abs(svk_limit - (1 / np.sqrt(2) - 1)) < 1e-5
# -

# ## 5. Relaxation and the complex modulus of a Prony series
#
# A Prony series adds memory: after a step strain the stress relaxes as
#
# $$g_R(t) = 1 - \sum_i g_i\left(1 - e^{-t/\tau_i}\right),$$
#
# from the instantaneous value (1) to the long-term one ($1 - \sum g_i$). The cushions share one
# series ($g = 0.3003, 0.1997$, $\tau = 10$ ms, 100 ms), the muscle has $g_1 = 0.5$,
# $\tau_1 = 0.8$ s. The driver applies a 10 % confined compression of the foam almost instantly
# and holds it; the computed stress, divided by its first value, lies on $g_R(t)$.

# +
foam, soft_tissue = saf6060(), muscle()
times = np.geomspace(1e-4, 5.0, SAMPLES)
F_step = np.diag([1.0, 0.9, 1.0])
held = driver.step_relaxation(foam, F_step, times)
ratio = held.cauchy[:, 1, 1] / held.cauchy[0, 1, 1] * foam.relaxation(times[0])

plt.semilogx(times, foam.relaxation(times), label="cushions: $g_R(t)$")
plt.semilogx(times[::4], ratio[::4], "o", mfc="none", label="driver, SAF 6060 step strain")
plt.semilogx(times, soft_tissue.relaxation(times), label="muscle: $g_R(t)$")
plt.xlabel("time after the step (s)"); plt.ylabel("σ(t) / σ(0⁺)"); plt.legend(); plt.grid(alpha=0.3)
plt.show()
print("largest |driver − g_R|:", float(np.abs(ratio - foam.relaxation(times)).max()))
# -

# Under harmonic shear $\gamma = \gamma_0 \sin\omega t$ the same series gives a complex
# modulus
#
# $$\frac{G^*(\omega)}{G_0} = 1 - \sum_i \frac{g_i}{1 + i\omega\tau_i},$$
#
# the storage part $G'$ (in phase) and the loss part $G''$ (out of phase, the damping). The
# curve is the formula; the dots are the driver, shaken at a few frequencies until the transient
# has died out, with the stress projected on $\sin$ and $\cos$. The loss peaks near
# $f = 1/(2\pi\tau_i)$: 16 Hz and 1.6 Hz, right inside the study's 0.1–50 Hz band.

# +
f = np.geomspace(0.1, 50.0, 200)
G0 = foam.shear_modulus
ratio_star = foam.complex_modulus_ratio(2 * np.pi * f)
plt.semilogx(f, G0 * ratio_star.real / 1e3, label="G′ formula")
plt.semilogx(f, G0 * ratio_star.imag / 1e3, label="G″ formula")
checked = (1.0, 10.0) if QUICK else (0.3, 1.0, 3.0, 10.0, 30.0)
storage, loss = driver.frequency_sweep(foam, checked)
plt.semilogx(checked, storage / 1e3, "o", label="G′ driver")
plt.semilogx(checked, loss / 1e3, "s", label="G″ driver")
plt.xlabel("frequency (Hz)"); plt.ylabel("kPa"); plt.legend(); plt.grid(alpha=0.3)
plt.title("SAF 6060: complex shear modulus")
plt.show()
expected = G0 * foam.complex_modulus_ratio(2 * np.pi * np.array(checked))
error = np.abs(storage + 1j * loss - expected).max() / G0
print(f"largest |G*_driver − G*_formula| / G0 = {error:.2e}")
assert error < 5e-3
# -

# The small remaining difference is the time discretisation of the driver (100 increments per
# cycle); it falls as $\Delta t^2$.
#
# ## 6. Fitting constants to test data
#
# In practice the constants come from a test. To see that the fit works we make the "test"
# ourselves: data of a known hyperfoam,
#
# $$W = \sum_i \frac{2\mu_i}{\alpha_i^2}\left(\lambda_1^{\alpha_i} + \lambda_2^{\alpha_i}
#       + \lambda_3^{\alpha_i} - 3 + \frac{1}{\beta_i}\left(J^{-\alpha_i\beta_i} - 1\right)\right),$$
#
# and ask `fit_hyperfoam` to find $\mu_i, \alpha_i$ and a common $\beta$ again. Which tests?
# For a foam with $\nu \approx 0$ a uniaxial and a planar test are almost the same test
# (there is no lateral expansion to hold back), so the second test here is *volumetric*:
# pressure against volume ratio $J$, which pins $\beta$, the foam's compressibility. The
# data cover compression, where a cushion works, and a little tension.

# +
beta = 0.01
truth = Hyperfoam(mu=(4e3, 1e3), alpha=(20.0, 2.0), beta=(beta, beta), density=60.0)
e = np.linspace(-0.8, 0.2, 26)
uniaxial_data = (e, nominal_stress(truth, "uniaxial", e))
stretch = np.linspace(0.7, 1.05, 15)
volumetric_data = (stretch**3, driver.volumetric(truth, stretch).pressure)
with np.errstate(over="ignore", invalid="ignore"):   # some trial exponents overflow; those starts lose
    fit = fit_hyperfoam(uniaxial_data, order=2, volumetric=volumetric_data,
                        alpha0=(10.0, 1.0) if QUICK else None)
print("fitted mu   :", fit.material.mu, " true", truth.mu)
print("fitted alpha:", fit.material.alpha, " true", truth.alpha)
print("fitted beta :", fit.material.beta, " true", truth.beta)
print(f"rms relative residual {fit.rms_relative_error:.2e}")
for r in fit.stability:
    print("   ", r.describe())

fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
e_fine = np.linspace(-0.8, 0.2, 200)
axes[0].plot(*uniaxial_data, "o", mfc="none", label="uniaxial data")
axes[0].plot(e_fine, nominal_stress(fit.material, "uniaxial", e_fine), label="fit")
axes[0].set(xlabel="nominal strain", ylabel="nominal stress (Pa)", title="uniaxial")
s_fine = np.linspace(0.7, 1.05, 100)
axes[1].plot(*volumetric_data, "s", mfc="none", label="volumetric data")
axes[1].plot(s_fine**3, driver.volumetric(fit.material, s_fine).pressure, label="fit")
axes[1].set(xlabel="volume ratio J", ylabel="pressure (Pa)", title="volumetric")
for ax in axes:
    ax.legend(); ax.grid(alpha=0.3)
plt.tight_layout()
plt.show()
# -

# Without `alpha0` (the default fidelity) the fit tries a dozen starting exponents and keeps
# the best, because the least-squares problem has several local minima; a good guess (quick
# mode) converges from one start. The terms may come back in another order: the sum is the same.
#
# Real data carry scatter. With 2 % noise on every point the constants move by a few per cent
# (β by 7 %) while the fitted curve stays within a few per cent of the truth (4 % at worst
# here, twice the noise of one point): the *curve* is what the
# data determine, and a fit is judged by its curve and by its Drucker ranges (checked above for
# every fit), not by how "nice" its constants look.

# +
rng = np.random.default_rng(1)
noisy_uniaxial = (e, uniaxial_data[1] * (1 + 0.02 * rng.standard_normal(e.size)))
noisy_volumetric = (volumetric_data[0], volumetric_data[1] * (1 + 0.02 * rng.standard_normal(stretch.size)))
with np.errstate(over="ignore", invalid="ignore"):
    noisy = fit_hyperfoam(noisy_uniaxial, order=2, volumetric=noisy_volumetric, alpha0=(10.0, 1.0))
print("from noisy data: mu", noisy.material.mu.round(1), " alpha", noisy.material.alpha.round(3),
      " beta", noisy.material.beta.round(5))
away_from_zero = np.abs(e_fine) > 0.02
curve_error = np.abs(nominal_stress(noisy.material, "uniaxial", e_fine)
                     / nominal_stress(truth, "uniaxial", e_fine) - 1)[away_from_zero].max()
print(f"largest relative difference of the uniaxial curve from the truth: {curve_error:.1%}")
# -

# **The checked number.** From exact data the fit must give back the constants it was made
# from, to 0.1 %.

order = np.argsort(fit.material.alpha)[::-1]
mu_error = np.abs(fit.material.mu[order] / np.asarray(truth.mu) - 1.0).max()
alpha_error = np.abs(fit.material.alpha[order] / np.asarray(truth.alpha) - 1.0).max()
beta_error = np.abs(fit.material.beta / beta - 1.0).max()
print(f"largest relative error: mu {mu_error:.1e}, alpha {alpha_error:.1e}, beta {beta_error:.1e}")
assert mu_error < 1e-3 and alpha_error < 1e-3 and beta_error < 1e-3
