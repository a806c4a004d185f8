"""Goring's (1978) piston law solved in pure Python: the tests' independent check of the core.

The core solves the implicit law by Newton's method from the explicit value (``motion/goring.rs``);
:func:`motion` here solves it from X = 0 with its own tolerance, so that the two agree only if
both are right (docs/formulation.md, "Wave makers"). ``celerity``, ``stroke`` and
``motion_duration`` are the package's own (``sphwave.physics``, law "goring"), under the names
the tests use.
"""

from __future__ import annotations

import math
from functools import partial

from sphwave.physics import paddle
from sphwave.physics.constants import GRAVITY
from sphwave.physics.solitary import celerity

__all__ = ["celerity", "motion", "motion_duration", "stroke"]

stroke = partial(paddle.stroke, "goring")
motion_duration = partial(paddle.motion_duration, "goring")


def motion(
    t: float, wave_height: float, depth: float, gravity: float = GRAVITY
) -> tuple[float, float]:
    """Paddle displacement X_p (m) and velocity U_p (m/s) at time ``t`` (s).

    Solves X_p = (H / (k d)) [tanh(k (c t - X_p - lambda)) + tanh(k lambda)] by Newton's method
    to machine precision, k = sqrt(3 H / (4 d^3)), c = sqrt(g (d + H)), lambda = 3.8 / k;
    U_p = (c H / d) / (cosh^2(theta) + H/d) with theta = k (c t - X_p - lambda).
    """
    k = math.sqrt(3.0 * wave_height / (4.0 * depth**3))
    c = math.sqrt(gravity * (depth + wave_height))
    lam = 3.8 / k
    a = wave_height / (k * depth)
    x = 0.0
    for _ in range(100):
        theta = k * (c * t - x - lam)
        f = x - a * (math.tanh(theta) + math.tanh(k * lam))
        df = 1.0 + a * k / math.cosh(theta) ** 2
        step = f / df
        x -= step
        if abs(step) <= 1e-15 * max(1.0, abs(x)):
            break
    theta = k * (c * t - x - lam)
    u = (c * wave_height / depth) / (math.cosh(theta) ** 2 + wave_height / depth)
    return x, u
