"""The linear dispersion relation of surface gravity waves (docs/formulation.md, "Wave makers").

    omega^2 = g k tanh(k d)

(Airy 1845; Dean & Dalrymple 1991, Water Wave Mechanics for Engineers and Scientists, World
Scientific, ch. 3), omega the angular frequency (rad/s), k the wave number (rad/m), d the
still-water depth (m), g gravity (m/s^2). :func:`wave_number` solves it for k exactly (Newton's
method to machine precision, any kd); :func:`angular_frequency` is the forward relation.
Functions take floats or numpy arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .constants import GRAVITY

_MAX_NEWTON = 50


def _check_positive(name: str, value: Any, unit: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr) & (arr > 0.0)):
        raise ValueError(f"{name} must be a finite number > 0 ({unit}), got {value!r}")
    return arr


def angular_frequency(k: Any, depth: Any, gravity: float = GRAVITY) -> Any:
    """omega = sqrt(g k tanh(k d)) (rad/s) of a linear wave of wave number k (rad/m) in depth d
    (m) (Dean & Dalrymple 1991, ch. 3)."""
    return np.sqrt(gravity * np.asarray(k) * np.tanh(np.asarray(k) * np.asarray(depth)))


def wave_number(omega: Any, depth: Any, gravity: float = GRAVITY) -> Any:
    """The wave number k (rad/m) with omega^2 = g k tanh(k d), for angular frequency omega
    (rad/s) and depth d (m), to machine precision.

    In y = k d and x = omega^2 d / g the relation is y tanh y = x, whose root is unique
    (f(y) = y tanh y - x increases, f'(y) = tanh y + y sech^2 y > 0) and at least sqrt(x)
    (tanh y <= y). Newton's iteration on f starts from Fenton & McKee's (1990, Coastal Eng.
    14, 499-513) explicit approximation y0 = x coth(x^(3/4))^(2/3) (within 1.5 % of the
    root, where Newton converges quadratically) and stops when the step is below 4 eps y (at
    most 50 iterations; 3-5 in practice). Deep water (y tanh y = y in floating
    point) gives k = omega^2 / g, shallow water k = omega / sqrt(g d).
    """
    w = _check_positive("omega", omega, "rad/s")
    d = _check_positive("depth", depth, "m")
    _check_positive("gravity", gravity, "m/s^2")
    x = w * w * d / gravity
    y = x / np.tanh(x**0.75) ** (2.0 / 3.0)
    y = np.maximum(y, np.sqrt(x))  # the root is >= sqrt(x)
    for _ in range(_MAX_NEWTON):
        th = np.tanh(y)
        step = (y * th - x) / (th + y * (1.0 - th * th))
        y = y - step
        if np.all(np.abs(step) <= 4.0 * np.finfo(float).eps * y):
            break
    k = y / d
    return float(k) if np.ndim(k) == 0 else k
