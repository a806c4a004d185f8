"""The main body of water: the fluid particles linked to one another, spray and droplets excluded
(docs/formulation.md, "Measurements")."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

from ..options import SCHEMES

LINK_DISTANCE = 1.5
"""Two fluid particles closer than LINK_DISTANCE * dp belong to the same body of water."""

TONGUE_DISTANCE = 2.0
"""Width of the band of water lying on the bed, in dp at the smoothing length of the paper's
scheme (:data:`TONGUE_COEF_H`); it scales with h (:func:`tongue_band`)."""

TONGUE_COEF_H = float(SCHEMES["paper"]["coef_h"])
"""The coef_h (h/dp) at which the band is TONGUE_DISTANCE dp: that of the paper's scheme (1.3),
at which the band was calibrated (the default scheme's h = 2 dp gives (2 / 1.3) 2 dp)."""


def tongue_band(dp: float, coef_h: float = TONGUE_COEF_H) -> float:
    """Water within this distance (m) of the bed, normal to it, lies on the bed: there it
    forms the run-up tongue on the beach (:mod:`sphwave.measure.runup`), and a breaking jet
    must be clear of it (:mod:`sphwave.measure.breaking`). The band is

        band = TONGUE_DISTANCE (coef_h / TONGUE_COEF_H) dp = (2 / 1.3) h,

    because the gap the boundary particles keep between the bed and the water grows with the
    smoothing length h = coef_h dp: water running up a 45 degree beach stands 1.3-1.4 dp off it
    at h = 1.3 dp and 2.0-2.1 dp at h = 2 dp. Written as TONGUE_DISTANCE * (coef_h /
    TONGUE_COEF_H) * dp so that at coef_h = 1.3 it is exactly 2 dp (1.0 * 2.0 * dp),
    bit for bit the former fixed band ((2 / 1.3) * h, h = 1.3 dp rounded first, is an ulp off
    2 dp for about a third of the values of dp)."""
    return TONGUE_DISTANCE * (coef_h / TONGUE_COEF_H) * dp


def main_body(points: NDArray[np.float64], dp: float) -> NDArray[np.bool_]:
    """Mask of the largest connected set of ``points`` ((N, 2), m), linking pairs closer than
    LINK_DISTANCE * dp: the body of water, without detached spray and droplets."""
    n = points.shape[0]
    if n == 0:
        return np.zeros(0, dtype=bool)
    pairs = cKDTree(points).query_pairs(LINK_DISTANCE * dp, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    return labels == np.argmax(np.bincount(labels))
