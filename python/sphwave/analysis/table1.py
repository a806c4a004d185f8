"""Table 1 of Ghadimi, Abtahi & Dashtimanesh (2012): the paper's seven generated solitary waves."""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from ..physics.solitary import k_boussinesq

PAPER_RATIOS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7)
"""The paper's H/d values for the non-breaking runs on the 45 degree beach."""

PAPER_DEPTH = 0.3
"""Still-water depth of the paper's tank (m)."""


def table1(depth: float = PAPER_DEPTH) -> xr.Dataset:
    """Table 1, computed: H/d, H (m), d (m) and 2 pi / k (m) for the paper's seven waves.

    ``depth`` is the still-water depth d (m); 0.3 m reproduces the paper, whose last row,
    unlabelled there, is 2 pi / k with Boussinesq's k = sqrt(3 H / (4 d^3)) (docs/formulation.md,
    "Wave makers"). The paper prints that row truncated (not rounded) to 3 decimals: 6.882 ...
    2.601.
    """
    ratio = np.array(PAPER_RATIOS)
    height = ratio * depth
    two_pi_over_k = np.array([2.0 * math.pi / k_boussinesq(h, depth) for h in height])
    return xr.Dataset(
        {
            "H": ("case", height, {"long_name": "solitary wave height", "units": "m"}),
            "d": (
                "case",
                np.full_like(ratio, depth),
                {"long_name": "still-water depth", "units": "m"},
            ),
            "two_pi_over_k": (
                "case",
                two_pi_over_k,
                {"long_name": "2 pi / k, k = sqrt(3 H / (4 d^3))", "units": "m"},
            ),
        },
        coords={
            "case": ("case", np.arange(1, ratio.size + 1), {"long_name": "case number"}),
            "H_over_d": ("case", ratio, {"long_name": "relative wave height H/d", "units": "1"}),
        },
        attrs={
            "title": "Table 1 of Ghadimi, Abtahi & Dashtimanesh (2012), computed",
            "source": "sphwave.table1()",
        },
    )


def format_table1(table: xr.Dataset) -> str:
    """Table 1 as plain text, one row per quantity as in the paper."""
    rows = [
        ("H/d", table["H_over_d"].values, "{:7.1f}"),
        ("H (m)", table["H"].values, "{:7.3f}"),
        ("d (m)", table["d"].values, "{:7.3f}"),
        ("2pi/k (m)", table["two_pi_over_k"].values, "{:7.4f}"),
    ]
    return "\n".join(
        f"{name:<10}" + "".join(fmt.format(v) for v in vals) for name, vals, fmt in rows
    )
