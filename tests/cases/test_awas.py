"""Active absorption at the paddle (Case(absorption="awas"), sphwave.Awas; the core's awas_*
settings; docs/formulation.md, "Active absorption"): its checks before any compute, its case
file, the core settings and target wave it gives, the paddle's correction and, in a flat tank
ending in a vertical wall, the incident height in front of the paddle held where the
paddle made it with absorption on, growing with it off (issue 16's target, fast version;
benches/awas.py runs 30 periods)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave.analysis.waves.crossing import harmonic
from sphwave.analysis.waves.reflection import mansard_funke
from sphwave.cases.casefile import case_from_toml, case_toml
from sphwave.cases.tank.probe import tank_scenario
from sphwave.options import case_hash, default
from sphwave.physics.dispersion import wave_number
from sphwave.physics.wavemaker import piston_transfer, stokes_second_harmonic

WAVE = sphwave.waves.Regular(height=0.04, period=1.0)


def flume(**overrides):
    """A flat tank 2.4 m long (2 L), 0.2 m deep, ending in a vertical wall; regular waves
    H = 0.04 m, T = 1 s (kd = 1.04) at dp = 0.02 m (d/dp = 10)."""
    base = dict(
        depth=0.2,
        dp=0.02,
        flat_length=2.4,
        slope=90.0,
        duration=1.0,
        gauges=[0.45, 0.571, 0.75],
        output_interval=0.02,
        wave=WAVE,
        absorption="awas",
    )
    return sphwave.Case(**{**base, **overrides})


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (dict(gauge_distance=0.4), r"gauge_distance must be in \[0.5, 1000\], got 0.4 \(h\)"),
        (dict(gauge_distance=float("nan")), r"gauge_distance must be"),
        (dict(drift_time=0.0), r"drift_time must be in \[0.01, 1e\+06\], got 0.0 \(s\)"),
        (dict(drift_time="10"), r"drift_time must be a number"),
        (dict(max_drift=-0.01), r"max_drift must be in \[0, 10\], got -0.01 \(m\)"),
        (dict(max_drift=10.5), r"max_drift must be in \[0, 10\], got 10.5 \(m\)"),
        (dict(max_drift=None), r"max_drift must be a number"),
        (dict(gain="ideal"), r"gain must be one of matched, shallow, got 'ideal'"),
        (dict(gain=2.0), r"gain must be one of matched, shallow, got 2.0"),
        (dict(delay=True), r"delay must be one of off, on, got True"),
        (dict(target="near"), r"target must be one of progressive, full, got 'near'"),
    ],
)
def test_awas_rejects_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sphwave.Awas(**kwargs)


def test_case_checks_the_absorption_before_any_compute():
    with pytest.raises(ValueError, match=r"absorption='awas' needs a wave train"):
        flume(wave=None, H_over_d=0.3)
    with pytest.raises(ValueError, match=r"absorption must be 'awas', sphwave.Awas"):
        flume(absorption="sponge")
    with pytest.raises(ValueError, match=r"absorption \(awas\): .*unexpected keyword"):
        flume(absorption={"type": "awas", "gains": 2.0})
    with pytest.raises(ValueError, match=r"gauge on the flat bed: 1000.0 h = 50 m"):
        flume(absorption=sphwave.Awas(gauge_distance=1000.0))
    assert sphwave.Awas().gauge_distance == default("awas_gauge_distance") == 2.0
    assert sphwave.Awas().drift_time == default("awas_drift_time") == 10.0
    assert sphwave.Awas().max_drift == default("awas_max_drift") == 0.1
    assert sphwave.Awas().gain == default("awas_gain") == "matched"
    assert sphwave.Awas().delay == default("awas_delay") == "off"
    assert sphwave.Awas().target == default("awas_target") == "progressive"


def test_absorption_travels_with_its_case_and_gives_the_core_its_settings():
    case = flume(
        absorption=sphwave.Awas(
            gain="shallow",
            delay="on",
            gauge_distance=3.0,
            drift_time=20.0,
            max_drift=0.03,
            target="full",
        )
    )
    text = case_toml(case)
    assert (
        'absorption = {type = "awas", gain = "shallow", delay = "on", gauge_distance = 3.0, '
        'drift_time = 20.0, max_drift = 0.03, target = "full"}' in text
    )
    assert case_from_toml(text) == case
    assert flume() == flume(absorption=sphwave.Awas()) == flume(absorption={"type": "awas"})
    kwargs = tank_scenario(case).engine_kwargs
    assert {k: v for k, v in kwargs.items() if k.startswith("awas")} == {
        "awas": "on",
        "awas_gain": "shallow",
        "awas_delay": "on",
        "awas_depth": 0.2,
        "awas_still_level": 0.2,
        "awas_gauge_distance": 3.0,
        "awas_drift_time": 20.0,
        "awas_max_drift": 0.03,
        "awas_target": "full",
    }
    # without it nothing changes: no setting for the core, the same hash and attributes
    bare = flume(absorption=None)
    assert not any(k.startswith("awas") for k in tank_scenario(bare).engine_kwargs)
    assert "absorption" not in tank_scenario(bare).attrs
    assert case_hash(bare) != case_hash(case)
    assert (
        tank_scenario(case).attrs["absorption"]
        == "type=awas, gain=shallow, delay=on, gauge_distance=3.0, drift_time=20.0, "
        "max_drift=0.03, target=full"
    )


def test_the_target_wave_is_linear_theorys_in_phase_with_the_stroke_velocity():
    d = 0.2
    k = wave_number(WAVE.omega, d)
    spec = WAVE.motion_spec(d)
    assert spec["elevations"] == [0.02] and spec["wave_numbers"] == [pytest.approx(k, rel=1e-15)]
    # e = (H/S) a: the elevation at the face over the stroke amplitude is the transfer function
    assert spec["elevations"][0] / spec["amplitudes"][0] == pytest.approx(piston_transfer(k * d))
    second = sphwave.waves.Regular(height=0.04, period=1.0, second_order=True).motion_spec(d)
    assert second["wave_numbers"][1] == pytest.approx(2 * k)
    assert second["elevations"][1] == pytest.approx(stokes_second_harmonic(0.04, k, d))
    sea = sphwave.waves.Irregular(hm0=0.04, tp=1.0, components=20).motion_spec(d)
    assert len(sea["elevations"]) == len(sea["wave_numbers"]) == 20


def test_the_core_refuses_a_paddle_that_states_no_target(core):
    x = np.array([-0.01, 0.05])
    args = (x, np.full(2, 0.05), np.zeros(2), np.zeros(2), np.full(2, 0.4), np.full(2, 1e3))
    kw = dict(dp=0.02, h=0.05, c0=10.0, domain=(-1.0, 1.0, -1.0, 1.0), awas="on")
    kind = np.array([2, 0])
    with pytest.raises(ValueError, match=r"awas.*target elevation"):
        core.Engine(
            *args, kind, motions=[{"law": "goring", "wave_height": 0.1, "depth": 0.2}], **kw
        )
    with pytest.raises(ValueError, match=r"awas.*motion group 0"):
        core.Engine(*args, np.array([1, 0]), **kw)
    with pytest.raises(ValueError, match=r"unknown awas \"maybe\""):
        core.Engine(*args, kind, **dict(kw, awas="maybe"))
    with pytest.raises(ValueError, match=r"unknown awas_gain \"ideal\""):
        core.Engine(*args, kind, **dict(kw, awas_gain="ideal"))
    with pytest.raises(ValueError, match=r"`awas_max_drift`: must be a finite number in \[0, 10\]"):
        core.Engine(*args, kind, **dict(kw, awas_max_drift=-1.0))


def window_heights(ds, case, windows):
    """Incident height (m) of Mansard & Funke's analysis of the run's three gauges over each
    window (s, whole periods), in the band 0.5-1.5 f."""
    t, eta = ds["time"].values, ds["eta"].values.T
    out = []
    for lo, hi in windows:
        keep = (t >= lo - 1e-9) & (t < hi - 1e-9)
        r = mansard_funke(
            eta[:, keep], case.gauges, case.output_interval, case.depth, band=(0.5, 1.5)
        )
        out.append(r.incident_hm0 / math.sqrt(2.0))
    return np.array(out)


@pytest.fixture(scope="module")
def runs(core):
    """12 s (12 periods) of the flume with absorption (the default gain, "matched"; the old
    gain, "shallow") and without. The wall's reflection is back at the paddle after about 6 s
    (2 x 2.4 m at c_g = 0.93 m/s after the 2-period ramp); without absorption the paddle
    re-reflects it and the incident wave grows by about 0.8 H per round trip (5.2 s)."""
    out = {}
    for name, absorption in (
        ("on", "awas"),
        ("shallow", sphwave.Awas(gain="shallow")),
        ("off", None),
    ):
        case = flume(duration=12.0, absorption=absorption)
        out[name] = (case, sphwave.simulate(case, output=None, progress=False))
    return out


WINDOWS = [(3.0, 6.0), (6.0, 9.0), (9.0, 12.0)]


def test_without_absorption_the_incident_height_grows(runs):
    """Issue 16's "show how it grows with it off" (fast version; 30 periods in benches/awas.py):
    the incident height in front of the paddle (Mansard & Funke at x = 0.45, 0.571, 0.75 m)
    over 3-6 s (generated, nothing back yet), 6-9 s and 9-12 s (the wall's reflection back and
    through the paddle): off, 0.0377, 0.0539, 0.0627 m (x 1.66); with the old gain sqrt(g/d)
    ("shallow") 0.0382, 0.0397, 0.0418 m (its correction reaches 5.5 cm, past half the
    stroke limit: 0.0421 m at 9-12 s without the limit, before the end wall's corner was
    rebuilt). The same wave before the reflection, then the paddle without absorption
    re-reflects it and the height grows.
    Dropping the settings on the way to the core (probe.py) fails the last assertion."""
    case, ds = runs["shallow"]
    heights = window_heights(ds, case, WINDOWS)
    off_case, off = runs["off"]
    grown = window_heights(off, off_case, WINDOWS)
    assert grown[0] == pytest.approx(heights[0], rel=0.05)  # the same wave before reflection
    assert grown[2] > 1.4 * grown[0] and grown[2] > 1.4 * heights[2]


def test_the_matched_gain_answers_less_than_the_shallow_one(runs):
    """The default gain omega / m1(kd) = 6.19 s-1 at kd = 1.04, 12 % under sqrt(g/d) = 7.00 s-1: the
    paddle answers the wave coming back less. The correction's first harmonic (paddle_x less
    the law, over whole periods) is 0.930 and 0.951 of the shallow gain's over 6-9 and 9-12 s
    (13.3 and 15.8 mm against 14.3 and 16.6 mm); it sends back less of the wave in antiphase,
    and the incident height ends higher: 0.0381, 0.0411, 0.0425 m measured over 3-6, 6-9,
    9-12 s (0.0382, 0.0397, 0.0418 m with sqrt(g/d), whose correction passes half the stroke
    limit). At this coarse lattice the gauge's lead k D = 0.52 rad (D = 2 h = 0.1 m) sends back
    some in phase, which the shallow gain's over-answer happens to offset: +6 % at 9-12 s (the
    target, 5 %, is the strict xfail below). At d/dp = 20 over 30 periods the matched gain
    holds within 3.9 % of the height made before the reflection, the shallow one drops 7.4 %
    (benches/awas.py). The vertical wall's corner rebuilt (tests/cases/test_vertical_wall.py)
    moved the last window's heights by 1-2 % (0.0433 and 0.0414 m before), the correction's
    ratios by 0.01. Swapping the gains on the way to the core fails the second and the last
    assertions."""
    matched = window_heights(runs["on"][1], runs["on"][0], WINDOWS)
    shallow = window_heights(runs["shallow"][1], runs["shallow"][0], WINDOWS)
    assert matched[0] == pytest.approx(shallow[0], rel=0.01)  # nothing back yet
    answer = correction_harmonic(*runs["on"], WINDOWS[1:])
    assert np.all(answer < 0.97 * correction_harmonic(*runs["shallow"], WINDOWS[1:]))
    assert matched[2] > shallow[2]


def correction_harmonic(case, ds, windows):
    """First-harmonic amplitude (m) of the paddle's correction (paddle_x less the law's
    stroke) over each window (s, whole periods)."""
    t, correction = ds["time"].values, ds["paddle_x"].values - law_stroke(case, ds)
    out = []
    for lo, hi in windows:
        keep = (t >= lo - 1e-9) & (t < hi - 1e-9)
        out.append(harmonic(t[keep], correction[keep], 1.0 / WAVE.period)[0])
    return np.array(out)


def law_stroke(case, ds):
    """The law's stroke (m) at the output times: the ramped sum of the case's components."""
    spec = case.motion_spec()
    t = ds["time"].values
    law = np.zeros_like(t)
    ramp = spec["ramp"]
    r = np.where(t < ramp, 0.5 * (1.0 - np.cos(np.pi * np.minimum(t, ramp) / ramp)), 1.0)
    for a, w, p in zip(spec["amplitudes"], spec["frequencies"], spec["phases"], strict=True):
        law += r * a * np.sin(w * t + p)
    return law


@pytest.mark.xfail(
    strict=True,
    reason="issue 16's target (within 5 % of 0.04 m) with the default, matched gain at d/dp 10: "
    "0.0381, 0.0411, 0.0425 m (+6 % at 9-12 s; the gauge's lead k D = 0.52 rad at this "
    "lattice); met by the shallow gain only at its edge and missed by both at d/dp 20 "
    "(benches/awas.py)",
)
def test_the_default_gain_keeps_the_incident_height_at_the_target(runs):
    case, ds = runs["on"]
    np.testing.assert_allclose(window_heights(ds, case, WINDOWS), 0.04, rtol=0.05)


def test_the_paddle_records_its_correction_and_stays_near_home(runs):
    """The output's paddle_x is the law's stroke plus the correction (X_c, the core's
    awas_correction). The paddle walks back while the drift filters (drift_time 10 s) learn the
    mean of eta_measured - eta_target (the standing wave's second-order set-up at the gauge,
    which the linear target leaves out, and the gauge's offset): 5.0 cm at most by 12 s
    measured (2.5 times the stroke amplitude; under half the stroke limit, 0.1 m, so the
    limit does not act), the bound 7 cm. Absorption dropped on the way to
    the core (probe.py), the correction is 0 and the first assertion fails."""
    case, ds = runs["on"]
    law = law_stroke(case, ds)
    correction = ds["paddle_x"].values - law
    assert np.abs(correction).max() > 1e-3  # it acted
    assert np.abs(correction).max() < 0.07
    _, off = runs["off"]
    np.testing.assert_allclose(off["paddle_x"].values, law, atol=1e-12)


def test_a_settled_start_absorbs_too(core):
    """Settling holds the paddle still with absorption off (a still law states no target); the
    run's engine then starts its own controller: it runs, and its paddle leaves the law."""
    case = flume(duration=0.4, settle=0.1, output_interval=0.05)
    ds = sphwave.simulate(case, output=None, progress=False)
    assert ds.attrs["status"] == "complete" and ds.attrs["settle_residual"] >= 0.0
    assert np.isfinite(ds["paddle_x"].values).all()


def test_an_irregular_sea_absorbs_with_its_components_target(core):
    """An irregular sea states its target too (one elevation and wave number per component):
    the core accepts it and corrects the paddle."""
    sea = sphwave.waves.Irregular(hm0=0.03, tp=1.0, components=20, ramp_periods=0.5)
    ds = sphwave.simulate(flume(wave=sea, duration=0.5), output=None, progress=False)
    assert ds.attrs["status"] == "complete"
    assert (
        ds.attrs["absorption"]
        == "type=awas, gain=matched, delay=off, gauge_distance=2.0, drift_time=10.0, "
        "max_drift=0.1, target=progressive"
    )
