"""Determinism end to end: the same small case run twice, and with 1 and 2 threads, writes
bit-identical NetCDF variables (a tank, a dam break, and a tank of regular waves whose paddle
absorbs: the active absorption's gauge reading is a deterministic reduction)."""

from __future__ import annotations

import pytest
from ncompare import assert_same_variables

import sphwave

pytestmark = pytest.mark.usefixtures("core")

TANK = dict(flat_length=1.0, dp=0.03, duration=0.2, output_interval=0.02, gauges=[0.3, 0.7])
DAM = dict(width=0.3, height=0.6, tank_length=1.0, tank_height=0.8, dp=0.03, duration=0.1)
AWAS = dict(TANK, wave=sphwave.waves.Regular(height=0.02, period=0.5), absorption="awas")


@pytest.mark.parametrize(
    "case",
    [sphwave.Case(**TANK), sphwave.DamBreak(**DAM), sphwave.Case(**AWAS)],
    ids=["tank", "dambreak", "tank_awas"],
)
def test_same_case_twice_and_one_vs_two_threads(case, tmp_path):
    paths = {}
    for name, threads in [("a", 2), ("b", 2), ("one", 1)]:
        paths[name] = tmp_path / f"{name}.nc"
        ds = sphwave.simulate(case, output=paths[name], threads=threads, progress=False)
        assert ds.attrs["status"] == "complete" and ds.attrs["steps"] > 50
    assert_same_variables(paths["a"], paths["b"])
    assert_same_variables(paths["a"], paths["one"])
    attrs = [sphwave.open_dataset(p).attrs for p in paths.values()]
    assert len({(a["steps"], a["dt_min"], a["dt_max"]) for a in attrs}) == 1
