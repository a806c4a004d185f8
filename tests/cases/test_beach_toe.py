"""The toe of the beach, where the bed's boundary layers meet the beach's, has no hole.

Each layer used to start afresh at the mitre on the beach's side while the bed's lattice ended
where the global dp lattice happened to: wherever flat_length is off that lattice (2.415 m at
dp = 0.02 m is 120.75 dp) every layer had a gap of up to 2 dp at the toe (largest empty circle
among the first two layers 0.88-1.07 dp, against a lattice's 0.71). Under
``boundary="mdbc_slip"`` still water drained through it: on a 1:10 beach a fluid particle was
3.75 dp below the bed 0.2 s in, 6.4 dp by 1 s. The layers now keep dp along themselves
through the joint (cases/tank/geometry.py, ``_bed_and_beach``).

Waves on the beach under mDBC's no-slip variant (``boundary="mdbc"``) went through it at the
waterline and through the bed at the toe until its mirrored velocity was kept out of the
continuity equation (solver/forces, ``ForceInputs::slip``): the last test here."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

import sphwave
from sphwave.cases.particles import FLUID
from sphwave.cases.tank.geometry import tank_particles

DP, DEPTH = 0.02, 0.2
SLOPES = [5.71, 30.0, 45.0, 60.0, 80.0, 85.0, 89.0, 89.99, 90.0]


def _case(slope: float, length: float, **kw: object) -> sphwave.Case:
    return sphwave.Case(
        depth=DEPTH,
        dp=DP,
        flat_length=length,
        slope=slope,
        wave=sphwave.waves.Regular(height=0.04, period=1.0),
        **{"duration": 1.0, **kw},
    )


def _behind(x: np.ndarray, z: np.ndarray, slope: float, toe: float) -> np.ndarray:
    """Depth (m) behind the interface (bed z = 0, beach through the toe at ``slope``) of
    points in the solid, negative in the fluid's side."""
    b = math.radians(slope)
    below_bed = -z
    behind_beach = (x - toe) * math.sin(b) - z * math.cos(b)
    return np.where(
        x <= toe,
        np.where(behind_beach > 0, np.maximum(below_bed, behind_beach), below_bed),
        np.where(below_bed > 0, np.maximum(below_bed, behind_beach), behind_beach),
    )


def _largest_hole(slope: float, length: float) -> float:
    """Radius (in dp) of the largest circle free of boundary particles centred in the first
    two layers behind the interface, within 6 dp of the toe."""
    p = tank_particles(_case(slope, length))
    wall = p.kind != FLUID
    tree = cKDTree(np.column_stack([p.x[wall], p.z[wall]]))
    gx, gz = np.meshgrid(
        np.linspace(length - 6 * DP, length + 6 * DP, 121), np.linspace(-2 * DP, 6 * DP, 81)
    )
    gx, gz = gx.ravel(), gz.ravel()
    depth = _behind(gx, gz, slope, length)
    band = (depth > 0) & (depth < 2 * DP)
    dist, _ = tree.query(np.column_stack([gx[band], gz[band]]))
    return float(dist.max()) / DP


@pytest.mark.parametrize("slope", SLOPES)
def test_the_toe_has_no_hole_at_any_lattice_phase(slope):
    # flat lengths 2.4 + (0 ... 0.9) dp; a lattice of rows dp apart leaves holes of 0.71 dp
    holes = [_largest_hole(slope, 2.4 + phase * DP) for phase in np.linspace(0.0, 0.9, 10)]
    assert max(holes) < 0.8, [round(h, 3) for h in holes]


@settings(max_examples=30, deadline=None)
@given(slope=st.floats(3.0, 90.0), length=st.floats(1.0, 3.0))
def test_any_toe_has_no_hole(slope, length):
    assert _largest_hole(slope, length) < 0.8


def _fluid_behind(case: sphwave.Case, path) -> tuple[np.ndarray, np.ndarray, object]:
    """Run ``case`` into ``path``; the fluid's positions over the snapshots, the snapshots."""
    sphwave.simulate(case, output=path, progress=False)
    snaps = sphwave.read_snapshots(path)
    fluid = snaps.kind.values == FLUID
    return snaps.x.values[:, fluid], snaps.z.values[:, fluid], snaps


# flat lengths off the dp lattice (120.75 and 121.25 dp) at which the old toe leaked
@pytest.mark.parametrize("slope, length", [(5.71, 2.415), (45.0, 2.425), (85.0, 2.425)])
def test_still_water_at_the_toe_stays_out_of_the_bed_under_mdbc_slip(slope, length, tmp_path):
    case = _case(
        slope,
        length,
        output_interval=0.1,
        snapshot_interval=0.1,
        gauges=[1.0],
        boundary="mdbc_slip",
        threads=1,
    )
    x, z, snaps = _fluid_behind(case, tmp_path / "toe.nc")
    fluid = snaps.kind.values == FLUID
    # the wave (c ~ 1.4 m/s) reaches the toe at about 1.7 s: up to 1 s the toe is still water
    near_toe = np.abs(x - length) < 0.1
    depth = np.where(near_toe, _behind(x, z, slope, length), -np.inf)
    assert float(depth.max()) < 0.0, f"{float(depth.max()) / DP:.2f} dp behind the wall"
    assert not snaps.lost.values[:, fluid].any()


@pytest.mark.parametrize("boundary", ["mdbc", "mdbc_slip"])
def test_waves_on_the_beach_stay_in_front_of_the_walls_under_mdbc(boundary, tmp_path):
    """Six periods of a regular wave running up a 45 degree beach at d/dp 10: no fluid particle
    gets 0.5 dp behind the walls' interface, none is lost, the run ends. Measured: none behind
    it under either variant (the deepest 0.05 and 0.08 dp in front), DBC 0.22 dp behind; before
    the Shepard fallback extrapolated hydrostatically (18 Dec) 0.95 dp under both (at the still
    waterline on the beach, 1.9 s), and before the no-slip variant's mirrored velocity was kept
    out of continuity 31.8 dp behind the beach and the bed, 63 of 1,255 particles lost and the
    run stopped at 5.1 s."""
    case = _case(
        45.0,
        2.42,
        duration=6.0,
        output_interval=0.1,
        snapshot_interval=0.1,
        gauges=[1.0],
        boundary=boundary,
        threads=1,
    )
    x, z, snaps = _fluid_behind(case, tmp_path / "beach.nc")
    assert float(snaps.time.values[-1]) == pytest.approx(6.0)
    depth = _behind(x, z, 45.0, 2.42)
    assert float(np.nanmax(depth)) < 0.5 * DP, f"{float(np.nanmax(depth)) / DP:.2f} dp behind"
    assert not snaps.lost.values[-1, snaps.kind.values == FLUID].any()
