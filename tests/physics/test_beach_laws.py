"""Run-up and breaking on a plane beach (sphwave.physics.beach) against the papers' numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sphwave.physics import beach


def test_synolakis_runup_non_breaking_and_breaking():
    # R/d = 2.831 sqrt(cot beta) (H/d)^(5/4), here on Synolakis' 1:19.85 beach
    tan_beta = 1.0 / 19.85
    assert beach.synolakis_runup(0.02, tan_beta) == pytest.approx(
        2.831 * math.sqrt(19.85) * 0.02**1.25, rel=1e-15
    )
    assert beach.synolakis_runup(0.3, 1.0, depth=0.3) == pytest.approx(0.3 * 2.831 * 0.3**1.25)
    assert beach.synolakis_runup_breaking(0.5, depth=2.0) == pytest.approx(2 * 0.918 * 0.5**0.606)
    h = np.array([0.1, 0.2])  # arrays too
    np.testing.assert_allclose(beach.synolakis_runup(h, 1.0), 2.831 * h**1.25)


def test_grilli_breaking_criterion_and_types():
    assert beach.grilli_s0(0.3, 1.0) == pytest.approx(1.521 / math.sqrt(0.3))
    assert not beach.breaks(0.3, 1.0)  # the paper's 45 degree beach: no breaking
    assert beach.breaks(0.794, 0.1)  # its 1:10 beach at H/d = 0.794: plunging
    assert beach.grilli_breaker_type(beach.grilli_s0(0.794, 0.1)) == "plunging"
    assert beach.breaks(0.8, 1.0)  # above McCowan's limit, whatever the slope
    types = [beach.grilli_breaker_type(s) for s in (0.37, 0.31, 0.30, 0.025, 0.01)]
    assert types == ["no breaking", "surging", "plunging", "spilling", "spilling"]
    s0 = beach.grilli_s0(0.5, 0.05)
    assert beach.grilli_breaking_depth(0.5, 0.05) == pytest.approx(0.149 / s0**0.523)


def test_runup_estimate_picks_the_branch():
    assert beach.runup_estimate(0.3, 1.0, 0.3) == beach.synolakis_runup(0.3, 1.0, 0.3)
    assert beach.runup_estimate(0.794, 0.1, 0.3) == beach.synolakis_runup_breaking(0.794, 0.3)
