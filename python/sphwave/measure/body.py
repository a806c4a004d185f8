"""The main body of water: the fluid particles linked to one another, spray and droplets excluded
(docs/formulation.md, "Measurements")."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

LINK_DISTANCE = 1.5
"""Two fluid particles closer than LINK_DISTANCE * dp belong to the same body of water."""

TONGUE_DISTANCE = 2.0
"""Water within TONGUE_DISTANCE * dp of the bed, normal to it, lies on the bed: there it forms
the run-up tongue on the beach (:mod:`sphwave.measure.runup`), and a breaking jet must be
clear of it (:mod:`sphwave.measure.breaking`)."""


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
