"""Regular waves in a flume ending in a damping zone.

The piston makes a regular wave train (``sphwave.waves.Regular``: H = 0.04 m, T = 1.2 s in
d = 0.3 m, kd = 1.06, L = 1.77 m, the preset ``damping_flume``) in a flat tank 8 m long whose
last 3.5 m (two wavelengths) are a damping zone (``sphwave.DampingZone``) in front of a
vertical wall (``slope=90``). Over the last whole periods of the run, once the wave train fills
the flume and what the zone returns has come back to the paddle's side, it prints the wave
height along the flume against the target (twice the amplitude of the first harmonic,
``sphwave.analysis.waves.crossing.harmonic``), the period of the waves at x = 3 m by zero
down-crossing against the paddle's, and the reflection coefficient of Mansard & Funke's (1980)
three-gauge method (gauges at x = 3, 3.18 and 3.44 m, spacings L/10 and L/4;
``sphwave.analysis.waves.reflection.mansard_funke``); it plots eta(t) at three gauges and
H(x)/H (``regular_waves_flume.png``). d/dp = 15 (dp = 0.02 m, H/dp = 2), 24 s simulated:
7,880 particles, 39,098 steps, 576 s of CPU time (16 minutes of wall time on a busy 2-core
machine, 2026-12-17). It prints H/H_target falling from 0.96 at x = 1 m to 0.92 at 4 m (the
coarse lattice damps the wave: 2 % a wavelength), the period 1.2020 s (+0.16 %) and
Kr = 0.009 (incident H = 0.037 m).

    python examples/regular_waves_flume.py

``SPHWAVE_EXAMPLES_FAST=1``: a coarse, short flume, 18 s of CPU time (1,508 particles, 4,254
steps; the test suite's mode): d = 0.2 m, d/dp = 10, H = 0.06 m, T = 0.8 s (L = 0.89 m), 1.8 m
long with a zone of one wavelength, 3.2 s simulated, two periods analysed (mostly before the
zone's reflection is back at the gauges: its Kr measures little).
"""

import os

import numpy as np
from matplotlib.figure import Figure

import sphwave
from sphwave.analysis.waves.crossing import harmonic, zero_down_crossing
from sphwave.analysis.waves.reflection import mansard_funke

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"

if FAST:
    d, H, T, flat, zone, dp, duration, ramp = 0.2, 0.06, 0.8, 1.8, 0.9, 0.02, 3.2, 1.0
    gauges = [0.3, 0.389, 0.522, 0.7]
    trio = [0.3, 0.389, 0.522]  # spacings L/10 and L/4 (L = 0.89 m)
    window = (1.6, 3.2)  # two periods
    since = 0.8  # s: the period from the end of the ramp on (three waves)
else:
    d, H, T, flat, zone, dp, duration, ramp = 0.3, 0.04, 1.2, 8.0, 3.5, 0.02, 24.0, 2.0
    gauges = [1.0, 2.0, 3.0, 3.18, 3.44, 4.0]
    trio = [3.0, 3.18, 3.44]
    window = (14.4, 24.0)  # 8 periods, once the zone's reflection is back at the gauges
    since = window[0]
case = sphwave.Case(
    depth=d,
    dp=dp,
    flat_length=flat,
    slope=90.0,  # a flat tank ending in a vertical wall, behind the zone
    duration=duration,
    gauges=gauges,
    output_interval=0.02,
    wave=sphwave.waves.Regular(height=H, period=T, ramp_periods=ramp),
    absorber=sphwave.DampingZone(length=zone),
)
ds = sphwave.simulate(case, output="regular_waves_flume.nc", overwrite=True, progress=False)

t = ds.time.values
keep = (t >= window[0] - 1e-9) & (t < window[1] - 1e-9)
eta = ds.eta.values.T[:, keep]  # (gauge, time) over the window

# the height along the flume: twice the first harmonic's amplitude at each gauge
amplitude, _ = harmonic(t[keep], eta, 1.0 / T)
print(f"target: H = {H:g} m, T = {T:g} s in d = {d:g} m; window {window[0]:g}-{window[1]:g} s")
for x, a in zip(gauges, amplitude, strict=True):
    print(f"x = {x:4.2f} m: H = {2 * a:.4f} m, H/H_target = {2 * a / H:.3f}")

# the period by zero down-crossing at the first gauge of the three
later = t >= since - 1e-9
waves = zero_down_crossing(t[later], ds.eta.sel(gauge_x=trio[0]).values[later])
print(
    f"period at x = {trio[0]:g} m: {waves.mean_period:.4f} s over {waves.period.size} waves "
    f"(paddle {T:g} s, {100 * (waves.mean_period / T - 1):+.2f} %)"
)

# incident and reflected waves from the three gauges, the first harmonic's band
three = np.stack([eta[gauges.index(x)] for x in trio])
r = mansard_funke(three, trio, case.output_interval, d, band=(0.5 / T, 1.5 / T))
print(
    f"Mansard & Funke at x = {trio}: incident H = {r.incident_hm0 / np.sqrt(2):.4f} m, "
    f"reflection coefficient Kr = {r.coefficient:.3f}"
)

fig = Figure(figsize=(7, 5.5), layout="constrained")
ax_t, ax_h = fig.subplots(2, 1)
for x in trio:
    ax_t.plot(t, ds.eta.sel(gauge_x=x), lw=0.9, label=f"x = {x:g} m")
ax_t.axvspan(*window, color="0.9", label="analysed")
ax_t.set_xlabel("t (s)")
ax_t.set_ylabel("η (m)")
ax_t.legend(fontsize=8, loc="upper left")
ax_h.plot(gauges, 2 * amplitude / H, "o-", label="SPH: 2 × first-harmonic amplitude")
ax_h.axhline(1.0, color="k", ls="--", lw=0.9, label="target")
ax_h.axvspan(flat - zone, flat, color="0.9", label="damping zone")
ax_h.set_xlim(0.0, flat)
ax_h.set_xlabel("x (m)")
ax_h.set_ylabel("H / H_target")
ax_h.legend(fontsize=8)
fig.suptitle(f"regular waves H = {H:g} m, T = {T:g} s: Kr = {r.coefficient:.3f}", fontsize=10)
fig.savefig("regular_waves_flume.png", dpi=90)
