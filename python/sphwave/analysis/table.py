"""The summary of a sweep (:func:`sphwave.summarize`) as a text table, one row per case."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import xarray as xr

COLUMNS = (
    ("H/H_target", "wave_height_ratio"),
    ("c (m/s)", "celerity"),
    ("c/c_theory", "celerity_ratio"),
    ("R max (m)", "runup_max"),
    ("R Synolakis (m)", "runup_synolakis"),
    ("R/R_Syn", "runup_ratio"),
    ("broke", "broke"),
    ("break x (m)", "break_x"),
    ("break t (s)", "break_t"),
)
"""Header and summary variable of each column after the axes and the status."""


def format_summary(summary: xr.Dataset) -> str:
    """One row per case: the axis values, the status, the measured over target wave height at
    the gauges (min..max over gauges), celerity and its ratio to sqrt(g (d + H)), run-up and
    Synolakis' prediction, breaking ("yes", "no", "?" unknown). "-" marks a missing value."""
    axes = summary.attrs.get("sweep_axes", "").split()
    header = [*axes, *(["status"] if "status" in summary else []), *(h for h, _ in COLUMNS)]
    rows = [header]
    shape = tuple(summary.sizes[d] for d in axes)
    for index in np.ndindex(*shape):
        case = summary.isel(dict(zip(axes, index, strict=True)))
        row = [_value(case[d].item()) for d in axes]
        if "status" in summary:
            row.append(str(case["status"].item()))
        for _, name in COLUMNS:
            row.append(_cell(name, case[name]))
        rows.append(row)
    widths = [max(len(r[j]) for r in rows) for j in range(len(header))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _cell(name: str, da: xr.DataArray) -> str:
    values = np.asarray(da.values, dtype=float).ravel()
    if name == "broke":
        v = values[0]
        return "?" if math.isnan(v) else ("yes" if v else "no")
    finite = values[np.isfinite(values)]
    if not finite.size:
        return "-"
    if finite.size == 1 or np.ptp(finite) == 0:
        return f"{finite[0]:.3g}"
    return f"{finite.min():.3g}..{finite.max():.3g}"


def _value(v: Any) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)
