"""Probes: velocity and pressure at fixed points (cases/probes.py, measure/probes.py): checked
inputs, variables only when asked for, hydrostatic pressure in still water and the velocity
under a solitary wave's crest against theory."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave.cases.solitary.case import WING
from sphwave.measure.probes import DRY_FRACTION, probe_samples
from sphwave.physics.constants import GRAVITY, RHO0
from sphwave.physics.solitary import k_grimshaw

TINY_TANK = dict(flat_length=1.0, dp=0.03, duration=0.1, gauges=[0.5])


@pytest.mark.parametrize(
    ("probes", "match"),
    [
        ([(0.5, math.nan)], r"probes\[0\] must be finite"),
        ([(0.5, 0.1), (math.inf, 0.1)], r"probes\[1\] must be finite"),
        ([(-0.1, 0.1)], r"probes\[0\] = \(-0.1, 0.1\) m is outside the tank: 0 < x <"),
        ([(0.5, -0.01)], r"outside the tank"),
        ([(0.5, 5.0)], r"bed < z <= crest_z"),
        ([(1.2, 0.1)], r"outside the tank"),  # under the 45 degree beach (bed z = 0.2 m)
        ([(0.5,)], r"probes\[0\] must be a pair of numbers"),
        ([("a", 0.1)], r"probes\[0\] must be a pair of numbers"),
        ([(True, 0.1)], r"probes\[0\] must be a pair of numbers"),
        ("0.5, 0.1", r"probes must be a sequence of \(x, z\) points"),
        ([], r"at least one"),
    ],
)
def test_bad_probes_are_refused_before_compute(probes, match):
    with pytest.raises(ValueError, match=match):
        sphwave.Case(**TINY_TANK, probes=probes)


def test_probes_of_every_case_are_checked_against_its_own_tank():
    with pytest.raises(ValueError, match=r"0 < x < tank_length = 4 m"):
        sphwave.DamBreak(probes=[(4.5, 0.1)])
    with pytest.raises(ValueError, match=r"0 < z <= 2 depth \+ H"):
        sphwave.SolitaryWave(probes=[(1.0, 10.0)])
    case = sphwave.DamBreak(probes=[[0.5, 0.25]])
    assert case.probes == ((0.5, 0.25),)
    assert sphwave.SolitaryWave(travel=2.0, probes=[(1, 0.1)]).probes == ((1.0, 0.1),)


def test_probes_from_a_toml_file(tmp_path):
    f = tmp_path / "case.toml"
    f.write_text("flat_length = 1.0\ndp = 0.03\nprobes = [[0.5, 0.15], [0.7, 0.1]]\n")
    assert sphwave.load_case(f).probes == ((0.5, 0.15), (0.7, 0.1))


def test_no_probes_records_nothing_new():
    """Without probes, neither the attributes nor the case hash change: no key ``probes``."""
    from sphwave.options import case_attributes, case_hash

    plain = sphwave.Case(**TINY_TANK)
    probed = sphwave.Case(**TINY_TANK, probes=[(0.5, 0.15)])
    assert "probes" not in case_attributes(plain)
    assert case_attributes(probed)["probes"] == [0.5, 0.15]
    assert case_hash(plain) != case_hash(probed)


def test_dry_points_are_nan():
    class Engine:
        def interpolate(self, points):
            return {
                "fraction": np.array([1.0, DRY_FRACTION, 0.49, 0.0]),
                "vx": np.array([1.0, 2.0, 3.0, np.nan]),
                "vz": np.array([0.1, 0.2, 0.3, np.nan]),
                "pressure": np.array([10.0, 20.0, 30.0, np.nan]),
            }

    u, w, p = probe_samples(Engine(), np.zeros((4, 2)))
    np.testing.assert_array_equal(u, [1.0, 2.0, np.nan, np.nan])
    np.testing.assert_array_equal(w, [0.1, 0.2, np.nan, np.nan])
    np.testing.assert_array_equal(p, [10.0, 20.0, np.nan, np.nan])


def test_probe_variables_in_the_file(core, tmp_path):
    out = tmp_path / "run.nc"
    ds = sphwave.simulate(
        sphwave.Case(**TINY_TANK, probes=[(0.5, 0.15), (0.5, 0.5)]), output=out, progress=False
    )
    disk = sphwave.open_dataset(out)
    for d in (ds, disk):
        assert d["probe_u"].dims == ("time", "probe")
        assert d["probe_p"].attrs["units"] == "Pa" and d["probe_u"].attrs["units"] == "m s-1"
        np.testing.assert_array_equal(d["probe_x"].values, [0.5, 0.5])
        np.testing.assert_array_equal(d["probe_z"].values, [0.15, 0.5])
        assert np.isfinite(d["probe_p"].values[:, 0]).all()  # under water
        assert np.isnan(d["probe_p"].values[:, 1]).all()  # 0.2 m above still water: dry
    np.testing.assert_array_equal(disk["probe_p"].values, ds["probe_p"].values)
    assert "probe_u" not in sphwave.simulate(sphwave.Case(**TINY_TANK), progress=False)


def test_hydrostatic_pressure_in_a_still_tank(core):
    """A water column that fills its tank (a dam break with nothing to break) stays still:
    at mid-depth, d/dp = 15, the pressure averaged over a row of 7 probes and the samples of
    t in [0.4, 0.8] s (after the start-up; the acoustic noise of weakly compressible SPH is
    about 2.5 % from sample to sample) is rho0 g (d - z) within 1 % (measured: -0.27 %), and
    the water stays still."""
    d, z = 0.3, 0.15
    case = sphwave.DamBreak(
        width=0.6 - 1e-9,
        height=d,
        tank_length=0.6,
        tank_height=0.4,
        dp=d / 15,
        duration=0.8,
        output_interval=0.01,
        probes=[(x, z) for x in np.linspace(0.15, 0.45, 7)],
    )
    ds = sphwave.simulate(case, progress=False)
    late = ds.time.values >= 0.4
    p = ds["probe_p"].values[late]
    expected = RHO0 * GRAVITY * (d - z)
    assert abs(p.mean() / expected - 1.0) < 0.01, p.mean() / expected
    assert np.abs(ds["probe_u"].values[late]).max() < 0.01 * math.sqrt(GRAVITY * d)


def test_velocity_under_a_solitary_crest(core):
    """Under the crest of a solitary wave of H/d = 0.2 at d/dp = 15, 2 d from its start (the
    shortest tank SolitaryWave builds: x0 = WING / alpha, 2 d of travel), the horizontal
    velocity at mid-depth is that of long-wave theory, u = c eta / (d + eta) with
    c = sqrt(g (d + H)) and eta the crest measured at a gauge on the same vertical, within 10 %
    (measured: 7 % low, 0.928)."""
    d = 0.3
    alpha = float(k_grimshaw(0.2 * d, d))
    base = sphwave.SolitaryWave(H_over_d=0.2, depth=d, dp=d / 15, travel=2.0, x0=WING / alpha)
    x = base.x0 + 2 * d
    case = base.replace(
        x0=base.x0, gauges=[x], probes=[(x, 0.5 * d)], duration=0.45, output_interval=0.01
    )
    ds = sphwave.simulate(case, progress=False)
    eta = ds["eta"].values[:, 0]
    i = int(np.nanargmax(eta))
    assert 0 < i < eta.size - 1  # the crest passed the probe during the run
    crest = eta[i]
    theory = math.sqrt(GRAVITY * (d + base.wave_height)) * crest / (d + crest)
    u = ds["probe_u"].values[i, 0]
    assert abs(u / theory - 1.0) < 0.10, (u, theory)
