"""A solitary wave breaking on the 1:10 beach: where and when.

The paper's breaking case (``sphwave.Case.paper_breaking(0.794)``): a solitary wave of
H/d = 0.794 (above McCowan's limit 0.78, so the case warns) made by the piston in d = 0.3 m
runs over a 2 m flat bed onto a 1:10 beach (the still shoreline at x = 5 m) and plunges. The
run detects the break itself (``sphwave.measure.breaking``: the first time the free surface
is multivalued, a jet over air thrown shoreward, for two samples running) and keeps it in its
attributes ``broke``, ``break_x`` and ``break_t``; this prints them against the paper's
x = 4 m and Grilli et al.'s (1997) slope parameter, breaker type and breaking depth
(``sphwave.physics.beach``), and draws the particles at the snapshot nearest the break
(``sphwave.plot.snapshot``, ``breaking.png``). d/dp = 20 (dp = 0.015 m), 3.5 s simulated
(the run-up is still rising at the end), snapshots every 0.1 s: 7,632 particles, 7,972 steps,
108 s of CPU time (3 minutes of wall time on a busy 2-core machine, 2026-12-17); it prints
the break at x = 4.21 m, t = 2.38 s (the still water 0.079 m deep there; Grilli's breaking
depth 0.113 m is at x = 3.87 m), a plunging jet in the figure. At d/dp = 15 the validation
study detected it at x = 4.44 m, t = 2.48 s (``docs/validation.md``).

    python examples/breaking.py

``SPHWAVE_EXAMPLES_FAST=1``: the same tank at d/dp = 10 for 2.7 s (snapshots every 0.2 s), 18 s
of CPU time (2,672 particles; the test suite's mode): the break at x = 4.68 m, t = 2.60 s.
"""

import math
import os
import warnings

import sphwave
from sphwave.physics import beach

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"
PAPER_BREAK_X = 4.0  # m: where the paper's wave breaks

with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always", sphwave.BreakingWaveWarning)
    case = sphwave.Case.paper_breaking(
        0.794,
        dp=0.03 if FAST else 0.015,
        duration=2.7 if FAST else 3.5,
        output_interval=0.02,  # breaking is looked for at every sample
        snapshot_interval=0.2 if FAST else 0.1,
    )
for w in caught:
    print(f"the case warns: {w.message}")
ds = sphwave.simulate(case, output="breaking.nc", overwrite=True, progress=False)

tan_beta = math.tan(math.radians(case.slope))
s0 = float(beach.grilli_s0(case.H_over_d, tan_beta))
h_b = float(beach.grilli_breaking_depth(case.H_over_d, tan_beta)) * case.depth
x_b = case.shoreline_x - h_b / tan_beta  # where the still water is h_b deep
print(
    f"Grilli et al. (1997): S0 = {s0:.3f}, {beach.grilli_breaker_type(s0)}; breaking depth "
    f"h_b = {h_b:.3f} m, at x = {x_b:.2f} m (still shoreline at x = {case.shoreline_x:g} m)"
)
if ds.attrs["broke"]:
    x, t = float(ds.attrs["break_x"]), float(ds.attrs["break_t"])
    print(
        f"broke: yes, at x = {x:.2f} m (the paper: {PAPER_BREAK_X:g} m), t = {t:.2f} s, "
        f"still-water depth there {(case.shoreline_x - x) * tan_beta:.3f} m"
    )
else:
    x = t = math.nan
    print(f"broke: no break detected in {case.duration:g} s")

snaps = sphwave.read_snapshots("breaking.nc")
when = t if math.isfinite(t) else float(snaps.time[-1])
fig = sphwave.plot.snapshot(
    snaps,
    time=when,
    xlim=(2.5, 5.5),
    zlim=(-0.05, 0.7),
    vmin=0.0,
    vmax=2.5,
    width=9.0,
    title=f"H/d = {case.H_over_d:g} on the 1:10 beach, t = "
    f"{float(sphwave.plot.select_time(snaps, when).time):.2f} s (break detected at x = {x:.2f} m)",
)
fig.savefig("breaking.png", dpi=90)
