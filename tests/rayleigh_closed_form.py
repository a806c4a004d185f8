"""Guizien & Barthelemy's (2002) Rayleigh-type piston law solved in pure Python: the tests'
independent check of the core's ``rayleigh_motion`` (docs/formulation.md, "Wave makers"), as
tests/goring_closed_form.py is for Goring's law. Written out here, not taken from the package."""

from __future__ import annotations

import math

__all__ = ["motion"]


def motion(t: float, h: float, d: float, g: float = 9.81) -> tuple[float, float]:
    """Guizien & Barthelemy (2002)'s Rayleigh-type piston, solved here by Newton's method:
    X = (H / (kappa d)) [tanh(kappa (c t - X - lambda)) + tanh(kappa lambda)],
    U = c (H/d) / (cosh^2(kappa (c t - X - lambda)) + H/d), kappa = sqrt(3H / (4 d^2 (d + H))),
    c = sqrt(g (d + H)), lambda = 3.8 / kappa: (X (m), U (m/s))."""
    kappa = math.sqrt(3 * h / (4 * d**2 * (d + h)))
    c = math.sqrt(g * (d + h))
    lam, a = 3.8 / kappa, h / (kappa * d)
    x = 0.0
    for _ in range(200):
        theta = kappa * (c * t - x - lam)
        step = (x - a * (math.tanh(theta) + math.tanh(kappa * lam))) / (
            1 + a * kappa / math.cosh(theta) ** 2
        )
        x -= step
        if abs(step) < 1e-16:
            break
    theta = kappa * (c * t - x - lam)
    return x, (c * h / d) / (math.cosh(theta) ** 2 + h / d)
