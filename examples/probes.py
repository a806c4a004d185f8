"""Velocity and pressure probes under a solitary wave.

Probes record the velocity (u, w) and the pressure at fixed points (x, z) by SPH interpolation,
NaN where the point is dry. Here a vertical line of probes stands at the gauge x = 3 m of a
shortened tank (H/d = 0.3, d/dp = 15, 3.5 s, 4,935 particles: 73 s of CPU time, 2 3/4 minutes
of wall time on a busy 2-core machine). Before the wave arrives the pressure is hydrostatic,
rho g (d - z); under the crest the horizontal velocity is about the long-wave value
c eta / (d + eta) (c = sqrt(g (d + H))), a depth average: it is slower near the bed. Prints
both comparisons and plots u(t) and p(t) (``probes.png``). Measured (the paper's scheme, the
default on 2026-12-17): p within 1.5 % of hydrostatic at the three heights; u under the crest
0.74, 0.86 and 0.93 of c eta / (d + eta) at z = 0.05, 0.15 and 0.25 m.

    python examples/probes.py

``SPHWAVE_EXAMPLES_FAST=1``: a coarse, short run in seconds (the test suite's mode).
"""

import os

import numpy as np
from matplotlib.figure import Figure

import sphwave

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"
G, RHO0 = 9.81, 1000.0  # m s-2, kg m-3: the core's (sphwave.physics.constants)

d = 0.3  # still-water depth (m)
x = 0.5 if FAST else 3.0  # the gauge and the probes' x (m)
zs = [0.05, 0.15, 0.25]  # the probes' heights above the bed (m)
case = sphwave.Case(
    depth=d,
    H_over_d=0.3,
    flat_length=1.0 if FAST else 5.0,
    dp=0.03 if FAST else 0.02,
    duration=0.5 if FAST else 3.5,
    gauges=[x],
    probes=[(x, z) for z in zs],
)
ds = sphwave.simulate(case, output="probes.nc", overwrite=True, progress=False)

# hydrostatic pressure while the water is still at the probes (t from 0.3 s to the wave's
# arrival, taken as the first time eta passes 5 % of H)
eta = ds.eta.sel(gauge_x=x).values
H = 0.3 * d
wet = eta > 0.05 * H
arrival = float(ds.time[np.argmax(wet)]) if wet.any() else np.inf
still = ds.sel(time=(ds.time > 0.3) & (ds.time < arrival))
for i, z in enumerate(zs):
    p = float(still.probe_p.isel(probe=i).mean())
    print(
        f"z = {z:.2f} m: p = {p:7.1f} Pa while still, rho g (d - z) = {RHO0 * G * (d - z):7.1f} Pa"
    )

# under the crest: u against c eta / (d + eta)
k = int(np.nanargmax(eta))
crest = float(eta[k])
c = np.sqrt(G * (d + H))
u = ds.probe_u.isel(time=k).values
print(
    f"crest eta = {crest:.4f} m at t = {float(ds.time[k]):.2f} s; "
    f"theory u = c eta / (d + eta) = {c * crest / (d + crest):.3f} m/s"
)
for z, uz in zip(zs, u, strict=True):
    print(f"  u at z = {z:.2f} m: {uz:.3f} m/s")

fig = Figure(figsize=(7, 5))
ax_u, ax_p = fig.subplots(2, 1, sharex=True)
for i, z in enumerate(zs):
    ax_u.plot(ds.time, ds.probe_u.isel(probe=i), label=f"z = {z:.2f} m")
    ax_p.plot(ds.time, ds.probe_p.isel(probe=i))
ax_u.set_ylabel("u (m/s)")
ax_u.legend()
ax_p.set_ylabel("p (Pa)")
ax_p.set_xlabel("t (s)")
fig.savefig("probes.png", dpi=90)
