"""Wave-breaking detection: the free surface becomes multivalued (an overturning jet).

Definition (used for ``break_x`` and ``break_t`` of a run)
----------------------------------------------------------
Grilli, Svendsen & Subramanya (1997), J. Waterway Port Coastal Ocean Eng. 123(3), 102-112,
take as the breaking point the place where the front face of the wave first becomes vertical;
past it, some vertical line crosses the free surface more than once: a jet overhangs air. On
the particles, at one instant:

1. keep the fluid particles of the main body of water (:func:`sphwave.measure.body.main_body`:
   particles linked within 1.5 dp; detached spray and droplets are not part of it);
2. cut the tank ahead of the paddle (x > X_p + ``PADDLE_CLEARANCE`` h) into columns
   ``COLUMN_WIDTH`` dp wide, twice: once from x_min and once shifted by half a column, so that
   the result does not hang on where the column edges fall;
3. in each column, sort the particles' z; a column *overhangs* when a vertical gap between
   consecutive particles (or the lowest particle's distance from the bed, normal to the bed at
   its own x, plus dp/2) exceeds ``GAP`` dp and the particles of the column above it, the jet,
   are
   a. at least ``MIN_ABOVE`` (a jet, not a stray particle);
   b. clear of the bed: each farther than the run-up tongue's band from it, normal to the bed
      (water on the beach, such as the run-up tongue or a sheet sliding down a steep beach, is
      held by the bed, not by air; :func:`sphwave.measure.body.tongue_band`, 2 h / 1.3: 2 dp
      at the default h = 1.3 dp);
   c. over air that opens towards the shore (+x), where the incident wave's front face looks:
      going shoreward from the column at the gap's mid-height, one reaches a vertical line with
      no water above that height (the particles above it leave a gap wider than the main
      body's linking distance) before meeting water at that height. A void inside the water, a
      surface layer of particles lifted off the layer under it, and the front of a wave
      reflected from the beach (running seaward, its overhang open seaward) are not jets;
   d. thrown forward by the wave: their mean horizontal velocity exceeds sqrt(g h), with h =
      d - z_b the still-water depth at the column (0 above the still shoreline). The jet of a
      breaker leaves the crest at least at the wave's speed c (the kinematic criterion of
      breaking, u >= c: Perlin, Choi & Tian 2013, Annu. Rev. Fluid Mech. 45, 115-145), and a
      wave of elevation is faster than the linear long wave, c > sqrt(g h). Water the run-down
      leaves standing at the toe of a steep beach, splash up the paddle or a wall, and a
      surface layer drifting with the water under it move slower (the depth-averaged velocity
      of a wave of permanent form, c eta / (h + eta) by continuity with c^2 <= g (h + H), is
      below sqrt(g h) for any H/h < (1 + sqrt 5)/2 = 1.6);
4. the surface is multivalued when at least ``MIN_COLUMNS`` adjacent columns overhang (one: at
   d/dp = 15 the jet of the paper's H/d = 0.794 breaker is one or two particles thick).

The first time this holds at consecutive samples spanning at least ``PERSIST_TIME`` (and at
least ``PERSIST`` samples) is ``break_t`` (s), and the middle of the first run of overhanging
columns then is ``break_x`` (m): a plunging jet lasts a few tenths of a second (its fall from
the crest takes about sqrt(2 H / g), 0.22 s for the paper's H = 0.24 m), a cluster of particles
lifted off a steep crest one or two samples at 0.02 s.

Thresholds and resolution: every length is a fixed number of particle spacings (GAP,
COLUMN_WIDTH in dp; the bed band and PADDLE_CLEARANCE in h = coef_h dp), because what they must
reject, the particles' disorder about their lattice, scales with dp: still water and a
non-breaking wave keep particles within about dp of their neighbours, so a gap of 3 dp in a 2
dp wide column (about 6 particles expected in that area) does not occur by disorder alone,
whereas a jet leaves a gap as tall as the air pocket it encloses. As dp falls, the detector
therefore sees smaller overhangs: it converges on the vertical front face of the definition,
and a spilling crest (a thin layer running ahead of the crest and over its front) counts as
soon as it is resolved. The speed sqrt(g h) of step 3d is physical and does not depend on
the resolution. Cost per sample: a k-d tree over the fluid and a sort, O(N log N), plus O(N)
per candidate gap, in numpy and scipy.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..physics.constants import GRAVITY
from .body import LINK_DISTANCE, TONGUE_COEF_H, main_body, tongue_band

Points = NDArray[np.float64]
"""Positions (N, 2) [x, z] (m), or x values (m)."""

GAP = 3.0
"""Smallest vertical gap (in dp, centre to centre) under a jet in a column."""

COLUMN_WIDTH = 2.0
"""Width of the columns (in dp)."""

MIN_ABOVE = 2
"""Fewest particles above the gap in a column for it to be a jet, not a stray particle."""

MIN_COLUMNS = 1
"""Fewest adjacent overhanging columns for the surface to count as multivalued."""

PERSIST = 2
"""Fewest consecutive samples (output intervals) the surface must stay multivalued."""

PERSIST_TIME = 0.05
"""Shortest time (s) from the first to the last of those samples. At the default output
interval (0.05 s) it is two samples; at the validation study's 0.02 s, four: at d/dp = 30
the paper's H/d = 0.794 wave, above the solitary limit, spills at its crest over the flat bed
and lifts particle clusters off it for one or two samples (nine such groups between t = 1.32
and 2.22 s, x = 1.7-3.8 m, in the study's run) before its jet forms at x = 3.9 m and stays
for 0.38 s (19 samples)."""

PADDLE_CLEARANCE = 4.0
"""Columns closer than this many h ahead of the paddle face are not examined."""


Bed = Callable[[Points], Points]
"""The bed's elevation z (m) at x (m)."""


def overhang_columns(
    points: Points,
    u: Points,
    dp: float,
    bed: Bed,
    x_min: float,
    depth: float,
    coef_h: float = TONGUE_COEF_H,
) -> Points:
    """x (m) of the centres of the columns that overhang (step 3 of the module's definition).

    ``points`` (N, 2) are the main body's particles (m) and ``u`` (N) their horizontal velocity
    (m/s); ``bed(x)`` is the bed elevation (m) and ``depth`` the still-water level (m, the
    tank's depth d); only columns with x > ``x_min`` (m) are examined; ``coef_h`` = h/dp sets
    the bed band (:func:`~sphwave.measure.body.tongue_band`).
    """
    width = COLUMN_WIDTH * dp
    band = tongue_band(dp, coef_h)
    both = [
        _columns(points, u, dp, band, bed, x_min + shift * width, depth) for shift in (0.0, 0.5)
    ]
    return np.unique(np.concatenate(both))


def _columns(
    points: Points,
    u: Points,
    dp: float,
    band: float,
    bed: Bed,
    x_min: float,
    depth: float,
) -> Points:
    ahead = points[:, 0] > x_min
    pts, vel = points[ahead], u[ahead]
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
    col, z, hb, vel = col[order], pts[order, 1], above_bed[order], vel[order]
    first = np.r_[True, col[1:] != col[:-1]]
    gap = np.where(first, hb + 0.5 * dp, np.r_[0.0, np.diff(z)])
    starts = np.flatnonzero(first)
    ends = np.r_[starts[1:], col.size]
    out: list[float] = []
    for k in np.flatnonzero(gap > GAP * dp)[::-1]:  # highest gap of each column first
        c = np.searchsorted(starts, k, side="right") - 1
        s, e = starts[c], ends[c]
        xc = x_min + (col[s] + 0.5) * width
        if (out and out[-1] == xc) or e - k < MIN_ABOVE or hb[k:e].min() <= band:
            continue
        z_bed = float(bed(np.array([xc]))[0])
        if vel[k:e].mean() <= math.sqrt(GRAVITY * max(depth - z_bed, 0.0)):
            continue
        z_low = z[k - 1] if k > s else z_bed
        if _opens_shoreward(points, xc, 0.5 * (z_low + z[k]), dp):
            out.append(xc)
    return np.unique(np.asarray(out))


def _opens_shoreward(points: Points, xc: float, z: float, dp: float) -> bool:
    """Whether the air at height ``z`` (m) under a jet in the column centred at ``xc`` (m) opens
    towards the shore (step 3c): going shoreward from the column at that height, some vertical
    line with no water above ``z`` (the particles above ``z`` leave a gap wider than the
    linking distance, LINK_DISTANCE dp) comes before the first water at ``z`` (within dp/2)."""
    ahead = points[points[:, 0] >= xc - 0.5 * COLUMN_WIDTH * dp]
    hit = ahead[np.abs(ahead[:, 1] - z) < 0.5 * dp, 0]
    end = hit.min() if hit.size else math.inf
    over = np.sort(ahead[(ahead[:, 1] > z) & (ahead[:, 0] < end), 0])
    return bool(np.any(np.diff(np.r_[over, end]) > LINK_DISTANCE * dp))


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
    positions: Points,
    velocities: Points,
    fluid: NDArray[np.bool_],
    dp: float,
    bed: Bed,
    x_min: float,
    depth: float,
    *,
    coef_h: float = TONGUE_COEF_H,
) -> float:
    """x (m) where the free surface is multivalued at this instant, NaN if nowhere.

    ``positions`` (N, 2) in m and ``velocities`` (N, 2) in m/s of all particles; ``fluid``
    marks the fluid particles still in the domain; ``bed``, ``x_min``, ``depth`` and
    ``coef_h`` as in :func:`overhang_columns`.
    """
    pts, u = positions[fluid], velocities[fluid, 0]
    if pts.shape[0] == 0:
        return math.nan
    body = main_body(pts, dp)
    cols = overhang_columns(pts[body], u[body], dp, bed, x_min, depth, coef_h)
    return multivalued_x(cols, dp)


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
        span = self._run[-1][0] - self._run[0][0]
        if len(self._run) >= PERSIST and span >= PERSIST_TIME - 1e-9:
            self.break_t, self.break_x = self._run[0]

    @property
    def broke(self) -> bool:
        """Whether a break was detected."""
        return math.isfinite(self.break_t)

    def attrs(self) -> dict[str, float | int]:
        """``broke`` (0/1), ``break_x`` (m) and ``break_t`` (s) for the run's attributes."""
        return {"broke": int(self.broke), "break_x": self.break_x, "break_t": self.break_t}
