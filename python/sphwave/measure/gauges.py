"""Wave gauges: the free-surface elevation on vertical lines (docs/formulation.md,
"Measurements")."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray


def free_surface_elevation(
    engine: Any, xs: NDArray[np.float64], z_bed: NDArray[np.float64], z_top: float, depth: float
) -> NDArray[np.float64]:
    """eta (m) above still water at the gauges ``xs`` (m): the highest z with fluid fraction
    >= 0.5 on each vertical line, searched from the bed ``z_bed`` (m) to ``z_top`` (m), minus the
    still-water ``depth`` (m); NaN where a line is dry."""
    zs = engine.free_surface(np.asarray(xs, float), np.asarray(z_bed, float), float(z_top))
    return np.asarray(zs, dtype=float) - depth
