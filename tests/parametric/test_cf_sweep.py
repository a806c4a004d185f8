"""The files of a sweep are CF files like a run's: the combined sweep.nc keeps every variable's
attributes (units), has no _FillValue on its coordinates and integer counts; summary.nc carries
Conventions and history; compliance-checker's CF-1.8 suite reports no error and no warning on
either (a run's own file: tests/io/test_netcdf.py)."""

from __future__ import annotations

import netCDF4
import pytest

import sphwave

TINY = dict(flat_length=1.0, dp=0.03, duration=0.2, output_interval=0.05, gauges=[0.5])


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    sphwave.sweep(sphwave.Case(**TINY), output_dir=out, H_over_d=[0.2, 0.3], progress=False)
    return out


def test_the_combined_file_keeps_units_and_counts(sweep_dir):
    ds = sphwave.open_dataset(sweep_dir / "sweep.nc")
    run = sphwave.open_dataset(sweep_dir / "H_over_d=0.2.nc")
    for name in ("eta", "runup", "paddle_x", "paddle_u", "n_lost", "fluid_volume"):
        assert ds[name].attrs == run[name].attrs, name
    assert ds["eta"].attrs["units"] == "m"
    assert ds["n_lost"].dtype.kind == "i"
    assert ds["eta"].dims == ("H_over_d", "gauge", "time")  # CF 2.4: time last
    with netCDF4.Dataset(sweep_dir / "sweep.nc") as nc:
        for name in ("time", "H_over_d"):
            assert "_FillValue" not in nc[name].ncattrs(), name


def test_the_summary_file_has_conventions_and_history(sweep_dir):
    ds = sphwave.open_dataset(sweep_dir / "summary.nc")
    assert ds.attrs["Conventions"] == "CF-1.8"
    assert "summarized by sphwave" in ds.attrs["history"]


@pytest.mark.parametrize("name", ["sweep.nc", "summary.nc"])
def test_cf_checker_reports_nothing(sweep_dir, tmp_path, name):
    from compliance_checker.runner import CheckSuite, ComplianceChecker

    CheckSuite.load_all_available_checkers()
    out = tmp_path / "report.json"
    ComplianceChecker.run_checker(
        str(sweep_dir / name),
        ["cf:1.8"],
        0,
        "normal",
        output_filename=str(out),
        output_format="json",
    )
    import json

    report = json.loads(out.read_text())["cf:1.8"]
    msgs = [
        m for level in ("high", "medium") for r in report[f"{level}_priorities"] for m in r["msgs"]
    ]
    assert msgs == []
