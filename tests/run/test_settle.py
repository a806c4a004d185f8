"""The settling phase before t = 0 (docs/formulation.md, "Initial state"; sphwave.run.settle):
still water settled first stays far stiller than water started on the lattice; the option is
checked, recorded and refused where it makes no sense."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave import _core
from sphwave.cases.dambreak import dambreak_scenario
from sphwave.run.settle import settled_state

D, L, DP = 0.3, 0.9, 0.03
PAPER = dict(kernel="cubic", coef_h=1.3, viscosity="artificial", alpha=0.01, shepard_every=30)


def _box(duration: float = 0.05, **options) -> sphwave.DamBreak:
    """A closed box 0.9 m long filled to d = 0.3 m at d/dp = 10 (the dam break's column
    filling its tank): still water."""
    return sphwave.DamBreak(
        width=L - 1e-9,
        height=D,
        tank_length=L,
        tank_height=1.5 * D,
        dp=DP,
        coef_sound=10.0,
        threads=1,
        duration=duration,
        **options,
    )


def _largest_speed(engine, duration: float) -> float:
    """The largest fluid speed over sqrt(g d), sampled every 0.25 s for ``duration`` s."""
    fluid = np.asarray(engine.kinds()) == 0
    worst, t = 0.0, engine.time
    for _ in range(int(round(duration / 0.25))):
        t += 0.25
        engine.advance(t)
        v = np.asarray(engine.velocities())[fluid]
        worst = max(worst, float(np.hypot(v[:, 0], v[:, 1]).max()))
    return worst / math.sqrt(9.81 * D)


def test_settled_still_water_stays_still():
    """The paper's scheme (given explicitly): started on the lattice, the box reaches max |u|
    0.022 sqrt(g d) within 1 s (measured; the lattice rearranging); settled for 5 s first
    (4 s free, 1 s at alpha = 1), 0.0044 over the first 2 s after t = 0 (asserted: < 0.01, the
    stillness target of issue 13), the residual at the settling's end 0.0008 sqrt(g d), and
    the clock restarts at 0."""
    sc = dambreak_scenario(_box(**PAPER))
    arrays = sc.particles.engine_arrays()
    plain = _core.Engine(**arrays, **sc.engine_kwargs)
    assert _largest_speed(plain, 1.0) > 0.015
    settled = _core.Engine(**arrays, **sc.engine_kwargs)
    state, residual = settled_state(_core, arrays, sc.engine_kwargs, 5.0)
    settled.set_state(state)
    assert settled.time == 0.0 and settled.steps == 0
    assert residual < 0.003 * math.sqrt(9.81 * D)
    assert np.all(np.asarray(settled.velocities()) == 0.0)
    assert _largest_speed(settled, 1.0) < 0.01


def test_settle_is_recorded_and_checked():
    """simulate() records settle and settle_residual (m/s); without settle neither attribute is
    written (files and case hashes of earlier runs unchanged); bad values and a dam-break
    column with a free side are refused, naming settle."""
    ds = sphwave.simulate(_box(settle=0.05), progress=False)
    assert ds.attrs["settle"] == 0.05 and 0.0 <= ds.attrs["settle_residual"] < 0.5
    assert float(ds["time"].values[0]) == 0.0
    plain = sphwave.simulate(_box(duration=0.01), progress=False)
    assert "settle" not in plain.attrs and "settle_residual" not in plain.attrs
    for bad in (0.0, -1.0, 1e3, float("nan")):
        with pytest.raises(ValueError, match="settle"):
            _box(settle=bad)
    with pytest.raises(ValueError, match="settle is for still water only"):
        sphwave.DamBreak(width=1.0, height=2.0, settle=1.0)
    assert sphwave.Case(settle=2.0).settle == 2.0
    with pytest.raises(ValueError, match="settle"):
        sphwave.Case(settle=0.0)
