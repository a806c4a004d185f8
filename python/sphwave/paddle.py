"""The piston laws a :class:`~sphwave.Case` can select, as motion specs for the core's Engine.

Both laws move the paddle with the depth-averaged velocity of a solitary wave,
dX/dt = c eta / (d + eta), eta = H sech^2(k (c t - X - lambda)), c = sqrt(g (d + H)),
lambda = 3.8 / k, which integrates to the implicit closed form

    X_p(t) = (H / (k d)) [tanh(k (c t - X_p - lambda)) + tanh(k lambda)],
    U_p(t) = c (H/d) / (cosh^2(k (c t - X_p - lambda)) + H/d).

- ``"goring"``: Goring (1978), Boussinesq's wave, k = sqrt(3 H / (4 d^3)), stroke
  sqrt(16 H d / 3).
- ``"rayleigh"``: Guizien & Barthelemy (2002), J. Hydraulic Res. 40(3), 321-331, Rayleigh's
  (1876) wave, kappa = sqrt(3 H / (4 d^2 (d + H))), stroke sqrt(16 H (d + H) / 3).

Both are the core's own laws (``motion/goring.rs`` and ``motion/guizien_barthelemy.rs``),
named in the Engine's motion spec.
"""

from __future__ import annotations

import math
from typing import Any

from .goring import GRAVITY

LAWS = ("goring", "rayleigh")
"""Names of the piston laws (``Case.paddle``)."""


def motion_spec(
    law: str, wave_height: float, depth: float, gravity: float = GRAVITY
) -> dict[str, Any]:
    """Engine motion spec (dict) moving the paddle by ``law`` for wave height H and depth d (m)."""
    if law == "goring":
        return {"law": "goring", "wave_height": wave_height, "depth": depth, "gravity": gravity}
    if law == "rayleigh":
        return {"law": "rayleigh", "wave_height": wave_height, "depth": depth, "gravity": gravity}
    raise ValueError(f"paddle law must be one of {LAWS}, got {law!r}")


def wavenumber(law: str, wave_height: float, depth: float) -> float:
    """Shape parameter of the law's wave (1/m): Goring's k or Rayleigh's kappa."""
    d_eff = depth + wave_height if law == "rayleigh" else depth
    return math.sqrt(3.0 * wave_height / (4.0 * depth**2 * d_eff))
