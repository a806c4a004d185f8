"""The measurements of each run of the study, from its file: one :class:`Row` per run.

Every number of the report is computed from the run files written by ``validate.py`` (crest
heights and times, celerity, shape, run-up, conservation, breaking); the text and the figures
only format and draw these rows.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from _sphwave import (
    GRAVITY,
    BreakDetector,
    beach,
    conservation,
    crest,
    height_line,
    max_runup,
    open_dataset,
    solitary,
    tan_deg,
)

PAPER_GAUGES = (2.0, 4.0, 6.0, 8.0)
"""Gauges of the paper (m)."""

SEGMENTS = ((2.0, 4.0), (4.0, 6.0), (6.0, 8.0))
"""The 2 m segments (m) over which the celerity is compared with the exact speed at the
amplitude fitted there (issue 13)."""


@dataclass
class Segment:
    """One 2 m segment: the least-squares celerity over its gauges (m/s) and their mean fitted
    amplitude A (m)."""

    x0: float
    x1: float
    celerity: float
    amplitude: float


def segments(xs: np.ndarray, amps: np.ndarray, times: np.ndarray) -> list[Segment]:
    """The :data:`SEGMENTS`' celerity (slope of x against crest time, gauges x0 <= x <= x1)
    and mean fitted A (NaN with fewer than two gauges)."""
    out = []
    for x0, x1 in SEGMENTS:
        on = (xs >= x0 - 1e-9) & (xs <= x1 + 1e-9) & np.isfinite(amps) & np.isfinite(times)
        c = crest.celerity_fit(xs[on], times[on])
        a = float(np.mean(amps[on])) if on.sum() >= 2 else math.nan
        out.append(Segment(x0, x1, c, a))
    return out


@dataclass
class Row:
    """The measurements of one non-breaking run (``runup_theory``: Synolakis' law at the target
    H; ``runup_theory_toe``: at the toe's measured height; ``runup_linear_toe``: his linear
    solution there, :func:`sphwave.physics.beach.synolakis_runup_linear`; all m)."""

    name: str
    law: str
    ratio: float
    resolution: float
    heights: dict[float, float]
    maxima: dict[float, float]
    celerity: float
    celerity_pairs: list[float]
    shape: crest.Shape
    k1: float
    kg: float
    runup: float
    runup_theory: float
    toe_x: float
    toe_height: float
    runup_theory_toe: float
    runup_linear_toe: float
    datums: dict[float, float]
    shelves: dict[float, float]
    segments: list[Segment]
    cons: dict[str, float]
    broke: int
    break_t: float
    attrs: dict[str, Any]
    ds: Any

    @property
    def h4(self) -> float:
        return self.heights.get(4.0, math.nan) / self.attrs["wave_height"]

    @property
    def decay(self) -> float:
        """1 - H(8)/H(2) of the least-squares line through the crest heights at the gauges
        from 2 to 8 m (one gauge's fit scatters by a few % on a particle-resolved crest)."""
        line = crest_line(self.heights)
        return math.nan if line is None else float(1.0 - line(8.0) / line(2.0))

    @property
    def c_local_ratio(self) -> float:
        """Celerity over sqrt(g (d + H_m)), H_m the mean fitted crest height from 2 to 8 m."""
        hs = [v for x, v in self.heights.items() if 2.0 - 1e-9 <= x <= 8.0 + 1e-9]
        return self.celerity / solitary.celerity(float(np.nanmean(hs)), self.attrs["depth"])

    @property
    def c_ratio(self) -> float:
        a = self.attrs
        return self.celerity / solitary.celerity(a["wave_height"], a["depth"])

    @property
    def h_mean(self) -> float:
        """Mean fitted crest amplitude A (m) over the gauges from 2 to 8 m."""
        hs = [v for x, v in self.heights.items() if 2.0 - 1e-9 <= x <= 8.0 + 1e-9]
        return float(np.nanmean(hs)) if hs else math.nan

    @property
    def c_grimshaw_ratio(self) -> float:
        """Celerity over Grimshaw's third-order speed at the mean fitted amplitude A_m."""
        return self.celerity / solitary.celerity_grimshaw(self.h_mean, self.attrs["depth"])

    @property
    def c_segment_ratios(self) -> list[float]:
        """Each 2 m segment's celerity over Grimshaw's speed at the segment's fitted A."""
        d = self.attrs["depth"]
        return [s.celerity / solitary.celerity_grimshaw(s.amplitude, d) for s in self.segments]

    @property
    def c_compressible_ratio(self) -> float:
        """The weakly compressible fluid's own long-wave speed over sqrt(g d), for the run's c0
        (:func:`sphwave.physics.solitary.long_wave_speed_compressible`)."""
        a = self.attrs
        d, c0, g = float(a["depth"]), float(a["c0"]), float(a.get("gravity", GRAVITY))
        c = solitary.long_wave_speed_compressible(d, c0, float(a["gamma"]), g)
        return float(c / math.sqrt(g * d))

    def shelf_mean(self) -> float:
        """Mean shelf behind the crest (m, over the datum) over the gauges from 2 to 8 m."""
        vs = [v for x, v in self.shelves.items() if 2.0 - 1e-9 <= x <= 8.0 + 1e-9]
        vs = [v for v in vs if math.isfinite(v)]
        return float(np.mean(vs)) if vs else math.nan


def measure(name: str, ds: Any) -> Row:
    """All measurements of a non-breaking run."""
    a = ds.attrs
    h, d = float(a["wave_height"]), float(a["depth"])
    xs, heights, times, maxima = crest.crests(ds)
    _, fits, _ = crest.gauge_fits(ds)
    nan = math.nan
    datums = {float(x): f.datum if f else nan for x, f in zip(xs, fits, strict=True)}
    shelves = {float(x): f.shelf if f else nan for x, f in zip(xs, fits, strict=True)}
    tan_beta = tan_deg(float(a["slope"]))
    on = {float(x): float(v) for x, v in zip(xs, heights, strict=True)}
    toe_x, line = float(a["flat_length"]), crest_line(on)
    toe_h = math.nan if line is None else float(line(toe_x))  # the incident wave's, at the toe
    peaks = {float(x): float(v) for x, v in zip(xs, maxima, strict=True)}
    span = (xs >= 2.0 - 1e-9) & (xs <= 8.0 + 1e-9)
    c = crest.celerity_fit(xs[span], times[span])
    pairs = []
    for x0, x1 in zip(PAPER_GAUGES[:-1], PAPER_GAUGES[1:], strict=True):
        i0, i1 = int(np.argmin(abs(xs - x0))), int(np.argmin(abs(xs - x1)))
        pairs.append((xs[i1] - xs[i0]) / (times[i1] - times[i0]))
    j4 = int(np.argmin(abs(xs - 4.0)))
    t = ds["time"].values
    keep = t <= crest.incident_cutoff(ds)
    shape = crest.shape_fit(t[keep], ds["eta"].values[keep, j4], c, h, d)
    h4 = heights[j4]
    return Row(
        name=name,
        law=str(a.get("paddle", "goring")),
        ratio=h / d,
        resolution=d / float(a["dp"]),
        heights=on,
        maxima=peaks,
        celerity=c,
        celerity_pairs=pairs,
        shape=shape,
        k1=solitary.k_boussinesq(h4, d) if h4 > 0 else math.nan,
        kg=solitary.k_grimshaw(h4, d) if h4 > 0 else math.nan,
        runup=max_runup(ds),
        runup_theory=beach.synolakis_runup(h / d, tan_beta) * d,
        toe_x=toe_x,
        toe_height=toe_h,
        runup_theory_toe=beach.synolakis_runup(toe_h / d, tan_beta) * d,
        runup_linear_toe=(
            beach.synolakis_runup_linear(toe_h / d, tan_beta) * d if toe_h > 0 else math.nan
        ),
        datums=datums,
        shelves=shelves,
        segments=segments(xs, heights, times),
        cons=conservation(ds),
        broke=int(a.get("broke", 0)),
        break_t=float(a.get("break_t", math.nan)),
        attrs=dict(a),
        ds=ds,
    )


def crest_line(heights: dict[float, float]) -> Any:
    """The least-squares line through the crest heights (m) at the gauges from 2 to 8 m, as a
    function of x (m); None with fewer than two finite heights. The incident wave's height
    along the flat: the gauges nearer the beach see the incident and the reflected wave at once
    (at x = 9.5 m, 0.2 m before the 45 degree beach, the crest fit reads 1.65 H at H/d = 0.1)."""
    pts = [(x, v) for x, v in heights.items() if 2.0 - 1e-9 <= x <= 8.0 + 1e-9]
    line = height_line(np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))
    if line is None:
        return None
    slope, icept = line
    return lambda x: icept + slope * x


def break_from_record(ds: Any) -> dict[str, float | int]:
    """``broke``, ``break_x``, ``break_t`` re-derived from the run's ``overhang_x`` record with
    the current :class:`~sphwave.breaking.BreakDetector` (the same per-sample definition;
    a run made before its persistence rule recorded the first single sample)."""
    det = BreakDetector()
    if "overhang_x" in ds:
        for t, x in zip(ds["time"].values, ds["overhang_x"].values, strict=True):
            det.update(float(t), float(x))
    return det.attrs()


def load_runs(runs: Path) -> dict[str, Any]:
    """Every finished run in ``runs`` and its subfolders, by name (of files with the same
    name, the newest finished one wins: a rerun replaces an older run)."""
    out = {}
    paths = sorted(runs.glob("**/*.nc"), key=lambda p: p.stat().st_mtime, reverse=True)
    for path in paths:
        if path.name.endswith(".part.nc") or path.stem in out:
            continue
        try:
            ds = open_dataset(path)
        except (OSError, ValueError):
            continue
        if ds.attrs.get("status") == "complete":
            ds.attrs["file"] = os.fspath(path)
            for key, value in break_from_record(ds).items():
                ds.attrs[f"recorded_{key}"] = ds.attrs.get(key, math.nan)
                ds.attrs[key] = value
            out[path.stem] = ds
    return dict(sorted(out.items()))


def pick(rows: dict[str, Row], law: str, res: float, prefix: str = "hd") -> list[Row]:
    """The runs ``<prefix>_<law>_..._dpd<res>`` (an H/d study of one law), by H/d."""
    suffix = f"_dpd{res:g}"
    return sorted(
        (
            r
            for r in rows.values()
            if r.name.startswith(f"{prefix}_{law}_") and r.name.endswith(suffix)
        ),
        key=lambda r: r.ratio,
    )


def convergence_rows(rows: dict[str, Row]) -> list[Row]:
    """The convergence study (H/d = 0.3, Goring, every d/dp run), coarsest first."""
    conv = (r for r in rows.values() if r.name.startswith("hd_goring_Hd0.300_"))
    return sorted(conv, key=lambda r: r.resolution)


def damping_rows(rows: dict[str, Row]) -> list[Row]:
    """The artificial-viscosity probe (``damping_*``, the paper's scheme at d/dp = 10, its
    baseline alpha = 0.01 among them), by alpha."""
    probe = [r for r in rows.values() if r.name.startswith("damping_")]
    return sorted(probe, key=lambda r: r.attrs["alpha"])
