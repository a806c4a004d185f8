"""The bound and free second harmonics of a regular wave along a flume
(sphwave.analysis.waves.harmonics) on synthetic gauge records whose parts are known: a Stokes
wave with a free second harmonic, a reflected first harmonic and gauge noise."""

from __future__ import annotations

import numpy as np
import pytest

from sphwave.analysis.waves import harmonics
from sphwave.physics import dispersion, wavemaker

G = 9.81
D = 0.2  # depth (m)
PERIODS, SAMPLES = 20, 32  # record length (periods), samples per period


def flume(kd: float, a1: float, free: float, reflected: float, noise: float, seed: int = 16):
    """(t, x, eta, k, k2, f, a2): gauges every L/8 from L/4 to 6 L, eta = a1 cos(wt - kx + 0.4)
    + reflected cos(wt + kx - 1.0) + a2 cos(2 (wt - kx + 0.4)) + free cos(2wt - k2 x + 2.1)
    + normal noise of standard deviation ``noise`` (m)."""
    k = kd / D
    w = dispersion.angular_frequency(k, D, G)
    k2 = dispersion.wave_number(2 * w, D, G)
    f = w / (2 * np.pi)
    t = np.arange(PERIODS * SAMPLES) / (SAMPLES * f)
    x = (0.25 + np.arange(47) / 8) * 2 * np.pi / k
    a2 = wavemaker.stokes_second_harmonic(2 * a1, k, D)
    xx, tt = np.meshgrid(x, t, indexing="ij")
    theta = w * tt - k * xx + 0.4
    eta = (
        a1 * np.cos(theta)
        + reflected * np.cos(w * tt + k * xx - 1.0)
        + a2 * np.cos(2 * theta)
        + free * np.cos(2 * w * tt - k2 * xx + 2.1)
    )
    eta += np.random.default_rng(seed).normal(0.0, noise, eta.shape)
    return t, x, eta, k, k2, f, a2


@pytest.mark.parametrize("kd", [0.6, 1.0, 1.6])
def test_exact_records_give_every_part_back(kd):
    a1 = 0.01
    t, x, eta, k, k2, f, a2 = flume(kd, a1, free=0.5 * 0.086 * a1, reflected=0.1 * a1, noise=0.0)
    h = harmonics.harmonics(t, eta, x, f, D, gravity=G)
    assert (h.k, h.k2) == (pytest.approx(k, rel=1e-12), pytest.approx(k2, rel=1e-12))
    assert h.incident == pytest.approx(a1 * np.exp(0.4j), abs=1e-12)
    assert h.reflected == pytest.approx(0.1 * a1 * np.exp(-1.0j), abs=1e-12)
    assert h.bound == pytest.approx(a2 * np.exp(0.8j), abs=1e-12)
    assert h.free == pytest.approx(0.5 * 0.086 * a1 * np.exp(2.1j), abs=1e-12)
    assert h.height == pytest.approx(2 * a1, rel=1e-12)
    assert h.stokes_bound == pytest.approx(a2, rel=1e-12)
    assert h.bound_ratio == pytest.approx(1.0, abs=1e-10)
    assert h.bound_phase == pytest.approx(0.0, abs=1e-10)
    assert max(h.misfit) < 1e-12


@pytest.mark.parametrize("kd", [0.6, 1.0, 1.6])
def test_noise_and_reflection_within_1_percent(kd):
    """White gauge noise of standard deviation s = 1 % of the first-harmonic amplitude (12 % of
    a2 at kd 1) on each of the N = 640 samples of P = 47 gauges, a first harmonic reflected at
    10 %: each gauge's complex amplitude scatters by 2 s / sqrt(N), each fitted wave's by about
    2 s / sqrt(N P) = 0.012 % of a1, 0.27 % of the free harmonic (half a2 at kd 1): 1 % is
    3.7 times that scatter. The misfit at 2 omega is the noise's, 2 s / sqrt(N) (within 20 %)."""
    a1 = 0.01
    t, x, eta, k, _, f, a2 = flume(kd, a1, free=0.5 * a2_of(kd, a1), reflected=0.1 * a1, noise=1e-4)
    h = harmonics.harmonics(t, eta, x, f, D, gravity=G)
    assert abs(h.bound) == pytest.approx(a2, rel=0.01)
    assert abs(h.free) == pytest.approx(0.5 * a2, rel=0.01)
    assert abs(h.incident) == pytest.approx(a1, rel=0.01)
    assert abs(h.reflected) == pytest.approx(0.1 * a1, rel=0.01)
    assert np.angle(h.free) == pytest.approx(2.1, abs=0.01)
    assert h.bound_ratio == pytest.approx(1.0, rel=0.01)
    assert h.misfit[1] == pytest.approx(2e-4 / np.sqrt(t.size), rel=0.2)  # the noise's


def a2_of(kd: float, a1: float) -> float:
    return float(wavemaker.stokes_second_harmonic(2 * a1, kd / D, D))


def test_a_small_free_harmonic_is_read_beside_the_bound_one():
    """Second-order generation leaves a free harmonic of a few per cent of the bound one; the
    fit reads 3 % of a2 within 0.5 % of a2 under the same noise (3.7 times its scatter)."""
    a1 = 0.01
    a2 = a2_of(1.0, a1)
    t, x, eta, *_ = flume(1.0, a1, free=0.03 * a2, reflected=0.02 * a1, noise=1e-4)
    h = harmonics.harmonics(t, eta, x, 1.0 / (t[SAMPLES] - t[0]), D, gravity=G)
    assert abs(h.free) == pytest.approx(0.03 * a2, abs=5e-3 * a2)
    assert abs(h.bound) == pytest.approx(a2, rel=5e-3)


def test_fit_wave_numbers_refuses_gauges_that_cannot_separate():
    k = np.array([10.0, 30.6])
    x = np.linspace(1.0, 1.02, 5)  # 0.02 m: a small fraction of the beat length 0.3 m
    with pytest.raises(ValueError, match="do not separate the wave numbers.*min_eigenvalue"):
        harmonics.fit_wave_numbers(np.ones(5), x, k)
    with pytest.raises(ValueError, match="more of them than wave numbers"):
        harmonics.fit_wave_numbers(np.ones(2), [0.0, 1.0], k)
    with pytest.raises(ValueError, match="one length"):
        harmonics.fit_wave_numbers(np.ones(3), [0.0, 1.0], k)
    with pytest.raises(ValueError, match="amplitudes must be finite"):
        harmonics.fit_wave_numbers([1.0, np.nan, 1.0], [0.0, 0.1, 0.2], [10.0])
    with pytest.raises(ValueError, match=r"min_eigenvalue must be in \(0, 1\]"):
        harmonics.fit_wave_numbers(np.ones(3), [0.0, 0.1, 0.2], [10.0], min_eigenvalue=0.0)


def test_harmonics_checks_its_records():
    t, x, eta, *_, f, _ = flume(1.0, 0.01, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="at least three gauges"):
        harmonics.harmonics(t, eta[:2], x[:2], f, D)
    with pytest.raises(ValueError, match="one position per gauge"):
        harmonics.harmonics(t, eta, x[:-1], f, D)
    with pytest.raises(ValueError, match="below the Nyquist frequency"):
        harmonics.harmonics(t, eta, x, SAMPLES * f / 3, D)
    with pytest.raises(ValueError, match="depth must be a finite number > 0"):
        harmonics.harmonics(t, eta, x, f, -1.0)


def test_measured_wave_numbers_follow_a_model_whose_waves_travel_at_other_speeds():
    """A first harmonic 0.9 % shorter in k (a faster wave) and a free second harmonic 4.5 %
    longer in k, as a coarse SPH run gives at kd 1 (benches/regular_waves.py): at the theory's
    wave numbers the free amplitude is off by tens of per cent over 5 L; measured, every part
    comes back within 1e-6 and the wave numbers within 1e-8 (exact records)."""
    kd, a1 = 1.0, 0.01
    t, x, _, k, k2, f, a2 = flume(kd, a1, 0.0, 0.0, 0.0)
    w = 2 * np.pi * f
    xx, tt = np.meshgrid(x, t, indexing="ij")
    kf, kfree = 0.991 * k, 1.045 * k2
    theta = w * tt - kf * xx + 0.4
    eta = (
        a1 * np.cos(theta)
        + 0.02 * a1 * np.cos(w * tt + kf * xx)
        + a2 * np.cos(2 * theta)
        + 0.3 * a2 * np.cos(2 * w * tt - kfree * xx + 2.1)
    )
    fixed = harmonics.harmonics(t, eta, x, f, D, gravity=G)
    assert abs(abs(fixed.free) / (0.3 * a2) - 1) > 0.2
    h = harmonics.harmonics(t, eta, x, f, D, gravity=G, measure_wave_numbers=True)
    assert h.k_first == pytest.approx(kf, rel=1e-8) and h.k_free == pytest.approx(kfree, rel=1e-8)
    assert h.incident == pytest.approx(a1 * np.exp(0.4j), abs=1e-6 * a1)
    assert h.bound == pytest.approx(a2 * np.exp(0.8j), abs=1e-6 * a2)
    assert h.free == pytest.approx(0.3 * a2 * np.exp(2.1j), abs=1e-6 * a2)
    assert (fixed.k_first, fixed.k_free) == (fixed.k, fixed.k2)
    with pytest.raises(ValueError, match=r"search in \(0, 0.5\)"):
        harmonics.harmonics(t, eta, x, f, D, measure_wave_numbers=True, search=0.6)
