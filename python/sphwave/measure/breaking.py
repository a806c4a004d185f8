"""Wave-breaking detection: the free surface becomes multivalued (an overturning jet).

Definition (used for ``break_x`` and ``break_t`` of a run)
----------------------------------------------------------
A wave has broken when its front face has passed vertical, so that some vertical line crosses
the free surface more than once: a jet overhangs air. On the particles, at one instant:

1. keep the fluid particles of the main body of water (:func:`sphwave.measure.body.main_body`:
   particles linked within 1.5 dp; detached spray and droplets are not part of it);
2. cut the tank ahead of the paddle (x > X_p + ``PADDLE_CLEARANCE`` h) into columns
   ``COLUMN_WIDTH`` dp wide, twice: once from x_min and once shifted by half a column, so that
   the result does not hang on where the column edges fall;
3. in each column, sort the particles' z; a column *overhangs* when, counting from the bed, a
   vertical gap between consecutive particles (or the lowest particle's distance from the bed,
   normal to the bed at its own x, plus dp/2) exceeds ``GAP`` dp with at least ``MIN_ABOVE``
   particles above it (the jet) in that column;
4. the surface is multivalued when at least ``MIN_COLUMNS`` adjacent columns overhang (one: at
   d/dp = 15 the jet of the paper's H/d = 0.794 breaker is one or two particles thick).

The first time this holds at ``PERSIST`` consecutive samples is ``break_t`` (s) and the
middle of the first run of overhanging columns then is ``break_x`` (m): a jet lasts a few
tenths of a second, a particle briefly lifted off a steep crest one sample.

Thresholds: still water and a non-breaking wave keep particles within about dp of their
neighbours (the lattice spacing), so a gap of 3 dp in a 2 dp wide column (about 6 particles
expected in that area) does not occur by particle disorder alone; a jet leaves a gap as tall as
the air pocket it encloses. Cost per sample: a k-d tree over the fluid and a sort, O(N log N),
in numpy and scipy.

Grilli, Svendsen & Subramanya (1997), J. Waterway Port Coastal Ocean Eng. 123(3), 102-112,
take as the breaking point the place where the front face first becomes vertical.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from .body import main_body

Points = NDArray[np.float64]
"""Positions (N, 2) [x, z] (m), or x values (m)."""

Bed = Callable[[Points], Points]
"""The bed's elevation z (m) at x (m)."""

GAP = 3.0
"""Smallest vertical gap (in dp, centre to centre) under a jet in a column."""

COLUMN_WIDTH = 2.0
"""Width of the columns (in dp)."""

MIN_ABOVE = 2
"""Fewest particles above the gap in a column for it to be a jet, not a stray particle."""

MIN_COLUMNS = 1
"""Fewest adjacent overhanging columns for the surface to count as multivalued."""

PERSIST = 2
"""Consecutive samples (output intervals) the surface must stay multivalued."""

PADDLE_CLEARANCE = 4.0
"""Columns closer than this many h ahead of the paddle face are not examined."""


def overhang_columns(points: Points, dp: float, bed: Bed, x_min: float) -> Points:
    """x (m) of the centres of the columns that overhang (step 3 of the module's definition).

    ``points`` (N, 2) are the main body's particles (m); ``bed(x)`` is the bed elevation (m);
    only columns with x > ``x_min`` (m) are examined.
    """
    width = COLUMN_WIDTH * dp
    both = [_columns(points, dp, bed, x_min + shift * width) for shift in (0.0, 0.5)]
    return np.unique(np.concatenate(both))


def _columns(points: Points, dp: float, bed: Bed, x_min: float) -> Points:
    pts = points[points[:, 0] > x_min]
    if pts.shape[0] == 0:
        return np.zeros(0)
    width = COLUMN_WIDTH * dp
    col = np.floor((pts[:, 0] - x_min) / width).astype(np.int64)
    # distance from the bed, normal to it, at each particle's own x: the bed gap of the lowest
    # particle (normal, so that the boundary's ~1.5 dp stand-off on a steep beach, sqrt(2)
    # taller in the vertical at 45 degrees, is not taken for air under a jet)
    x = pts[:, 0]
    slope = (bed(x + 0.5 * dp) - bed(x - 0.5 * dp)) / dp
    above_bed = (pts[:, 1] - bed(x)) / np.sqrt(1.0 + slope**2)
    order = np.lexsort((pts[:, 1], col))
    col, z, hb = col[order], pts[order, 1], above_bed[order]
    first = np.r_[True, col[1:] != col[:-1]]
    gap = np.where(first, hb + 0.5 * dp, np.r_[0.0, np.diff(z)])
    big = gap > GAP * dp
    # particles above the highest big gap of each column
    idx = np.arange(col.size)
    starts = np.flatnonzero(first)
    ends = np.r_[starts[1:], col.size]
    out = []
    for s, e in zip(starts, ends, strict=True):
        hits = idx[s:e][big[s:e]]
        if hits.size and e - hits[-1] >= MIN_ABOVE:
            out.append(x_min + (col[s] + 0.5) * width)
    return np.asarray(out)


def multivalued_x(xs: Points, dp: float) -> float:
    """Middle x (m) of the first run of at least MIN_COLUMNS adjacent overhanging columns at
    ``xs`` (m, column centres), or NaN if there is none."""
    if xs.size < MIN_COLUMNS:
        return math.nan
    xs = np.sort(xs)
    width = COLUMN_WIDTH * dp
    breaks = np.flatnonzero(np.diff(xs) > 1.01 * width)
    for run in np.split(xs, breaks + 1):
        if run.size >= MIN_COLUMNS:
            return float(0.5 * (run[0] + run[-1]))
    return math.nan


def overhang_x(
    positions: Points, fluid: NDArray[np.bool_], dp: float, bed: Bed, x_min: float
) -> float:
    """x (m) where the free surface is multivalued at this instant, NaN if nowhere.

    ``positions`` (N, 2) in m, ``fluid`` marks the fluid particles still in the domain.
    """
    pts = positions[fluid]
    if pts.shape[0] == 0:
        return math.nan
    body = pts[main_body(pts, dp)]
    return multivalued_x(overhang_columns(body, dp, bed, x_min), dp)


@dataclass
class BreakDetector:
    """Keeps the first detection over a run: ``break_t`` (s) and ``break_x`` (m), NaN if none."""

    break_t: float = math.nan
    break_x: float = math.nan
    _run: list[tuple[float, float]] = field(default_factory=list)

    def update(self, t: float, x: float) -> None:
        """Record the overhang position ``x`` (m, NaN if none) found at time ``t`` (s)."""
        if math.isfinite(self.break_t):
            return
        if not math.isfinite(x):
            self._run.clear()
            return
        self._run.append((float(t), float(x)))
        if len(self._run) >= PERSIST:
            self.break_t, self.break_x = self._run[0]

    @property
    def broke(self) -> bool:
        """Whether a break was detected."""
        return math.isfinite(self.break_t)

    def attrs(self) -> dict[str, float | int]:
        """``broke`` (0/1), ``break_x`` (m) and ``break_t`` (s) for the run's attributes."""
        return {"broke": int(self.broke), "break_x": self.break_x, "break_t": self.break_t}
