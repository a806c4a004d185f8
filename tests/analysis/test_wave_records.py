"""The analysis of wave records (sphwave.analysis.waves): Mansard & Funke's reflection analysis,
zero down-crossing waves, harmonic amplitude and phase, and Welch spectra, on synthetic records
whose answer is known."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import optimize

from sphwave.analysis.waves import crossing, reflection, spectrum
from sphwave.physics import dispersion, spectra

G = 9.81
D = 0.5  # depth (m)
DT = 0.02  # sampling step (s)
N = 4096  # samples: a record of 81.92 s


def _gauges(k: float) -> np.ndarray:
    """Three gauges as Mansard & Funke recommend: x_12 = L/10, x_13 = L/4, from x = 3 m."""
    wavelength = 2 * np.pi / k
    return np.array([3.0, 3.0 + wavelength / 10, 3.0 + wavelength / 4])


def _two_waves(x, t, f, k, a_i, a_r, phi_i, phi_r):
    """eta(x, t) of an incident wave a_i cos(w t - k x + phi_i) and a reflected one
    a_r cos(w t + k x + phi_r)."""
    w = 2 * np.pi * f
    xx, tt = np.meshgrid(x, t, indexing="ij")
    return a_i * np.cos(w * tt - k * xx + phi_i) + a_r * np.cos(w * tt + k * xx + phi_r)


@pytest.mark.parametrize("kd", [0.4, 1.0, 1.8, 3.0])
@pytest.mark.parametrize("kr", [0.0, 0.25, 1.0])
def test_mansard_funke_regular_wave_is_exact(kd, kr):
    t = np.arange(N) * DT
    # the frequency of that kd, moved onto the nearest Fourier bin (kd changes by < 1 %)
    f = round(dispersion.angular_frequency(kd / D, D, G) / (2 * np.pi) * N * DT) / (N * DT)
    k = dispersion.wave_number(2 * np.pi * f, D, G)
    x = _gauges(k)
    eta = _two_waves(x, t, f, k, 0.02, 0.02 * kr, 0.3, -1.1)
    r = reflection.mansard_funke(eta, x, DT, D, band=(0.5 * f, 1.5 * f))
    assert r.coefficient == pytest.approx(kr, abs=1e-9)
    assert r.incident_hm0 == pytest.approx(np.sqrt(2) * 0.04, rel=1e-9)  # Hm0 = sqrt(2) H
    main = np.argmax(np.abs(r.incident))
    assert r.frequency[main] == pytest.approx(f)
    assert np.angle(r.incident[main]) == pytest.approx(0.3, abs=1e-8)
    if kr:
        assert np.angle(r.reflected[main]) == pytest.approx(-1.1, abs=1e-8)


@pytest.mark.parametrize("kd", [0.6, 1.6])
def test_mansard_funke_with_noise_within_1_percent(kd):
    rng = np.random.default_rng(16)
    t = np.arange(N) * DT
    f = round(dispersion.angular_frequency(kd / D, D, G) / (2 * np.pi) * N * DT) / (N * DT)
    k = dispersion.wave_number(2 * np.pi * f, D, G)
    x = _gauges(k)
    eta = _two_waves(x, t, f, k, 0.02, 0.006, 2.0, 0.4)
    eta += rng.normal(0.0, 0.002, eta.shape)  # gauge noise, 10 % of the incident amplitude
    r = reflection.mansard_funke(eta, x, DT, D, band=(0.9 * f, 1.1 * f))
    assert r.coefficient == pytest.approx(0.3, rel=0.01)
    assert r.incident_hm0 == pytest.approx(np.sqrt(2) * 0.04, rel=0.01)


def test_mansard_funke_irregular_sea():
    """A JONSWAP sea on the Fourier bins, reflected with Kr = 0.4 and a frequency-dependent
    phase: Kr over the band is exact; ill-posed frequencies are left out, not wrong."""
    rng = np.random.default_rng(3)
    t = np.arange(N) * DT
    f = np.fft.rfftfreq(N, DT)[1:200]
    k = dispersion.wave_number(2 * np.pi * f, D, G)
    a = np.sqrt(2 * spectra.jonswap(f, 0.05, 1.2) * (f[1] - f[0]))
    x = _gauges(dispersion.wave_number(2 * np.pi / 1.2, D, G))
    eta = np.zeros((3, N))
    for fn, kn, an in zip(f, k, a, strict=True):
        eta += _two_waves(x, t, fn, kn, an, 0.4 * an, rng.uniform(0, 2 * np.pi), 3 * kn)
    r = reflection.mansard_funke(eta, x, DT, D, band=(0.5 / 1.2, 2.0 / 1.2))
    assert r.coefficient == pytest.approx(0.4, rel=1e-9)
    assert r.frequency.min() >= 0.5 / 1.2 and r.frequency.max() <= 2.0 / 1.2


def test_mansard_funke_rejects_bad_input():
    eta = np.zeros((3, 100))
    with pytest.raises(ValueError, match="eta must have shape"):
        reflection.mansard_funke(np.zeros((2, 100)), [0, 1, 2], DT, D)
    with pytest.raises(ValueError, match="positions must be three distinct"):
        reflection.mansard_funke(eta, [0, 1, 1], DT, D)
    with pytest.raises(ValueError, match="dt must be"):
        reflection.mansard_funke(eta, [0, 1, 2], 0.0, D)
    with pytest.raises(ValueError, match="depth must be"):
        reflection.mansard_funke(eta, [0, 1, 2], DT, -1.0, band=(0.1, 1.0))


def test_zero_down_crossing_finds_each_wave():
    dt = 0.01
    waves = [(0.03, 1.0), (0.05, 1.5), (0.02, 0.8), (0.04, 1.2)]  # (amplitude m, period s)
    eta = np.concatenate(
        [-a * np.sin(2 * np.pi * np.arange(round(p / dt)) / round(p / dt)) for a, p in waves]
        + [np.array([0.0, -0.01])]
    )
    t = 0.7 + np.arange(eta.size) * dt
    w = crossing.zero_down_crossing(t, eta + 0.25)  # a mean level that is not 0
    # the last segment's start closes the third wave; the fourth is not closed by a crossing
    assert w.period == pytest.approx([1.0, 1.5, 0.8, 1.2], abs=2e-3)
    assert w.height == pytest.approx([0.06, 0.1, 0.04, 0.08], rel=1e-3)
    assert w.start[0] == pytest.approx(0.7, abs=1e-3)
    assert w.significant_height == pytest.approx(0.1, rel=1e-3)
    assert w.mean_period == pytest.approx(1.125, rel=2e-3)


def test_zero_down_crossing_of_a_stokes_wave():
    """H and T of a regular Stokes second-order wave a cos + a2 cos 2: H = 2a, T exact."""
    t = np.arange(23 * 65) * 0.02  # 23 whole periods: the record's mean is 0
    w = 2 * np.pi / 1.3
    eta = 0.02 * np.cos(w * t + 0.4) + 0.003 * np.cos(2 * (w * t + 0.4))
    waves = crossing.zero_down_crossing(t, eta)
    assert waves.period == pytest.approx(np.full(waves.period.size, 1.3), abs=1e-4)
    assert waves.height == pytest.approx(np.full(waves.height.size, 0.04), rel=2e-3)
    assert waves.period.size == 22  # 23 down-crossings in 23 periods
    # the first down-crossing: psi = w t + 0.4 where a cos psi + a2 cos 2 psi = 0, psi in (0, pi)
    psi = optimize.brentq(lambda p: 0.02 * np.cos(p) + 0.003 * np.cos(2 * p), 0.1, 3.0)
    assert waves.start[0] == pytest.approx((psi - 0.4) / w, abs=1e-4)  # dt = 0.02 s


def test_harmonic_amplitude_and_phase_along_the_flume():
    t = np.arange(0, 13.7, 0.01)  # not a whole number of periods
    f, k = 0.8, 3.1
    x = np.linspace(0.0, 2.0, 9)
    eta = 0.015 * np.cos(2 * np.pi * f * t[None, :] - k * x[:, None] + 0.5) + 0.01
    eta += 0.004 * np.cos(2 * np.pi * 2.3 * f * t)[None, :]  # another frequency
    amp, phase = crossing.harmonic(t, eta, f)
    # the other frequency leaks into the fit of a record of 10.96 periods: a bias of about its
    # amplitude / (pi (2.3 - 1) 11) = 2e-4 m, 1 % of A
    assert amp == pytest.approx(np.full(9, 0.015), rel=0.01)
    slope = np.polyfit(x, np.unwrap(phase), 1)[0]
    assert -slope == pytest.approx(k, rel=0.01)
    a1, p1 = crossing.harmonic(t, eta[0] - 0.004 * np.cos(2 * np.pi * 2.3 * f * t), f)
    assert a1 == pytest.approx(0.015, rel=1e-12) and p1 == pytest.approx(0.5, abs=1e-12)
    with pytest.raises(ValueError, match="frequency must be"):
        crossing.harmonic(t, eta, 0.0)
    with pytest.raises(ValueError, match="t must be finite and strictly increasing"):
        crossing.harmonic(t[::-1], eta, f)


def test_welch_of_a_sinusoid_keeps_its_variance():
    n, dt = 2048, 0.05
    t = np.arange(n) * dt
    eta = 0.03 * np.cos(2 * np.pi * (40 / (n * dt)) * t + 1.0)
    s = spectrum.welch(eta, dt, segment=n)
    assert s.hm0 == pytest.approx(4 * np.sqrt(0.03**2 / 2), rel=1e-12)
    assert s.peak_frequency == pytest.approx(40 / (n * dt))


def test_welch_of_a_jonswap_record():
    """A 3300 s JONSWAP record (random phases, amplitudes sqrt(2 S df)): Hm0 within 1 %, Tp
    within 3 %, the band-averaged spectrum within 10 % of the target over 0.7-1.5 fp."""
    hm0, tp, dt, n = 0.06, 1.5, 0.05, 2**16
    rng = np.random.default_rng(2026)
    f = np.fft.rfftfreq(n, dt)[1:]
    amp = np.sqrt(2 * spectra.jonswap(f, hm0, tp, 3.3) * (f[1] - f[0]))
    coef = np.concatenate([[0.0], amp * np.exp(1j * rng.uniform(0, 2 * np.pi, f.size))])
    eta = np.fft.irfft(coef * n / 2, n)
    s = spectrum.welch(eta, dt, segment=2048)
    assert s.hm0 == pytest.approx(hm0, rel=0.01)
    assert s.tp == pytest.approx(tp, rel=0.03)
    for lo, hi in [(0.7, 0.9), (0.9, 1.1), (1.1, 1.3), (1.3, 1.5)]:
        band = (s.frequency >= lo / tp) & (s.frequency < hi / tp)
        target = spectra.jonswap(s.frequency[band], hm0, tp, 3.3)
        assert np.mean(s.density[band]) == pytest.approx(np.mean(target), rel=0.1), (lo, hi)


def test_component_amplitudes_of_a_sea_over_its_repeat_period_are_exact():
    """The sea the paddle makes (sphwave.waves.Irregular's band centres, deterministic
    amplitudes, random phases) as a linear surface record over one repeat period 2 / df: every
    component's amplitude comes back to 1e-12; a record half a bin too short leaks (the test
    of the whole-periods condition), and bad input is refused."""
    import sphwave

    sea = sphwave.waves.Irregular(hm0=0.04, tp=1.2, seed=7, components=50)
    f = sea.frequencies()
    _, _, phases = sea.paddle_components(0.3)
    elevations, _ = sea.target_components(0.3)
    dt = 0.02
    repeat = 2.0 / (f[1] - f[0])
    n = round(repeat / dt)
    assert n * dt == pytest.approx(repeat, rel=1e-12)
    t = 3.7 + np.arange(n) * dt  # any start
    eta = 0.01 + sum(
        a * np.cos(2 * np.pi * fi * t + p) for a, fi, p in zip(elevations, f, phases, strict=True)
    )
    got = crossing.component_amplitudes(t, eta, f)
    np.testing.assert_allclose(got, elevations, rtol=1e-9, atol=1e-12 * elevations.max())
    cut = n - n // (2 * f.size)
    short = crossing.component_amplitudes(t[:cut], eta[:cut], f)
    assert np.max(np.abs(short / elevations - 1)) > 0.01
    with pytest.raises(ValueError, match="below Nyquist"):
        crossing.component_amplitudes(t, eta, [30.0])
    with pytest.raises(ValueError, match="eta must be finite"):
        crossing.component_amplitudes(t, np.full(n, np.nan), f)


def test_welch_rejects_bad_input():
    with pytest.raises(ValueError, match="segment must be an integer"):
        spectrum.welch(np.zeros(100), 0.1, segment=200)
    with pytest.raises(ValueError, match="eta must be finite"):
        spectrum.welch(np.full(100, np.nan), 0.1, segment=50)
