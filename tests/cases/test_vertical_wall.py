"""A flat tank ending in a vertical wall (slope = 90) holds its water under mDBC.

The wall and the bed are built as the back wall is (the bed's layers run on under the wall),
so the corner has no hole. Before, the layers met as on a sloping beach: where flat_length is
off the dp lattice (here 2.425 m at dp = 0.02 m, as benches/awas.py's flume of 2 L) the corner
held gaps 1.3-1.5 dp wide, and under ``boundary = "mdbc_slip"`` the fluid drained through them
from the start, in still water: the corner's fluid particle was 0.8 dp below the bed behind the
wall by t = 0.24 s, and 5 % of the fluid was gone by 6.6 s (the run stopped)."""

from __future__ import annotations

import pytest

import sphwave
from sphwave.cases.particles import FLUID

DP, DEPTH, LENGTH = 0.02, 0.2, 2.425


@pytest.mark.parametrize("boundary", ["mdbc_slip", "dbc"])
def test_the_corner_of_a_vertical_end_wall_holds_the_water(boundary, tmp_path):
    case = sphwave.Case(
        depth=DEPTH,
        dp=DP,
        flat_length=LENGTH,
        slope=90.0,
        duration=1.0,
        output_interval=0.1,
        snapshot_interval=0.2,
        gauges=[1.0],
        wave=sphwave.waves.Regular(height=0.04, period=1.0),
        boundary=boundary,
        threads=1,
    )
    out = tmp_path / "wall.nc"
    sphwave.simulate(case, output=out, progress=False)
    snaps = sphwave.read_snapshots(out)
    fluid = snaps.kind.values == FLUID
    x, z = snaps.x.values[:, fluid], snaps.z.values[:, fluid]
    # no fluid particle's centre more than dp/4 beyond the wall's or the bed's interface
    assert float(z.min()) > -0.25 * DP
    assert float(x.max()) < LENGTH + 0.25 * DP
    assert not snaps.lost.values[:, fluid].any()
