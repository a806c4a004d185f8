"""An irregular sea from a JONSWAP spectrum.

The piston makes a JONSWAP sea (``sphwave.waves.Irregular``: Hm0 = 0.04 m, Tp = 1.2 s, gamma =
3.3, 200 components between 0.5 and 3 fp, random phases from ``seed=7``, so the same sea on
every machine) in d = 0.3 m, in a flat tank 5 m long whose last 2.5 m (1.4 peak wavelengths) are
a damping zone in front of a vertical wall. From the gauge at x = 1.5 m, over the record once
the ramp has passed it, it prints the spectral significant height Hm0 = 4 sqrt(m0) and the peak
period Tp of Welch's spectrum (``sphwave.analysis.waves.spectrum.welch``) against the target's
(the target spectrum, ``sphwave.physics.spectra.jonswap``, over the band the paddle makes), and
the significant height H1/3 of the individual waves (zero down-crossing); it plots the record
and the spectrum against the target (``irregular_waves.png``). d/dp = 15 (dp = 0.02 m), 70 s
simulated, 60 s analysed (50 peak periods, Welch segments of 20 s: df = 0.05 Hz, five averaged):
5,098 particles, 113,940 steps, 1,087 s of CPU time (29 minutes of wall time on a busy 2-core
machine, 2026-12-17). It prints Hm0 = 0.0381 m, 0.957 of the target's 0.0398 m over the paddle's
band, Tp = 1.176 s (the bin at 0.85 Hz, next to 1/Tp = 0.833 Hz), Tm01 = 1.079 s against 1.026 s
(the spectrum falls a little below the target above about 1.5 fp: the short waves are damped
more) and H1/3 = 0.0366 m over 59 waves.

    python examples/irregular_waves.py

``SPHWAVE_EXAMPLES_FAST=1``: a coarse, short sea, 20 s of CPU time (1,366 particles, 5,195
steps; the test suite's mode): d = 0.2 m, d/dp = 10, Hm0 = 0.05 m, Tp = 0.8 s, a 1.5 m tank, 4 s
simulated, 2.8 s analysed (a single periodogram: a rough spectrum).
"""

import os

import numpy as np
from matplotlib.figure import Figure

import sphwave
from sphwave.analysis.waves.crossing import zero_down_crossing
from sphwave.analysis.waves.spectrum import Spectrum, welch
from sphwave.physics.spectra import jonswap

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"

if FAST:
    d, hm0, tp, flat, zone, dp, duration, ramp = 0.2, 0.05, 0.8, 1.5, 0.8, 0.02, 4.0, 1.0
    x, since, segment = 0.4, 1.2, 140  # gauge (m), start of the record (s), Welch segment
else:
    d, hm0, tp, flat, zone, dp, duration, ramp = 0.3, 0.04, 1.2, 5.0, 2.5, 0.02, 70.0, 2.0
    x, since, segment = 1.5, 10.0, 1000  # segments of 20 s: df = 0.05 Hz
sea = sphwave.waves.Irregular(hm0=hm0, tp=tp, gamma=3.3, seed=7, ramp_periods=ramp)
case = sphwave.Case(
    depth=d,
    dp=dp,
    flat_length=flat,
    slope=90.0,
    duration=duration,
    gauges=[x],
    output_interval=0.02,
    wave=sea,
    absorber=sphwave.DampingZone(length=zone),
)
ds = sphwave.simulate(case, output="irregular_waves.nc", overwrite=True, progress=False)

t = ds.time.values
later = t >= since - 1e-9
eta = ds.eta.sel(gauge_x=x).values[later]
measured = welch(eta, case.output_interval, segment)
f = np.linspace(sea.f_min, sea.f_max, 2001) / tp  # the band the paddle makes (Hz)
target = Spectrum(frequency=f, density=jonswap(f, hm0, tp, sea.gamma))
waves = zero_down_crossing(t[later], eta)
print(f"JONSWAP target: Hm0 = {hm0:g} m, Tp = {tp:g} s, gamma = {sea.gamma:g}, seed {sea.seed}")
print(f"record at x = {x:g} m from t = {since:g} s: {eta.size} samples, {waves.period.size} waves")
print(
    f"Hm0 = {measured.hm0:.4f} m (target {hm0:g} m; {target.hm0:.4f} m over the paddle's band "
    f"{sea.f_min:g}-{sea.f_max:g} fp): measured/target {measured.hm0 / target.hm0:.3f}"
)
print(
    f"Tp = {measured.tp:.3f} s (target {tp:g} s, spectral resolution "
    f"{measured.frequency[1]:.3f} Hz); Tm01 = {measured.tm01:.3f} s (target {target.tm01:.3f} s)"
)
print(f"H1/3 of the individual waves = {waves.significant_height:.4f} m")

fig = Figure(figsize=(7, 5.5), layout="constrained")
ax_t, ax_s = fig.subplots(2, 1)
ax_t.plot(t, ds.eta.sel(gauge_x=x), lw=0.8)
ax_t.axvspan(since, t[-1], color="0.9", label="analysed")
ax_t.set_xlabel("t (s)")
ax_t.set_ylabel(f"η at x = {x:g} m (m)")
ax_t.legend(fontsize=8, loc="upper left")
label = f"SPH (Welch), Hm0 = {measured.hm0:.3g} m"
ax_s.plot(measured.frequency, measured.density, "o-", ms=3, label=label)
ax_s.plot(f, target.density, "k--", lw=0.9, label=f"JONSWAP target, Hm0 = {hm0:g} m")
ax_s.set_xlim(0.0, sea.f_max / tp)
ax_s.set_xlabel("f (Hz)")
ax_s.set_ylabel("S (m²/Hz)")
ax_s.legend(fontsize=8)
fig.savefig("irregular_waves.png", dpi=90)
