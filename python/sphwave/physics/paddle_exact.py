"""The piston law of the fully nonlinear solitary wave: Goring's (1978) method applied to the
exact wave of :mod:`~sphwave.physics.solitary_exact` (docs/formulation.md, "Wave makers").

The paddle moves with the depth-averaged velocity of the wave, dX/dt = c eta / (d + eta),
eta = eta_exact(s) at the paddle, s = c t - X - lambda the crest's position relative to it
(the wave runs towards +x), c the exact celerity. For a wave of permanent form this is the
exact volume flux: the flux through a section moving with the wave is c eta, and
(c - U) (d + eta) = c d through the paddle's, so the piston displaces the wave's own volume,
d dX = eta ds. (The piston's velocity is uniform over depth while the wave's is not: the law
matches the flux, not the velocity profile.)

The ODE is solved by quadrature. Since ds/dt = c - U = c d / (d + eta),

    t(s) = (s + lambda) / c + Q(s) / (c d),   X(s) = Q(s) / d,   U(s) = c eta(s) / (d + eta(s)),

with Q(s) the wave's volume per unit width from -lambda to s. On the exact wave's surface,
parametrised by the conformal coordinate alpha (units of d; s = d x(alpha), eta = d eta(alpha),
x_alpha = 1 + C eta), Q = d^2 int eta x_alpha d alpha is a cosine series integrated term by term
(its coefficients from the product eta x_alpha sampled on twice its band, exact for the
product of two band-limited series), so the samples are exact to the wave's 1e-14.

Start: the paddle starts (and stops) where eta = :data:`START_FRACTION` H at the paddle, the
Goring laws' sech^2(3.8) = 2.0e-3. The exact tail decays as exp(-kappa |x|), kappa d =
:func:`~sphwave.physics.solitary_exact.tail_rate` (0.954 at H/d = 0.5, against 2 k d = 1.22 for
Boussinesq's sech^2), so lambda is longer than 3.8 / k; the volume left outside |s| < lambda
is 2 START_FRACTION H / kappa (0.12 % of the wave's at H/d = 0.5), and halving START_FRACTION
would lengthen the motion by 2 ln(2) / (kappa c). Stroke S = X_final = (wave volume within
|s| < lambda) / d; duration T = (2 lambda + S) / c.

The samples are equally spaced in alpha (:data:`SPACING`: 1765 samples 1.1 to 3.0 ms apart
at d = 0.3 m, H/d = 0.5) and the core's tabulated piston (``motion/tabulated.rs``)
interpolates them by cubic Hermite (within 1e-9 of the stroke, tested at H/d = 0.1, 0.5, 0.7:
tests/physics/test_paddle_exact.py). Heights and depths in m,
times in s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from .constants import GRAVITY
from .solitary_exact import MAX_H_OVER_D, MIN_H_OVER_D, ExactWave, exact_wave, tail_rate

Array = NDArray[np.float64]

START_FRACTION = 1.0 / math.cosh(3.8) ** 2
"""eta at the paddle when it starts and stops, over H (dimensionless, 2.0e-3): that of the
Goring laws, sech^2(k lambda) with k lambda = 3.8."""

SPACING = 1.0 / 128.0
"""Spacing of the samples in the conformal coordinate alpha (units of d)."""

_CHUNK = 256


@dataclass(frozen=True)
class ExactPaddle:
    """The law's samples: ``time`` (s, from 0), ``displacement`` X (m, from 0) and
    ``velocity`` U (m/s); ``offset`` lambda (m), ``celerity`` c (m/s), ``tail_rate`` kappa
    (1/m), ``volume`` the whole wave's excess volume (m^2)."""

    time: Array
    displacement: Array
    velocity: Array
    offset: float
    celerity: float
    tail_rate: float
    volume: float

    @property
    def stroke(self) -> float:
        """Total stroke S = X_final (m)."""
        return float(self.displacement[-1])

    @property
    def duration(self) -> float:
        """Duration T of the motion (s), (2 lambda + S) / c."""
        return float(self.time[-1])


def _cos(alpha: Array, c: Array, k: Array) -> Array:
    """sum_m c_m cos(k_m alpha) at every alpha (direct sums in chunks; numpy's sums, not
    BLAS, whose threads stall on a loaded machine)."""
    out = np.empty(alpha.size)
    for lo in range(0, alpha.size, _CHUNK):
        out[lo : lo + _CHUNK] = (np.cos(np.outer(alpha[lo : lo + _CHUNK], k)) * c).sum(axis=1)
    return out


def _sin(alpha: Array, c: Array, k: Array) -> Array:
    """sum_m c_m sin(k_m alpha) at every alpha (direct sums, in chunks)."""
    out = np.empty(alpha.size)
    for lo in range(0, alpha.size, _CHUNK):
        out[lo : lo + _CHUNK] = (np.sin(np.outer(alpha[lo : lo + _CHUNK], k)) * c).sum(axis=1)
    return out


def _on_grid(c: Array, n: int, constant: float = 0.0) -> Array:
    """constant + sum_m c_m cos(2 pi m j / n) at j = 0 ... n - 1 (n > 2 len(c)), by one
    inverse FFT."""
    spectrum = np.zeros(n // 2 + 1)
    spectrum[: c.size] = 0.5 * n * c
    spectrum[0] = n * (c[0] + constant)
    return np.fft.irfft(spectrum, n)


class _Series:
    """eta(alpha), X(alpha) and q(alpha) = int_0^alpha eta x_alpha of one exact wave, summed
    from its cosine coefficients a_m (units of d)."""

    def __init__(self, wave: ExactWave) -> None:
        a = wave.coefficients
        top = int(np.nonzero(np.abs(a) > 1e-17 * wave.H)[0][-1]) + 1
        self.a = a[:top]
        self.k = 2.0 * math.pi * np.arange(top) / wave.length
        self.coth = np.ones(top)
        self.coth[1:] = 1.0 / np.tanh(self.k[1:])
        # eta x_alpha has modes up to 2 (top - 1) < 2 top: sampled exactly on 4 top points,
        # where both series are inverse FFTs of their coefficients (direct sums would take
        # (4 top) x top cosines: 25 s at H/d = 0.794, whose spectrum holds 12,847 modes)
        n = 4 * top
        product = _on_grid(self.a, n) * _on_grid(self.a * self.k * self.coth, n, 1.0 + self.a[0])
        spec = np.fft.rfft(product) / n
        self.b = 2.0 * spec.real[: 2 * top]
        self.b[0] = spec[0].real
        self.kb = 2.0 * math.pi * np.arange(2 * top) / wave.length

    def eta(self, alpha: Array) -> Array:
        """eta(alpha) = sum a_m cos(k_m alpha) (units of d)."""
        return _cos(alpha, self.a, self.k)

    def eta_slope(self, alpha: Array) -> Array:
        """d eta / d alpha (dimensionless)."""
        return -_sin(alpha, self.a * self.k, self.k)

    def x_alpha(self, alpha: Array) -> Array:
        """dX / d alpha = 1 + C eta = 1 + a_0 + sum_{m>0} a_m k_m coth(k_m) cos(k_m alpha)."""
        return 1.0 + self.a[0] + _cos(alpha, self.a * self.k * self.coth, self.k)

    def x(self, alpha: Array) -> Array:
        """X(alpha) = alpha (1 + a_0) + sum a_m coth(k_m) sin(k_m alpha) (units of d)."""
        return alpha * (1.0 + self.a[0]) + _sin(alpha, self.a * self.coth, self.k)

    def q(self, alpha: Array) -> Array:
        """int_0^alpha eta x_alpha d alpha (units of d^2), odd in alpha."""
        return alpha * self.b[0] + _sin(alpha, self.b[1:] / self.kb[1:], self.kb[1:])


def start_alpha(series: _Series, height: float, fraction: float = START_FRACTION) -> float:
    """alpha > 0 where eta = fraction * H on the wave's front (units of d): the first grid
    point of spacing 1/64 d below it, then Newton's method (eta decreases from the crest). The
    grid runs to twice the long-wave estimate arccosh(fraction^(-1/2)) / sqrt(3 H / 4) of that
    point (at least 60 d) within the series' half period: 62 d at H/d = 0.005 and 139 d at
    MIN_H_OVER_D, past a fixed 60 d."""
    estimate = math.acosh(1.0 / math.sqrt(fraction)) / math.sqrt(0.75 * height)
    reach = min(max(60.0, 2.0 * estimate), math.pi / float(series.k[1]))
    grid = np.arange(1, math.ceil(64 * reach)) / 64.0
    target = fraction * height
    below = np.nonzero(series.eta(grid) < target)[0]
    if below.size == 0:
        raise RuntimeError("the exact wave's tail did not fall to START_FRACTION H")
    alpha = float(grid[below[0]])
    last = math.inf
    for _ in range(50):
        one = np.array([alpha])
        step = float((series.eta(one)[0] - target) / series.eta_slope(one)[0])
        if abs(step) < 1e-15 * alpha or (abs(step) < 1e-12 * alpha and abs(step) >= last):
            # converged, or the steps stopped falling at the sums' rounding (a few ulp of
            # alpha: near the highest wave, H/d 0.78-0.8, they jitter there)
            return alpha - step if abs(step) < 1e-15 * alpha else alpha
        alpha -= step
        last = abs(step)
    raise RuntimeError("Newton's method did not find the exact paddle law's start")


def check_height(wave_height: float, depth: float) -> None:
    """ValueError unless H (m) and d (m) are finite and positive and H/d is in the exact
    wave's range."""
    for name, value in (("wave_height", wave_height), ("depth", depth)):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be a finite number > 0 (m), got {value!r}")
    ratio = wave_height / depth
    if not MIN_H_OVER_D <= ratio <= MAX_H_OVER_D:
        raise ValueError(
            f"paddle 'exact' needs wave_height / depth in [{MIN_H_OVER_D}, {MAX_H_OVER_D}] (the "
            f"exact solitary wave's range), got {ratio:.6g}"
        )


def exact_paddle(wave_height: float, depth: float, gravity: float = GRAVITY) -> ExactPaddle:
    """The samples of the exact law for wave height H (m) in depth d (m) (cached)."""
    check_height(wave_height, depth)
    return _exact_paddle(float(wave_height), float(depth), float(gravity))


@lru_cache(maxsize=16)
def _exact_paddle(wave_height: float, depth: float, gravity: float) -> ExactPaddle:
    wave = exact_wave(wave_height / depth)
    series = _Series(wave)
    edge = start_alpha(series, wave.H)
    n = math.ceil(2.0 * edge / SPACING)
    alpha = -edge + 2.0 * edge * np.arange(n + 1) / n
    alpha[-1] = edge  # exactly: both ends at eta = START_FRACTION H
    c = wave.froude * math.sqrt(gravity * depth)
    x, q = series.x(alpha), series.q(alpha)
    eta = series.eta(alpha)
    time = (depth / c) * ((x - x[0]) + (q - q[0]))
    return ExactPaddle(
        time=time,
        displacement=depth * (q - q[0]),
        velocity=c * eta / (1.0 + eta),
        offset=float(depth * x[-1]),
        celerity=c,
        tail_rate=tail_rate(wave.froude) / depth,
        volume=wave.volume() * depth**2,
    )
