"""A solitary wave running up the beach: the figure of the README.

A solitary wave of H/d = 0.3 made by the piston runs over a 2 m flat bed onto the 45-degree
beach (d = 0.3 m, d/dp = 20); particle snapshots are written every 0.1 s, and the one at the
highest run-up is drawn near the beach, fluid coloured by speed, into
``docs/figures/runup_beach.png`` (or the directory given as the first argument). About 4
minutes on 2 cores.

    python examples/runup_beach.py docs/figures

``SPHWAVE_EXAMPLES_FAST=1``: a coarse, short run in seconds (the test suite's mode).
"""

import os
import sys
import tempfile
from pathlib import Path

import sphwave

FAST = os.environ.get("SPHWAVE_EXAMPLES_FAST") == "1"
out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")

case = sphwave.Case(
    H_over_d=0.3,
    flat_length=1.0 if FAST else 2.0,
    dp=0.03 if FAST else 0.015,
    duration=0.4 if FAST else 3.0,
    gauges=[0.5],
    snapshot_interval=0.1,
)
with tempfile.TemporaryDirectory() as tmp:
    ds = sphwave.simulate(case, output=Path(tmp) / "runup.nc", progress=False)
    t_max = float(ds.runup.idxmax("time"))
    print(
        f"highest run-up {float(ds.runup.max()):.3f} m at t = {t_max:.2f} s "
        f"(Synolakis' law: {float(sphwave.summarize(ds).runup_synolakis):.3f} m)"
    )
    snaps = sphwave.read_snapshots(Path(tmp) / "runup.nc")
    shore = case.shoreline_x  # x (m) where the beach meets still water
    fig = sphwave.plot.snapshot(
        snaps,
        "speed",
        time=t_max,
        xlim=(shore - 2.2, shore + 0.6),
        zlim=(0.0, case.crest_z),
        width=8.0,
        title=f"sphwave: H/d = 0.3 at its highest run-up, t = {t_max:.1f} s (fluid by speed)",
    )
    fig.savefig(out / "runup_beach.png", dpi=80)
