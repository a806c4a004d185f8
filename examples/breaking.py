"""A solitary wave breaking on the 1:10 beach: where and when.

The paper's breaking case (``sphwave.Case.paper_breaking(0.794)``): a solitary wave of
H/d = 0.794 (above McCowan's limit 0.78, so the case warns) made by the piston in d = 0.3 m,
with the paper's law (Goring's; the default exact law's wave breaks later, at x = 4.66 m,
t = 2.86 s at d/dp = 15), runs over a 2 m flat bed onto a 1:10 beach (the still shoreline at
x = 5 m) and plunges. The run detects the break itself (``sphwave.measure.breaking``: the
first time the free surface is multivalued, a jet over air thrown shoreward, for 0.05 s
running) and keeps it in its attributes ``broke``, ``break_x`` and ``break_t``; this prints
them against the paper's
x = 4 m and Grilli et al.'s (1997) slope parameter, breaker type and breaking depth
(``sphwave.physics.beach``), and draws the particles at the snapshot nearest the break
(``sphwave.plot.snapshot``, ``breaking.png``). d/dp = 20 (dp = 0.015 m), 3.5 s simulated
(the run-up is still rising at the end), snapshots every 0.1 s; it prints the break at
x = 4.52 m, t = 2.52 s (h = 2.5 dp, 2026-12-17; Grilli's breaking depth 0.113 m is at
x = 3.87 m), a plunging jet in the figure. Before it, at t = 1.60-1.64 s near x = 2.3 m, the
crest of this wave (above the solitary limit) spills a few particles for 0.04 s, which the
detector's 0.05 s persistence leaves out. The validation study detects the break at
x = 4.58 m, t = 2.54 s at d/dp = 15 and at x = 3.92 m, t = 2.26 s at d/dp = 30
(``docs/validation.md``).

    python examples/breaking.py

``SPHWAVE_EXAMPLES_FAST=1``: the same tank at d/dp = 15 for 2.8 s (snapshots every 0.2 s),
18 s of wall time on an idle 2-core machine (the test suite's mode): the break at x = 4.58 m,
t = 2.54 s. (At d/dp = 10 the jet, one particle thick, flickers: no 0.05 s of it.)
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
        paddle="goring",  # the paper's law, against the paper's x = 4 m
        dp=0.02 if FAST else 0.015,
        duration=2.8 if FAST else 3.5,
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
