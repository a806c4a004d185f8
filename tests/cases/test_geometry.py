"""Tank and dam-break particles: counts, spacing, no overlaps, volume, initial density."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from sphwave import Case, DamBreak
from sphwave.cases.dambreak import dambreak_particles
from sphwave.cases.particles import CROWDED, FIXED, FLUID, MOVING
from sphwave.cases.tank.geometry import (
    back_wall_x,
    beach_top_x,
    bed_z,
    estimate_counts,
    tank_particles,
)
from sphwave.cases.tank.geometry import wet_area as tank_wet_area
from sphwave.physics.constants import GAMMA, RHO0

CASES = [
    Case(dp=0.03),
    Case(dp=0.02, flat_length=3.0, slope=30.0),
    Case(dp=0.03, flat_length=2.0, slope="1:10", H_over_d=0.5),
    Case(dp=0.01, depth=0.1, flat_length=1.0, slope=80.0),
]


@pytest.fixture(params=CASES, ids=lambda c: f"slope{c.slope:.3g}-dp{c.dp}")
def case(request):
    return request.param


def test_no_fluid_particle_closer_than_dp_to_any_other(case):
    p = tank_particles(case)
    pts = np.column_stack([p.x, p.z])
    fluid = p.kind == FLUID
    dist, _ = cKDTree(pts).query(pts[fluid], k=2)
    assert dist[:, 1].min() >= case.dp * (1 - 1e-9)


@pytest.mark.parametrize("slope", [2.0, 5.71, 17.0, 30.0, 45.0, 60.0, 73.0, 80.0, 88.0])
def test_no_overlaps_at_any_slope(slope):
    """Boundary particles never overlap: at the toe, where the bed's and the beach's layers
    meet, two boundary particles may come to 0.8 dp (boundaries do not interact with each
    other); everywhere else, and between fluid and anything, the spacing is at least dp."""
    c = Case(dp=0.01, depth=0.1, flat_length=1.0, slope=slope, gauges=[0.5])
    p = tank_particles(c)
    pts = np.column_stack([p.x, p.z])
    dist, _ = cKDTree(pts).query(pts, k=2)
    assert dist[:, 1].min() >= 0.75 * c.dp
    far_from_toe = np.abs(p.x - c.flat_length) > 3 * c.boundary_layers() * c.dp
    assert dist[far_from_toe, 1].min() >= c.dp * (1 - 1e-9)
    fluid = p.kind == FLUID
    assert dist[fluid, 1].min() >= c.dp * (1 - 1e-9)


def test_fluid_is_a_dp_lattice(case):
    p = tank_particles(case)
    f = p.kind == FLUID
    for coord in (p.x[f], p.z[f]):
        frac = coord / case.dp - 0.5
        np.testing.assert_allclose(frac, np.round(frac), atol=1e-9)
    pts = np.column_stack([p.x[f], p.z[f]])
    dist, _ = cKDTree(pts).query(pts, k=2)
    np.testing.assert_allclose(dist[:, 1], case.dp, rtol=1e-9)  # each has a neighbour at dp


def test_fluid_volume_is_the_wet_area_within_one_row(case):
    p = tank_particles(case)
    volume = p.n_fluid * case.dp**2
    row = case.dp * case.shoreline_x  # one row of particles along the tank
    assert abs(volume - tank_wet_area(case)) <= row
    assert p.z[p.kind == FLUID].max() == pytest.approx(case.depth - case.dp / 2)
    assert p.z[p.kind == FLUID].min() == pytest.approx(case.dp / 2)


def test_walls_have_enough_layers_and_reach_the_crest(case):
    p = tank_particles(case)
    layers = case.boundary_layers()
    assert layers >= 2
    assert layers * case.dp >= 2 * case.h - case.dp  # the support of a fluid particle dp away
    bed = (p.kind == FIXED) & (p.x < case.flat_length - case.dp) & (p.x > 0)
    assert sorted(set(np.round(p.z[bed] / case.dp, 6))) == [
        -(k - 0.5) for k in range(layers, 0, -1)
    ]
    paddle = p.kind == MOVING
    assert np.all(p.group[paddle] == 0) and np.all(p.group[~paddle] == -1)
    assert sorted(set(np.round(p.x[paddle] / case.dp, 6))) == [
        -(k - 0.5) for k in range(layers, 0, -1)
    ]
    assert p.z[paddle].max() >= case.crest_z - case.dp
    # the beach above the bed's top (z > 0): below it, the toe's corner fill is off the layers
    beach = (p.kind == FIXED) & (p.x > case.flat_length) & (p.z > 0)
    assert p.z[beach].max() >= case.crest_z - 1.5 * case.dp
    back = (p.kind == FIXED) & (p.x < back_wall_x(case))
    assert p.z[back].max() >= case.crest_z - case.dp
    # beach particles sit in layers (k - 1/2) dp below the slope surface
    beta = math.radians(case.slope)
    depth_below = ((p.x[beach] - case.flat_length) * math.tan(beta) - p.z[beach]) * math.cos(beta)
    layer = depth_below / case.dp + 0.5
    np.testing.assert_allclose(layer, np.round(layer), atol=1e-6)
    assert np.round(layer).min() == 1 and np.round(layer).max() == layers


def test_hydrostatic_density(case):
    p = tank_particles(case)
    b = case.c0**2 * RHO0 / GAMMA
    expect = RHO0 * (1 + RHO0 * 9.81 * np.maximum(case.depth - p.z, 0) / b) ** (1 / GAMMA)
    np.testing.assert_allclose(p.rho, expect, rtol=1e-14)
    assert p.rho.min() == RHO0  # above the water line, boundaries start at rho0, never below
    np.testing.assert_allclose(p.mass, RHO0 * case.dp**2)


def test_domain_holds_the_tank_with_margins(case):
    p = tank_particles(case)
    xmin, xmax, zmin, zmax = p.domain
    assert xmin < p.x.min() - 5 * case.h and xmax > p.x.max() + 5 * case.h
    assert zmin < p.z.min() - 5 * case.h and zmax >= 2 * case.crest_z
    assert beach_top_x(case) == pytest.approx(case.flat_length + case.crest_z / case.tan_beta)


def test_estimate_is_close_to_the_real_count(case):
    p = tank_particles(case)
    n, _ = estimate_counts(case)
    assert abs(n - p.x.size) < 0.05 * p.x.size


def test_bed_profile():
    c = Case(dp=0.03, flat_length=2.0, slope=45.0)
    np.testing.assert_allclose(bed_z(c, [0.0, 2.0, 2.5, 3.0]), [0.0, 0.0, 0.5, 1.0])


@pytest.mark.parametrize(("scheme", "n_boundary"), [("low_damping", 3002), ("paper", 1787)])
def test_default_case_counts(scheme, n_boundary):
    c = Case(scheme=scheme)
    p = tank_particles(c)
    # Regression counts, beside an estimate from the geometry alone (not from the code that
    # builds it). Fluid: the wet area over dp^2, 9.7 m x 0.3 m flat + 0.045 m^2 triangle at
    # dp = 0.02 m: 7387.5 cells. The lattice's staircase along the wet beach (0.3 m / sin 45
    # = 0.42 m, 21 cells along it) may gain or lose up to one row of cells: tolerance 21.
    d, dp, beta = 0.3, 0.02, math.radians(45.0)
    fluid_estimate = (d * 9.7 + 0.5 * d * d / math.tan(beta)) / dp**2
    assert abs(p.n_fluid - fluid_estimate) <= d / math.sin(beta) / dp
    assert p.n_fluid == 7380
    # Boundary: layers x wall length / dp. Layers fill the kernel support: ceil(2h/dp) =
    # ceil(2.6) = 3 for the paper's h = 1.3 dp, 5 at the default h = 2.5 dp. Walls (m): bed
    # from the back wall's outer face to the toe, 9.7 + (2 layers + 1) dp (back wall one dp
    # behind the paddle's layers, itself as thick); the beach up to the crest, crest_z / sin
    # 45; the back wall and the paddle, crest_z each; crest_z = d + 1.5 R rounded up to dp
    # (Synolakis: R = 2.831 (0.3)^1.25 d = 0.189 m) = 0.6 m. That is 1783.3 (3 layers), 2992.1
    # (5); each of the 4 walls x layers may round by one particle: tolerance 4 layers.
    layers = math.ceil(2 * c.coef_h)
    crest = d + math.ceil(1.5 * 2.831 * 0.3**1.25 * d / dp) * dp
    assert crest == pytest.approx(c.crest_z)
    walls = (9.7 + (2 * layers + 1) * dp) + crest / math.sin(beta) + 2 * crest
    assert abs(p.n_boundary - layers * walls / dp) <= 4 * layers
    assert p.n_boundary == n_boundary


def test_dambreak_particles():
    c = DamBreak(width=1.0, height=2.0, dp=0.05)
    p = dambreak_particles(c)
    assert p.n_fluid == 20 * 40
    f = p.kind == FLUID
    assert p.x[f].min() == pytest.approx(0.025) and p.x[f].max() == pytest.approx(0.975)
    assert p.z[f].max() == pytest.approx(1.975)
    pts = np.column_stack([p.x, p.z])
    dist, _ = cKDTree(pts).query(pts, k=2)
    assert dist[:, 1].min() >= c.dp * (1 - 1e-9)
    assert np.all(p.rho[(~f) & (p.x > 1.0)] == RHO0)
    assert p.rho[f].max() > RHO0


@settings(max_examples=25, deadline=None)
@given(
    slope=st.floats(3.0, 87.0),
    depth=st.floats(0.1, 0.5),
    per_depth=st.integers(10, 20),
    flat=st.floats(0.5, 3.0),
)
# hypothesis found it: the bed and the 86 degree beach met with two boundary particles 0.74 dp
# apart at the toe. The layers now keep dp along themselves through the joint, where a layer's
# last bed particle and first beach particle come as close as dp cos(beta / 2) (0.731 dp
# here): no closer than CROWDED, which drop_crowded keeps (tests/cases/test_beach_toe.py: a
# hole at the toe drains the water under mDBC, a close pair does not)
@example(slope=86.0, depth=0.1171875, per_depth=19, flat=0.96635)
def test_any_tank_is_well_formed(slope, depth, per_depth, flat):
    case = Case(
        depth=depth,
        dp=depth / per_depth,
        flat_length=flat,
        slope=slope,
        gauges=[flat / 2],
        H_over_d=0.3,
    )
    p = tank_particles(case)
    pts = np.column_stack([p.x, p.z])
    fluid = p.kind == FLUID
    dist, _ = cKDTree(pts).query(pts, k=2)
    assert dist[fluid, 1].min() >= case.dp * (1 - 1e-9)
    assert dist[:, 1].min() >= CROWDED * case.dp * (1 - 1e-9)
    assert abs(p.n_fluid * case.dp**2 - tank_wet_area(case)) <= case.dp * case.shoreline_x
    xmin, xmax, zmin, zmax = p.domain
    assert xmin < p.x.min() and p.x.max() < xmax and zmin < p.z.min() and p.z.max() < zmax


@pytest.mark.parametrize("max_drift", [0.05, 0.031, 0.0])
def test_the_back_wall_makes_room_for_the_absorptions_stroke_limit(max_drift):
    """With active absorption the back wall stands the stroke limit (whole dp) further back
    than for the law's backstroke alone, so that the paddle's correction never takes its back
    layers into the wall's; without absorption (or with no limit) the tank is unchanged,
    particle for particle. Dropping the room in back_wall_x fails the first assertion."""
    from sphwave import Awas, waves

    dp = 0.02
    train = dict(
        depth=0.2, dp=dp, flat_length=1.0, slope=90.0, wave=waves.Regular(height=0.04, period=1.0)
    )
    bare = Case(**train)
    awas = Case(**train, absorption=Awas(max_drift=max_drift))
    moved = back_wall_x(bare) - back_wall_x(awas)
    assert moved == pytest.approx(math.ceil(max_drift / dp - 1e-9) * dp, abs=1e-12)
    # the law's backstroke (whole dp) and one dp stay behind the paddle's back layer as before
    layers, backstroke = bare.boundary_layers(), bare.paddle_backstroke
    room = -(layers + 1) * dp - back_wall_x(bare)
    assert room == pytest.approx(math.ceil(backstroke / dp - 1e-9) * dp, abs=1e-12)
    # the water and the paddle are the same particles; the wall and the bed under it move
    p, q = tank_particles(bare), tank_particles(awas)
    for kind in (FLUID, MOVING):
        np.testing.assert_array_equal(p.x[p.kind == kind], q.x[q.kind == kind])
        np.testing.assert_array_equal(p.z[p.kind == kind], q.z[q.kind == kind])
    assert (q.kind == FIXED).sum() >= (p.kind == FIXED).sum()
    # the solitary-wave tank has no law's backstroke, and takes no absorption
    assert back_wall_x(Case(dp=0.03)) == -(Case(dp=0.03).boundary_layers() + 1) * 0.03
