"""End to end with the compiled engine: a short tank run measures the wave it makes."""

from __future__ import annotations

import math
import warnings

import goring_closed_form as goring
import numpy as np
import pytest

import sphwave

SHORT = dict(
    flat_length=4.0, dp=0.03, duration=4.0, output_interval=0.02, gauges=[1.5, 2.5], paddle="goring"
)
"""The wave runs up the 45 degree beach (shoreline at 4.3 m) and back by t = 4 s; its reflection
is still on the beach. Goring's piston, whose law the tests below solve again in pure Python
(the default, exact law is the regression suite's tank_exact)."""


@pytest.fixture(scope="module")
def short_run(core, tmp_path_factory):
    path = tmp_path_factory.mktemp("run") / "short.nc"
    return sphwave.simulate(output=path, progress=False, **SHORT), path


def _crest_time(t, eta):
    """Time of the maximum, refined by a parabola through the three samples around it (s)."""
    i = int(np.nanargmax(eta))
    y0, y1, y2 = eta[i - 1 : i + 2]
    return t[i] + 0.5 * (t[1] - t[0]) * (y0 - y2) / (y0 - 2 * y1 + y2)


def test_wave_has_the_target_height_and_celerity(short_run):
    ds, _ = short_run
    case = sphwave.Case(**SHORT)
    eta = ds["eta"].values
    # d/dp = 10 only: the crest is within 10 % of the target H at both gauges
    np.testing.assert_allclose(np.nanmax(eta, axis=0), case.wave_height, rtol=0.10)
    t = ds["time"].values
    t1, t2 = (_crest_time(t, eta[:, j]) for j in range(2))
    c = 1.0 / (t2 - t1)
    assert c == pytest.approx(goring.celerity(case.wave_height, case.depth), rel=0.05)


def test_run_records_everything(short_run):
    ds, path = short_run
    assert ds.sizes["time"] == 201
    assert ds.attrs["status"] == "complete" and ds.attrs["n_lost"] == 0
    assert ds.attrs["steps"] > 0 and 0 < ds.attrs["dt_min"] <= ds.attrs["dt_max"]
    case = sphwave.Case(**SHORT)
    # the paddle follows Goring's law exactly
    for t, x, u in zip(
        ds["time"].values, ds["paddle_x"].values, ds["paddle_u"].values, strict=True
    ):
        gx, gu = goring.motion(t, case.wave_height, case.depth)
        assert x == pytest.approx(gx, abs=1e-12) and u == pytest.approx(gu, abs=1e-12)
    back = sphwave.open_dataset(path)
    np.testing.assert_array_equal(back["eta"].values, ds["eta"].values)
    assert back.attrs["wall_time"] == ds.attrs["wall_time"]


def test_runup_of_the_wave_on_the_beach(short_run):
    """The run-up record of a real run: 0 at rest, a maximum near Synolakis' law
    R = 2.831 sqrt(cot beta) (H/d)^(5/4) d after the crest has passed the last gauge, and
    run-down after it. Bound: within 10 % of the law (its fit to the laboratory data), plus up
    to 1.5 dp above it: the still shoreline's wedge of particles climbs the beach by about
    one dp before any wave arrives (test_gauges' xfail), and the tongue's tip is read to a
    particle. Measured at this commit: R_max = 0.209 m at t = 3.68 s, Synolakis 0.189 m
    (+10.7 %); at dp = 0.03 on a 2 m flat, 0.223 m (+18 %), with alpha x10 0.210 m: the
    run-up depends little on the viscosity. A run-up read over every particle (the beach's
    boundary particles taken for water) reads 0.28 m at rest and fails; one with the beach's
    angle taken as radians passes (the tongue's highest particle is the same)."""
    ds, _ = short_run
    case = sphwave.Case(**SHORT)
    t, r = ds["time"].values, ds["runup"].values
    assert r[0] == pytest.approx(0.0, abs=1e-12)  # the still shoreline: tip at z = d
    i = int(np.nanargmax(r))
    law = 2.831 * math.sqrt(1 / case.tan_beta) * case.H_over_d**1.25 * case.depth
    assert law == pytest.approx(case.runup_estimate)
    msg = f"R_max = {r[i]:.4f} m at t = {t[i]:.2f} s; Synolakis {law:.4f} m"
    assert 0.9 * law <= r[i] <= 1.1 * law + 1.5 * case.dp, msg
    crest_at_last_gauge = t[int(np.nanargmax(ds["eta"].values[:, -1]))]
    assert crest_at_last_gauge < t[i] < t[-1], msg
    assert r[-1] < 0.8 * r[i], msg  # the tongue is on its way back down (0.63 R_max at 4 s)


def test_breaking_height_warns_and_runs(core):
    with pytest.warns(sphwave.BreakingWaveWarning):
        ds = sphwave.simulate(
            H_over_d=0.9,
            paddle="goring",
            flat_length=1.0,
            dp=0.03,
            duration=0.1,
            gauges=[0.5],
            progress=False,
        )
    assert ds.attrs["status"] == "complete" and ds.sizes["time"] == 3


def test_progress_bar_can_be_forced(core, capsys):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sphwave.simulate(flat_length=1.0, dp=0.03, duration=0.1, gauges=[0.5], progress=True)
    err = capsys.readouterr().err
    assert "steps/s" in err and "0.100/0.100" in err


def test_toml_case_with_overrides(core, tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("flat_length = 1.0\ndp = 0.03\nduration = 0.1\ngauges = [0.5]\n")
    ds = sphwave.simulate(f, progress=False, duration=0.08)
    np.testing.assert_allclose(ds["time"].values, [0.0, 0.05, 0.08])
    assert math.isclose(ds.attrs["duration"], 0.08)


def test_ctrl_c_closes_the_file_and_propagates(core, tmp_path, sigint_raises):
    """A real SIGINT mid-run: KeyboardInterrupt reaches the caller, the file is valid and
    holds the samples taken up to then."""
    import os
    import signal
    import threading

    path = tmp_path / "ctrl_c.nc"
    timer = threading.Timer(1.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sphwave.simulate(
                flat_length=2.0, dp=0.03, duration=60.0, gauges=[1.0], output=path, progress=False
            )
    finally:
        timer.cancel()
    back = sphwave.open_dataset(path)
    assert back.attrs["status"] == "interrupted"
    n = back.sizes["time"]
    assert 1 <= n < 1200
    np.testing.assert_allclose(back["time"].values, np.arange(n) * 0.05, atol=1e-9)
    assert np.all(np.isfinite(back["eta"].values))
    assert back.attrs["steps"] > 0
