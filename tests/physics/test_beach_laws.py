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


def _runup_quadrature(h: float, x1: float) -> float:
    """Synolakis' linear shoreline elevation, maximised over t, by quadrature of the analytic
    spectrum of H sech^2(gamma t): pi w H / (gamma^2 sinh(pi w / (2 gamma))) (no FFT)."""
    from scipy import integrate, optimize, special

    gamma = math.sqrt(0.75 * h)

    def shore(t: float) -> float:
        def integrand(w: float) -> float:
            a = math.pi * w * h / (gamma**2 * math.sinh(math.pi * w / (2 * gamma)))
            z = 2 * w * x1
            return (a * 2 / complex(special.j0(z), special.j1(z)) * np.exp(1j * w * t)).real

        return integrate.quad(integrand, 1e-12, 60 * gamma, limit=400)[0] / math.pi

    best = optimize.minimize_scalar(lambda t: -shore(t), bounds=(-5, 4 * x1 + 5), method="bounded")
    return -float(best.fun)


@pytest.mark.parametrize("cot", [1.0, 4.0])
def test_synolakis_linear_runup_against_quadrature(cot):
    # the FFT evaluation against a quadrature of the same integral with the exact spectrum
    got = beach.synolakis_runup_linear(0.2, 1.0 / cot)
    assert got == pytest.approx(_runup_quadrature(0.2, cot), rel=2e-4)


def test_synolakis_linear_runup_limits():
    # mild beaches: the asymptotic law 2.831 sqrt(cot beta) (H/d)^(5/4) is its limit
    for cot, tol in ((19.85, 0.007), (50.0, 0.0025)):
        law = beach.synolakis_runup(0.3, 1.0 / cot)
        assert beach.synolakis_runup_linear(0.3, 1.0 / cot) == pytest.approx(law, rel=tol)
    # a (nearly) vertical wall doubles the wave: R = 2 H
    assert beach.synolakis_runup_linear(0.1, 100.0, depth=0.3) == pytest.approx(0.06, rel=1e-6)
    # the paper's 45 degree beach: well above the asymptotic law (the wave is long there)
    assert beach.synolakis_runup_linear(0.3, 1.0) > 1.15 * beach.synolakis_runup(0.3, 1.0)
