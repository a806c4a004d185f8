"""A solitary wave on a plane beach: run-up and breaking (docs/formulation.md, "Theory for
comparison").

The beach rises at the angle beta; functions take its slope ``tan_beta`` = tan(beta) (the
caller converts degrees once, so that a case and its derived quantities use one value), and
``H_over_d`` = H/d (floats or numpy/xarray arrays).

- Synolakis (1987), J. Fluid Mech. 185, 523-545: maximum run-up of a non-breaking solitary wave,
  R/d = 2.831 sqrt(cot beta) (H/d)^(5/4); of a breaking one (his fit on a 1:19.85 beach),
  R/d = 0.918 (H/d)^0.606.
- Grilli, Svendsen & Subramanya (1997), J. Waterway Port Coastal Ocean Eng. 123(3), 102-112:
  slope parameter S0 = 1.521 tan(beta) / sqrt(H/d); breaking for S0 < 0.37, surging for
  0.30 < S0 < 0.37, plunging for 0.025 < S0 <= 0.30, spilling below; breaking depth
  h_b/d = 0.149 / S0^0.523 (their fit over the plunging range, as commonly quoted).
- McCowan (1894), Phil. Mag. (5) 38, 351-358: no solitary wave is higher than H/d = 0.78.
"""

from __future__ import annotations

from typing import Any

import numpy as np

SYNOLAKIS = 2.831
"""Coefficient of Synolakis' (1987) run-up law for non-breaking solitary waves (dimensionless)."""

BREAKING_LIMIT = 0.78
"""McCowan's limit of H/d for a solitary wave (dimensionless); above it the wave breaks."""

GRILLI_BREAKING_S0 = 0.37
"""Grilli et al. (1997): a solitary wave breaks on a slope when S0 is below this value."""


def synolakis_runup(H_over_d: Any, tan_beta: Any, depth: Any = 1.0) -> Any:
    """Synolakis' (1987) maximum run-up of a non-breaking solitary wave,
    R = 2.831 d sqrt(cot beta) (H/d)^(5/4) (m for ``depth`` d in m; R/d with the default 1)."""
    return SYNOLAKIS * depth * np.sqrt(1.0 / tan_beta) * H_over_d**1.25


def synolakis_runup_breaking(H_over_d: Any, depth: Any = 1.0) -> Any:
    """Synolakis' (1987) fit for breaking waves, R = 0.918 d (H/d)^0.606 (m; R/d by default)."""
    return 0.918 * depth * H_over_d**0.606


def grilli_s0(H_over_d: Any, tan_beta: Any) -> Any:
    """Grilli et al.'s (1997) slope parameter S0 = 1.521 tan(beta) / sqrt(H/d)."""
    return 1.521 * tan_beta / np.sqrt(H_over_d)


def breaks(H_over_d: float, tan_beta: float) -> bool:
    """Whether the wave is expected to break: H/d above McCowan's limit, or Grilli's
    S0 < 0.37."""
    return bool(H_over_d > BREAKING_LIMIT or grilli_s0(H_over_d, tan_beta) < GRILLI_BREAKING_S0)


def grilli_breaker_type(s0: float) -> str:
    """Breaker type from S0 (Grilli et al. 1997): surging 0.30 < S0 < 0.37, plunging
    0.025 < S0 <= 0.30, spilling below 0.025; no breaking from 0.37 up."""
    if s0 >= GRILLI_BREAKING_S0:
        return "no breaking"
    if s0 > 0.30:
        return "surging"
    if s0 > 0.025:
        return "plunging"
    return "spilling"


def grilli_breaking_depth(H_over_d: Any, tan_beta: Any) -> Any:
    """Depth at breaking over the still-water depth, h_b/d = 0.149 / S0^0.523 (plunging range)."""
    return 0.149 / grilli_s0(H_over_d, tan_beta) ** 0.523


def runup_estimate(H_over_d: float, tan_beta: float, depth: float) -> float:
    """Expected maximum run-up R above still water (m): Synolakis' breaking fit if the wave is
    expected to break (:func:`breaks`), else his non-breaking law."""
    if breaks(H_over_d, tan_beta):
        return float(synolakis_runup_breaking(H_over_d, depth))
    return float(synolakis_runup(H_over_d, tan_beta, depth))
