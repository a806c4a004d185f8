"""A parametric sweep: run-up against Synolakis' law.

Runs a shortened tank (flat bed 3 m, 45-degree beach, d/dp = 10) for three wave heights,
H/d = 0.1, 0.2, 0.3, one case after the other (``sphwave.sweep``; with ``client=`` a Dask
cluster runs them in parallel), into ``sweep/``; then ``sphwave.summarize`` measures each
case's wave height, celerity and maximum run-up against theory, printed as a table and plotted
against Synolakis (1987) (``sweep_runup.png``). 1,572 particles a case, estimated 34 s each on 2
busy cores by ``sphwave run --dry-run``. Rerunning it skips
the cases already done.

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
    base = sphwave.Case(dp=0.03, flat_length=3.0, duration=4.0, gauges=[1.0, 2.0, 3.0])
    heights = [0.1, 0.2, 0.3]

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
