"""A parametric sweep: run-up against Synolakis' law.

Runs a shortened tank (flat bed 4 m, 45-degree beach, d/dp = 10) for three wave heights,
H/d = 0.2, 0.3, 0.4, one case after the other (``sphwave.sweep``; with ``client=`` a Dask
cluster runs them in parallel), into ``sweep/``; then ``sphwave.summarize`` measures each
case's wave height, celerity and maximum run-up against theory, printed as a table and plotted
against Synolakis (1987) (``sweep_runup.png``). Rerunning it skips the cases already done.
97 s of CPU time in all (3 1/4 minutes of wall time on a busy 2-core machine). At this coarse
resolution the numbers are rough (measured with the paper's scheme, the default on
2026-12-17): H within 11 % of the target at the gauges, celerity 0.96-1.14 of
sqrt(g (d + H)), run-up 0.156, 0.210 and 0.266 m against Synolakis' 0.114, 0.189 and 0.270 m.

    python examples/sweep.py

``SPHWAVE_EXAMPLES_FAST=1``: two tiny, short cases in seconds (the test suite's mode).
"""

import os

import sphwave

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"

if FAST:
    base = sphwave.Case(dp=0.03, flat_length=1.0, duration=0.3, gauges=[0.3, 0.6])
    heights = [0.1, 0.3]
else:
    # gauges on the flat, 1 m or more from the beach's toe (the reflection) and the paddle
    base = sphwave.Case(dp=0.03, flat_length=4.0, duration=5.0, gauges=[1.0, 2.0, 3.0])
    heights = [0.2, 0.3, 0.4]

ds = sphwave.sweep(base, output_dir="sweep", progress=False, H_over_d=heights)
summary = sphwave.summarize(ds)
for h in heights:
    s = summary.sel(H_over_d=h)
    print(
        f"H/d = {h:.1f}: measured/target H at the gauges {s.wave_height_ratio.values.round(3)}, "
        f"c/c_theory {float(s.celerity_ratio):.3f}, run-up {float(s.runup_max):.3f} m "
        f"(Synolakis {float(s.runup_synolakis):.3f} m)"
    )

fig = sphwave.plot.runup(summary)  # needs sphwave[plot] (matplotlib)
fig.savefig("sweep_runup.png", dpi=90)
