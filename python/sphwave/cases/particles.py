"""Particle sets: lattices, wall layers and the hydrostatic initial state (docs/formulation.md,
"Initial state")."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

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
        """Particle masses rho0 dp^2 (kg per metre of tank width)."""
        return np.full(self.x.size, RHO0 * self.dp**2)

    def set_hydrostatic(self, surface_z: float, c0: float) -> None:
        """Tait-consistent hydrostatic density under a free surface at ``surface_z`` (m):
        rho = rho0 (1 + rho0 g (z_s - z) / B)^(1/gamma), B = c0^2 rho0 / gamma, for fluid and
        boundary particles alike; rho0 above the surface (boundaries never start below rho0)."""
        head = np.maximum(surface_z - self.z, 0.0)
        self.rho = tait_density(RHO0 * GRAVITY * head, c0)

    def engine_arrays(self) -> dict[str, NDArray[np.generic]]:
        """The positional arrays and ``group`` of ``sphwave._core.Engine``."""
        zeros = np.zeros(self.x.size)
        return dict(
            x=self.x,
            z=self.z,
            vx=self.vx if self.vx.size else zeros,
            vz=self.vz if self.vz.size else zeros.copy(),
            mass=self.mass,
            rho=self.rho,
            kind=self.kind,
            group=self.group,
        )


def tait_density(pressure: Array, c0: float) -> Array:
    """Density (kg m-3) of the Tait law p = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma
    (docs/formulation.md, "Equation of state"), for a pressure (Pa) >= 0:
    rho = rho0 (1 + p / B)^(1/gamma)."""
    b = c0**2 * RHO0 / GAMMA
    return RHO0 * (1.0 + pressure / b) ** (1.0 / GAMMA)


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


CROWDED = 0.75
"""Boundary particles closer than CROWDED * dp to an earlier one are dropped (fraction of dp)."""


def drop_crowded(x: Array, z: Array, dp: float) -> tuple[Array, Array]:
    """Remove each point closer than ``CROWDED`` dp to a point kept before it (in array order).

    Where the layers of the bed and of a steep beach (above about 83 degrees) meet, a layer's
    last bed particle and a beach particle of the same or the next layer can fall 0.71-0.75 dp
    apart (dp sin((180 - beta)/2) at the corner): one of each such pair goes, so that the wall's
    particles stay at the lattice's density. No pair is that close on gentler beaches, whose
    particles are therefore unchanged."""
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
