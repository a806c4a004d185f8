"""The breaking detector.

On synthetic particle sets (no engine): still water, a jet over air, spray, a tongue on a steep
beach, the persistence rule, and the look-alikes of a jet that fooled it on real runs (each
reproduces what the particles showed at a false detection: the front of the wave reflected from
a 45 degree beach, its lip open to the sea; a surface layer lifted off the water; a void in a
fast crest; the water left standing at the toe by the run-down, its lip over the drained beach;
a sparse run-up tongue on a steep beach). On the real core: the paper's breaker breaks on the
beach, and a surging wave runs up a 45 degree beach and back down without breaking.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import sphwave
from sphwave.measure.breaking import PERSIST_TIME, BreakDetector, overhang_columns, overhang_x

DP = 0.02
DEPTH = 0.3  # still-water level (m) of the synthetic sets
JET_U = 2.2  # m/s: the speed of an H/d = 0.6 solitary wave, sqrt(g (d + H)), at d = 0.3 m
C_FLAT = math.sqrt(9.81 * DEPTH)  # 1.72 m/s: sqrt(g h) over the flat, the jet's lower bound


def flat(x):
    return np.zeros_like(x)


def beach45(x, toe=1.0):
    return np.where(x > toe, x - toe, 0.0)


def block(x0, x1, z0, z1, dp=DP):
    xs = np.arange(x0 + dp / 2, x1, dp)
    zs = np.arange(z0 + dp / 2, z1, dp)
    gx, gz = np.meshgrid(xs, zs, indexing="ij")
    return np.column_stack([gx.ravel(), gz.ravel()])


def moving(points, u=0.0, w=0.0):
    """(points, velocities): every particle of the set at (u, w) (m/s)."""
    return points, np.tile([u, w], (len(points), 1))


def detect(*parts, bed=flat):
    """overhang_x of the union of (points, velocities) parts, columns from x = 0.1 m."""
    points = np.vstack([p for p, _ in parts])
    velocities = np.vstack([v for _, v in parts])
    return overhang_x(points, velocities, np.ones(len(points), bool), DP, bed, 0.1, DEPTH)


def test_still_water_is_single_valued():
    rng = np.random.default_rng(1)
    water = block(0.0, 2.0, 0.0, 0.3)
    water += rng.uniform(-0.2 * DP, 0.2 * DP, water.shape)  # particle disorder
    assert math.isnan(detect(moving(water)))


def test_a_jet_over_air_is_detected_where_it_overhangs():
    water = block(0.0, 2.0, 0.0, 0.3)
    wave = block(1.0, 1.4, 0.3, 0.5)
    jet = block(1.4, 1.6, 0.44, 0.5)  # 3 rows thick, 0.14 m above the still water
    x = detect(moving(water), moving(wave, 0.8), moving(jet, JET_U))
    assert 1.4 < x < 1.6


def test_a_jet_slower_than_the_slowest_wave_is_not_thrown_by_the_wave():
    water = block(0.0, 2.0, 0.0, 0.3)
    wave = block(1.0, 1.4, 0.3, 0.5)
    jet = block(1.4, 1.6, 0.44, 0.5)
    assert math.isnan(detect(moving(water), moving(wave, 0.8), moving(jet, 0.95 * C_FLAT)))
    assert 1.4 < detect(moving(water), moving(wave, 0.8), moving(jet, 1.05 * C_FLAT)) < 1.6


def test_detached_spray_is_ignored():
    water = block(0.0, 2.0, 0.0, 0.3)
    drops = np.array([[1.5, 0.45], [1.5 + 0.6 * DP, 0.45]])  # a pair of droplets in the air
    assert math.isnan(detect(moving(water), moving(drops, JET_U)))


def test_tongue_on_a_45_degree_beach_is_not_an_overhang():
    water = block(0.0, 1.6, 0.0, 0.5)
    # keep particles 2 dp from the beach surface, normal to it (a generous stand-off of the
    # dynamic boundary particles), which is 2.8 dp in the vertical: more than the 3 dp gap
    # with the particle's own half spacing, were it measured vertically
    off = (water[:, 1] - beach45(water[:, 0])) / math.sqrt(2)
    water = water[(water[:, 0] <= 1.0) | (off >= 2.0 * DP)]
    assert math.isnan(detect(moving(water, JET_U), bed=beach45))


def test_the_front_of_a_wave_running_seaward_is_not_a_break():
    # the crest reflected from the 45 degree beach runs seaward (-x) with a lip of particles
    # over its seaward face (H/d = 0.6, 2 m flat: at d/dp = 15, t = 3.72 s, x = 1.74 m, two
    # particles over a 3.3 dp gap, u = -0.7 m/s): the mirror image of a jet, open to the sea
    water = block(0.0, 2.0, 0.0, 0.3)
    wave = block(1.0, 1.4, 0.3, 0.5)
    lip = block(0.94, 1.0, 0.44, 0.5)
    assert math.isnan(detect(moving(water), moving(wave, -0.7), moving(lip, -0.7)))
    mirrored = block(1.4, 1.46, 0.44, 0.5)  # the same lip on the shoreward face, thrown forward
    assert 1.4 < detect(moving(water), moving(wave, 0.8), moving(mirrored, JET_U)) < 1.46


def test_a_surface_layer_lifted_off_the_water_is_not_a_jet():
    # the top row lifted 3 dp off the row under it over 0.25 m and joined to the water at both
    # ends (Wendland C2, h = 2 dp, H/d = 0.5, d/dp = 15, t = 1.96-2.30 s, x = 2.6-3.4 m: three
    # to seven particles over a 3.0-3.2 dp gap): air under a lid, closed towards the shore.
    # The lid moves as fast as the crest's top layers at d/dp = 30 (2 m/s, above sqrt(g d)),
    # so that only its closed air tells it from a jet
    water = block(0.0, 2.0, 0.0, 0.3)
    lid = block(0.9, 1.3, 0.36, 0.38)
    ends = np.vstack([block(0.88, 0.9, 0.3, 0.38), block(1.3, 1.32, 0.3, 0.38)])
    assert math.isnan(detect(moving(water), moving(lid, 2.0), moving(ends, 2.0)))


def test_a_void_in_a_fast_crest_is_not_a_jet():
    water = block(0.0, 2.0, 0.0, 0.4)
    void = (np.abs(water[:, 0] - 1.0) < 0.1) & (np.abs(water[:, 1] - 0.25) < 0.05)
    assert math.isnan(detect(moving(water[~void], 2.0)))  # a 5 dp hole under 7 rows of water


def test_water_left_standing_by_the_run_down_is_not_a_jet():
    # at the toe of the 45 degree beach the run-down drains the beach below still water and
    # leaves the water standing in a near-vertical face, a lip of it over the drained beach
    # (H/d = 0.6, 2 m flat, d/dp = 30: t = 2.80-2.98 s, x = 2.04-2.10 m, 2-35 particles over
    # gaps of 3.4-15 dp, u = -0.13 to 0.35 m/s): air under water, open towards the shore, but
    # water not thrown forward by a wave
    water = block(0.0, 1.06, 0.0, 0.34)  # its face 0.06 m past the toe, from the bed up
    water = water[water[:, 1] - beach45(water[:, 0]) >= DP]
    x = np.arange(1.06 + DP / 2, 1.12, DP / 2)
    sheet = np.column_stack([x, beach45(x) + DP])  # the backwash, 1 dp off the drained beach
    lip = block(1.06, 1.12, 0.24, 0.3)  # 3 columns, 3 rows, 5-7 dp over the sheet
    parts = (moving(water), moving(sheet, -0.5), moving(lip, 0.1, -0.9))
    assert math.isnan(detect(*parts, bed=beach45))
    thrown = (moving(water), moving(sheet, -0.5), moving(lip, JET_U))
    assert 1.06 < detect(*thrown, bed=beach45) < 1.12  # the same lip thrown forward is a jet


def test_water_on_a_steep_beach_is_not_a_jet():
    # on a 45 degree beach a 2 dp column rises 2 dp from its seaward edge to its shoreward
    # one: a sparse run-up tongue can put one particle hugging the bed at the seaward edge and
    # two more, 1.9 dp off the bed, at the shoreward edge, 3.4 dp higher: a vertical gap under
    # water that touches the bed (within the run-up tongue's 2 dp of it), not a jet over air.
    # The column scan is given these particles as the main body (step 3 alone).
    x0 = 1.4 + 0.02 * DP  # the seaward edge of a column (columns start at x = 0.1), above the
    # still shoreline (x = 1.3), where any shoreward motion counts as thrown forward
    along = np.array([0.05, 1.5, 1.95]) * DP
    normal = np.array([0.5, 1.9, 1.9]) * DP * math.sqrt(2)
    tongue = np.column_stack([x0 + along, beach45(x0 + along) + normal])
    water = block(0.0, 1.3, 0.0, 0.3)
    water = water[water[:, 1] - beach45(water[:, 0]) >= DP]
    points = np.vstack([water, tongue])
    u = np.r_[np.zeros(len(water)), np.ones(len(tongue))]  # running up the beach at 1 m/s
    assert overhang_columns(points, u, DP, beach45, 0.1, DEPTH).size == 0


def test_the_bed_band_scales_with_h():
    """The same sparse tongue as above, its two upper particles 2.6 dp off the beach: beyond
    the 2 dp band of h = 1.3 dp they are over air, a jet; at h = 2 dp the band, the run-up
    tongue's (2 h / 1.3 = 3.08 dp), holds them on the bed, as the boundary's stand-off there
    is 2.0-2.1 dp."""
    x0 = 1.4 + 0.02 * DP
    along = np.array([0.05, 1.5, 1.95]) * DP
    normal = np.array([0.5, 2.6, 2.6]) * DP * math.sqrt(2)
    tongue = np.column_stack([x0 + along, beach45(x0 + along) + normal])
    water = block(0.0, 1.3, 0.0, 0.3)
    water = water[water[:, 1] - beach45(water[:, 0]) >= DP]
    points = np.vstack([water, tongue])
    u = np.r_[np.zeros(len(water)), np.ones(len(tongue))]
    assert overhang_columns(points, u, DP, beach45, 0.1, DEPTH).size > 0
    assert overhang_columns(points, u, DP, beach45, 0.1, DEPTH, coef_h=2.0).size == 0


def test_one_sample_is_not_a_break_two_are():
    # at the default output interval, 0.05 s: two consecutive samples span PERSIST_TIME
    det = BreakDetector()
    for t, x in [(1.0, math.nan), (1.05, 3.0), (1.1, math.nan), (1.15, 3.5), (1.2, 3.6)]:
        det.update(t, x)
    assert det.attrs() == {"broke": 1, "break_x": 3.5, "break_t": 1.15}
    assert BreakDetector().attrs()["broke"] == 0


def test_a_break_must_last_persist_time_at_any_sampling():
    # at 0.02 s, two or three samples (0.02, 0.04 s) are a spill off a crest, four a jet
    det = BreakDetector()
    track = [(1.0, 1.7), (1.02, 1.7), (1.04, math.nan), (1.10, 2.3), (1.12, 2.3), (1.14, 2.4)]
    track += [(1.16, math.nan), (1.5, 3.9), (1.52, 4.0), (1.54, 4.1), (1.56, 4.1)]
    for t, x in track:
        det.update(t, x)
    assert det.attrs() == {"broke": 1, "break_x": 3.9, "break_t": 1.5}
    assert PERSIST_TIME == 0.05


# -- real waves on the real core -----------------------------------------------------------


@pytest.fixture(scope="module")
def breaker():
    """The paper's breaker (H/d = 0.794, 2 m flat, 1:10 beach) at d/dp = 12, past its break,
    in the paper's scheme, sampled every 0.02 s. At d/dp = 10 its jet is not resolved: since
    the beach's toe has no hole (tests/cases/test_beach_toe.py) it overhangs for 0.02 s only
    (t = 2.67-2.69 s at 0.01 s sampling, under PERSIST_TIME), where the old toe's run happened
    to hold it for two samples of 0.05 s; with the default (low_damping) at d/dp = 10 no sample
    overhangs in 3 s (the jet is thinner than its kernel support 4 dp = 0.12 m). At d/dp = 15
    it breaks at x = 4.44 m, t = 2.48 s (the validation study's breaking run)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sphwave.BreakingWaveWarning)
        case = sphwave.Case.paper_breaking(
            0.794, dp=0.025, duration=2.8, output_interval=0.02, scheme="paper"
        )
    return case, sphwave.simulate(case, progress=False)


@pytest.fixture(scope="module")
def surging():
    """H/d = 0.6 on the 45 degree beach (2 m flat, d/dp = 10), through run-up and run-down."""
    case = sphwave.Case.paper(0.6, flat_length=2.0, dp=0.03, duration=3.2, output_interval=0.05)
    return case, sphwave.simulate(case, progress=False)


def test_the_paper_breaker_breaks_on_the_beach(breaker):
    """It breaks on the wet beach, between the toe and the still shoreline, within 1 m (3.3
    depths) of the paper's x = 4 m (Grilli's breaking depth puts it at 3.87 m; this coarse run
    measures 4.67 m at t = 2.58 s)."""
    case, ds = breaker
    assert ds.attrs["broke"] == 1
    x = ds.attrs["break_x"]
    assert case.flat_length < x < case.shoreline_x
    assert abs(x - 4.0) < 1.0


def test_a_surging_wave_on_a_45_degree_beach_does_not_break(surging):
    """Grilli's S0 = 1.52 tan(45) / sqrt(0.6) = 1.96 (> 0.37: surging). The run covers the run-up
    (above half Synolakis' R) and the run-down below still water, and no sample overhangs."""
    case, ds = surging
    assert not case.breaks
    runup = ds["runup"].values
    top = int(np.nanargmax(runup))
    assert runup[top] > 0.5 * case.runup_estimate
    assert np.nanmin(runup[top:]) < 0.0
    assert ds.attrs["broke"] == 0
    assert np.isnan(ds["overhang_x"].values).all()
