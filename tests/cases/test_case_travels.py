"""The case travels with its results: every output file holds its case as TOML text (global
attribute ``case``); ``Case.from_dataset(ds)`` (for every kind of case) and ``sphwave run
run.nc`` rerun it."""

from __future__ import annotations

import os
import stat
import warnings

import numpy as np
import pytest

import sphwave
from sphwave.cli import main
from sphwave.io.checkpoint import atomic_write

CASES = {
    "tank": sphwave.Case(
        H_over_d=0.3, flat_length=1.0, slope="1:5", dp=0.03, duration=0.1, gauges=[0.5]
    ),
    "dambreak": sphwave.DamBreak(dp=0.1, duration=0.05),
    "solitary": sphwave.SolitaryWave(H_over_d=0.2, dp=0.03, duration=0.05),
}


@pytest.mark.parametrize("kind", list(CASES))
def test_from_dataset_gives_back_the_case(fake_core, tmp_path, kind):
    case = CASES[kind]
    path = tmp_path / "run.nc"
    ds = sphwave.simulate(case, output=path, progress=False)
    assert f'type = "{kind}"' in ds.attrs["case"]
    cls = type(case)
    assert cls.from_dataset(ds) == case
    assert cls.from_dataset(sphwave.open_dataset(path)) == case
    assert cls.from_dataset(path) == case
    assert sphwave.load_case(path) == case  # so simulate("run.nc") reruns it too
    other = sphwave.Case if cls is not sphwave.Case else sphwave.DamBreak
    with pytest.raises(ValueError, match=f"describes a {cls.__name__}"):
        other.from_dataset(ds)


def test_a_file_without_a_case_says_so(tmp_path):
    import xarray as xr

    path = tmp_path / "other.nc"
    xr.Dataset({"a": ("t", [1.0])}).to_netcdf(path)
    with pytest.raises(ValueError, match="no 'case' attribute"):
        sphwave.Case.from_dataset(path)


def test_sphwave_run_reruns_a_results_file(core, tmp_path, capsys):
    first, again = tmp_path / "run.nc", tmp_path / "again.nc"
    sphwave.simulate(CASES["tank"], output=first, progress=False)
    assert main(["run", str(first), "-o", str(again), "--no-progress"]) == 0
    a, b = sphwave.open_dataset(first), sphwave.open_dataset(again)
    np.testing.assert_array_equal(a["eta"].values, b["eta"].values)
    assert a.attrs["case"] == b.attrs["case"]


@pytest.mark.parametrize(("umask", "mode"), [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_checkpoints_follow_the_umask(tmp_path, umask, mode):
    old = os.umask(umask)
    try:
        atomic_write(tmp_path / "run.ckpt", b"data")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "run.ckpt").stat().st_mode) == mode


def test_the_toml_text_round_trips_every_value_exactly():
    from sphwave.cases.casefile import case_from_toml, case_toml

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        case = sphwave.Case.paper_breaking(0.794, dp=0.03, threads=2, snapshot_interval=0.1)
        back = case_from_toml(case_toml(case))
    assert back == case and back.slope == case.slope and back.gauges == case.gauges
