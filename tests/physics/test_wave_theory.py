"""Linear wave theory for the wave maker: the dispersion relation, the piston transfer function,
Madsen's second-order stroke and the target spectra (sphwave.physics.dispersion, .wavemaker,
.spectra)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, optimize

from sphwave.physics import dispersion, spectra, wavemaker

G = 9.81


def _bisect_kd(x: float) -> float:
    """The root of y tanh y = x by bisection (independent of the Newton solve)."""
    return optimize.brentq(lambda y: y * math.tanh(y) - x, 1e-12, x + 10.0, xtol=1e-300, rtol=1e-15)


def test_dispersion_known_value():
    # y tanh y = 1 has the root 1.19967864025773... (omega^2 d / g = 1)
    d = 0.5
    omega = math.sqrt(G / d)
    assert dispersion.wave_number(omega, d, G) * d == pytest.approx(1.19967864025773, rel=1e-13)


@pytest.mark.parametrize("x", [1e-8, 1e-4, 0.01, 0.3, 1.0, 2.5, 10.0, 50.0, 1e3, 1e6])
def test_dispersion_to_machine_precision_at_any_kd(x):
    d = 0.7
    omega = math.sqrt(x * G / d)
    k = dispersion.wave_number(omega, d, G)
    assert k * d == pytest.approx(_bisect_kd(x), rel=4e-15)
    assert dispersion.angular_frequency(k, d, G) == pytest.approx(omega, rel=4e-15)


def test_dispersion_limits_and_arrays():
    d = 0.4
    omega = np.array([1e-3, 100.0])
    k = dispersion.wave_number(omega, d, G)
    assert k[0] == pytest.approx(omega[0] / math.sqrt(G * d), rel=1e-7)  # shallow: k = w/sqrt(gd)
    assert k[1] == pytest.approx(omega[1] ** 2 / G, rel=1e-15)  # deep: k = w^2/g
    # the tables of linear theory (Dean & Dalrymple 1991, app. C): d/L0 = 0.1 gives d/L = 0.1410
    # (L0 = g T^2 / (2 pi))
    t = 2.0
    l0 = G * t**2 / (2 * math.pi)
    k = dispersion.wave_number(2 * math.pi / t, 0.1 * l0, G)
    assert 0.1 * l0 * k / (2 * math.pi) == pytest.approx(0.1410, abs=5e-5)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_dispersion_rejects_bad_input(bad):
    with pytest.raises(ValueError, match="omega must be"):
        dispersion.wave_number(bad, 1.0)
    with pytest.raises(ValueError, match="depth must be"):
        dispersion.wave_number(1.0, bad)


def test_piston_transfer_formula_and_limits():
    for kd in (0.05, 0.5, 1.0, 2.0, 5.0):
        biesel = 2.0 * (math.cosh(2 * kd) - 1.0) / (math.sinh(2 * kd) + 2 * kd)
        assert wavemaker.piston_transfer(kd) == pytest.approx(biesel, rel=1e-13)
    assert wavemaker.piston_transfer(1.0) == pytest.approx(0.98178, abs=1e-5)
    # shallow water: H/S -> kd (the volume the piston sweeps, S d, is the wave's, H L / (2 pi))
    assert wavemaker.piston_transfer(1e-4) == pytest.approx(1e-4, rel=1e-8)
    # deep water: H/S -> 2, without overflow far past it
    assert wavemaker.piston_transfer(30.0) == pytest.approx(2.0, rel=1e-15)
    assert wavemaker.piston_transfer(1e4) == 2.0
    assert np.all(np.diff(wavemaker.piston_transfer(np.linspace(0.01, 8.0, 500))) > 0)
    with pytest.raises(ValueError, match="kd must be"):
        wavemaker.piston_transfer(-0.1)


def test_madsen_second_order_stroke():
    h, d = 0.05, 0.4
    for kd in (0.3, 0.8, 1.5):
        k = kd / d
        expected = (
            h**2
            / (32 * d)
            * (
                3 * math.cosh(kd) / math.sinh(kd) ** 3
                - 2 * (math.sinh(2 * kd) + 2 * kd) / (2 * (math.cosh(2 * kd) - 1))
            )
        )
        assert wavemaker.madsen_second_order_stroke(h, k, d) == pytest.approx(expected, rel=1e-13)
    # shallow water: the second-order stroke is the long-wave stroke a2 / (2 k d) of Stokes'
    # bound harmonic a2 (wave number 2k), to leading order in kd
    kd = 1e-3
    k = kd / d
    a2 = wavemaker.stokes_second_harmonic(h, k, d)
    assert a2 == pytest.approx(3 * h**2 / (16 * k**2 * d**3), rel=1e-5)
    assert wavemaker.madsen_second_order_stroke(h, k, d) == pytest.approx(a2 / (2 * kd), rel=1e-5)
    # deep water: -H^2 / (32 d)
    assert wavemaker.madsen_second_order_stroke(h, 30.0 / d, d) == pytest.approx(
        -(h**2) / (32 * d), rel=1e-12
    )


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0])
def test_spectra_integrate_to_hm0(gamma):
    hm0, tp = 0.07, 1.6
    fp = 1.0 / tp
    m0 = sum(
        integrate.quad(lambda f: spectra.jonswap(f, hm0, tp, gamma), a, b, epsrel=1e-11)[0]
        for a, b in [(0.0, fp), (fp, 3.0 * fp), (3.0 * fp, np.inf)]
    )
    assert spectra.significant_height(m0) == pytest.approx(hm0, rel=1e-7)
    assert m0 == pytest.approx(hm0**2 / 16, rel=1e-7)
    # the peak is at fp and Goda's fit of the normalisation holds to 1 %
    f = np.linspace(0.3, 1.5, 12001) / tp
    assert f[np.argmax(spectra.jonswap(f, hm0, tp, gamma))] * tp == pytest.approx(1.0, abs=1e-4)
    goda = 1.0 - 0.287 * math.log(gamma)
    assert spectra.jonswap_normalisation(gamma) == pytest.approx(goda, rel=0.01)


def test_pierson_moskowitz_is_jonswap_with_gamma_1():
    f = np.linspace(0.0, 3.0, 301)
    pm = spectra.pierson_moskowitz(f, 0.1, 2.0)
    assert np.allclose(spectra.jonswap(f, 0.1, 2.0, gamma=1.0), pm, rtol=1e-10, atol=0)
    m0, _ = integrate.quad(lambda x: spectra.pierson_moskowitz(x, 0.1, 2.0), 0, np.inf)
    assert m0 == pytest.approx(0.1**2 / 16, rel=1e-9)
    # the peak enhancement: S_J(fp) / S_PM(fp) = C(gamma) gamma
    fp = np.array([0.5])
    ratio = spectra.jonswap(fp, 0.1, 2.0, 3.3) / spectra.pierson_moskowitz(fp, 0.1, 2.0)
    assert ratio[0] == pytest.approx(3.3 * spectra.jonswap_normalisation(3.3), rel=1e-14)


def test_spectra_reject_bad_input():
    with pytest.raises(ValueError, match="hm0 must be"):
        spectra.jonswap(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="tp must be"):
        spectra.pierson_moskowitz(1.0, 0.1, float("nan"))
    with pytest.raises(ValueError, match="gamma must be in"):
        spectra.jonswap(1.0, 0.1, 1.0, gamma=0.5)


def test_piston_near_field_is_the_sum_of_the_evanescent_modes():
    # an independent sum: k_n d by scipy's brentq in ((n - 1/2) pi, n pi), 400 modes; the
    # benches' wave, T = 1 s in d = 0.2 m, at the AWAS gauge 2 h = 0.1, 0.05, 0.025 m
    from scipy.optimize import brentq

    omega, d, g = 2.0 * math.pi, 0.2, 9.81
    nu = omega**2 * d / g
    roots = [
        brentq(lambda y: y * math.tan(y) + nu, (n - 0.5) * math.pi + 1e-12, n * math.pi)
        for n in range(1, 401)
    ]
    m = [4.0 * math.sin(y) ** 2 / (2.0 * y + math.sin(2.0 * y)) for y in roots]
    for x, want in ((0.1, 0.01362), (0.05, 0.02873), (0.025, 0.04243)):
        independent = sum(mn * math.exp(-y * x / d) for mn, y in zip(m, roots, strict=True))
        got = wavemaker.piston_near_field(omega, d, x, gravity=g)
        assert got == pytest.approx(independent, rel=1e-8)
        assert got == pytest.approx(want, abs=5e-6)
    # the first mode's decay far from the face: e^(-k_1 dx)
    ratio = wavemaker.piston_near_field(omega, d, 0.85) / wavemaker.piston_near_field(omega, d, 0.8)
    assert ratio == pytest.approx(math.exp(-roots[0] / d * 0.05), rel=1e-6)
    # a few % of the progressive wave's m1 at the gauge, nothing 5 d away
    kd = dispersion.wave_number(omega, d, g) * d
    assert wavemaker.piston_near_field(omega, d, 1.0) < 1e-6 * wavemaker.piston_transfer(kd)
    for bad in (dict(x=0.0), dict(depth=-1.0), dict(omega=float("nan")), dict(x=True)):
        args = {"omega": omega, "depth": d, "x": 0.1, **bad}
        with pytest.raises(ValueError, match=f"{next(iter(bad))} must be a finite number > 0"):
            wavemaker.piston_near_field(**args)
