"""Gauges and run-up: still water reads zero; the run-up tongue excludes spray."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave.cases.tank.geometry import bed_z
from sphwave.measure.body import main_body, tongue_band
from sphwave.measure.gauges import free_surface_elevation
from sphwave.measure.runup import runup


@pytest.fixture(scope="module")
def still_tank(core):
    """The paddle held still for 1 s, d/dp = 15, 45 degree beach: (case, Dataset)."""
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
    return case, _run(engine, core, sc, rec, progress=False)


def test_still_water_reads_zero_within_a_quarter_dp_for_one_second(still_tank):
    """Paddle held still: every gauge reads |eta| <= dp/4 at every sample over 1 s."""
    case, ds = still_tank
    eta = ds["eta"].values
    assert eta.shape == (21, 10)
    assert np.all(np.isfinite(eta))
    assert np.abs(eta).max() <= case.dp / 4
    assert ds.attrs["n_lost"] == 0


def test_still_water_runup_stays_at_zero(still_tank):
    """Still water's run-up stays within dp/2 of 0 for 1 s on the 45 degree beach (d/dp = 15):
    0.42 dp at most (at t = 0.95 s) with the default h = 2.5 dp, 2026-12-17. At h = 2 dp the
    shoreline's wedge of particles climbed the beach, pushed up by the boundary particles:
    1.08 dp at t = 0.55 s (1.2 dp at d/dp = 10, 0.4 dp on 1:10; this was a strict xfail)."""
    case, ds = still_tank
    assert np.abs(ds["runup"].values).max() <= case.dp / 2


def _columns(core, top, dp=0.02, n_columns=150):
    """An engine (never stepped) holding fluid columns of width dp whose heights are
    ``top(x)`` (m) rounded to whole cells, on three rows of bed: (engine, column x, column
    top), the tops being the upper edges of the columns' top cells (m)."""
    xs = (np.arange(n_columns) + 0.5) * dp
    cells = np.rint(np.array([top(x) for x in xs]) / dp).astype(int)
    fx = np.repeat(xs, cells)
    fz = np.concatenate([(np.arange(n) + 0.5) * dp for n in cells])
    bx = np.tile((np.arange(-5, n_columns + 5) + 0.5) * dp, 3)
    bz = np.repeat(-(np.arange(3) + 0.5) * dp, n_columns + 10)
    x, z = np.concatenate([fx, bx]), np.concatenate([fz, bz])
    kind = np.concatenate([np.zeros(fx.size), np.ones(bx.size)]).astype(np.uint8)
    n = x.size
    engine = core.Engine(
        x, z, np.zeros(n), np.zeros(n), np.full(n, 1000.0 * dp * dp), np.full(n, 1000.0), kind,
        dp=dp, h=1.3 * dp, c0=17.0, domain=(-1.0, 4.0, -1.0, 2.0), threads=1,
    )  # fmt: skip
    return engine, xs, cells * dp


@pytest.mark.parametrize("shape", ["slope", "hump"])
def test_gauges_read_a_known_non_flat_surface(core, shape):
    """A surface sloping at 1:10, and a solitary-wave hump of 0.09 m on 0.3 m, made of
    particle columns: every gauge (at column centres over 2.2 m) reads the columns' tops
    within dp/4 (the still-water tolerance). The kernel (support 2.6 dp) sees the staircase
    smoothed, so the truth is the tops averaged over the column and its two neighbours;
    measured 0.12 dp (0.22 dp against the column's own top). A 0.3 contour instead of 0.5
    reads 0.37 dp high and fails."""
    d, dp = 0.3, 0.02
    k = math.sqrt(3 * 0.09 / (4 * d**3))
    tops = {
        "slope": lambda x: d + 0.1 * (x - 1.5),
        "hump": lambda x: d + 0.09 / math.cosh(k * (x - 1.5)) ** 2,
    }
    engine, xs, top = _columns(core, tops[shape], dp)
    idx = np.arange(20, 130)
    eta = free_surface_elevation(engine, xs[idx], np.zeros(idx.size), 1.0, d)
    truth = (top[idx - 1] + top[idx] + top[idx + 1]) / 3 - d
    assert np.ptp(truth) > 2.5 * dp  # relief of several cells (3 to 11 dp)
    np.testing.assert_allclose(eta, truth, rtol=0, atol=dp / 4)


@pytest.mark.parametrize("scheme", ["low_damping", "paper"])
@pytest.mark.parametrize("slope", [45.0, "1:10"])
def test_gauges_over_the_beach_read_still_water(core, slope, scheme):
    """The tank at rest: gauges over the beach, searched from the beach surface up, read
    eta = 0 within 0.01 dp wherever the still water is at least 2.3 h deep: 3 dp at the
    paper's h = 1.3 dp (measured within 0.006 dp), 4.6 dp at h = 2 dp (0.0035 dp). Closer to
    the bed the fluid fraction, which counts fluid particles only, falls below 0.5 (at 2h:
    -0.02 dp at h = 2 dp on 45 degrees; see the xfail below)."""
    from sphwave.cases.tank.probe import tank_scenario

    case = sphwave.Case(
        flat_length=1.0, dp=0.02, slope=slope, duration=0.1, gauges=[0.5], scheme=scheme
    )
    sc = tank_scenario(case)
    engine = core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
    xs = np.linspace(case.flat_length, case.shoreline_x - 2.3 * case.h / case.tan_beta, 20)
    z_bed = bed_z(case, xs)
    assert z_bed.max() > case.depth / 2  # half-way up the wet beach and beyond
    eta = free_surface_elevation(engine, xs, z_bed, case.crest_z + case.depth, case.depth)
    np.testing.assert_allclose(eta, 0.0, atol=0.01 * case.dp)


@pytest.mark.xfail(
    strict=True,
    reason="target: a gauge over the beach reads still water as eta = 0 where it is wet; "
    "today one in 1.3 dp of still water reads dry (NaN), and one in 2 dp reads -0.25 dp on "
    "1:10: the fluid fraction counts fluid particles only, so within 2h of the bed it stays "
    "below 0.5",
)
def test_gauge_in_shallow_still_water_over_the_beach_reads_zero(core):
    from sphwave.cases.tank.probe import tank_scenario

    case = sphwave.Case(flat_length=1.0, dp=0.02, slope="1:10", duration=0.1, gauges=[0.5])
    sc = tank_scenario(case)
    engine = core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
    xs = case.shoreline_x - np.array([2.0, 1.3]) * case.dp / case.tan_beta
    eta = free_surface_elevation(engine, xs, bed_z(case, xs), case.crest_z + case.depth, case.depth)
    np.testing.assert_allclose(eta, 0.0, atol=0.1 * case.dp)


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


@pytest.mark.parametrize(
    ("scheme", "disorder", "mean_bound"),
    [("paper", 0.0, 0.001), ("paper", 0.2, 0.02), ("low_damping", 0.0, 0.002)]
    + [("low_damping", 0.2, 0.02)],
)
def test_surface_read_on_still_water_has_no_shelf_sized_bias(core, scheme, disorder, mean_bound):
    """Issue 13, the shelf behind the crest: is it an artefact of reading the surface? The
    gauge code on the still tank's particle set (the lattice, and the lattice with every fluid
    particle moved by up to +-0.2 dp in x and z, the disorder a wave leaves) reads a mean eta
    over 13 gauges within 0.001 dp and 0.02 dp with the paper's kernel (measured: 2e-6 dp and
    0.006 dp; largest gauge 0.0006 dp and 0.14 dp), within 0.002 dp and 0.02 dp with Wendland
    at h = 2 dp (measured: -0.0013 dp and -0.0019 dp; largest 0.0018 dp and 0.083 dp), every
    gauge within dp/4.
    The shelf measured behind the crest is 0.05 H = 0.15 dp at d/dp = 10, H/d = 0.3 and 0.15 H
    = 0.45 dp at d/dp = 30, H/d = 0.1 (issue 13): 8-20 times more; the particle count behind
    the crest (no surface read) shows it too, as the volume the decaying crest sheds
    (benches/validation/shelf_probe.py)."""
    from sphwave.cases.tank.probe import tank_scenario
    from sphwave.measure.gauges import free_surface_elevation

    gauges = [float(x) for x in np.arange(0.25, 1.76, 0.125)]
    case = sphwave.Case(flat_length=2.0, dp=0.02, gauges=gauges, scheme=scheme)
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
