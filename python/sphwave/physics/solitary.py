"""The solitary wave: shape parameters, celerities and profile (docs/formulation.md, "Theory for
comparison").

All lengths in m, times in s; ``eps`` is H/d. Functions take floats or numpy (or xarray) arrays,
except :func:`long_wave_speed` (floats).

- First order (Boussinesq 1872; the wave Goring's piston makes): eta = H sech^2(k (x - c t)),
  k = sqrt(3 H / (4 d^3)), c = sqrt(g (d + H)).
- Rayleigh (1876), as used by Guizien & Barthelemy (2002), J. Hydraulic Res. 40(3), 321-331:
  the same profile with kappa = sqrt(3 H / (4 d^2 (d + H))).
- Grimshaw (1971), J. Fluid Mech. 46, 611-622, third order (as given by Fenton 1972, J. Fluid
  Mech. 53, 257-271): width parameter alpha d = sqrt(3 eps / 4) (1 - 5/8 eps + 71/128 eps^2);
  celerity c^2 / (g d) = 1 + eps - eps^2/20 - 3 eps^3/70.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .constants import GRAVITY


def long_wave_speed(depth: float, gravity: float = GRAVITY) -> float:
    """Speed of linear long waves in shallow water, sqrt(g d) (m/s), for depth d (m)."""
    return math.sqrt(gravity * depth)


def k_boussinesq(wave_height: Any, depth: Any) -> Any:
    """Boussinesq's (first-order) shape parameter k = sqrt(3 H / (4 d^3)) (1/m), the k of
    Goring's (1978) piston law, for wave height H and depth d (m)."""
    return np.sqrt(3.0 * wave_height / (4.0 * depth**3))


def kappa_rayleigh(wave_height: Any, depth: Any) -> Any:
    """Rayleigh's (1876) shape parameter kappa = sqrt(3 H / (4 d^2 (d + H))) (1/m), the k of
    Guizien & Barthelemy's (2002) piston law."""
    return np.sqrt(3.0 * wave_height / (4.0 * depth**2 * (depth + wave_height)))


def k_grimshaw(wave_height: Any, depth: Any) -> Any:
    """Grimshaw's (1971) third-order width parameter
    alpha = sqrt(3 eps / 4) (1 - 5/8 eps + 71/128 eps^2) / d (1/m)."""
    eps = wave_height / depth
    return np.sqrt(0.75 * eps) * (1.0 - 0.625 * eps + 71.0 / 128.0 * eps**2) / depth


def celerity(wave_height: Any, depth: Any, gravity: Any = GRAVITY) -> Any:
    """Solitary-wave celerity to first order, c = sqrt(g (d + H)) (m/s)."""
    return np.sqrt(gravity * (depth + wave_height))


def celerity_grimshaw(wave_height: Any, depth: Any, gravity: Any = GRAVITY) -> Any:
    """Third-order celerity c = sqrt(g d (1 + eps - eps^2/20 - 3 eps^3/70)) (m/s)."""
    eps = wave_height / depth
    return np.sqrt(gravity * depth * (1.0 + eps - eps**2 / 20.0 - 3.0 * eps**3 / 70.0))


def profile(
    x: ArrayLike, wave_height: float, k: float, x_crest: float = 0.0
) -> NDArray[np.float64]:
    """eta = H sech^2(k (x - x_crest)) (m); use ``x = c t`` (or k c for k and t for x) for a
    time series at a gauge."""
    arg = k * (np.asarray(x, dtype=float) - x_crest)
    return wave_height / np.cosh(np.clip(arg, -350.0, 350.0)) ** 2
