"""The piston laws of the wave maker (docs/formulation.md, "Wave makers").

All three laws move the paddle with the depth-averaged velocity of a solitary wave,
dX/dt = c eta / (d + eta), eta evaluated at the paddle. The first two take a first-order wave,
eta = H sech^2(k (c t - X - lambda)), c = sqrt(g (d + H)), lambda = 3.8 / k, which integrates to
the implicit closed form

    X_p(t) = (H / (k d)) [tanh(k (c t - X_p - lambda)) + tanh(k lambda)],
    U_p(t) = c (H/d) / (cosh^2(k (c t - X_p - lambda)) + H/d).

- ``"goring"``: Goring (1978), Caltech report KH-R-38 (the paper's eq. 22-23), Boussinesq's
  wave, k = sqrt(3 H / (4 d^3)), stroke sqrt(16 H d / 3).
- ``"rayleigh"``: Guizien & Barthelemy (2002), J. Hydraulic Res. 40(3), 321-331, Rayleigh's
  (1876) wave, kappa = sqrt(3 H / (4 d^2 (d + H))), stroke sqrt(16 H (d + H) / 3).
- ``"exact"``: Goring's method applied to the fully nonlinear solitary wave (Clamond & Dutykh
  2013, :mod:`~sphwave.physics.solitary_exact`), its exact eta and celerity: the paddle
  displaces exactly the wave's volume flux, and the wave it makes is the exact one but for the
  piston's approximation (a velocity uniform over depth). Solved by quadrature in
  :mod:`~sphwave.physics.paddle_exact`, which also chooses the start (eta = 2.0e-3 H at the
  paddle, as the other laws) and gives the stroke (the wave's volume within the motion / d)
  and duration; H/d in [0.001, 0.8].

The core solves the implicit laws (``motion/goring.rs``, ``motion/guizien_barthelemy.rs``) and
interpolates the exact law's samples (``motion/tabulated.rs``, the motion spec
``{"law": "table", "time": ..., "displacement": ..., "velocity": ...}``); a run names the law
in the Engine's motion spec (:func:`motion_spec`) and :func:`motion` asks the core for X_p and
U_p. Heights and depths in m, times in s.
"""

from __future__ import annotations

import math
from typing import Any

from .._core import goring_motion, rayleigh_motion, table_motion
from .constants import GRAVITY
from .paddle_exact import check_height, exact_paddle
from .solitary import celerity, k_boussinesq, kappa_rayleigh

LAWS = ("goring", "rayleigh", "exact")
"""Names of the piston laws (``Case.paddle``)."""

DECAY = 3.8
"""k lambda: the wave starts lambda = DECAY / k ahead of its crest (dimensionless)."""

_MOTIONS = {"goring": goring_motion, "rayleigh": rayleigh_motion}


def _check(law: str) -> None:
    if law not in LAWS:
        raise ValueError(f"paddle law must be one of {LAWS}, got {law!r}")


def check(law: str, wave_height: float, depth: float) -> None:
    """ValueError unless ``law`` is a piston law that can make the wave of height H (m) in
    depth d (m): the exact law needs H/d in [0.001, 0.8], the exact wave's range."""
    _check(law)
    if law == "exact":
        check_height(wave_height, depth)


def shape_parameter(law: str, wave_height: Any, depth: Any) -> Any:
    """The sech^2 law's k (1/m): Boussinesq's k for ``"goring"``, Rayleigh's kappa for
    ``"rayleigh"`` (:mod:`~sphwave.physics.solitary`). The exact wave is no sech^2 and has
    none (ValueError)."""
    _check(law)
    if law == "exact":
        raise ValueError("the exact solitary wave has no sech^2 shape parameter")
    if law == "rayleigh":
        return kappa_rayleigh(wave_height, depth)
    return k_boussinesq(wave_height, depth)


def stroke(law: str, wave_height: float, depth: float) -> float:
    """Total paddle stroke S = 2 H / (k d) (m): sqrt(16 H d / 3) for Goring, sqrt(16 H (d + H)
    / 3) for Rayleigh; for the exact law, X_final = (the exact wave's volume within the motion)
    / d (floats)."""
    check(law, wave_height, depth)
    if law == "exact":
        return exact_paddle(wave_height, depth).stroke
    d_eff = depth + wave_height if law == "rayleigh" else depth
    return math.sqrt(16.0 * wave_height * d_eff / 3.0)


def motion_duration(law: str, wave_height: float, depth: float, gravity: float = GRAVITY) -> float:
    """Duration of the paddle motion T = 2 (3.8 + H/d) / (k c) (s), c = sqrt(g (d + H)); for
    the exact law, T = (2 lambda + S) / c with the exact c, after which the paddle rests."""
    check(law, wave_height, depth)
    if law == "exact":
        return exact_paddle(wave_height, depth, gravity).duration
    k = shape_parameter(law, wave_height, depth)
    return float(2.0 * (DECAY + wave_height / depth) / (k * celerity(wave_height, depth, gravity)))


def motion_spec(
    law: str, wave_height: float, depth: float, gravity: float = GRAVITY
) -> dict[str, Any]:
    """Engine motion spec (dict) moving the paddle by ``law`` for wave height H and depth d:
    the exact law's is its table of samples (``{"law": "table", ...}``), rebuilt bit for bit
    from (H, d, g), so that a restarted run moves the paddle as the first did."""
    check(law, wave_height, depth)
    if law == "exact":
        table = exact_paddle(wave_height, depth, gravity)
        return {
            "law": "table",
            "time": table.time.tolist(),
            "displacement": table.displacement.tolist(),
            "velocity": table.velocity.tolist(),
        }
    return {"law": law, "wave_height": wave_height, "depth": depth, "gravity": gravity}


def motion(
    law: str, t: float, wave_height: float, depth: float, gravity: float = GRAVITY
) -> tuple[float, float]:
    """Paddle displacement X_p (m) and velocity U_p (m/s) at time ``t`` (s), from the core's
    solution of the implicit law (Newton's method to machine precision), or its interpolation
    of the exact law's samples."""
    check(law, wave_height, depth)
    if law == "exact":
        table = exact_paddle(wave_height, depth, gravity)
        x, u = table_motion(
            t, table.time.tolist(), table.displacement.tolist(), table.velocity.tolist()
        )
        return float(x), float(u)
    x, u = _MOTIONS[law](t, wave_height, depth, gravity)
    return float(x), float(u)
