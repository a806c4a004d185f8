"""The weakly compressible fluid's long-wave speed (sphwave.physics.solitary) against its
series and against an independent numerical solve of the stratified column's dispersion."""

from __future__ import annotations

import math

import pytest
from scipy.integrate import solve_ivp  # type: ignore[import-untyped]
from scipy.optimize import brentq  # type: ignore[import-untyped]

from sphwave.physics.solitary import long_wave_speed_compressible

G, D = 9.81, 0.3


def dispersion_speed(k: float, c0: float, gamma: float) -> float:
    """Phase speed omega/k (m/s) of the linear wave exp(i(kx - omega t)) on a still column of
    a barotropic fluid, sound speed a(z)^2 = c0^2 + (gamma - 1) g (d - z) (Tait's still state),
    rigid bed, free surface, without the long-wave (hydrostatic) approximation.

    With p' and V (rho_s w = i V): p'_z = -omega V - g p' / a^2, V_z = p' (omega / a^2 -
    k^2 / omega) (momentum and continuity), V(0) = 0 at the bed and p' + g V / omega = 0 at
    z = d (the surface's Lagrangian pressure stays 0). Shoot from the bed, root in omega."""

    def surface(omega: float) -> float:
        def rhs(z, y):
            a2 = c0**2 + (gamma - 1.0) * G * (D - z)
            return [-omega * y[1] - G * y[0] / a2, y[0] * (omega / a2 - k**2 / omega)]

        sol = solve_ivp(rhs, (0.0, D), [1.0, 0.0], rtol=1e-12, atol=1e-14, method="DOP853")
        p, v = sol.y[:, -1]
        return p + G * v / omega

    c_lin = math.sqrt(G * D)
    omega = brentq(surface, 0.5 * k * c_lin, 1.01 * k * c_lin, xtol=1e-15, rtol=1e-14)
    return omega / k


def test_incompressible_limit_is_the_classical_dispersion_relation():
    """c0 -> infinity: omega^2 = g k tanh(k d), here at k d = 1 (the shooting is right)."""
    k = 1.0 / D
    c = dispersion_speed(k, 1e5, 7.0)
    assert c == pytest.approx(math.sqrt(G / k * math.tanh(k * D)), rel=1e-8)


@pytest.mark.parametrize("gamma", [7.0, 1.0])
@pytest.mark.parametrize("coef_sound", [10.0, 5.0])
def test_long_wave_speed_matches_the_dispersion_of_the_stratified_column(gamma, coef_sound):
    """At k d = 1e-3 the non-hydrostatic solve's phase speed is the long-wave formula's
    (dispersion would add -(k d)^2 / 6 = -2e-7); it is slower than sqrt(g d) by eps/4 (eps =
    g d / c0^2) to first order, whose relative correction is ((2 gamma - 1)/3 - 1/8) eps
    (4.2 eps at gamma = 7), not eps/2 as c^2 = g d / (1 + g d / c0^2) would have it."""
    c0 = coef_sound * math.sqrt(G * D)
    c_num = dispersion_speed(1e-3 / D, c0, gamma)
    c = long_wave_speed_compressible(D, c0, gamma, G)
    assert c == pytest.approx(c_num, rel=2e-6)
    eps = 1.0 / coef_sound**2
    assert 1.0 - c_num / math.sqrt(G * D) == pytest.approx(eps / 4, rel=5 * eps)
    wrong = math.sqrt(G * D / (1.0 + eps))  # the formula: twice the slowing
    assert abs(c_num - wrong) > 0.8 * (eps / 4) * math.sqrt(G * D)


@pytest.mark.parametrize("gamma", [7.0, 1.0])
def test_series_expansion(gamma):
    """c^2 / (g d) = 1 - eps/2 + (2 gamma - 1) eps^2 / 6 + O(eps^3); at coef_sound 10
    (eps = 0.01), c / sqrt(g d) = sqrt(1 - 0.005 + 13 / 6e4) = 0.997605 for gamma = 7."""
    for eps in (1e-2, 1e-3):
        c0 = math.sqrt(G * D / eps)
        ratio = long_wave_speed_compressible(D, c0, gamma, G) ** 2 / (G * D)
        series = 1.0 - eps / 2 + (2 * gamma - 1) * eps**2 / 6
        assert ratio == pytest.approx(series, abs=3 * gamma**2 * eps**3)
    c0 = 10.0 * math.sqrt(G * D)
    if gamma == 7.0:
        assert long_wave_speed_compressible(D, c0) / math.sqrt(G * D) == pytest.approx(
            0.997601, abs=1e-6
        )
