"""mDBC through the compiled engine (docs/formulation.md, "Boundary particles"): still water in
a closed box (the dam-break case with the column filling the tank, d = 0.3 m, d/dp = 10) stays
still and keeps its volume; runs are bit-identical whatever the thread count and across a
restart from the engine's state; the case geometry gives the analytic normals."""

from __future__ import annotations

import numpy as np
import pytest

import sphwave
from sphwave.cases.dambreak import DamBreak, dambreak_scenario
from sphwave.cases.particles import FIXED, MOVING
from sphwave.cases.tank.geometry import tank_particles

pytestmark = pytest.mark.usefixtures("core")

D, L, DP = 0.3, 0.9, 0.03


def box(core, boundary: str, threads: int = 1):
    case = DamBreak(
        width=L - 1e-9,
        height=D,
        tank_length=L,
        tank_height=0.45,
        dp=DP,
        coef_sound=10.0,
        boundary=boundary,
        threads=threads,
        scheme="paper",  # the artificial viscosity damps the start (low_damping: 0.035-0.04)
    )
    sc = dambreak_scenario(case)
    return core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)


def fluid_state(e):
    k = np.asarray(e.kinds()) == 0
    return np.asarray(e.positions())[k], np.asarray(e.velocities())[k], k


@pytest.mark.parametrize("boundary", ["mdbc", "mdbc_slip"])
def test_still_water_stays_still_and_keeps_its_volume(core, boundary):
    """After 0.5 s, measured (both variants, and DBC alike): max |u| 0.015-0.019 sqrt(g d),
    lowest fluid layer at 0.49-0.50 dp above the bed (the interface), volume within 1.5e-4,
    nothing lost. A wrong sign of the extrapolation or a ghost node behind the wall blows
    up or lets the water sink through the bed in a few hundred steps."""
    e = box(core, boundary)
    vol0 = np.sum(np.asarray(e.masses()) / np.asarray(e.densities()), where=fluid_state(e)[2])
    e.advance(0.5)
    pos, vel, k = fluid_state(e)
    assert e.n_lost == 0
    assert np.hypot(vel[:, 0], vel[:, 1]).max() < 0.03 * np.sqrt(9.81 * D)
    inner = (pos[:, 0] > 0.2) & (pos[:, 0] < L - 0.2)
    lowest = np.sort(pos[inner, 1])[: int((L - 0.4) / DP)].mean() / DP
    assert 0.45 < lowest < 0.55, lowest
    vol = np.sum(np.asarray(e.masses()) / np.asarray(e.densities()), where=k)
    assert abs(vol / vol0 - 1.0) < 1e-3
    # the boundary densities are set from the fluid: the bed's hydrostatic increase with depth
    rho = np.asarray(e.densities())
    z = np.asarray(e.positions())[:, 1]
    bed = (~k) & (z < 0) & (np.asarray(e.positions())[:, 0] > 0.2)
    bed &= np.asarray(e.positions())[:, 0] < L - 0.2
    first, second = rho[bed & (z > -DP)].mean(), rho[bed & (z < -DP) & (z > -2 * DP)].mean()
    assert second - first == pytest.approx(1000 * 9.81 * DP / (10**2 * 9.81 * D), rel=0.3)


def test_mdbc_changes_the_boundary_densities_but_dbc_stays_the_default(core):
    a, b, c = box(core, "dbc"), box(core, "mdbc"), box(core, "mdbc_slip")
    for e in (a, b, c):
        e.step(5)
    assert sphwave.SolverOptions().boundary == "dbc"
    assert not np.array_equal(a.densities(), b.densities())
    # the two mDBC variants share the density rule; only the velocity differs
    assert not np.array_equal(b.velocities(), c.velocities())


@pytest.mark.parametrize("boundary", ["mdbc", "mdbc_slip"])
def test_threads_and_restart_are_bit_identical(core, boundary):
    one, two = box(core, boundary, threads=1), box(core, boundary, threads=2)
    one.step(60)
    saved = one.state()
    one.step(60)
    two.step(120)
    for get in ("positions", "velocities", "densities"):
        np.testing.assert_array_equal(getattr(one, get)(), getattr(two, get)(), err_msg=get)
    again = box(core, boundary, threads=2)
    again.set_state(saved)
    again.step(60)
    for get in ("positions", "velocities", "densities"):
        np.testing.assert_array_equal(getattr(one, get)(), getattr(again, get)(), err_msg=get)


def test_mdbc_needs_the_walls_geometry(core):
    case = DamBreak(dp=0.1, boundary="mdbc")
    sc = dambreak_scenario(case)
    arrays = sc.particles.engine_arrays()
    for key in ("normal_x", "normal_z", "wall_distance"):
        arrays.pop(key)
    with pytest.raises(ValueError, match=r"needs every boundary particle's wall normal"):
        core.Engine(**arrays, **sc.engine_kwargs)
    arrays = sc.particles.engine_arrays()
    arrays["wall_distance"] = np.zeros_like(arrays["wall_distance"])
    with pytest.raises(ValueError, match=r"wall_distance"):
        core.Engine(**arrays, **sc.engine_kwargs)


def test_the_tank_gives_analytic_normals_and_distances():
    """Bed n = +z at d = (k - 1/2) dp; paddle n = +x; beach the slope's normal; corners the
    diagonal to the corner point."""
    case = sphwave.Case(flat_length=1.0, dp=0.03, gauges=[0.5])
    p = tank_particles(case)
    nx, nz, d = p.normal_x, p.normal_z, p.wall_distance
    layers = case.boundary_layers()
    bed = (p.kind == FIXED) & (p.z < 0) & (p.x > 0.1) & (p.x < 0.9)
    assert np.allclose(nx[bed], 0.0) and np.allclose(nz[bed], 1.0)
    np.testing.assert_allclose(d[bed], -p.z[bed])
    assert set(np.round(d[bed] / case.dp, 6)) == {k - 0.5 for k in range(1, layers + 1)}
    paddle = p.kind == MOVING
    assert np.allclose(nx[paddle], 1.0) and np.allclose(d[paddle], -p.x[paddle])
    beta = np.radians(float(case.slope))
    top = p.z > 0.1
    beach = (p.kind == FIXED) & top & (p.x > case.flat_length)
    assert np.allclose(nx[beach], -np.sin(beta)) and np.allclose(nz[beach], np.cos(beta))
    assert np.allclose(np.hypot(nx, nz)[p.kind != 0], 1.0)
    assert np.all(d[p.kind != 0] > 0) and np.all(d[p.kind == 0] == 0)
