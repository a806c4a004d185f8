"""A solitary wave running up the beach: the figure of the README.

A solitary wave of H/d = 0.3 made by the piston runs over a 2 m flat bed onto the 45-degree
beach (d = 0.3 m, d/dp = 20, 3,954 particles, 3.5 s); particle snapshots are written every
0.05 s, and three of them are drawn near the beach, fluid coloured by speed: 0.6 s and 0.3 s
before the highest run-up, and at it. The figure goes to ``docs/figures/runup_beach.png`` (or
the directory given as the first argument). 26 s of CPU time with the default scheme (h =
2.5 dp; 10 minutes of wall time on a 2-core machine at load 6-7, 2026-12-17); it prints the
highest run-up, 0.205 m at t = 2.60 s against Synolakis' law's 0.189 m (0.210 m at 2.65 s with
h = 2 dp).

    python examples/runup_beach.py docs/figures

``SPHWAVE_EXAMPLES_FAST=1``: a coarse, short run in seconds (the test suite's mode).
"""

import os
import sys
import tempfile
from pathlib import Path

from matplotlib.figure import Figure

import sphwave

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"
out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")

case = sphwave.Case(
    H_over_d=0.3,
    flat_length=1.0 if FAST else 2.0,
    dp=0.03 if FAST else 0.015,
    duration=0.4 if FAST else 3.5,
    gauges=[0.5],
    snapshot_interval=0.05,  # = output_interval: a frame at the run-up's sample
)
with tempfile.TemporaryDirectory() as tmp:
    ds = sphwave.simulate(case, output=Path(tmp) / "runup.nc", progress=False)
    snaps = sphwave.read_snapshots(Path(tmp) / "runup.nc")
t_max = float(ds.runup.idxmax("time"))
synolakis = float(sphwave.summarize(ds).runup_synolakis)
print(
    f"highest run-up {float(ds.runup.max()):.3f} m at t = {t_max:.2f} s "
    f"(Synolakis' law: {synolakis:.3f} m)"
)

# three frames near the beach, one colour scale (speed, m/s)
shore = case.shoreline_x  # x (m) where the beach meets still water
x0, x1 = shore - 1.6, shore + 0.5
z1 = case.depth + max(2.0 * case.height, float(ds.runup.max())) + 0.05
fig = Figure(figsize=(5.8, 5.2))
axes = [fig.add_axes((0.10, 0.65 - 0.28 * i, 0.76, 0.23)) for i in range(3)]
cax = fig.add_axes((0.89, 0.09, 0.025, 0.79))
for i, (ax, before) in enumerate(zip(axes, (0.6, 0.3, 0.0), strict=True)):
    one = sphwave.plot.select_time(snaps, max(t_max - before, 0.0))
    ax.set_xlim(x0, x1)
    ax.set_ylim(0.0, z1)
    ax.set_aspect("equal", adjustable="box")
    sphwave.plot.draw_particles(fig, ax, cax, one, "speed", vmin=0.0, vmax=1.0)
    t = float(one.time)
    lead = t_max - t
    what = f"{lead:.2f} s before the highest run-up" if lead > 1e-6 else "the highest run-up"
    ax.set_title(f"t = {t:.2f} s: {what}", fontsize=9, loc="left")
    ax.set_ylabel("z (m)")
    if i < 2:
        ax.tick_params(labelbottom=False)
axes[-1].set_xlabel("x (m)")
fig.suptitle(
    "sphwave: a solitary wave of H/d = 0.3 running up a 45-degree beach", fontsize=10, y=0.98
)
fig.savefig(out / "runup_beach.png", dpi=80)
