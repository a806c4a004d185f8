"""Linear and second-order theory of the piston wave maker for periodic waves
(docs/formulation.md, "Wave makers").

A piston in depth d (m) moving as X(t) = (S/2) sin(omega t + delta) makes, far from the
paddle, the progressive wave eta = (H/2) cos(k x - omega t - delta) with k the root of the
dispersion relation (:mod:`~sphwave.physics.dispersion`) and

    H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) = 2 sinh^2 kd / (sinh kd cosh kd + kd)

(Biesel & Suquet 1951, La Houille Blanche 6(2); Dean & Dalrymple 1991, Water Wave Mechanics for
Engineers and Scientists, ch. 6): kd in shallow water (the long-wave volume balance
H/S = kd), 2 in deep water.

Second order (Madsen 1971, J. Geophys. Res. 76(36), 8672-8683): adding

    X2(t) = (H^2 / (32 d)) (3 cosh kd / sinh^3 kd - 2 / m1) sin(2 omega t + 2 delta),
    m1 = H / S (the first-order transfer function),

to the first-order stroke makes the Stokes second-order wave without the spurious free second
harmonic, in the approximation the expression embodies (it follows exactly from it; Madsen's
own derivation was not read): the second-order paddle condition u2 + X1 du1/dx = dX2/dt (at
x = 0) is balanced in its depth integral, with u2 the Stokes bound harmonic alone and the
first-order evanescent modes neglected (the full theory, with those terms and the depth
profile of the free wave, is Schaffer 1996, Ocean Eng. 23(1), 47-88; not implemented). The
first term is the depth-integrated flux of the bound harmonic, amplitude
a2 = (k a^2 / 4) cosh kd (2 + cosh 2kd) / sinh^3 kd (a = H/2), the second, -2/m1, that of
X1 du1/dx (tests/physics/test_madsen.py rederives it so, sign and sine phase included). The
same expression in the same convention (e1 = (S0/2) sin(omega t + delta),
e2 = H^2/(32 d) (3 cosh kd / sinh^3 kd - 2/m1) sin(2 omega t + 2 delta)) is written out in
public MATLAB theory scripts for DualSPHysics' second-order piston (Altomare et al. 2017,
Coastal Eng. 127, 37-54), whose documentation (wiki "3. SPH formulation", 3.9.2) also gives
Madsen's limit H L^2 / d^3 < 8 pi^2 / 3. Madsen's paper itself was not consulted. The
neglected evanescent terms matter most where the piston fits the wave's velocity profile
worst, i.e. at large kd (Schaffer 1996, abstract).

The first-order near field itself, the evanescent modes in front of the piston (Havelock 1929),
is :func:`piston_near_field`: the core's sum, which active absorption's ``awas_target = "full"``
adds to its target.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .._core import piston_near_field as _core_near_field
from .._core import piston_transfer as _core_transfer
from .constants import GRAVITY

_TRANSFER = np.frompyfunc(_core_transfer, 1, 1)


def piston_transfer(kd: Any) -> Any:
    """Height-to-stroke ratio H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) (dimensionless) of a
    piston wave maker for the dimensionless depth kd (Biesel & Suquet 1951; Dean & Dalrymple
    1991, ch. 6), elementwise; a float for a scalar. The core's function
    (``sphwave._core.piston_transfer``, the one its active absorption's matched gain uses): 2
    sinh^2 kd / (sinh kd cosh kd + kd) (the same ratio, no cancellation at small kd) and 2 tanh
    kd past kd = 20 (no overflow; 2 to machine precision there)."""
    kd = np.asarray(kd, dtype=float)
    if not np.all(np.isfinite(kd) & (kd > 0.0)):
        raise ValueError(f"kd must be a finite number > 0 (dimensionless), got {kd!r}")
    ratio = np.asarray(_TRANSFER(kd), dtype=np.float64)
    return float(ratio) if ratio.ndim == 0 else ratio


def piston_near_field(omega: float, depth: float, x: float, gravity: float = GRAVITY) -> float:
    """The near field of a piston moving as X = a sin(omega t) in depth d (m): its evanescent
    modes' surface elevation x (m) in front of the face, a sin(omega t) sum_n m_n exp(-k_n x)
    with m_n = 4 sin^2 k_n d / (2 k_n d + sin 2 k_n d) and omega^2 = -g k_n tan k_n d, k_n d
    in ((n - 1/2) pi, n pi) (Havelock 1929; Dean & Dalrymple 1991, ch. 6; docs/formulation.md,
    "Wave makers"); returns the sum (dimensionless, per unit of displacement, in phase with
    it), to 1e-8 of its first term. The core's function
    (``sphwave._core.piston_near_field``, the one its active absorption's full target uses)."""
    values = {"omega": omega, "depth": depth, "x": x, "gravity": gravity}
    for name, value in values.items():
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if not (number and math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return float(_core_near_field(float(omega), float(depth), float(gravity), float(x)))


def stokes_second_harmonic(height: Any, k: Any, depth: Any) -> Any:
    """Amplitude a2 (m) of the bound second harmonic of Stokes' second-order wave of height H
    (m), wave number k (rad/m) in depth d (m): a2 = (k H^2 / 16) cosh kd (2 + cosh 2kd) /
    sinh^3 kd (Stokes 1847; Dean & Dalrymple 1991), eta = (H/2) cos theta + a2 cos 2 theta."""
    kd = np.asarray(k) * np.asarray(depth)
    return (
        np.asarray(k)
        * np.asarray(height) ** 2
        / 16.0
        * np.cosh(kd)
        * (2.0 + np.cosh(2.0 * kd))
        / np.sinh(kd) ** 3
    )


def madsen_second_order_stroke(height: Any, k: Any, depth: Any) -> Any:
    """Amplitude X2 (m) of the second-order paddle displacement X2 sin(2 omega t + 2 delta) of a
    piston making the regular wave of height H (m), wave number k (rad/m) in depth d (m)
    without a free second harmonic (Madsen 1971, in its depth-integrated approximation; see
    the module docstring), with the first-order stroke (S/2) sin(omega t + delta):

        X2 = (H^2 / (32 d)) (3 cosh kd / sinh^3 kd - 2 / m1),   m1 = H/S = piston_transfer(kd).

    Positive in shallow water (the bound harmonic dominates; 3 H^2 / (32 d (kd)^3) - H^2 /
    (16 d kd) to leading orders), it changes sign at kd = 1.1566 and tends to -H^2 / (32 d) in
    deep water (3 cosh kd / sinh^3 kd -> 0, m1 -> 2)."""
    kd = np.asarray(k) * np.asarray(depth)
    m1 = piston_transfer(kd)
    return (
        np.asarray(height) ** 2
        / (32.0 * np.asarray(depth))
        * (3.0 * np.cosh(kd) / np.sinh(kd) ** 3 - 2.0 / m1)
    )
