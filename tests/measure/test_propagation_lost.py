"""The crest height lost along a propagation path (sphwave.measure.propagation.height_lost):
the least-squares line through every gauge's height, not the two end gauges alone."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sphwave.measure.propagation import height_line, height_lost

XS = 0.6 * np.arange(11)  # 11 gauges 2 d apart at d = 0.3 m


def test_a_linear_decay_is_read_exactly() -> None:
    """A crest that falls linearly by 2 % from the first gauge to the last loses 2 %."""
    heights = 0.06 * (1.0 - 0.02 * XS / XS[-1])
    assert height_lost(XS, heights) == pytest.approx(0.02, rel=1e-9)
    slope, icept = height_line(XS, heights)
    assert icept == pytest.approx(0.06, rel=1e-12)
    assert slope == pytest.approx(-0.06 * 0.02 / XS[-1], rel=1e-9)


def test_scatter_at_the_end_gauges_does_not_read_as_a_loss() -> None:
    """A steady crest that scatters by +/-1 % from gauge to gauge (as a particle-resolved
    crest does), here with no trend at all (the scatter is orthogonal to x), loses nothing
    on the line, where the end gauges alone read about 2 %."""
    scatter = np.array([1, -1, 1, 1, -1, -1, 1, 1, 1, 1, -1.0])
    assert float(np.dot(scatter, XS - XS.mean())) == pytest.approx(0.0, abs=1e-12)
    heights = 0.18 * (1.0 + 0.01 * scatter)
    ends = 1.0 - heights[-1] / heights[0]
    assert ends == pytest.approx(0.0198, abs=1e-4)
    assert height_lost(XS, heights) == pytest.approx(0.0, abs=1e-12)


def test_gauges_without_a_crest_are_left_out() -> None:
    """NaN heights (a failed fit) are skipped, and the ends are the first and last gauges
    with a height; fewer than two give NaN."""
    heights = 0.06 * (1.0 - 0.01 * XS / XS[-1])
    gappy = heights.copy()
    gappy[[0, 5, 10]] = math.nan
    span = (XS[9] - XS[1]) / XS[-1]
    expected = 1.0 - (1.0 - 0.01 * XS[9] / XS[-1]) / (1.0 - 0.01 * XS[1] / XS[-1])
    assert height_lost(XS, gappy) == pytest.approx(expected, rel=1e-9)
    assert expected == pytest.approx(0.01 * span, rel=0.01)
    one = np.full(XS.size, math.nan)
    one[3] = 0.06
    assert math.isnan(height_lost(XS, one))
    assert height_line(XS, one) is None
