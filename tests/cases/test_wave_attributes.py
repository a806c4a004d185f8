"""A wave-train run's file describes its own wave (``wave_type`` and the train's parameters, with
units in ``parameter_units``), not the solitary wave its case's unused ``wave_height``,
``H_over_d`` and ``paddle`` would describe; a solitary run's attributes are as before; the
solitary-wave measures refuse a train's file instead of comparing it with a solitary wave."""

from __future__ import annotations

import pytest

import sphwave
from sphwave.parametric.combine import _parameter_units

TANK = dict(depth=0.2, dp=0.02, flat_length=2.0, duration=0.1, output_interval=0.05, gauges=[0.5])
SOLITARY_ONLY = ("wave_height", "H_over_d", "paddle")


def _run(tmp_path, **kwargs):
    path = tmp_path / "run.nc"
    sphwave.simulate(sphwave.Case(**TANK, **kwargs), output=path, progress=False)
    return sphwave.open_dataset(path)


def test_a_regular_run_describes_its_train(fake_core, tmp_path):
    wave = sphwave.waves.Regular(height=0.04, period=1.2, second_order=True)
    ds = _run(tmp_path, wave=wave)
    a = ds.attrs
    assert a["wave_type"] == "regular"
    assert (a["train_height"], a["train_period"], a["train_ramp_periods"]) == (0.04, 1.2, 2.0)
    assert a["train_second_order"] == 1
    assert not [k for k in SOLITARY_ONLY if k in a]
    assert "solitary" not in a["title"]
    units = _parameter_units(a["parameter_units"])
    assert units["train_height"] == "m" and units["train_period"] == "s"
    assert not [k for k in SOLITARY_ONLY if k in units]
    assert sphwave.Case.from_dataset(ds) == sphwave.Case(**TANK, wave=wave)


def test_an_irregular_run_describes_its_sea(fake_core, tmp_path):
    wave = sphwave.waves.Irregular(hm0=0.03, tp=1.2, gamma=2.0, seed=7, components=20)
    a = _run(tmp_path, wave=wave).attrs
    assert a["wave_type"] == "irregular"
    assert (a["train_hm0"], a["train_tp"], a["train_gamma"]) == (0.03, 1.2, 2.0)
    assert (a["train_seed"], a["train_components"], a["train_spectrum"]) == (7, 20, "jonswap")
    assert (a["train_f_min"], a["train_f_max"]) == (0.5, 3.0)
    assert a["gamma"] == 7.0  # the equation of state's exponent, not the spectrum's
    assert not [k for k in SOLITARY_ONLY if k in a]
    units = _parameter_units(a["parameter_units"])
    assert (units["train_hm0"], units["train_tp"], units["train_gamma"]) == ("m", "s", "1")


def test_a_solitary_run_keeps_its_attributes(fake_core, tmp_path):
    a = _run(tmp_path, H_over_d=0.3).attrs
    assert "wave_type" not in a and not [k for k in a if k.startswith("train_")]
    assert (a["wave_height"], a["H_over_d"], a["paddle"]) == (pytest.approx(0.06), 0.3, "exact")
    assert sphwave.cases.waves.wave_type(a) == "solitary"


def test_solitary_measures_refuse_a_train(fake_core, tmp_path):
    ds = _run(tmp_path, wave=sphwave.waves.Regular(height=0.04, period=1.2))
    assert sphwave.cases.waves.wave_type(ds) == "regular"
    with pytest.raises(ValueError, match="regular wave train.*sphwave.analysis.waves"):
        sphwave.summarize(ds)
    with pytest.raises(ValueError, match="regular wave train"):
        sphwave.plot.runup([ds])
    sphwave.plot.gauges(ds)  # the record without a solitary wave's overlay


def test_a_sweep_of_trains_writes_no_solitary_summary(fake_core, tmp_path):
    base = sphwave.Case(**TANK, wave=sphwave.waves.Regular(height=0.04, period=1.2))
    ds = sphwave.sweep(base, output_dir=tmp_path / "ok", dp=[0.02, 0.019], progress=False)
    assert list(ds["status"].values) == ["complete", "complete"]
    assert ds.attrs["wave_type"] == "regular" and ds.attrs["train_height"] == 0.04
    assert not [k for k in SOLITARY_ONLY if k in ds.attrs or k in ds.variables]
    assert (tmp_path / "ok" / "sweep.nc").exists()
    assert not (tmp_path / "ok" / "summary.nc").exists()
    # cases whose runs failed are recorded by their parameters as their files would hold them
    fake_core.Engine.fail_after = 0.02
    ds = sphwave.sweep(base, output_dir=tmp_path / "failed", dp=[0.02, 0.019], progress=False)
    assert list(ds["status"].values) == ["failed", "failed"]
    assert ds.attrs["wave_type"] == "regular" and ds.attrs["train_period"] == 1.2
    assert not [k for k in SOLITARY_ONLY if k in ds.attrs or k in ds.variables]


def test_the_sweep_command_of_a_train_prints_no_solitary_table(fake_core, tmp_path, capsys):
    from sphwave.cases.casefile import case_toml
    from sphwave.cli import main

    path = tmp_path / "train.toml"
    wave = sphwave.waves.Regular(height=0.04, period=1.2)
    path.write_text(case_toml(sphwave.Case(**TANK, wave=wave)))
    out_dir = tmp_path / "out"
    args = ["sweep", "--base", str(path), "--set", "dp=0.02,0.019", "--no-progress"]
    assert main([*args, "-o", str(out_dir)]) == 0
    out = capsys.readouterr().out
    assert "no summary table: sphwave.summarize measures solitary waves, not regular" in out
    assert (out_dir / "sweep.nc").is_file() and not (out_dir / "summary.nc").exists()
