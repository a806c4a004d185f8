"""Wave trains from the piston (sphwave.waves, Case(wave=...)): the descriptions and their
checks, the paddle components from linear theory, reproducibility from the seed, the case file,
and a short SPH run of a regular wave whose period and height are measured."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave.analysis.waves import crossing
from sphwave.cases.casefile import case_from_toml, case_toml
from sphwave.options import case_hash
from sphwave.physics import dispersion, spectra, wavemaker

G = 9.81


def test_regular_components_follow_the_transfer_function():
    d = 0.3
    wave = sphwave.waves.Regular(height=0.05, period=1.4)
    amps, omegas, phases = wave.paddle_components(d)
    k = dispersion.wave_number(2 * math.pi / 1.4, d)
    assert amps == [pytest.approx(0.05 / (2 * wavemaker.piston_transfer(k * d)), rel=1e-15)]
    assert omegas == [pytest.approx(2 * math.pi / 1.4, rel=1e-15)] and phases == [0.0]
    spec = wave.motion_spec(d)
    assert spec["law"] == "harmonic" and spec["ramp"] == pytest.approx(2.8)
    second = sphwave.waves.Regular(height=0.05, period=1.4, second_order=True)
    amps2, omegas2, phases2 = second.paddle_components(d)
    assert amps2[0] == amps[0] and omegas2[1] == pytest.approx(2 * omegas[0])
    assert amps2[1] == pytest.approx(wavemaker.madsen_second_order_stroke(0.05, k, d))
    # X = (S/2) sin(omega t) + X2 sin(2 omega t): Madsen's phase 2 delta with delta = 0
    # (tests/physics/test_madsen.py checks X2 in that sine convention)
    assert phases2 == [0.0, 0.0]


def test_irregular_sea_is_reproducible_from_its_seed_and_keeps_hm0():
    d = 0.4
    sea = sphwave.waves.Irregular(hm0=0.05, tp=1.5, gamma=3.3, seed=7, components=400)
    a1, w1, p1 = sea.paddle_components(d)
    a2, w2, p2 = sphwave.waves.Irregular(
        hm0=0.05, tp=1.5, seed=7, components=400
    ).paddle_components(d)
    assert np.array_equal(p1, p2) and np.array_equal(a1, a2)
    _, _, p3 = sphwave.waves.Irregular(hm0=0.05, tp=1.5, seed=8, components=400).paddle_components(
        d
    )
    assert not np.array_equal(p1, p3)
    # the elevation amplitudes a_i m1(k_i d) carry the spectrum's variance in the band
    k = dispersion.wave_number(w1, d)
    eta_amps = a1 * wavemaker.piston_transfer(k * d)
    f = np.linspace(0.5, 3.0, 20001) / 1.5
    band_m0 = np.trapezoid(spectra.jonswap(f, 0.05, 1.5, 3.3), f)
    assert np.sum(eta_amps**2) / 2 == pytest.approx(band_m0, rel=1e-3)
    assert band_m0 == pytest.approx(0.99 * 0.05**2 / 16, rel=1e-3)  # the band holds 99.0 % of m0


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (dict(height=0.0, period=1.0), "height must be"),
        (dict(height=0.05, period=-1.0), "period must be"),
        (dict(height=0.05, period=1.0, ramp_periods=0.0), "ramp_periods must be"),
        (dict(height=0.05, period=1.0, second_order="yes"), "second_order must be"),
    ],
)
def test_regular_rejects_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sphwave.waves.Regular(**kwargs)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (dict(hm0=-0.1, tp=1.0), "hm0 must be"),
        (dict(hm0=0.1, tp=0.0), "tp must be"),
        (dict(hm0=0.1, tp=1.0, gamma=0.9), "gamma must be"),
        (dict(hm0=0.1, tp=1.0, spectrum="bretschneider"), "spectrum must be one of"),
        (dict(hm0=0.1, tp=1.0, seed=-1), r"seed must be an integer in \[0"),
        (dict(hm0=0.1, tp=1.0, seed=1.5), "seed must be an integer"),
        (dict(hm0=0.1, tp=1.0, components=0), "components must be an integer"),
        (dict(hm0=0.1, tp=1.0, f_min=1.2), "f_min must be"),
        (dict(hm0=0.1, tp=1.0, f_max=0.9), "f_max must be"),
    ],
)
def test_irregular_rejects_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sphwave.waves.Irregular(**kwargs)


def test_case_checks_the_wave_against_its_depth_before_any_compute():
    with pytest.raises(ValueError, match="Miche's breaking limit"):
        sphwave.Case(depth=0.2, dp=0.02, wave=sphwave.waves.Regular(height=0.15, period=1.0))
    with pytest.raises(ValueError, match="wave must be sphwave.waves.Regular"):
        sphwave.Case(wave={"type": "focused"})
    with pytest.raises(ValueError, match="wave must be sphwave.waves.Regular"):
        sphwave.Case(wave=0.04)


def test_wave_case_round_trips_and_the_solitary_case_is_unchanged():
    wave = sphwave.waves.Irregular(hm0=0.03, tp=1.2, seed=3, components=50)
    case = sphwave.Case(depth=0.3, dp=0.03, flat_length=3.0, duration=1.0, wave=wave)
    text = case_toml(case)
    assert 'wave = {type = "irregular", hm0 = 0.03, tp = 1.2' in text
    assert case_from_toml(text) == case
    assert case.motion_spec()["law"] == "harmonic"
    # the back wall stands back by the paddle's largest backward travel
    assert case.paddle_backstroke == pytest.approx(np.sum(np.abs(wave.paddle_components(0.3)[0])))
    solitary = sphwave.Case()
    assert "\nwave = " not in case_toml(solitary) and solitary.paddle_backstroke == 0.0
    assert solitary.motion_spec()["law"] == "table"  # the exact law's samples
    assert case_hash(solitary) != case_hash(solitary.replace(wave=wave))
    assert case_hash(solitary) == case_hash(sphwave.Case(wave=None))


def test_regular_wave_in_a_short_flat_tank(core):
    """H = 0.08 m, T = 1 s in d = 0.2 m (kd = 1.04, L = 1.21 m, H/L = 0.066) at dp = 0.02 m
    (H/dp = 4, d/dp = 10), ramped over one period; the gauge at x = 0.3 m (1.5 d: the
    evanescent modes have decayed by exp(-pi x / d) = 0.009), read over 1.5-3.5 s, before the
    wave reflected by the beach at x = 2 m is back (about 4.5 s).

    The period is the paddle's: exact to the sampling (0.02 s, 2 %). The height: first-order
    generation of so steep a wave (Ursell number H L^2 / d^3 = 15) makes a free second harmonic
    that modulates the height along the flume by up to twice its amplitude, and 10 particles
    across the depth damp it; 12 % bounds both (measured: -6.8 %, H = 0.0745 m). The test
    fails when the stroke is wrong by a few per cent: the shallow-water law H/S = kd, a stroke
    2.1 % smaller at this kd, gives H = 0.0684 m (-14.5 %; the one wave read is still growing
    out of the ramp, so the height responds more than in proportion)."""
    d, period, height = 0.2, 1.0, 0.08
    case = sphwave.Case(
        depth=d,
        dp=0.02,
        flat_length=2.0,
        duration=3.5,
        gauges=[0.3],
        output_interval=0.02,
        wave=sphwave.waves.Regular(height=height, period=period, ramp_periods=1.0),
        alpha=0.01,
        delta=0.0,
        kernel="cubic",
        coef_h=1.3,
        shepard_every=30,
        viscosity="artificial",
        boundary="dbc",
        integrator="symplectic",
        cfl=0.2,
    )
    ds = sphwave.simulate(case, output=None, progress=False)
    t = ds["time"].values
    eta = ds["eta"].isel(gauge=0).values
    late = t >= 1.5
    waves = crossing.zero_down_crossing(t[late], eta[late])
    assert waves.period.size >= 1
    assert waves.mean_period == pytest.approx(period, rel=0.02)
    assert waves.mean_height == pytest.approx(height, rel=0.12)
    # the paddle moved as the ramped sinusoid X = r(t) (S/2) sin(omega t), S = H / m1
    amp = case.motion_spec()["amplitudes"][0]
    ramp = np.where(t < period, 0.5 * (1 - np.cos(np.pi * t / period)), 1.0)
    exact = amp * ramp * np.sin(2 * np.pi * t / period)
    assert np.max(np.abs(ds["paddle_x"].values - exact)) < 1e-12


def test_a_wave_case_travels_with_its_file(fake_core, tmp_path):
    wave = sphwave.waves.Regular(height=0.04, period=1.2, second_order=True)
    case = sphwave.Case(depth=0.2, dp=0.02, flat_length=2.0, duration=0.1, gauges=[0.5], wave=wave)
    ds = sphwave.simulate(case, output=tmp_path / "run.nc", progress=False)
    assert (
        ds.attrs["wave"] == "type=regular, height=0.04, period=1.2, second_order=True, "
        "ramp_periods=2.0"
    )
    assert sphwave.Case.from_dataset(tmp_path / "run.nc") == case
    assert (
        "wave"
        not in sphwave.simulate(
            sphwave.Case(depth=0.2, dp=0.02, flat_length=2.0, duration=0.1, gauges=[0.5]),
            output=None,
            progress=False,
        ).attrs
    )
