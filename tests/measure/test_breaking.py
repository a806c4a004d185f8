"""The breaking detector on synthetic particle sets (no engine): still water, a jet over air,
spray, a tongue on a steep beach, and the persistence rule."""

from __future__ import annotations

import math

import numpy as np

from sphwave.measure.breaking import BreakDetector, overhang_x

DP = 0.02


def flat(x):
    return np.zeros_like(x)


def block(x0, x1, z0, z1, dp=DP):
    xs = np.arange(x0 + dp / 2, x1, dp)
    zs = np.arange(z0 + dp / 2, z1, dp)
    gx, gz = np.meshgrid(xs, zs, indexing="ij")
    return np.column_stack([gx.ravel(), gz.ravel()])


def detect(points, bed=flat):
    return overhang_x(points, np.ones(len(points), bool), DP, bed, 0.1)


def test_still_water_is_single_valued():
    rng = np.random.default_rng(1)
    water = block(0.0, 2.0, 0.0, 0.3)
    water += rng.uniform(-0.2 * DP, 0.2 * DP, water.shape)  # particle disorder
    assert math.isnan(detect(water))


def test_a_jet_over_air_is_detected_where_it_overhangs():
    water = block(0.0, 2.0, 0.0, 0.3)
    wave = block(1.0, 1.4, 0.3, 0.5)
    jet = block(1.4, 1.6, 0.44, 0.5)  # 3 rows thick, 0.14 m above the still water
    x = detect(np.vstack([water, wave, jet]))
    assert 1.4 < x < 1.6


def test_detached_spray_is_ignored():
    water = block(0.0, 2.0, 0.0, 0.3)
    drops = np.array([[1.5, 0.45], [1.5 + 0.6 * DP, 0.45]])  # a pair of droplets in the air
    assert math.isnan(detect(np.vstack([water, drops])))


def test_tongue_on_a_45_degree_beach_is_not_an_overhang():
    toe = 1.0

    def beach(x):
        return np.where(x > toe, x - toe, 0.0)

    water = block(0.0, 1.6, 0.0, 0.5)
    # keep particles 2 dp from the beach surface, normal to it (a generous stand-off of the
    # dynamic boundary particles), which is 2.8 dp in the vertical: more than the 3 dp gap
    # with the particle's own half spacing, were it measured vertically
    off = (water[:, 1] - beach(water[:, 0])) / math.sqrt(2)
    water = water[(water[:, 0] <= toe) | (off >= 2.0 * DP)]
    assert math.isnan(detect(water, beach))


def test_one_sample_is_not_a_break_two_are():
    det = BreakDetector()
    for t, x in [(1.0, math.nan), (1.02, 3.0), (1.04, math.nan), (1.06, 3.5), (1.08, 3.6)]:
        det.update(t, x)
    assert det.attrs() == {"broke": 1, "break_x": 3.5, "break_t": 1.06}
    assert BreakDetector().attrs()["broke"] == 0
