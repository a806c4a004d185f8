"""Particles of the wave tank: fluid lattice, bed, beach, back wall and Goring paddle.

Layout (x = 0 at the paddle's rest face, z = 0 on the flat bed; all in m):
- fluid on the dp lattice of cell centres ((i + 1/2) dp, (j + 1/2) dp) filling the wet tank
  (0 < x, 0 < z < depth, above the beach), so the particles' cells tile the wet area;
- every wall is ``layers`` rows of boundary particles at (k - 1/2) dp behind its surface, so a
  fluid particle and the nearest boundary particle start dp apart (docs/formulation.md,
  "Boundary particles");
- the paddle (kind 2, motion group 0) is a column of layers just behind x = 0, from z = dp/2 to
  the crest; the back wall stands behind it, the bed runs from under the back wall to the toe
  of the beach at x = flat_length, and the beach rises at ``slope`` to :attr:`Case.crest_z`;
  a vertical end wall (``slope`` 90) stands on the bed's layers, as the back wall does.
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np

from ...options import check_range
from ..particles import (
    FIXED,
    FLUID,
    MOVING,
    Array,
    Particles,
    combine,
    drop_crowded,
    drop_fluid_near_boundary,
)
from ..particles import half_lattice as lattice


class Case(Protocol):
    """What the geometry reads of a tank case (:class:`sphwave.Case`; a protocol, so that the
    geometry, a layer below the case, imports nothing of it)."""

    @property
    def depth(self) -> float: ...
    @property
    def dp(self) -> float: ...
    @property
    def flat_length(self) -> float: ...
    @property
    def slope(self) -> float | str: ...
    @property
    def c0(self) -> float: ...
    @property
    def h(self) -> float: ...
    @property
    def crest_z(self) -> float: ...
    @property
    def shoreline_x(self) -> float: ...
    @property
    def tan_beta(self) -> float: ...
    @property
    def paddle_backstroke(self) -> float: ...
    @property
    def paddle_drift_room(self) -> float: ...
    def boundary_layers(self) -> int: ...


def parse_slope(slope: float | str) -> float:
    """Beach angle in degrees from a number of degrees or a ratio string "rise:run" ("1:10");
    90 is a vertical end wall."""
    if isinstance(slope, str):
        parts = slope.replace("/", ":").split(":")
        try:
            rise, run = (float(p) for p in parts)
        except ValueError:
            raise ValueError(
                f"slope must be an angle in degrees in (0, 90] (90: a vertical end wall) or a "
                f"ratio 'rise:run' such as '1:10', got {slope!r}"
            ) from None
        if not (rise > 0 and run > 0 and math.isfinite(rise / run)):
            raise ValueError(f"slope ratio {slope!r} must have rise > 0 and run > 0")
        return math.degrees(math.atan2(rise, run))
    return check_range("slope", slope, 0.0, 90.0)


PADDLE_GROUP = 0
"""Motion group of the paddle particles (index into the core's ``motions``)."""


def back_wall_x(case: Case) -> float:
    """x of the back wall's inner surface (m): one dp behind the paddle's back layer, and as far
    again as the paddle can move back: its law's backstroke (a wave train's; whole dp, 0 for
    the solitary wave) and, with active absorption, the correction's stroke limit (whole dp)."""
    back = math.ceil(case.paddle_backstroke / case.dp - 1e-9) * case.dp
    room = case.paddle_drift_room
    if room > 0.0:
        back += math.ceil(room / case.dp - 1e-9) * case.dp
    return -(case.boundary_layers() + 1) * case.dp - back


def beach_top_x(case: Case) -> float:
    """x where the beach surface reaches the crest (m)."""
    return case.flat_length + case.crest_z / case.tan_beta


def domain(case: Case) -> tuple[float, float, float, float]:
    """Box (xmin, xmax, zmin, zmax) in m for the core: the tank with generous margins (spray
    that leaves it is only counted lost)."""
    wall = case.boundary_layers() * case.dp
    margin = max(10.0 * case.h, 0.5 * case.depth)
    return (
        back_wall_x(case) - wall - margin,
        beach_top_x(case) + wall + margin,
        -wall - margin,
        case.crest_z + max(case.crest_z, margin),
    )


def bed_z(case: Case, x: Array | float) -> Array:
    """Elevation of the bed or beach surface at x (m)."""
    x = np.asarray(x, dtype=float)
    return np.where(x > case.flat_length, (x - case.flat_length) * case.tan_beta, 0.0)


def _bed_and_beach(case: Case) -> tuple[list[Array], list[Array]]:
    """(x, z) blocks of the bed, from under the back wall, and of the beach (m)."""
    dp, layers, top = case.dp, case.boundary_layers(), case.crest_z
    xw, xf = back_wall_x(case), case.flat_length
    bx, bz = [], []
    if case.slope == 90.0:
        # a vertical end wall is built as the back wall is: the bed's layers run on under it
        # to its outer face, and its columns stand on the bed from z = dp/2 up. The layers'
        # crossing below would leave holes 1.3-1.5 dp wide in this corner, through which the
        # fluid drains under mDBC (tests/cases/test_vertical_wall.py)
        xs = lattice(xw - layers * dp, xf + layers * dp, dp)
        zs = lattice(0.0, top, dp)
        for k in range(1, layers + 1):
            bx += [xs, np.full(zs.size, xf + (k - 0.5) * dp)]
            bz += [np.full(xs.size, -(k - 0.5) * dp), zs]
        return bx, bz
    beta = math.radians(float(case.slope))
    sin_b, cos_b = math.sin(beta), math.cos(beta)
    # bed and beach, layer by layer, joined where the layer lines cross (the mitre) with the
    # spacing dp kept along the layer through the joint: the bed's lattice runs to its last
    # point before the mitre, the beach's first point is dp further along the layer. Started
    # afresh at the mitre, the beach would leave a gap of up to 2 dp in every layer wherever
    # flat_length is off the dp lattice, through which the fluid drains under mDBC
    # (tests/cases/test_beach_toe.py)
    for k in range(1, layers + 1):
        off = (k - 0.5) * dp
        x_corner = xf + off * (1.0 - cos_b) / sin_b
        xs = lattice(xw - layers * dp, x_corner, dp)
        bx.append(xs)
        bz.append(np.full(xs.size, -off))
        s_corner = off * (cos_b - 1.0) / sin_b
        s_first = s_corner + dp - (x_corner - xs[-1])
        s_top = top / sin_b  # every layer ends under the crest point of the surface
        n_along = int(math.floor((s_top - s_first) / dp + 1e-9)) + 1
        s = s_first + np.arange(n_along, dtype=np.float64) * dp
        bx.append(xf + s * cos_b + off * sin_b)
        bz.append(s * sin_b - off * cos_b)
    return bx, bz


def tank_particles(case: Case) -> Particles:
    """All particles of the tank at rest, with hydrostatic density (docs/formulation.md,
    "Initial state")."""
    dp, layers, top = case.dp, case.boundary_layers(), case.crest_z
    xw, xf = back_wall_x(case), case.flat_length
    bx, bz = _bed_and_beach(case)
    zs = lattice(0.0, top, dp)
    for k in range(1, layers + 1):  # back wall
        bx.append(np.full(zs.size, xw - (k - 0.5) * dp))
        bz.append(zs)
    px = np.concatenate([np.full(zs.size, -(k - 0.5) * dp) for k in range(1, layers + 1)])
    pz = np.tile(zs, layers)
    fixed_x, fixed_z = drop_crowded(np.concatenate(bx), np.concatenate(bz), dp)
    fx, fz = _fluid_lattice(case)
    fx, fz = drop_fluid_near_boundary(
        fx, fz, np.concatenate([fixed_x, px]), np.concatenate([fixed_z, pz]), dp
    )
    parts = [
        (fx, fz, FLUID, -1),
        (fixed_x, fixed_z, FIXED, -1),
        (px, pz, MOVING, PADDLE_GROUP),
    ]
    particles = combine(parts, dp, domain(case))
    particles.set_hydrostatic(case.depth, case.c0)
    # walls' interfaces for mDBC: the bed (under the paddle too, whose stroke uncovers it),
    # the beach, the back wall's inner face; the paddle's face x = 0 at rest (n = +x)
    fixed = [((xw, 0.0), (xf, 0.0)), ((xf, 0.0), (beach_top_x(case), top)), ((xw, 0.0), (xw, top))]
    particles.set_walls(particles.kind == FIXED, fixed)
    particles.set_walls(particles.kind == MOVING, [((0.0, 0.0), (0.0, top))])
    return particles


def _fluid_lattice(case: Case) -> tuple[Array, Array]:
    """Cell centres of the wet tank: 0 < x, 0 < z < depth, at least dp/2 above the beach."""
    dp = case.dp
    xs = lattice(0.0, case.shoreline_x, dp)
    zs = lattice(0.0, case.depth, dp)
    grid_x, grid_z = np.meshgrid(xs, zs, indexing="ij")
    gx, gz = grid_x.ravel(), grid_z.ravel()
    cos_b = math.cos(math.radians(float(case.slope)))
    above_beach = (gz - bed_z(case, gx)) * cos_b >= 0.5 * dp * (1.0 - 1e-9)
    keep = (gx <= case.flat_length) | above_beach
    return gx[keep], gz[keep]


def wet_area(case: Case) -> float:
    """Area of the wet tank in the x-z plane (m^2): flat plus the triangle over the beach."""
    return case.depth * case.flat_length + 0.5 * case.depth**2 / case.tan_beta


def estimate_counts(case: Case) -> tuple[int, int]:
    """Estimated numbers of particles and of cells of the core's 2h grid, without building."""
    dp, layers = case.dp, case.boundary_layers()
    walls = (
        (case.flat_length - back_wall_x(case))
        + case.crest_z / math.sin(math.radians(float(case.slope)))
        + 2.0 * case.crest_z
    )
    n = wet_area(case) / dp**2 + layers * walls / dp
    xmin, xmax, zmin, zmax = domain(case)
    cells = (xmax - xmin) * (zmax - zmin) / (2.0 * case.h) ** 2
    return int(n), int(cells)
