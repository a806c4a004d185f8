"""Gauges and run-up: still water reads zero; the run-up tongue excludes spray."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave.measure.body import main_body
from sphwave.measure.runup import runup


def test_still_water_reads_zero_within_a_quarter_dp_for_one_second(core):
    """Paddle held still: every gauge reads |eta| <= dp/4 at every sample over 1 s."""
    from sphwave.cases.tank.probe import tank_scenario
    from sphwave.io.netcdf import Recorder
    from sphwave.run.simulate import _run

    case = sphwave.Case(
        flat_length=2.0,
        dp=0.02,
        duration=1.0,
        output_interval=0.05,
        gauges=[0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.1],
    )
    sc = tank_scenario(case)
    sc.engine_kwargs["motions"] = [{"law": "still"}]
    engine = core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
    rec = Recorder(None, sc.probe.variables, sc.probe.statics, {})
    ds = _run(engine, core, sc, rec, progress=False)
    eta = ds["eta"].values
    assert eta.shape == (21, 10)
    assert np.all(np.isfinite(eta))
    assert np.abs(eta).max() <= case.dp / 4
    assert ds.attrs["n_lost"] == 0


def _tank_of_particles(dp=0.02, depth=0.3, toe=1.0, slope=45.0, tongue_top=0.45):
    """Still water to x = shoreline, a tongue up the beach, and spray above it (m)."""
    xs = np.arange(dp / 2, toe + depth, dp)
    zs = np.arange(dp / 2, depth, dp)
    gx, gz = (a.ravel() for a in np.meshgrid(xs, zs, indexing="ij"))
    t = math.tan(math.radians(slope))
    keep = (gx < toe) | (gz - (gx - toe) * t > dp / 2)
    water = np.column_stack([gx[keep], gz[keep]])
    # a tongue one particle thick, dp/2 above the beach, from the shoreline up to tongue_top
    s = np.arange(depth - 3 * dp, tongue_top, dp / 2)
    tongue = np.column_stack([toe + s / t, s + dp])
    spray = np.array([[toe + 0.7 / t, 0.75], [toe + 0.9, 0.02 + 0.9 * t]])  # near the beach
    return np.vstack([water, tongue, spray]), dp, depth, toe, slope


def test_runup_is_the_tongue_tip_without_spray():
    pts, dp, depth, toe, slope = _tank_of_particles()
    fluid = np.ones(len(pts), dtype=bool)
    r = runup(pts, fluid, toe_x=toe, slope_deg=slope, depth=depth, dp=dp)
    tip = pts[:-2, 1].max()  # the spray (last two) is higher but detached
    assert pts[-2:, 1].min() > tip
    assert r == pytest.approx(tip + dp / 2 - depth)
    assert r == pytest.approx(0.45 - 0.3 + dp, abs=dp)


def test_runup_nan_without_water_on_the_beach():
    pts = np.array([[0.1, 0.1], [0.12, 0.1]])
    r = runup(pts, np.ones(2, bool), toe_x=1.0, slope_deg=45.0, depth=0.3, dp=0.02)
    assert math.isnan(r)


def test_main_body_is_the_largest_linked_set():
    dp = 0.02
    block = np.column_stack([np.repeat(np.arange(10) * dp, 10), np.tile(np.arange(10) * dp, 10)])
    blob = block[:4] + [1.0, 1.0]
    mask = main_body(np.vstack([block, blob]), dp)
    assert mask[:100].all() and not mask[100:].any()
