"""The exact piston law (sphwave.physics.paddle_exact): its samples solve Goring's ODE with the
exact wave, its stroke is the wave's volume over the depth, its start is where the exact eta is
START_FRACTION H (H/d 0.78 too, near the highest wave, where the start's Newton steps jitter at
the sums' rounding), and the core's interpolation of the samples is exact at the nodes and
accurate between them."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from sphwave.physics import paddle, paddle_exact, solitary_exact

D = 0.3


@pytest.fixture(scope="module", params=[0.1, 0.5, 0.7])
def law(request):
    h = request.param * D
    return h, paddle_exact.exact_paddle(h, D)


def test_the_samples_solve_the_ode(law):
    """dX/dt = U (a spline through X(t), independent of the samples' U) and U = c eta / (d +
    eta) with eta the exact wave's surface (solitary_exact's Newton inversion) at the paddle,
    the crest lambda + X - c t ahead of it."""
    h, p = law
    t, x, u = p.time, p.displacement, p.velocity
    assert p.celerity == solitary_exact.celerity_exact(h, D)
    slope = CubicSpline(t, x)(t, 1)
    assert np.abs(slope - u)[3:-3].max() < 1e-7 * u.max()
    eta = solitary_exact.surface_exact(p.celerity * t - x - p.offset, h, D)
    assert np.abs(u - p.celerity * eta / (D + eta)).max() < 1e-13 * u.max()
    assert np.all(np.diff(t) > 0) and np.all(np.diff(x) > 0)
    assert t[0] == 0.0 and x[0] == 0.0


def test_the_stroke_is_the_volume_pushed_over_the_depth(law):
    """int U dt = X_final = (wave volume within |s| < lambda) / d (Gauss-Legendre on the exact
    surface), and the volume left out is the tail's, 2 START_FRACTION H / kappa."""
    h, p = law
    nodes, weights = np.polynomial.legendre.leggauss(40)
    edges = np.linspace(-p.offset, p.offset, 41)
    half = 0.5 * np.diff(edges)
    xs = (edges[:-1, None] + half[:, None] * (nodes[None, :] + 1.0)).ravel()
    ws = (half[:, None] * weights[None, :]).ravel()
    window = float(np.sum(ws * solitary_exact.surface_exact(xs, h, D)))
    assert p.stroke * D == pytest.approx(window, rel=1e-12)
    tail = 2.0 * paddle_exact.START_FRACTION * h / p.tail_rate
    assert (p.volume - p.stroke * D) == pytest.approx(tail, rel=0.02)
    assert p.volume == solitary_exact.excess_volume_exact(h, D)
    assert p.duration == pytest.approx((2.0 * p.offset + p.stroke) / p.celerity, rel=1e-14)
    assert paddle.stroke("exact", h, D) == p.stroke
    assert paddle.motion_duration("exact", h, D) == p.duration


def test_the_paddle_starts_and_stops_at_start_fraction(law):
    """Where the Goring laws start, eta = H sech^2(3.8) = 2.0e-3 H at the paddle."""
    h, p = law
    assert paddle_exact.START_FRACTION == pytest.approx(1.9998e-3, rel=1e-4)
    edge = solitary_exact.surface_exact(np.array([-p.offset, p.offset]), h, D)
    assert edge / h == pytest.approx([paddle_exact.START_FRACTION] * 2, rel=1e-11)
    assert p.velocity[0] == pytest.approx(p.velocity[-1], rel=1e-12)
    # lambda against the tail's decay: eta ~ A exp(-kappa s), so kappa lambda = ln(A / eta)
    assert 5.0 < p.tail_rate * p.offset < 9.0


@pytest.mark.parametrize("ratio", [0.78, 0.8])
def test_the_law_is_built_near_the_highest_wave(ratio):
    """Near the highest wave (H/d 0.78-0.8: the breaking preset's 0.794 is the default law
    there) the start's Newton steps stop falling at a few ulp (the tail's sums round), where a
    fixed 1e-15 tolerance never stopped (a RuntimeError at 0.78); the start is still where eta =
    START_FRACTION H. (The core's interpolation there is within 3e-9 of the stroke, not the
    1e-9 of H/d <= 0.7: the crest is sharper at the same spacing.)"""
    h = ratio * D
    p = paddle_exact.exact_paddle(h, D)
    edge = solitary_exact.surface_exact(np.array([-p.offset, p.offset]), h, D)
    assert edge / h == pytest.approx([paddle_exact.START_FRACTION] * 2, rel=1e-11)
    assert p.velocity[0] == pytest.approx(p.velocity[-1], rel=1e-12)
    assert p.stroke * D == pytest.approx(
        p.volume - 2 * paddle_exact.START_FRACTION * h / p.tail_rate, rel=2e-3
    )


@pytest.mark.parametrize("ratio", [solitary_exact.MIN_H_OVER_D, 0.005])
def test_the_law_is_built_for_the_longest_waves(ratio):
    """The smallest waves are the longest: at H/d = 0.005 eta falls to START_FRACTION H only 62 d
    from the crest and at MIN_H_OVER_D 139 d, past the 60 d the start was once searched within
    (a RuntimeError, found by test_hostile_input at H/d 0.005); the start is still where eta =
    START_FRACTION H."""
    h = ratio * D
    p = paddle_exact.exact_paddle(h, D)
    assert p.offset / D > 60.0
    edge = solitary_exact.surface_exact(np.array([-p.offset, p.offset]), h, D)
    assert edge / h == pytest.approx([paddle_exact.START_FRACTION] * 2, rel=1e-9)
    assert 5.0 < p.tail_rate * p.offset < 9.0


def test_the_core_interpolates_the_samples(core, law):
    """paddle.motion is the core's Hermite interpolation: the samples at the nodes, and within
    1e-9 of the stroke at the midpoints in alpha (the exact trajectory evaluated there)."""
    h, p = law
    for i in (0, 1, p.time.size // 2, p.time.size - 1):
        assert paddle.motion("exact", p.time[i], h, D) == (p.displacement[i], p.velocity[i])
    assert paddle.motion("exact", -1.0, h, D) == (0.0, 0.0)
    assert paddle.motion("exact", p.duration + 1.0, h, D) == (p.stroke, 0.0)
    mid_t, mid_x = _midpoints(h)
    got = np.array([paddle.motion("exact", t, h, D)[0] for t in mid_t])
    assert np.abs(got - mid_x).max() < 1e-9 * p.stroke


def _midpoints(h: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, X) of the exact trajectory halfway between the samples in alpha."""
    series = paddle_exact._Series(solitary_exact.exact_wave(h / D))
    edge = paddle_exact.start_alpha(series, h / D)
    n = math.ceil(2.0 * edge / paddle_exact.SPACING)
    alpha = np.concatenate([[-edge], -edge + 2.0 * edge * (np.arange(n) + 0.5) / n])
    x, q = series.x(alpha), series.q(alpha)
    c = solitary_exact.celerity_exact(h, D)
    t = (D / c) * ((x - x[0]) + (q - q[0]))
    return t[1:], D * (q - q[0])[1:]


def test_the_samples_are_rebuilt_bit_for_bit():
    h = 0.5 * D
    first = paddle.motion_spec("exact", h, D)
    paddle_exact._exact_paddle.cache_clear()
    solitary_exact._exact_wave.cache_clear()
    again = paddle.motion_spec("exact", h, D)
    assert first == again and first["law"] == "table"
    assert len(first["time"]) == len(first["displacement"]) == len(first["velocity"]) > 100


@pytest.mark.parametrize("ratio", [0.0005, 0.85])
def test_heights_outside_the_exact_waves_range_are_refused(ratio):
    with pytest.raises(ValueError, match=r"paddle 'exact' needs wave_height / depth in"):
        paddle.motion_spec("exact", ratio * D, D)
    with pytest.raises(ValueError, match=r"depth must be a finite number > 0 \(m\), got 0.0"):
        paddle.stroke("exact", 0.1, 0.0)
    with pytest.raises(ValueError, match=r"wave_height must be a finite number > 0"):
        paddle.motion("exact", 1.0, math.nan, D)


def test_the_case_takes_the_exact_law():
    import sphwave

    case = sphwave.Case.paper(0.5, paddle="exact")
    assert case.motion_spec() == paddle.motion_spec("exact", 0.15, 0.3)
    assert case.stroke == paddle.stroke("exact", 0.15, 0.3)
    with pytest.raises(ValueError, match=r"paddle 'exact' needs wave_height / depth in"):
        sphwave.Case(H_over_d=0.0005, paddle="exact")
    with pytest.raises(ValueError, match=r"paddle must be one of \('goring', 'rayleigh', 'exact'"):
        sphwave.Case(paddle="kdv")
