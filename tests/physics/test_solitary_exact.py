"""The fully nonlinear solitary wave of sphwave.physics.solitary_exact: against Grimshaw's
third order at small amplitude (their difference falls as eps^4), published Froude numbers at
large amplitude, and the conditions it must satisfy exactly (Bernoulli on the surface, the
surface a streamline, the bed, still water far away)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sphwave.physics.solitary import (
    celerity_grimshaw,
    excess_volume_grimshaw,
    k_grimshaw,
    pressure_grimshaw,
    surface_grimshaw,
    velocity_grimshaw,
)
from sphwave.physics.solitary_exact import (
    celerity_exact,
    exact_wave,
    excess_volume_exact,
    pressure_exact,
    surface_exact,
    velocity_exact,
)

D, RHO, G = 0.3, 1000.0, 9.81


def _differences(ratio: float) -> dict[str, float]:
    """Largest |exact - Grimshaw| of eta / d, c, u, w (over sqrt(g d)) and p / (rho g d) on
    |x| <= 4 / alpha, six levels from the bed to just below the surface."""
    h = ratio * D
    x = np.linspace(-4.0, 4.0, 41) / k_grimshaw(h, D)
    big_x, s = np.meshgrid(x, np.linspace(0.0, 0.999, 6))
    z = s * (D + surface_grimshaw(big_x, h, D))
    ue, we = velocity_exact(big_x, z, h, D)
    ug, wg = velocity_grimshaw(big_x, z, h, D)
    scale = math.sqrt(G * D)
    return {
        "eta": float(np.abs(surface_exact(x, h, D) - surface_grimshaw(x, h, D)).max() / D),
        "c": abs(celerity_exact(h, D) - float(celerity_grimshaw(h, D))) / scale,
        "u": float(np.abs(ue - ug).max() / scale),
        "w": float(np.abs(we - wg).max() / scale),
        "p": float(
            np.abs(
                pressure_exact(big_x, z, h, D, RHO) - pressure_grimshaw(big_x, z, h, D, RHO)
            ).max()
            / (RHO * G * D)
        ),
    }


def test_small_amplitude_agrees_with_grimshaw_to_third_order() -> None:
    """The two waves differ at O(eps^4) (eta, c, u, p; w, which carries alpha ~ eps^(1/2), at
    eps^(9/2)): halving eps from 0.1 to 0.05 divides the differences by 2^4 = 16 (measured
    15.6, 16.4, 16.0, 15.5; w 23.5 against 2^4.5 = 22.6), not by 8 as a wrong third-order term
    would, nor 32 as agreement to fourth order. Measured coefficients (difference / eps^4 at
    0.05): eta 0.19, c 0.018 (Fenton's 1972 eps^4 term of c^2 / (g d), -1/28, halved), u 2.27,
    p 2.21."""
    coarse, fine = _differences(0.1), _differences(0.05)
    for name, (lo, hi) in {
        "eta": (12, 20),
        "c": (12, 20),
        "u": (12, 20),
        "p": (12, 20),
        "w": (18, 28),
    }.items():
        assert lo < coarse[name] / fine[name] < hi, (name, coarse[name] / fine[name])
        assert fine[name] < 3.0 * 0.05**4, (name, fine[name])


def test_froude_number_against_published_values() -> None:
    """F = c / sqrt(g d) has its maximum, about 1.294, near a/d = 0.79 (Longuet-Higgins &
    Fenton 1974, Proc. R. Soc. A 340, 471-493): the parabola through F(0.78), F(0.79),
    F(0.8) (measured 1.293518, 1.294107, 1.294157) peaks at 1.29420 at a/d = 0.796.
    Grimshaw's third order gives 1.309 at 0.79, still rising; an error of 1e-3 in F moves the
    peak's height by as much."""
    ratios = np.array([0.78, 0.79, 0.8])
    froude = np.array([exact_wave(r).froude for r in ratios])
    c2, c1, c0 = np.polyfit(ratios - 0.79, froude, 2)
    peak = 0.79 - c1 / (2.0 * c2)
    assert c2 < 0.0 and 0.785 < peak < 0.8, peak
    assert c0 - c1**2 / (4.0 * c2) == pytest.approx(1.294, abs=5e-4)
    assert float(celerity_grimshaw(0.79, 1.0, 1.0)) > 1.3


@pytest.mark.parametrize("ratio", [0.3, 0.75])
def test_surface_bed_and_far_field_conditions_hold_to_solver_tolerance(ratio: float) -> None:
    """On the surface found by surface_exact, p = 0 (Bernoulli in the moving frame) to 1e-12
    rho g d; the surface is a streamline: the mass flux through every section in the fixed
    frame is c eta (Gauss-Legendre, 32 points in z) to 1e-11 c d; the bed: w = 0, and below it
    the reflection (u, -w); far from the crest (the periodic domain's trough) still water to
    1e-13. A wrong sign in Babenko's equation or in Bernoulli's pressure fails the first."""
    h = ratio * D
    wave = exact_wave(ratio)
    assert wave.trough < 1e-12 and wave.residual < 1e-11
    x = np.linspace(-6.0, 6.0, 25) * D
    eta = surface_exact(x, h, D)
    assert surface_exact(0.0, h, D) == pytest.approx(h, rel=1e-13)
    assert np.abs(pressure_exact(x, D + eta, h, D, RHO)).max() < 1e-12 * RHO * G * D
    nodes, weights = np.polynomial.legendre.leggauss(32)
    z = 0.5 * (nodes[:, None] + 1.0) * (D + eta)[None, :]
    u, _ = velocity_exact(np.broadcast_to(x, z.shape), z, h, D)
    flux = 0.5 * (D + eta) * np.sum(weights[:, None] * u, axis=0)
    c = celerity_exact(h, D)
    assert np.abs(flux - c * eta).max() < 1e-11 * c * D
    ub, wb = velocity_exact(x, 0.0, h, D)
    assert np.abs(wb).max() < 1e-14 * c
    ur, wr = velocity_exact(x, -0.1 * D, h, D)
    ua, wa = velocity_exact(x, 0.1 * D, h, D)
    assert np.allclose(ur, ua, rtol=0, atol=1e-13 * c) and np.allclose(
        wr, -wa, rtol=0, atol=1e-13 * c
    )
    far = 0.999 * wave.half_period * D
    uf, wf = velocity_exact(far, 0.5 * D, h, D)
    assert abs(float(uf)) < 1e-12 * c and abs(float(surface_exact(far, h, D))) < 1e-12 * D


def test_excess_volume_is_the_integral_of_the_surface() -> None:
    """V = int eta dx (the spectral sum of eta x_alpha over the conformal grid) against the
    trapezoidal rule on surface_exact at H/d = 0.5, and against Grimshaw's closed form
    (d / alpha)(2 eps - eps^2 / 2 + 2 eps^3 / 25), whose relative error is O(eps^3): measured
    0.27 eps^3 at eps = 0.05 and 0.1 (ratio 7.9 against 2^3)."""
    h = 0.5 * D
    x = np.linspace(-30.0, 30.0, 6001) * D
    integral = np.trapezoid(surface_exact(x, h, D), x)
    assert excess_volume_exact(h, D) == pytest.approx(integral, rel=1e-9)
    error = {
        e: excess_volume_exact(e * D, D) / excess_volume_grimshaw(e * D, D) - 1.0
        for e in (0.05, 0.1)
    }
    assert 6.0 < error[0.1] / error[0.05] < 10.0 and 0 < error[0.05] < 0.5 * 0.05**3, error


def test_heights_beyond_the_range_are_refused() -> None:
    with pytest.raises(ValueError, match=r"H_over_d must be in \[0.001, 0.8\]"):
        exact_wave(0.82)
