"""The fluid's density band has one home, the solver settings (``rho_min``, ``rho_max``, the
core's SolverParams): a band narrowed there is the one the run removes with under
``density_out="remove"`` and stops with under ``"stop"``; the health check takes no band of
its own."""

from __future__ import annotations

import logging

import numpy as np
import pytest
from test_blowup import TINY, sabotage

import sphwave
from sphwave import _core as core

NARROW = dict(rho_min=0.9, rho_max=1.1)
"""A band inside the default [0.8, 1.3], clear of the tiny tank's densities (its bed's
hydrostatic density is about 1.01 rho0)."""

RHO = 1200.0
"""The density (kg/m^3) the sabotage gives one fluid particle: inside the default band,
outside the narrow one."""


def _one_particle_at(rho: float):
    """A sabotage that gives one fluid particle the density ``rho`` (kg/m^3), once."""
    done = []

    def hurt(state, fluid, domain):
        if not done:
            state["rho"][fluid[len(fluid) // 2]] = rho
            done.append(True)

    return hurt


def test_a_narrowed_band_stops_the_run_under_stop(monkeypatch):
    sabotage(monkeypatch, _one_particle_at(RHO))
    with pytest.raises(core.SimulationError) as info:
        sphwave.simulate(density_out="stop", **NARROW, **TINY)
    text = str(info.value)
    assert "fluid density 1200.0 kg/m^3 outside the band [900, 1100] kg/m^3" in text, text
    assert "t = 0.08" in text and "step" in text and "(x, z)" in text


def test_a_narrowed_band_removes_under_remove(monkeypatch, caplog):
    sabotage(monkeypatch, _one_particle_at(RHO))
    caplog.set_level(logging.WARNING)
    ds = sphwave.simulate(**NARROW, **TINY)
    assert ds.attrs["status"] == "complete" and ds.attrs["n_lost"] == 1
    np.testing.assert_array_equal(ds["n_lost"].values, [0, 0, 0, 0, 0, 1, 1])
    said = [r.getMessage() for r in caplog.records if "removed" in r.getMessage()]
    assert len(said) == 1 and "left the band [900, 1100] kg/m^3" in said[0], said
    # recorded, with their units, because they are set
    assert (ds.attrs["rho_min"], ds.attrs["rho_max"]) == (0.9, 1.1)
    assert ds.attrs["parameter_units"].endswith("; rho_min: 1; rho_max: 1")


@pytest.mark.parametrize("density_out", ["remove", "stop"])
def test_the_default_band_keeps_that_density(monkeypatch, density_out):
    """The control: the same density inside the default band neither stops nor removes."""
    sabotage(monkeypatch, _one_particle_at(RHO))
    ds = sphwave.simulate(density_out=density_out, **TINY)
    assert ds.attrs["status"] == "complete" and ds.attrs["n_lost"] == 0
    assert "rho_min" not in ds.attrs and "rho_max" not in ds.attrs["parameter_units"]


def test_the_health_check_takes_no_band():
    """The band is the engine's: check_health() accepts only max_lost_fraction."""
    e = core.Engine(
        np.array([0.0]),
        np.array([0.0]),
        np.zeros(1),
        np.zeros(1),
        np.array([0.4]),
        np.array([1000.0]),
        np.array([0], dtype=np.uint8),
        dp=0.02,
        h=0.026,
        c0=20.0,
        domain=(-1.0, 1.0, -1.0, 1.0),
        threads=1,
        density_out="stop",
        rho_min=0.99,
        rho_max=1.01,
    )
    e.check_health(max_lost_fraction=0.5)
    for name in ("rho_min", "rho_max"):
        with pytest.raises(TypeError, match=name):
            e.check_health(**{name: 1.0})
    state = e.state()
    state["rho"][0] = 1020.0  # outside [990, 1010]
    e.set_state(state)
    with pytest.raises(core.SimulationError, match=r"outside the band \[990, 1010\] kg/m\^3"):
        e.check_health()


@pytest.mark.parametrize(
    ("given", "message"),
    [
        (dict(rho_min=0.0), r"rho_min must be in \(0, 1\), got 0.0"),
        (dict(rho_max=-1.0), r"rho_max must be in \(1, inf\), got -1.0"),
        (dict(rho_max=0.7), r"rho_max must be in \(1, inf\), got 0.7"),
        # a band without rho0 (still water's surface density): every particle out at once
        (dict(rho_min=1.2, rho_max=1.3), r"rho_min must be in \(0, 1\), got 1.2"),
        (dict(rho_min=0.5, rho_max=1.0), r"rho_max must be in \(1, inf\), got 1.0"),
    ],
)
def test_a_bad_band_is_refused_before_the_run_naming_it(given, message):
    with pytest.raises(ValueError, match=message):
        sphwave.Case(**given)
