"""Particle sets: lattices, wall layers and the hydrostatic initial state (docs/formulation.md,
"Initial state")."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

from ..physics import libm
from ..physics.constants import GAMMA, GRAVITY, RHO0

FLUID, FIXED, MOVING = 0, 1, 2
"""Particle kinds of the core: fluid, fixed boundary, moving (prescribed-motion) boundary."""

Array = NDArray[np.float64]


@dataclass
class Particles:
    """Initial particles in SI units: positions x, z (m), kind (0 fluid, 1 fixed, 2 moving),
    group (index of the motion of a moving particle, else -1); ``domain`` is the box
    (xmin, xmax, zmin, zmax) in m outside which the core counts particles as lost."""

    x: Array
    z: Array
    kind: NDArray[np.uint8]
    group: NDArray[np.int32]
    domain: tuple[float, float, float, float]
    dp: float
    rho: Array = field(default_factory=lambda: np.empty(0))
    vx: Array = field(default_factory=lambda: np.empty(0))
    vz: Array = field(default_factory=lambda: np.empty(0))
    """Initial velocities (m/s); empty (the default) for a set at rest."""
    normal_x: Array = field(default_factory=lambda: np.empty(0))
    normal_z: Array = field(default_factory=lambda: np.empty(0))
    wall_distance: Array = field(default_factory=lambda: np.empty(0))
    """Unit wall normal into the fluid (-) and distance to the wall's interface (m) of each
    boundary particle, for mDBC (:meth:`set_walls`); zero for fluid, empty when not set."""
    masses: Array = field(default_factory=lambda: np.empty(0))
    """Particle masses (kg per metre of tank width); empty (the default): rho0 dp^2 each."""

    @property
    def n_fluid(self) -> int:
        """Number of fluid particles."""
        return int(np.count_nonzero(self.kind == FLUID))

    @property
    def n_boundary(self) -> int:
        """Number of boundary particles (fixed and moving)."""
        return int(self.kind.size - self.n_fluid)

    @property
    def mass(self) -> Array:
        """Particle masses (kg per metre of tank width): ``masses`` when set, else rho0 dp^2."""
        if self.masses.size:
            return self.masses
        return np.full(self.x.size, RHO0 * self.dp**2)

    def set_hydrostatic(self, surface_z: float, c0: float) -> None:
        """Tait-consistent hydrostatic density under a free surface at ``surface_z`` (m):
        rho = rho0 (1 + rho0 g (z_s - z) / B)^(1/gamma), B = c0^2 rho0 / gamma, for fluid and
        boundary particles alike; rho0 above the surface (boundaries never start below rho0)."""
        head = np.maximum(surface_z - self.z, 0.0)
        self.rho = tait_density(RHO0 * GRAVITY * head, c0)

    def set_walls(self, mask: NDArray[np.bool_], segments: list[Segment]) -> None:
        """Wall normals and distances of the particles in ``mask`` from the interface
        ``segments`` of their walls (see :func:`wall_geometry`)."""
        if self.normal_x.size == 0:
            self.normal_x, self.normal_z = np.zeros(self.x.size), np.zeros(self.x.size)
            self.wall_distance = np.zeros(self.x.size)
        nx, nz, d = wall_geometry(self.x[mask], self.z[mask], segments)
        self.normal_x[mask], self.normal_z[mask], self.wall_distance[mask] = nx, nz, d

    def engine_arrays(self) -> dict[str, NDArray[np.generic]]:
        """The positional arrays, ``group`` and (when set) the walls' normals and distances of
        ``sphwave._core.Engine``."""
        zeros = np.zeros(self.x.size)
        walls = (
            dict(normal_x=self.normal_x, normal_z=self.normal_z, wall_distance=self.wall_distance)
            if self.normal_x.size
            else {}
        )
        return dict(
            **walls,
            x=self.x,
            z=self.z,
            vx=self.vx if self.vx.size else zeros,
            vz=self.vz if self.vz.size else zeros.copy(),
            mass=self.mass,
            rho=self.rho,
            kind=self.kind,
            group=self.group,
        )


Segment = tuple[tuple[float, float], tuple[float, float]]
"""A straight piece ((x0, z0), (x1, z1)) of a wall's interface with the fluid (m)."""


def wall_geometry(x: Array, z: Array, segments: list[Segment]) -> tuple[Array, Array, Array]:
    """Unit normal (n_x, n_z) and distance d (m) of boundary particles at (x, z) to the
    boundary interface, the union of ``segments`` (docs/formulation.md, "Boundary particles"):
    the interface lies dp/2 beyond the first layer, so d = (k - 1/2) dp for layer k of a
    flat wall. The normal points from the particle to its nearest point r_s of the interface,
    into the fluid, and mDBC's ghost node r_b + 2 d n is the mirror image 2 r_s - r_b: behind
    a straight stretch this is the wall's own normal; in a corner's wedge (where bed meets
    wall or beach), where the nearest point is the corner, the normal is the diagonal towards
    it and the ghost node the image through the corner point."""
    best = np.full(x.size, np.inf)
    sx, sz = np.zeros(x.size), np.zeros(x.size)
    for (x0, z0), (x1, z1) in segments:
        ex, ez = x1 - x0, z1 - z0
        t = np.clip(((x - x0) * ex + (z - z0) * ez) / (ex * ex + ez * ez), 0.0, 1.0)
        px, pz = x0 + t * ex, z0 + t * ez
        dist = np.hypot(px - x, pz - z)
        nearer = dist < best
        best = np.where(nearer, dist, best)
        sx, sz = np.where(nearer, px, sx), np.where(nearer, pz, sz)
    if x.size and not np.all(best > 0.0):
        raise ValueError("a boundary particle lies on its wall's interface: no normal is defined")
    return (sx - x) / best, (sz - z) / best, best


def box_interface(length: float, height: float) -> list[Segment]:
    """The interface of a rectangular tank, bed z = 0 and walls x = 0 and x = ``length`` up to
    z = ``height`` (m), as :func:`wall_geometry`'s segments."""
    return [
        ((0.0, 0.0), (length, 0.0)),
        ((0.0, 0.0), (0.0, height)),
        ((length, 0.0), (length, height)),
    ]


def tait_density(pressure: Array, c0: float) -> Array:
    """Density (kg m-3) of the Tait law p = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma
    (docs/formulation.md, "Equation of state"), for a pressure (Pa) >= 0:
    rho = rho0 (1 + p / B)^(1/gamma), the power by the C library (:mod:`..physics.libm`: the
    same bits on every CPU)."""
    b = c0**2 * RHO0 / GAMMA
    return RHO0 * libm.power(1.0 + np.asarray(pressure, dtype=float) / b, 1.0 / GAMMA)


def half_lattice(lo: float, hi: float, dp: float) -> Array:
    """Points (i + 1/2) dp lying in [lo, hi] (m), i integer: cell centres of a dp grid."""
    i0 = int(np.ceil(lo / dp - 0.5 - 1e-9))
    i1 = int(np.floor(hi / dp - 0.5 + 1e-9))
    return (np.arange(i0, i1 + 1, dtype=np.float64) + 0.5) * dp


def combine(
    parts: list[tuple[Array, Array, int, int]], dp: float, domain: tuple[float, float, float, float]
) -> Particles:
    """Join (x, z, kind, group) blocks into one particle set."""
    x = np.concatenate([p[0] for p in parts])
    z = np.concatenate([p[1] for p in parts])
    kind = np.concatenate([np.full(p[0].size, p[2], np.uint8) for p in parts])
    group = np.concatenate([np.full(p[0].size, p[3], np.int32) for p in parts])
    return Particles(x=x, z=z, kind=kind, group=group, domain=domain, dp=dp)


CROWDED = 0.70
"""Boundary particles closer than CROWDED * dp to an earlier one are dropped (fraction of dp)."""


def drop_crowded(x: Array, z: Array, dp: float) -> tuple[Array, Array]:
    """Remove each point closer than ``CROWDED`` dp to a point kept before it (in array order).

    A safeguard for walls built in overlapping pieces. The tank's layers of bed and beach
    keep dp along each layer through their joint at the toe, where a layer's last bed
    particle and its first beach particle come as close as dp cos(beta/2) (0.707 dp at a
    vertical wall): above CROWDED, so that they stay; dropping one of them (as a threshold of
    0.75 dp did on beaches steeper than about 83 degrees) leaves a hole 0.9 dp wide
    (tests/cases/test_beach_toe.py)."""
    if x.size < 2:
        return x, z
    pairs = cKDTree(np.column_stack([x, z])).query_pairs(CROWDED * dp, output_type="ndarray")
    keep = np.ones(x.size, dtype=bool)
    for i, j in sorted((min(a, b), max(a, b)) for a, b in pairs.tolist()):
        if keep[i]:
            keep[j] = False
    return x[keep], z[keep]


def drop_fluid_near_boundary(
    fx: Array, fz: Array, bx: Array, bz: Array, dp: float
) -> tuple[Array, Array]:
    """Remove fluid points closer than dp to any boundary point (tolerance 1e-6 dp)."""
    if fx.size == 0 or bx.size == 0:
        return fx, fz
    dist, _ = cKDTree(np.column_stack([bx, bz])).query(np.column_stack([fx, fz]))
    keep = dist >= dp * (1.0 - 1e-6)
    return fx[keep], fz[keep]
