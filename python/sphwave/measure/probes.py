"""Probes: velocity and pressure at fixed points, by kernel interpolation over the fluid
(docs/formulation.md, "Measurements")."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

DRY_FRACTION = 0.5
"""A probe is dry where the fluid fraction (the Shepard sum of kernel weights over fluid
particles, phi = sum_j (m_j / rho_j) W(x - r_j), about 1 inside the water) is below this
(dimensionless): the gauges' free surface is the same phi = 0.5 level, so a probe reads a value
exactly where it lies below the surface the gauges measure."""


def probe_samples(
    engine: Any, points: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(u, w, p) at ``points`` (M, 2) [x, z] (m): the Shepard-normalised velocity (m/s) and
    pressure (Pa, the Tait pressure, zero at rest at the free surface) over the fluid particles;
    NaN where the fluid fraction is below :data:`DRY_FRACTION`."""
    s = engine.interpolate(np.asarray(points, dtype=float))
    dry = ~(np.asarray(s["fraction"], dtype=float) >= DRY_FRACTION)

    def wet(values: Any) -> NDArray[np.float64]:
        return np.where(dry, np.nan, np.asarray(values, dtype=float))

    return wet(s["vx"]), wet(s["vz"]), wet(s["pressure"])
