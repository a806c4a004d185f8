"""A solitary wave travelling along a flat tank, no paddle: what the scheme does to it.

``sphwave.SolitaryWave`` places the fully nonlinear solitary wave of H/d = 0.3 (d = 0.3 m;
``theory="exact"``, the default: Clamond & Dutykh 2013) in a flat tank at t = 0 and lets it
travel; there is no paddle and no beach, so whatever the wave loses is the scheme's own damping.
From the run file, with the package's measurement (``sphwave.measure.propagation.propagation``:
the sech^2 crest fit at each gauge), it prints the crest height H(x)/H along the path, the
celerity between gauges and over all of them against the wave's theoretical celerity
(``case.celerity``), and the wave's energy (kinetic + potential above the undisturbed level, the
run's ``energy_kinetic`` and ``energy_potential``) at the start and the end; it plots the three
(``solitary_propagation.png``). d/dp = 15 (dp = 0.02 m), 30 depths of travel, 5.74 s simulated,
gauges every 2 depths: 16,081 particles, 8,897 steps, 250 s of CPU time (6 2/3 minutes of wall
time on a busy 2-core machine, 2026-12-17). With Grimshaw's initial state
(``theory="grimshaw"``, the default until that day; not yet rerun with the exact one) it printed
H(x)/H = 0.962 after 30 depths (0.98 at 12-16 depths; the gauges within 3/alpha = 6 depths of
the start see a record that begins inside the wave's front, and their fits scatter: 0.93 at 2
depths), the celerity over all gauges 1.0004 of theory (the pairs from 10 depths on within 0.6
%) and 98.3 % of the energy kept (it rises by 0.3 % over the first second, then falls steadily).
The validation study (``docs/validation.md``, "Propagation only", gauges from 3/alpha ahead of
the start and 20 depths on) measured the same case at 0.75 % of the height lost over 20 depths
and the celerity 0.3 % above theory.

    python examples/solitary_propagation.py

``SPHWAVE_EXAMPLES_FAST=1``: a coarse, short run, 20 s of CPU time (4,171 particles, 1,749
steps; the test suite's mode): d/dp = 10, 3 depths of travel, gauges every depth. Those gauges
lie within 3/alpha of the start: their records begin inside the wave, and the crest fits read
the celerity about 8 % high (1.085 with the exact initial state, 1.034 with Grimshaw's).
"""

import os

from matplotlib.figure import Figure

import sphwave
from sphwave.measure.propagation import propagation

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"

d = 0.3  # still-water depth (m)
if FAST:
    case = sphwave.SolitaryWave(H_over_d=0.3, depth=d, dp=d / 10, travel=3.0)
    case = case.replace(gauges=[case.x0 + d * i for i in (1, 2, 3)], output_interval=0.01)
else:
    case = sphwave.SolitaryWave(H_over_d=0.3, depth=d, dp=d / 15, travel=30.0)
sphwave.simulate(case, output="solitary_propagation.nc", overwrite=True, progress=False)

ds = sphwave.open_dataset("solitary_propagation.nc")  # the run file, as one would later
p = propagation(ds)
H = case.wave_height
print(f"H = {H:g} m (H/d = {case.H_over_d:g}), crest placed at x0 = {case.x0:.3f} m")
for x, a in zip(p.x, p.height, strict=True):
    print(f"x - x0 = {(x - case.x0) / d:5.2f} d: H(x)/H = {a / H:.4f}")
for x, c in zip(p.x_mid, p.celerity, strict=True):
    ratio = c / case.celerity
    print(f"  celerity about x - x0 = {(x - case.x0) / d:5.2f} d: c/c_theory = {ratio:.4f}")
print(
    f"celerity over all gauges {p.celerity_mean:.4f} m/s, theory ({case.theory}) "
    f"{case.celerity:.4f} m/s: c/c_theory = {p.celerity_mean / case.celerity:.4f}"
)
print(
    f"energy {p.energy[0]:.3f} J/m at t = 0, {p.energy[-1]:.3f} J/m at t = {p.time[-1]:.2f} s: "
    f"E(end)/E(0) = {p.energy[-1] / p.energy[0]:.4f}"
)

fig = Figure(figsize=(7, 7), layout="constrained")
ax_h, ax_c, ax_e = fig.subplots(3, 1)
travelled = (p.x - case.x0) / d
ax_h.plot(travelled, p.height / H, "o-")
ax_h.axhline(1.0, color="k", ls="--", lw=0.9)
ax_h.set_xlabel("(x - x0) / d")
ax_h.set_ylabel("H(x) / H")
ax_c.plot((p.x_mid - case.x0) / d, p.celerity / case.celerity, "o-")
ax_c.axhline(1.0, color="k", ls="--", lw=0.9)
ax_c.set_xlabel("(x - x0) / d")
ax_c.set_ylabel(f"c / c_{case.theory}")
ax_e.plot(p.time, p.energy / p.energy[0])
ax_e.set_xlabel("t (s)")
ax_e.set_ylabel("E(t) / E(0)")
fig.suptitle(f"solitary wave H/d = {case.H_over_d:g} at d/dp = {d / case.dp:g}", fontsize=10)
fig.savefig("solitary_propagation.png", dpi=90)
