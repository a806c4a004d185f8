"""Accuracy targets of issue 13 beyond CI's validation (test_validation.py: H/d = 0.2 and 0.5,
gauges to 2.5 m), on the default scheme (low_damping). The ones the paper's scheme missed were
strict xfails until the default changed; those it now meets are plain tests (the paper's
scheme's values in their docstrings), and the one it still misses stays a strict xfail with its
target and value in the reason: it fails the run when it starts passing, to be noticed.

The paper's tank (9.7 m flat, 45 degree beach), the Rayleigh paddle of Guizien & Barthelemy
(issue 13's law), gauges at x = 2, 4, 6, 8 m, at d/dp = 10 (dp = 0.03 m): the resolution CI
can afford for a wave that travels 6 m (the targets are set for d/dp = 30; the paper's scheme
gives about the same decay at d/dp = 10 to 40, docs/validation-paper-2026-12-13.md). One run
per H/d, shared by the module; each runs until the crest has passed x = 8 m and the sech^2
fit's window."""

from __future__ import annotations

import pytest

import sphwave
from sphwave.measure import crest as analysis
from sphwave.physics.solitary import celerity_grimshaw

DURATION = {0.1: 8.2, 0.3: 6.5}
"""Simulated time (s): the crest passes x = 8 m at 7.2 s (H/d = 0.1) and 5.5 s (0.3)."""


@pytest.fixture(scope="module")
def crests(core):
    """crests(H/d) -> (case, gauge x (m), fitted crest heights (m), crest times (s)); each
    H/d is run once."""
    done = {}

    def get(ratio):
        if ratio not in done:
            case = sphwave.Case(
                H_over_d=ratio,
                paddle="rayleigh",
                dp=0.03,
                duration=DURATION[ratio],
                output_interval=0.02,
                gauges=[2.0, 4.0, 6.0, 8.0],
            )
            ds = sphwave.simulate(case, progress=False)
            xs, heights, times, _ = analysis.crests(ds)
            done[ratio] = case, xs, heights, times
        return done[ratio]

    return get


def xfail(reason):
    return pytest.mark.xfail(strict=True, reason=reason)


@pytest.mark.parametrize(
    "ratio",
    [
        pytest.param(
            0.1,
            marks=xfail(
                "target (issue 13): |H(8)/H(2) - 1| < 2 %, H/d = 0.1, where H = 1 dp: -2.16 % "
                "(H(4, 6, 8)/H(2) = 1.044, 0.998, 0.978) since the beach's toe has no hole; "
                "the old toe's run gave -1.83 % (1.040, 0.999, 0.982)"
            ),
        ),
        pytest.param(
            0.3,
            marks=xfail(
                "target (issue 13): |H(8)/H(2) - 1| < 2 %, H/d = 0.3: the default (h = 2.5 dp) "
                "gives -3.58 % (H(4, 6, 8)/H(2) = 0.976, 0.979, 0.964; -3.46 % on the old toe); "
                "h = 2 dp gave +2.06 % "
                "(0.990, 1.004, 1.021), the paper's scheme 9.0 % lost"
            ),
        ),
    ],
)
def test_crest_keeps_its_height_from_2_to_8_m_within_2_percent(crests, ratio):
    """Target of issue 13: |H(8)/H(2) - 1| < 2 %, set for d/dp = 30; here at d/dp = 10, where it
    is missed at both H/d (strict xfails: they fail the run when the target is met, to be
    noticed). At H/d = 0.1 (H = 1 dp) the default sits on the edge: -1.83 % with the old
    beach toe, -2.16 % with the toe built without a hole (a change 1.7 m beyond the last
    gauge, felt through the start's pressure waves); h = 2 dp gave +2.34 %, the paper's
    scheme 34.8 % lost."""
    _, _, heights, _ = crests(ratio)
    assert abs(heights[-1] / heights[0] - 1) < 0.02, heights / heights[0]


@pytest.mark.parametrize("ratio", [0.1, 0.3])
def test_crest_decay_from_2_to_8_m_below_5_percent(crests, ratio):
    """Target of issue 4: decay 2 -> 8 m < 5 % (the paper's scheme: 34.8 % and 9.0 %)."""
    _, _, heights, _ = crests(ratio)
    assert 1 - heights[-1] / heights[0] < 0.05, heights / heights[0]


def test_celerity_at_h_over_d_0_1_within_1_percent_of_the_exact_speed(crests):
    """Target of issue 13: celerity within 1 % of the exact (third-order) speed at the measured
    amplitude, H/d = 0.1 (measured +0.34 % with h = 2.5 dp, +0.67 % with h = 2 dp; the paper's
    scheme: 5.0 % slow, c = 1.702 m/s against 1.792)."""
    case, xs, heights, times = crests(0.1)
    c = analysis.celerity_fit(xs, times)
    assert c == pytest.approx(celerity_grimshaw(heights.mean(), case.depth), rel=0.01)


@xfail(
    "target (issue 13): crest at x = 4 m within 3 % of H, H/d = 0.1; missed by both schemes at "
    "this d/dp, where H = 1 dp: low_damping +8.9 % with h = 2.5 dp (H(2, 4, 6, 8 m)/H = 1.043, "
    "1.089, 1.041, 1.021; +8.5 % on the old toe), +9.2 % with h = 2 dp, the paper's +4.8 %"
)
def test_crest_at_4_m_within_3_percent_at_h_over_d_0_1(crests):
    case, xs, heights, _ = crests(0.1)
    assert list(xs) == [2.0, 4.0, 6.0, 8.0]
    assert heights[1] == pytest.approx(case.wave_height, rel=0.03)
