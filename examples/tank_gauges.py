"""The default tank and its gauges.

Runs the default case, the paper's 10 m tank with a solitary wave of H/d = 0.3 made by a Goring
piston (d/dp = 15, 10 s, 9,165 particles: about 2 1/4 minutes on 2 idle cores), writes
``tank.nc``, prints the crest height at each gauge, selects the gauge at x = 4 m by its
position and plots eta(t) at every gauge against the theoretical solitary wave
(``tank_gauges.png``).

    python examples/tank_gauges.py

With ``SPHWAVE_EXAMPLES_FAST=1`` it runs a coarse, short tank in seconds instead (what the
test suite does).
"""

import os

import sphwave

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"

if FAST:
    settings = dict(dp=0.03, flat_length=1.0, duration=0.5, gauges=[0.5, 0.8])
    x = 0.5
else:
    settings = {}
    x = 4.0

ds = sphwave.simulate(output="tank.nc", overwrite=True, progress=False, **settings)

# the crest height at each gauge (m), then one gauge by its position: the gauges are indexed by
# gauge_x (on a file opened with plain xarray: ds.set_xindex("gauge_x"))
print(ds.eta.max("time"))
eta = ds.eta.sel(gauge_x=x)
print(f"crest at x = {x:g} m: {float(eta.max()):.4f} m at t = {float(eta.idxmax()):.2f} s")

fig = sphwave.plot.gauges(ds)  # needs sphwave[plot] (matplotlib)
fig.savefig("tank_gauges.png", dpi=90)
