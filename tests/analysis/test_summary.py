"""sphwave.summarize on synthetic records: a sech^2 solitary wave passing three gauges at the
theoretical celerity, a larger reflected wave later, run-up, breaking variables present or not."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr

import sphwave
from sphwave.analysis.table import format_summary
from sphwave.physics import beach
from sphwave.physics.constants import GRAVITY

D, H, SLOPE = 0.3, 0.09, 45.0
GAUGES = np.array([1.0, 2.0, 3.0])


def record(height=H, duration=6.0, dt=0.02, reflected=1.5, **attrs) -> xr.Dataset:
    """A tank run's Dataset: crest at x = 0 at t = 1 s, travelling at sqrt(g (d + H))."""
    t = np.arange(0.0, duration + dt / 2, dt)
    c = math.sqrt(GRAVITY * (D + height))
    k = math.sqrt(3 * height / (4 * D**3))
    x = GAUGES[None, :]
    eta = height / np.cosh(k * (x - c * (t[:, None] - 1.0))) ** 2
    # reflected from a wall at x = 5 m, higher than the incident wave: it comes later
    eta += reflected * height / np.cosh(k * ((10.0 - x) - c * (t[:, None] - 1.0))) ** 2
    runup = 0.2 * np.exp(-(((t - 3.0) / 0.5) ** 2))
    return xr.Dataset(
        {"eta": (("time", "gauge"), eta), "runup": ("time", runup)},
        coords={"time": t, "gauge_x": ("gauge", GAUGES)},
        attrs={"depth": D, "wave_height": height, "slope": SLOPE, "gravity": GRAVITY, **attrs},
    )


def bare(ds: xr.Dataset) -> xr.Dataset:
    ds = ds.copy()
    ds.attrs = {}
    return ds


def test_incident_wave_height_crest_times_and_celerity():
    s = sphwave.summarize(record())
    np.testing.assert_allclose(s["wave_height_measured"], H, rtol=2e-3)
    np.testing.assert_allclose(s["wave_height_ratio"], 1.0, rtol=2e-3)
    c = math.sqrt(GRAVITY * (D + H))
    np.testing.assert_allclose(s["crest_time"], 1.0 + GAUGES / c, atol=2e-3)
    assert s["celerity"].item() == pytest.approx(c, rel=1e-3)
    assert s["celerity_theory"].item() == pytest.approx(c, rel=1e-12)
    assert s["celerity_ratio"].item() == pytest.approx(1.0, rel=1e-3)
    assert s["wave_height_measured"].attrs["units"] == "m"


def test_runup_against_synolakis():
    s = sphwave.summarize(record())
    assert s["runup_max"].item() == pytest.approx(0.2, rel=1e-9)
    syn = D * 2.831 * (H / D) ** 1.25  # cot 45 degrees = 1
    assert s["runup_synolakis"].item() == pytest.approx(syn, rel=1e-12)
    assert s["runup_ratio"].item() == pytest.approx(0.2 / syn, rel=1e-9)
    lin = D * beach.synolakis_runup_linear(H / D, 1.0)
    assert s["runup_linear"].item() == pytest.approx(lin, rel=1e-12) and lin > 1.1 * syn
    assert s["runup_linear_ratio"].item() == pytest.approx(0.2 / lin, rel=1e-9)
    s = sphwave.summarize(record().assign_attrs(slope=math.degrees(math.atan(0.1))))
    assert s["runup_synolakis"].item() == pytest.approx(syn * math.sqrt(10), rel=1e-9)
    assert s["runup_linear"].item() == pytest.approx(
        D * beach.synolakis_runup_linear(H / D, 0.1), rel=1e-9
    )


def test_gauge_the_wave_has_not_passed_is_nan():
    s = sphwave.summarize(record(duration=1.0 + 2.0 / math.sqrt(GRAVITY * (D + H))))
    ratio = s["wave_height_ratio"].values
    assert np.isfinite(ratio[0]) and np.isnan(ratio[1:]).all()  # crest at 2 m is the last sample
    assert np.isnan(s["celerity"].item())


def test_breaking_unknown_without_detection_and_read_when_present():
    s = sphwave.summarize(record())
    assert math.isnan(s["broke"].item()) and math.isnan(s["break_x"].item())
    s = sphwave.summarize(record(broke=1, break_x=4.1, break_t=3.2))
    assert s["broke"].item() == 1.0 and s["break_x"].item() == 4.1 and s["break_t"].item() == 3.2
    s = sphwave.summarize(record(break_x=math.nan, break_t=math.nan))
    assert s["broke"].item() == 0.0
    s = sphwave.summarize(record().assign(break_t=xr.DataArray(2.5), break_x=xr.DataArray(3.9)))
    assert s["broke"].item() == 1.0 and s["break_t"].item() == 2.5


def sweep_like() -> xr.Dataset:
    """Two cases along H_over_d as sphwave.sweep combines them; the second failed."""
    runs = [record(height=0.3 * D), record(height=0.5 * D)]
    ds = xr.concat([bare(r) for r in runs], "H_over_d")
    ds = ds.assign_coords(H_over_d=[0.3, 0.5])
    ds["eta"][1] = np.nan
    ds["runup"][1] = np.nan
    ds["wave_height"] = ("H_over_d", [0.3 * D, 0.5 * D])
    ds["status"] = ("H_over_d", np.array(["complete", "failed"], dtype=object))
    ds["break_x"] = ("H_over_d", [4.0, math.nan])
    ds["break_t"] = ("H_over_d", [2.0, math.nan])
    ds.attrs = {"depth": D, "slope": SLOPE, "sweep_axes": "H_over_d"}
    return ds


def test_sweep_dataset_gives_one_summary_per_case_and_the_table(tmp_path):
    s = sphwave.summarize(sweep_like())
    assert s["wave_height_ratio"].dims == ("H_over_d", "gauge")
    np.testing.assert_allclose(s["wave_height_ratio"][0], 1.0, rtol=2e-3)
    assert np.isnan(s["wave_height_ratio"][1]).all() and np.isnan(s["runup_synolakis"][1])
    assert list(s["broke"].values[:1]) == [1.0] and np.isnan(s["broke"].values[1])
    assert list(s["status"].values) == ["complete", "failed"]
    table = format_summary(s).splitlines()
    assert table[0].split()[:3] == ["H_over_d", "status", "H/H_target"]
    assert table[2].split()[:2] == ["0.3", "complete"] and "yes" in table[2]
    assert table[3].split()[:2] == ["0.5", "failed"] and table[3].split()[-3:] == ["?", "-", "-"]
    path = tmp_path / "s.nc"
    sweep_like().to_netcdf(path)
    xr.testing.assert_allclose(sphwave.summarize(path).drop_vars("status"), s.drop_vars("status"))


def test_not_a_tank_run():
    with pytest.raises(ValueError, match="'eta'"):
        sphwave.summarize(xr.Dataset({"front_x": ("time", [0.0])}))
    with pytest.raises(ValueError, match="'depth'"):
        sphwave.summarize(bare(record()))
