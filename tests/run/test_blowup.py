"""Blow-up detection with the compiled engine, sabotaged mid-run: the run stops with
SimulationError naming the check, the time, the step and the place; the NetCDF file and the
last checkpoint stay valid. Lost particles are counted, not fatal, up to a fraction."""

from __future__ import annotations

import logging
import re
from types import SimpleNamespace

import numpy as np
import pytest

import sphwave
import sphwave.run.simulate
from sphwave import _core as core  # a missing core fails the run, never skips
from sphwave.io.checkpoint import read_checkpoint

TINY = dict(
    flat_length=1.0, dp=0.03, duration=0.12, output_interval=0.02, gauges=[0.5], progress=False
)
AFTER = 0.06
"""The sabotage strikes in the advance past this time (s): after the samples 0 ... 0.06."""


def sabotage(monkeypatch, hurt):
    """Make simulate's engine call ``hurt(state, fluid, domain)`` on its state (``fluid``: the
    indices of fluid particles) in the advance past AFTER."""

    class Engine:
        def __init__(self, *args, **kwargs):
            self._e = core.Engine(*args, **kwargs)
            self._domain = kwargs["domain"]

        def __getattr__(self, name):
            return getattr(self._e, name)

        def advance(self, t_end):
            n = self._e.advance(t_end)
            if t_end > AFTER + 1e-9:
                state = self._e.state()
                fluid = np.flatnonzero(state["kind"] == 0)
                hurt(state, fluid, self._domain)
                self._e.set_state(state)
            return n

    mod = SimpleNamespace(
        Engine=Engine,
        SimulationError=core.SimulationError,
        __version__=core.__version__,
        __build__=core.__build__,
    )
    monkeypatch.setattr(sphwave.run.simulate, "_core_module", lambda: mod)


def test_density_blowup_stops_the_run_and_keeps_file_and_checkpoint(monkeypatch, tmp_path):
    """Under density_out "stop" (the default "remove" takes the particle out instead)."""

    def hurt(state, fluid, domain):
        state["rho"][fluid[len(fluid) // 2]] = 1500.0

    sabotage(monkeypatch, hurt)
    out = tmp_path / "run.nc"
    with pytest.raises(core.SimulationError) as info:
        sphwave.simulate(output=out, checkpoint_interval=0.04, density_out="stop", **TINY)
    text = str(info.value)
    assert "density" in text and "t = 0.08" in text and "step" in text and "(x, z)" in text
    back = sphwave.open_dataset(out)
    assert back.attrs["status"].startswith("failed: ") and "density" in back.attrs["status"]
    np.testing.assert_allclose(back["time"].values, [0.0, 0.02, 0.04, 0.06])
    assert info.value.dataset.sizes["time"] == 4  # type: ignore[attr-defined]
    ckpt = read_checkpoint(tmp_path / "run.ckpt")  # the last good one, before the blow-up
    assert ckpt.time == pytest.approx(0.04) and ckpt.times.size == 3
    # and it restarts: the healthy engine reproduces the samples the failed run took
    monkeypatch.undo()
    ds = sphwave.simulate(output=out, restart=tmp_path / "run.ckpt", density_out="stop", **TINY)
    assert ds.attrs["status"] == "complete" and ds.sizes["time"] == 7
    assert ds.attrs["density_out"] == "stop"  # recorded when set, with its unit
    assert ds.attrs["parameter_units"].endswith("; density_out: name")
    np.testing.assert_array_equal(ds["eta"].values[:4], back["eta"].values)


def test_a_density_outside_the_band_is_removed_logged_and_counted(monkeypatch, caplog):
    """Under the default density_out "remove" the particle given a density outside the band
    after the sample at 0.08 s is removed in the next step: the run completes, the removal
    is logged (time, particle, position, density) and counted in n_lost from the sample at
    0.10 s on; the file does not record the setting, left at its default."""

    victims = []

    def hurt(state, fluid, domain):
        if not state["lost"].any():
            k = fluid[len(fluid) // 2]
            state["rho"][k] = 600.0
            victims.append(int(state["id"][k]))

    sabotage(monkeypatch, hurt)
    caplog.set_level(logging.WARNING)
    ds = sphwave.simulate(**TINY)
    assert ds.attrs["status"] == "complete" and ds.attrs["n_lost"] == 1
    np.testing.assert_array_equal(ds["n_lost"].values, [0, 0, 0, 0, 0, 1, 1])
    assert "density_out" not in ds.attrs and "density_out" not in ds.attrs["parameter_units"]
    said = [r.getMessage() for r in caplog.records if "removed" in r.getMessage()]
    assert len(said) == 1, said
    m = re.search(
        r"t = (0\.\d+) s: fluid particle #(\d+) at \(x, z\) = \([-\d.]+, [-\d.]+\) m removed: "
        r"its density ([\d.]+) kg/m\^3 left the band \[800, 1300\] kg/m\^3",
        said[0],
    )
    assert m, said
    assert 0.08 < float(m[1]) <= 0.10 and int(m[2]) == victims[0] and float(m[3]) < 800.0
    assert "1 lost in all" in said[0]


def test_non_finite_velocity_is_caught(monkeypatch, tmp_path):
    def hurt(state, fluid, domain):
        state["vz"][fluid[3]] = np.nan

    sabotage(monkeypatch, hurt)
    with pytest.raises(core.SimulationError, match=r"(?i)non-finite|nan") as info:
        sphwave.simulate(output=tmp_path / "nan.nc", **TINY)
    assert "t = 0.08" in str(info.value)
    assert sphwave.open_dataset(tmp_path / "nan.nc").sizes["time"] == 4


def test_collapsing_time_step_is_caught(monkeypatch):
    """A particle at 1e5 m/s makes the CFL step h / 1e5 m/s, below the floor. The state the
    sabotage restores drops the leapfrog's kept rates (and the step they set), as a real
    velocity jump would be seen by the force pass that follows it: with them kept, the
    default leapfrog takes one more step of the old size and the particle leaves the domain
    (a lost particle, not a collapse)."""

    def hurt(state, fluid, domain):
        state["vx"][fluid[3]] = 1.0e5
        for name in ("ax", "az", "drho"):
            state[name] = np.empty(0)
        state["dt_next"] = 0.0

    sabotage(monkeypatch, hurt)
    with pytest.raises(core.SimulationError, match="time step .* below the floor"):
        sphwave.simulate(**TINY)


def test_a_lost_particle_is_counted_and_the_run_goes_on(monkeypatch):
    def hurt(state, fluid, domain):
        if not state["lost"].any():  # about to leave through the domain's top, fast
            state["z"][fluid[0]] = domain[3] - 1e-4
            state["vz"][fluid[0]] = 5.0

    sabotage(monkeypatch, hurt)
    ds = sphwave.simulate(**TINY)
    assert ds.attrs["status"] == "complete" and ds.attrs["n_lost"] == 1
    np.testing.assert_array_equal(ds["n_lost"].values, [0, 0, 0, 0, 0, 1, 1])
    assert ds["n_lost"].attrs["long_name"] == (
        "number of particles lost: left the domain or removed for their density"
    )


def test_too_many_lost_particles_stop_the_run(monkeypatch):
    def hurt(state, fluid, domain):
        leave = fluid[: len(fluid) // 10]  # 10 % > 5 %
        state["z"][leave] = domain[3] - 1e-4
        state["vz"][leave] = 5.0

    sabotage(monkeypatch, hurt)
    said = r"left the domain or were removed for their density, more than the allowed 5"
    with pytest.raises(core.SimulationError, match=said):
        sphwave.simulate(**TINY)
