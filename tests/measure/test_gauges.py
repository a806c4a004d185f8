"""Gauges and run-up: still water reads zero; the run-up tongue excludes spray."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave.measure.body import main_body, tongue_band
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


def _standing_tongue(normal, dp=0.02, depth=0.3, toe=1.0, tongue_top=0.42):
    """Still water to the shoreline and a tongue one particle thick running up a 45 degree
    beach ``normal`` (m) off it, normal to the beach: where the water runs up at h = 2 dp."""
    xs = np.arange(dp / 2, toe + depth, dp)
    zs = np.arange(dp / 2, depth, dp)
    gx, gz = (a.ravel() for a in np.meshgrid(xs, zs, indexing="ij"))
    keep = (gx < toe) | (gz - (gx - toe) > dp / 2)
    s = np.arange((depth - 3 * dp) * math.sqrt(2), (tongue_top - normal) * math.sqrt(2), dp / 2)
    c = math.sqrt(0.5)  # cos 45 = sin 45
    tongue = np.column_stack([toe + s * c - normal * c, s * c + normal * c])
    return np.vstack([np.column_stack([gx[keep], gz[keep]]), tongue]), tongue


def test_runup_band_scales_with_h():
    """A tongue 2.05 dp off the beach (its stand-off at h = 2 dp) is read with the band scaled
    to h = 2 dp (2 h / 1.3 = 3.08 dp) and missed by the 2 dp band of h = 1.3 dp, which then
    sees only the still water (run-up near 0, against the tongue's 0.12 m)."""
    dp, depth = 0.02, 0.3
    pts, tongue = _standing_tongue(2.05 * dp)
    fluid = np.ones(len(pts), dtype=bool)
    kw = dict(toe_x=1.0, slope_deg=45.0, depth=depth, dp=dp)
    tip = tongue[:, 1].max() + dp / 2 - depth
    assert tip > 0.1
    assert runup(pts, fluid, coef_h=2.0, **kw) == pytest.approx(tip, abs=1e-12)
    assert runup(pts, fluid, **kw) < dp
    assert runup(pts, fluid, coef_h=1.3, **kw) == runup(pts, fluid, **kw)
    # at the default h the band is exactly the former fixed 2 dp, bit for bit
    assert tongue_band(dp) == 2.0 * dp and tongue_band(dp, 1.3) == 2.0 * dp
    assert tongue_band(dp, 2.0) == pytest.approx(2.0 * dp * 2.0 / 1.3, rel=1e-15)


@pytest.mark.parametrize(("disorder", "mean_bound"), [(0.0, 0.001), (0.2, 0.02)])
def test_surface_read_on_still_water_has_no_shelf_sized_bias(core, disorder, mean_bound):
    """Issue 13, the shelf behind the crest: is it an artefact of reading the surface? The
    gauge code on the still tank's particle set (the lattice, and the lattice with every fluid
    particle moved by up to +-0.2 dp in x and z, the disorder a wave leaves) reads a mean eta
    over 13 gauges within 0.001 dp and 0.02 dp (measured: 2e-6 dp and 0.006 dp; largest
    gauge 0.0006 dp and 0.14 dp), every gauge within dp/4.
    The shelf measured behind the crest is 0.05 H = 0.15 dp at d/dp = 10, H/d = 0.3 and 0.15 H
    = 0.45 dp at d/dp = 30, H/d = 0.1 (issue 13): 8-20 times more; the particle count behind
    the crest (no surface read) shows it too, as the volume the decaying crest sheds
    (benches/validation/shelf_probe.py)."""
    from sphwave.cases.tank.probe import tank_scenario
    from sphwave.measure.gauges import free_surface_elevation

    gauges = [float(x) for x in np.arange(0.25, 1.76, 0.125)]
    case = sphwave.Case(flat_length=2.0, dp=0.02, gauges=gauges)
    sc = tank_scenario(case)
    arrs = sc.particles.engine_arrays()
    fluid = arrs["kind"] == 0
    rng = np.random.default_rng(0)
    for key in ("x", "z"):
        arrs[key] = arrs[key].copy()
        arrs[key][fluid] += rng.uniform(-disorder, disorder, fluid.sum()) * case.dp
    engine = core.Engine(**arrs, **sc.engine_kwargs)
    p = sc.probe
    eta = free_surface_elevation(engine, p.xs, p.z_bed, p.z_top, case.depth)
    assert abs(eta.mean()) < mean_bound * case.dp
    assert np.abs(eta).max() < case.dp / 4
