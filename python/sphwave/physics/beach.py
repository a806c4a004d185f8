"""A solitary wave on a plane beach: run-up and breaking (docs/formulation.md, "Theory for
comparison").

The beach rises at the angle beta; functions take its slope ``tan_beta`` = tan(beta) (the
caller converts degrees once, so that a case and its derived quantities use one value), and
``H_over_d`` = H/d (floats or numpy/xarray arrays).

- Synolakis (1987), J. Fluid Mech. 185, 523-545: maximum run-up of a non-breaking solitary wave,
  R/d = 2.831 sqrt(cot beta) (H/d)^(5/4); of a breaking one (his fit on a 1:19.85 beach),
  R/d = 0.918 (H/d)^0.606; and the linear solution that law approximates,
  :func:`synolakis_runup_linear`, valid on any slope.
- Grilli, Svendsen & Subramanya (1997), J. Waterway Port Coastal Ocean Eng. 123(3), 102-112:
  slope parameter S0 = 1.521 tan(beta) / sqrt(H/d); breaking for S0 < 0.37, surging for
  0.30 < S0 < 0.37, plunging for 0.025 < S0 <= 0.30, spilling below; breaking depth
  h_b/d = 0.149 / S0^0.523 (their fit over the plunging range, as commonly quoted).
- McCowan (1894), Phil. Mag. (5) 38, 351-358: no solitary wave is higher than H/d = 0.78.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy import special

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


def synolakis_runup_linear(H_over_d: float, tan_beta: float, depth: float = 1.0) -> float:
    """Maximum run-up of a solitary wave by Synolakis' (1987, section 2) linear solution for
    a plane beach joined to a flat bed, before its asymptotic approximation (m for ``depth``
    in m; R/d with the default 1).

    In units of d and sqrt(d/g), with X1 = cot beta the toe's distance from the shoreline, the
    linear shallow-water equations give on the beach eta = B(w) J0(2 w sqrt(x X1)) e^(-i w t);
    matching eta and eta_x at the toe to an incident wave a(w) e^(-i w (x + t)) and its
    reflection gives the shoreline's elevation

        R(t) = integral of 2 a_toe(w) e^(-i w t) / (J0(2 w X1) - i J1(2 w X1)) dw,

    a_toe the spectrum of the incident wave at the toe, here H sech^2(gamma t), gamma =
    sqrt(3 H / 4) (linear speed 1), evaluated by FFT. For large w X1 the denominator is
    sqrt(1 / (pi w X1)) e^(-i (2 w X1 - pi / 4)), which gives 2.831 sqrt(cot beta) (H/d)^(5/4)
    (:func:`synolakis_runup`), and is close to it only when the wave is short against the
    beach: 1.2 % above it at H/d = 0.3 on a 1:10 beach, 17 % above on a 45 degree beach, 36 %
    at H/d 0.1 there (docs/formulation.md, "Theory for comparison"). As cot beta -> 0 it
    tends to a vertical wall's 2 H. Non-breaking waves only (a linear theory: no breaking, no
    dispersion, the wave's nonlinear steepening ignored); NaN unless H/d > 0 and
    0 < beta < 90 degrees."""
    h = float(H_over_d)
    x1 = 1.0 / float(tan_beta)
    if not (math.isfinite(h) and math.isfinite(x1) and h > 0.0 and x1 > 0.0):
        return math.nan  # no wave, or no beach (a failed case of a sweep reads NaN)
    gamma = math.sqrt(0.75 * h)
    span = 80.0 / gamma + 8.0 * x1  # the pulse (sech^2 < 1e-30 at its ends) and the delay 2 X1
    n = 1 << max(12, math.ceil(math.log2(span / (0.05 / gamma))))
    t = (np.arange(n) - n // 2) * (span / n)
    spectrum = np.fft.rfft(h / np.cosh(gamma * t) ** 2)
    z = 4.0 * np.pi * np.fft.rfftfreq(n, span / n) * x1  # 2 w X1; numpy's e^(+i w t)
    shore = np.fft.irfft(spectrum * 2.0 / (special.j0(z) + 1j * special.j1(z)), n)
    return float(shore.max()) * float(depth)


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
