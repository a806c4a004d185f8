"""Run-up on the beach: the tip of the water tongue, per sample and over a record
(docs/formulation.md, "Measurements")."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .body import TONGUE_COEF_H, main_body, tongue_band

Mask = NDArray[np.bool_]
"""Which particles are fluid particles still in the domain (N,)."""


def runup(
    positions: NDArray[np.float64],
    fluid: Mask,
    *,
    toe_x: float,
    slope_deg: float,
    depth: float,
    dp: float,
    coef_h: float = TONGUE_COEF_H,
) -> float:
    """Run-up (m): elevation above still water of the tip of the water tongue on the beach.

    ``positions`` (N, 2) in m; ``fluid`` marks the fluid particles still in the domain. The
    tongue is the part of the main body of water (see :func:`~sphwave.measure.body.main_body`)
    within :func:`~sphwave.measure.body.tongue_band` (2 h / 1.3, h = ``coef_h`` dp) of the
    beach surface (toe at ``toe_x`` m, angle ``slope_deg``);
    its highest particle's top (its centre + dp/2, as a particle stands for a dp x dp cell),
    minus ``depth``, is the run-up (about 0 in still water, negative during run-down). NaN if no
    water touches the beach.
    """
    pts = positions[fluid]
    if pts.shape[0] == 0:
        return math.nan
    beta = math.radians(slope_deg)
    on_beach = pts[:, 0] > toe_x
    height = (pts[:, 1] - (pts[:, 0] - toe_x) * math.tan(beta)) * math.cos(beta)
    near = on_beach & (height <= tongue_band(dp, coef_h)) & (height >= -dp)
    if not near.any():
        return math.nan
    body = main_body(pts, dp)
    tongue = near & body
    if not tongue.any():
        return math.nan
    return float(pts[tongue, 1].max() + 0.5 * dp - depth)


def max_runup(ds: Any) -> float:
    """Largest recorded run-up R (m) of a run's Dataset, NaN if none was recorded."""
    r = ds["runup"].values
    return float(np.nanmax(r)) if np.isfinite(r).any() else math.nan
