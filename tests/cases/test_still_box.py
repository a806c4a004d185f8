"""Still water in a closed box under the default scheme (issue 13's stillness target,
max |u| < 0.01 sqrt(g d); docs/formulation.md, "Initial state", "Boundary particles"): the
dam break's column filling its tank, both end walls at hydrostatic density at t = 0."""

from __future__ import annotations

import numpy as np
import pytest
from stillbox import D, L, largest_speed, still_box

import sphwave
from sphwave import _core
from sphwave.cases.dambreak import dambreak_scenario
from sphwave.run.settle import settled_state


def box(dp: float, **options) -> sphwave.DamBreak:
    """The still box (tests/stillbox.py) under the default scheme with the leapfrog at CFL
    0.3, on 2 threads."""
    return still_box(dp, integrator="leapfrog", cfl=0.3, threads=2, **options)


def test_both_end_walls_start_at_hydrostatic_density():
    """A column filling the tank wets both end walls: every boundary particle below the
    surface starts at the hydrostatic density (the far wall was once set dry, at rho0)."""
    case = box(0.03)
    assert case.fills_tank and not case.replace(width=0.5).fills_tank
    p = dambreak_scenario(case).particles
    wall = (p.kind != 0) & (p.z > 0) & (p.z < D)
    expected = 1000.0 * (1 + 7 * 9.81 * (D - p.z[wall]) / case.sound_speed**2) ** (1 / 7)
    np.testing.assert_allclose(p.rho[wall], expected, rtol=1e-12)
    assert np.any(p.x[wall] > L) and np.any(p.x[wall] < 0)


MISSED_BY_THE_DEFAULT = pytest.mark.xfail(
    strict=True,
    reason="issue 13's stillness target (max |u| < 0.01 sqrt(g d)) is missed with the default "
    "h = 2.5 dp: the wider kernel doubles the motion at the walls (values in the docstring)",
)
"""The default kernel support (h = 2.5 dp) misses the target where h = 2 dp met it: a strict
xfail, so that a fix is noticed."""


@pytest.mark.parametrize(
    "coef_h", [2.0, pytest.param(None, marks=MISSED_BY_THE_DEFAULT, id="default")]
)
def test_still_box_stays_still_for_two_seconds_at_d_over_dp_20(coef_h):
    """d/dp = 20, sampled every 0.25 s: max |u| 0.0077 sqrt(g d) over the first 2 s at h = 2 dp
    (measured; asserted < 0.01, issue 13's target), at the top corners; 0.0216 with the default
    h = 2.5 dp (2026-12-17: a strict xfail). With the far wall started dry (the former set-up)
    it was 0.022 at h = 2 dp (measured: the test fails). Neither keeps the target for 10 s: the
    motion at the walls grows (h = 2 dp: 0.0158 at 3.25 s, 0.0247 at 10 s; h = 2.5 dp settled
    5 s: 0.0622 over 10 s against 0.0269 at h = 2 dp; benches/validation/still_box.py)."""
    options = {} if coef_h is None else {"coef_h": coef_h}
    sc = dambreak_scenario(box(D / 20, **options))
    e = _core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
    assert largest_speed(e, 2.0) < 0.01


def settled_engine(case: sphwave.DamBreak, settle: float) -> _core.Engine:
    """The engine of ``case`` started from its state settled for ``settle`` s."""
    sc = dambreak_scenario(case)
    arrays = sc.particles.engine_arrays()
    e = _core.Engine(**arrays, **sc.engine_kwargs)
    e.set_state(settled_state(_core, arrays, sc.engine_kwargs, settle)[0])
    return e


def settled_for_ten_seconds(case: sphwave.DamBreak, dp: float) -> tuple[_core.Engine, float, float]:
    """``case`` (the still box at spacing ``dp``) settled 5 s, then run 10 s: the engine, the
    largest fluid speed over sqrt(g d) (sampled every 0.25 s) and the spread of the surface
    0.2 m or more from the walls against its reading on the start's lattice (in dp)."""
    sc = dambreak_scenario(case)
    lattice = _core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
    xs = (np.arange(round(L / dp)) + 0.5) * dp
    eta0 = np.asarray(lattice.free_surface(xs, np.zeros(xs.size), 2 * D))
    e = settled_engine(case, 5.0)
    speed = largest_speed(e, 10.0)
    eta = np.asarray(e.free_surface(xs, np.zeros(xs.size), 2 * D))
    inner = (xs > 0.2) & (xs < L - 0.2)
    flat = float(np.ptp((eta - eta0)[inner]) / dp)
    print(f"max |u| {speed:.4f} sqrt(g d), surface within {flat:.3f} dp")
    return e, speed, flat


@pytest.mark.parametrize(
    "coef_h", [2.0, pytest.param(None, marks=MISSED_BY_THE_DEFAULT, id="default")]
)
def test_settled_box_with_mdbc_slip_walls_stays_still_for_ten_seconds(coef_h):
    """mDBC walls with the wall's own velocity (``boundary="mdbc_slip"``), settled 5 s, at
    d/dp = 10, h = 2 dp: max |u| 0.0076 sqrt(g d) over 10 s sampled every 0.25 s (measured;
    asserted < 0.01, issue 13's target); the surface read by the fluid fraction at 10 s, against
    its reading on the start's lattice, flat within 0.015 dp on the columns 0.2 m or more from
    the walls (asserted < 0.1 dp; the whole surface stands 0.09 dp higher), the columns next to
    the walls 0.13 dp low (0.23 dp over all columns, not asserted: a meniscus at the slip
    wall). With the default h = 2.5 dp: 0.0178 at d/dp = 10 (a strict xfail), 0.0092 at
    d/dp = 20 (at 10 s: still growing; benches/validation/still_box.py, 2026-12-17). With DBC
    walls: 0.0294 (the motion at the walls grows; the test fails with boundary="dbc");
    mdbc_slip unsettled: 0.0376 at 0.25 s."""
    options = {} if coef_h is None else {"coef_h": coef_h}
    e, speed, flat = settled_for_ten_seconds(box(D / 10, boundary="mdbc_slip", **options), D / 10)
    assert speed < 0.01
    assert flat < 0.1
    assert e.n_lost == 0


@pytest.mark.parametrize("boundary", ["mdbc", "mdbc_slip"])
def test_settled_mdbc_box_meets_the_target_at_d_over_dp_15_with_the_default_kernel(boundary):
    """Both mDBC variants, settled 5 s, at d/dp = 15 with the default h = 2.5 dp: max |u|
    0.0089 sqrt(g d) over 10 s sampled every 0.25 s (measured, both; asserted < 0.01, issue
    13's target), the fastest particle at the contact line beside an end wall 1.5 s in; the
    surface 0.2 m or more from the walls flat within 0.009 dp of its start (asserted < 0.1 dp).
    DBC walls: 0.0696 (the test fails with boundary="dbc"); at d/dp = 10 the mDBC box misses
    (0.0177 settled 5 s, 0.0111-0.0127 settled 10 s: the strict xfail above)."""
    e, speed, flat = settled_for_ten_seconds(box(0.02, boundary=boundary), 0.02)
    assert speed < 0.01
    assert flat < 0.1
    assert e.n_lost == 0
