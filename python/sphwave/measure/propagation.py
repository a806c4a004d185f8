"""A solitary wave's propagation along a flat tank, from a run's records (docs/formulation.md,
"Measurements"): crest height H(x) and celerity c(x) along the path by the crest fit of
:mod:`sphwave.measure.crest`, the height lost along the path (:func:`height_lost`) and the
energy against time."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .crest import celerity_fit, crest_fit

Array = NDArray[np.float64]


@dataclass
class Propagation:
    """``x`` gauge positions (m); ``height`` the fitted crest amplitude A at each (m, NaN where
    the fit fails); ``t0`` its time (s); ``x_mid`` (m) and ``celerity`` (m/s) the celerity
    between consecutive gauges (:func:`~sphwave.measure.crest.celerity_fit` of the pair);
    ``celerity_mean`` the least-squares celerity over all gauges (m/s); ``time`` (s) and
    ``energy`` (J m-1, kinetic + potential above the still state) the energy series."""

    x: Array
    height: Array
    t0: Array
    x_mid: Array
    celerity: Array
    celerity_mean: float
    time: Array
    energy: Array

    @property
    def height_lost(self) -> float:
        """The crest height lost from the first gauge to the last (:func:`height_lost`)."""
        return height_lost(self.x, self.height)


def height_line(xs: Array, heights: Array) -> tuple[float, float] | None:
    """(slope (-), intercept (m)) of the least-squares line through the crest heights (m) at
    the gauges ``xs`` (m) where both are finite; None with fewer than two. One gauge's fit
    scatters by about 1 % on a particle-resolved crest (0.586-0.597 d along the path at
    H/d 0.6, d/dp 30): the line reads the trend under that scatter."""
    xs, heights = np.asarray(xs, dtype=float), np.asarray(heights, dtype=float)
    ok = np.isfinite(xs) & np.isfinite(heights)
    if ok.sum() < 2 or np.ptp(xs[ok]) <= 0.0:
        return None
    slope, icept = np.polyfit(xs[ok], heights[ok], 1)
    return float(slope), float(icept)


def height_lost(xs: Array, heights: Array) -> float:
    """1 - H(x_last) / H(x_first) (-) of :func:`height_line` through the crest heights (m) at
    the gauges ``xs`` (m), x_first and x_last the first and last gauge with a finite height:
    positive when the crest loses height along the path; NaN without a line."""
    line = height_line(xs, heights)
    if line is None:
        return math.nan
    xs, heights = np.asarray(xs, dtype=float), np.asarray(heights, dtype=float)
    ok = np.isfinite(xs) & np.isfinite(heights)
    first, last = (line[1] + line[0] * x for x in (xs[ok][0], xs[ok][-1]))
    return float(1.0 - last / first) if first > 0.0 else math.nan


def propagation(ds: Any) -> Propagation:
    """The :class:`Propagation` of a :class:`~sphwave.SolitaryWave` run's Dataset: the crest fit
    (:func:`~sphwave.measure.crest.crest_fit`) over each gauge's whole record (the case's tank
    keeps reflections out of it)."""
    t = ds["time"].values
    xs = ds["gauge_x"].values.astype(float)
    fits = [crest_fit(t, ds["eta"].values[:, j]) for j in range(xs.size)]
    height = np.array([f.amplitude if f else np.nan for f in fits])
    t0 = np.array([f.t0 if f else np.nan for f in fits])
    pairs = [celerity_fit(xs[i : i + 2], t0[i : i + 2]) for i in range(xs.size - 1)]
    energy = ds["energy_kinetic"].values + ds["energy_potential"].values
    return Propagation(
        x=xs,
        height=height,
        t0=t0,
        x_mid=0.5 * (xs[1:] + xs[:-1]),
        celerity=np.array(pairs),
        celerity_mean=celerity_fit(xs, t0),
        time=t,
        energy=energy,
    )
