"""The scheme options of issue 13 (docs/formulation.md, "Artificial viscosity" and "Particle
shifting") with the compiled engine, on a small still tank built by the tank's own path
(Case -> tank_scenario -> Engine, paddle held still): they reach the core, a still tank stays
still with shifting on, and the run stays bit-identical for 1 and 2 threads and across a
state round trip (what a restart does), with mass conserved exactly."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave import _core
from sphwave.cases.tank.probe import tank_scenario

pytestmark = pytest.mark.usefixtures("core")

DEPTH, DP = 0.3, 0.03
SCHEME = dict(viscosity="laminar", delta=0.1, shepard_every=0, shifting=2.0)
"""Laminar viscosity, density diffusion and shifting together, as a user would set them."""


def still_tank(threads: int = 1, stir: bool = False, **options) -> _core.Engine:
    """An engine of the 1 m flat tank at d/dp = 10, paddle held still; with ``stir`` the
    fluid starts with a random velocity field (0.05 m/s), so that both the viscosity and the
    shifting (D = A h |v| dt) have something to act on."""
    case = sphwave.Case(
        flat_length=1.0, dp=DP, duration=1.0, gauges=[0.5], threads=threads, **options
    )
    sc = tank_scenario(case)
    sc.engine_kwargs["motions"] = [{"law": "still"}]
    arrays = sc.particles.engine_arrays()
    if stir:
        fluid = arrays["kind"] == 0
        rng = np.random.default_rng(7)
        for key in ("vx", "vz"):
            arrays[key] = np.where(fluid, rng.normal(0.0, 0.05, fluid.size), 0.0)
    return _core.Engine(**arrays, **sc.engine_kwargs)


def test_the_options_reach_the_core_and_unused_ones_change_nothing():
    runs = {}
    for name, extra in {
        "plain": {},
        "unused": {"nu": 0.5, "shifting_surface_threshold": 0.3},
        "laminar": {"viscosity": "laminar"},
        "shifting": {"shifting": 2.0},
    }.items():
        e = still_tank(stir=True, **extra)
        e.step(20)
        runs[name] = (e.positions(), e.velocities())
    assert np.array_equal(runs["plain"][0], runs["unused"][0])
    assert np.array_equal(runs["plain"][1], runs["unused"][1])
    assert not np.array_equal(runs["plain"][1], runs["laminar"][1])
    assert not np.array_equal(runs["plain"][0], runs["shifting"][0])
    # laminar water viscosity is far weaker than alpha = 0.01: a stirred field decays less
    speed = {k: np.linalg.norm(v[1], axis=1).max() for k, v in runs.items()}
    assert speed["laminar"] > speed["plain"]


def test_a_still_tank_with_shifting_stays_still():
    """1 s of still water with laminar viscosity, delta 0.1 and shifting A = 2: every fluid
    speed below 0.01 sqrt(g d) and the free surface (the highest fluid particle of each
    column away from the walls) flat within 0.1 dp; no particle lost, the masses untouched."""
    e = still_tank(threads=2, **SCHEME)
    mass0 = e.masses().copy()
    e.advance(1.0)
    fluid = e.kinds() == 0
    pos, vel = e.positions()[fluid], e.velocities()[fluid]
    assert np.abs(vel).max() < 0.01 * math.sqrt(9.81 * DEPTH)
    columns = np.round(pos[:, 0] / DP).astype(int)
    inner = [c for c in np.unique(columns) if 3 * DP < c * DP < 1.0 - 3 * DP]
    tops = np.array([pos[columns == c, 1].max() for c in inner])
    assert tops.size > 10
    assert tops.max() - tops.min() < 0.1 * DP, (tops.max() - tops.min()) / DP
    assert e.n_lost == 0
    np.testing.assert_array_equal(e.masses(), mass0)


def test_shifting_runs_are_thread_count_independent_and_restart_bit_identical():
    runs = []
    for threads in (1, 2):
        e = still_tank(threads=threads, stir=True, **SCHEME)
        e.step(30)
        runs.append(e)
    a, b = runs
    np.testing.assert_array_equal(a.positions(), b.positions())
    np.testing.assert_array_equal(a.velocities(), b.velocities())
    np.testing.assert_array_equal(a.densities(), b.densities())
    # a restart: a fresh engine given the state at step 30 continues as the straight run
    fresh = still_tank(threads=2, **SCHEME)
    fresh.set_state(a.state())
    a.step(30)
    fresh.step(30)
    np.testing.assert_array_equal(a.positions(), fresh.positions())
    np.testing.assert_array_equal(a.velocities(), fresh.velocities())
    np.testing.assert_array_equal(a.densities(), fresh.densities())
    assert a.time == fresh.time
