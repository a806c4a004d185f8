"""The first and second harmonics of a regular wave along a flume, the second split into its
bound and free parts (docs/formulation.md, "Measurements").

A regular wave of angular frequency omega made by a piston is, to second order, a first
harmonic travelling with the wave number k of the linear dispersion relation, the Stokes bound
second harmonic phase-locked to it (2 omega, wave number 2 k), and a free second harmonic
(2 omega, the wave number k2 of the dispersion relation at 2 omega: (2 omega)^2 = g k2 tanh k2 d)
that a first-order paddle emits and Madsen's (1971) second-order motion suppresses. Their sum
beats along the flume with the length 2 pi / (k2 - 2 k).

With the complex amplitudes at each gauge p (position x_p, m) from the harmonic fit
eta_p = c_p + Re(B_p e^(i omega t)) (:func:`~sphwave.analysis.waves.crossing.harmonic`, a
record of whole periods), the model along the gauges is

    B_p(omega)   = A_1 e^(-i k x_p)   + R_1 e^(+i k x_p)        (incident, reflected),
    B_p(2 omega) = A_b e^(-i 2k x_p)  + A_f e^(-i k2 x_p)       (bound, free),

each solved by linear least squares over the gauges (:func:`fit_wave_numbers`): Mansard &
Funke's (1980, Proc. 17th ICCE, 154-172) least-squares separation of waves of known wave
numbers, with the bound and free second harmonics in place of the incident and reflected
waves. Bound and free harmonics, incident and reflected, are separated this way by Lykke
Andersen, Eldrup & Clavero (2019, J. Mar. Sci. Eng. 7(2), 39; their abstract was read, not
their equations). The reflected second harmonics and the 2 omega interaction of the incident
and reflected first harmonics (order |R_1 / A_1| a2) are not in the model: the fit is meant
for a flume with an absorbing end. The wave numbers are the dispersion relation's, or, with
``measure_wave_numbers``, the ones that fit best near them (:func:`harmonics`). Phases refer
to x = 0 (the paddle's rest position in a sphwave tank). Stokes' bound amplitude for the
measured first harmonic is a2 = (k H^2 / 16) cosh kd (2 + cosh 2kd) / sinh^3 kd, H = 2 |A_1|
(:func:`sphwave.physics.wavemaker.stokes_second_harmonic`), in phase with the first harmonic
squared: arg A_b = 2 arg A_1.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import optimize

from ...physics.constants import GRAVITY
from ...physics.dispersion import wave_number
from ...physics.wavemaker import stokes_second_harmonic
from .crossing import harmonic


def fit_wave_numbers(
    amplitudes: Any, positions: Any, wave_numbers: Any, min_eigenvalue: float = 0.05
) -> tuple[NDArray[np.complex128], float]:
    """Complex amplitudes Z_j (m) of waves exp(i (omega t - k_j x)) whose sum best fits, in
    least squares, the complex amplitudes B_p (m) measured at the positions x_p (m):
    B_p = sum_j Z_j e^(-i k_j x_p) (a wave travelling towards -x has k_j < 0). Returns Z and
    the rms misfit (m) sqrt(mean |B_p - sum_j Z_j e^(-i k_j x_p)|^2).

    The problem is well posed when the waves' patterns along the gauges differ: the Gram matrix
    G = M^H M / P of the design matrix M_pj = e^(-i k_j x_p) (unit diagonal) must have its
    smallest eigenvalue at least ``min_eigenvalue`` (dimensionless, in (0, 1]); for two waves
    it is 1 - |mean_p e^(i (k_1 - k_2) x_p)|, near 1 when the gauges span many beat lengths
    2 pi / |k_1 - k_2|, 0 when they all lie at one phase of the beat.
    """
    b = np.asarray(amplitudes, dtype=complex)
    x = np.asarray(positions, dtype=float)
    k = np.asarray(wave_numbers, dtype=float)
    if x.ndim != 1 or b.shape != x.shape:
        raise ValueError(
            f"amplitudes and positions must be 1-D of one length (one per gauge), got shapes "
            f"{b.shape} and {x.shape}"
        )
    if k.ndim != 1 or k.size < 1 or not np.all(np.isfinite(k)):
        raise ValueError(f"wave_numbers must be a 1-D array of finite k (rad/m), got {k!r}")
    if not (np.all(np.isfinite(x)) and np.unique(x).size == x.size and x.size > k.size):
        raise ValueError(
            f"positions must be finite, distinct x (m), more of them than wave numbers "
            f"({k.size}), got {x.size}"
        )
    if not np.all(np.isfinite(b)):
        raise ValueError("amplitudes must be finite (a gauge that lost the surface gives NaN)")
    if not (0.0 < min_eigenvalue <= 1.0):
        raise ValueError(f"min_eigenvalue must be in (0, 1], got {min_eigenvalue!r}")
    m = np.exp(-1j * np.outer(x, k))
    smallest = float(np.linalg.eigvalsh(m.conj().T @ m / x.size)[0])
    if smallest < min_eigenvalue:
        raise ValueError(
            f"the gauges at positions {x.min():g}-{x.max():g} m do not separate the wave "
            f"numbers {k.tolist()} rad/m: the Gram matrix's smallest eigenvalue is "
            f"{smallest:.3g} < min_eigenvalue = {min_eigenvalue:g} (spread the gauges over "
            f"more of the beat length 2 pi / |k_i - k_j|)"
        )
    return _lstsq(b, x, k)


def _lstsq(
    b: NDArray[np.complex128], x: NDArray[np.float64], k: NDArray[np.float64]
) -> tuple[NDArray[np.complex128], float]:
    m = np.exp(-1j * np.outer(x, k))
    z, *_ = np.linalg.lstsq(m, b, rcond=None)
    return z, float(np.sqrt(np.mean(np.abs(b - m @ z) ** 2)))


def _best_wave_number(
    b: NDArray[np.complex128], x: NDArray[np.float64], basis: Any, centre: float, search: float
) -> float:
    """The wave number kappa in [(1 - search), (1 + search)] centre (rad/m) whose waves
    ``basis(kappa)`` fit B_p with the least misfit: a scan of 121 values, then Brent's bounded
    minimisation between the best one's neighbours (variable projection, Golub & Pereyra 1973,
    SIAM J. Numer. Anal. 10(2), 413-432: the amplitudes solved linearly at each kappa)."""
    grid = centre * np.linspace(1.0 - search, 1.0 + search, 121)
    cost = [_lstsq(b, x, np.asarray(basis(kappa)))[1] for kappa in grid]
    i = int(np.argmin(cost))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    res = optimize.minimize_scalar(
        lambda kappa: _lstsq(b, x, np.asarray(basis(kappa)))[1],
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": 1e-10 * centre},
    )
    return float(res.x)


@dataclass(frozen=True)
class Harmonics:
    """The first and second harmonics of a regular wave along the gauges; complex amplitudes
    (m) with phases referred to x = 0, each wave a |Z| cos(omega_n t -+ k_n x + arg Z)."""

    frequency: float
    """First-harmonic frequency f (Hz)."""
    depth: float
    """Still-water depth d (m)."""
    k: float
    """Wave number k (rad/m) of the dispersion relation at omega = 2 pi f."""
    k2: float
    """Wave number k2 (rad/m) of the dispersion relation at 2 omega (the free second harmonic)."""
    incident: complex
    """First harmonic towards +x, A_1 (m)."""
    reflected: complex
    """First harmonic towards -x, R_1 (m)."""
    bound: complex
    """Bound second harmonic A_b (m), wave number 2 k_first."""
    free: complex
    """Free second harmonic A_f (m), wave number k_free."""
    k_first: float
    """Wave number (rad/m) of the first harmonic in the fit (k, or the measured one); the bound
    harmonic's is 2 k_first."""
    k_free: float
    """Wave number (rad/m) of the free second harmonic in the fit (k2, or the measured one)."""
    misfit: tuple[float, float]
    """Rms misfit (m) of the fits at omega and at 2 omega (:func:`fit_wave_numbers`)."""

    @property
    def height(self) -> float:
        """First-harmonic height of the incident wave, 2 |A_1| (m)."""
        return 2.0 * abs(self.incident)

    @property
    def stokes_bound(self) -> float:
        """Stokes' bound second-harmonic amplitude a2 (m) for the height 2 |A_1| at kd."""
        return float(stokes_second_harmonic(self.height, self.k, self.depth))

    @property
    def bound_ratio(self) -> float:
        """|A_b| / a2 (dimensionless): 1 for Stokes' second order."""
        return abs(self.bound) / self.stokes_bound

    @property
    def bound_phase(self) -> float:
        """arg A_b - 2 arg A_1 (rad, in (-pi, pi]): 0 for Stokes' second order (crests
        sharpened, troughs flattened)."""
        return float(np.angle(self.bound * np.conj(self.incident) ** 2))


def harmonics(
    t: Any,
    eta: Any,
    positions: Any,
    frequency: float,
    depth: float,
    min_eigenvalue: float = 0.05,
    gravity: float = GRAVITY,
    measure_wave_numbers: bool = False,
    search: float = 0.15,
) -> Harmonics:
    """The incident and reflected first harmonic and the bound and free second harmonics of a
    regular wave of frequency f (Hz) in depth d (m), from the records eta[p, n] (m) at the
    gauges x_p (m, ``positions``, at least three) at times t (s, 1-D, equally spaced, a whole
    number of periods 1/f for an exact harmonic fit). ``min_eigenvalue``: see
    :func:`fit_wave_numbers` (both fits must be well posed at the theory's wave numbers).

    ``measure_wave_numbers`` (default False: k, 2 k and k2 of the dispersion relation): fit
    the wave numbers too, the first harmonic's k_first within ``search`` (relative, in
    (0, 0.5)) of k (the reflected wave at -k_first), then the free one's within ``search`` of
    k2 with the bound one at 2 k_first, each by the least misfit (variable projection). A
    model's waves travel at its own speeds: Stokes' third order makes a steep wave faster
    (k_first < k; 0.8 % at ka = 0.06, kd = 1) and a coarse resolution slows the short free
    wave (k_free > k2), and at the theory's wave numbers over several beat lengths such a
    shift moves the fitted amplitudes.
    """
    t, eta = np.asarray(t, dtype=float), np.asarray(eta, dtype=float)
    x = np.asarray(positions, dtype=float)
    if eta.ndim != 2 or x.shape != (eta.shape[0],) or x.size < 3:
        raise ValueError(
            f"eta must have shape (gauges, samples) with one position per gauge and at least "
            f"three gauges, got eta {eta.shape} and positions {x.shape}"
        )
    first = _complex_amplitudes(t, eta, frequency)  # checks t, eta and f > 0
    nyquist = 0.5 / float(t[1] - t[0])
    if not 2.0 * frequency < nyquist:
        raise ValueError(
            f"frequency must be a finite number > 0 (Hz) with 2 f below the Nyquist frequency "
            f"{nyquist:g} Hz, got {frequency!r}"
        )
    second = _complex_amplitudes(t, eta, 2.0 * frequency)
    omega = 2.0 * np.pi * frequency
    k = float(wave_number(omega, depth, gravity))
    k2 = float(wave_number(2.0 * omega, depth, gravity))
    if not (isinstance(measure_wave_numbers, bool) and 0.0 < search < 0.5):
        raise ValueError(
            f"measure_wave_numbers must be True or False and search in (0, 0.5), got "
            f"{measure_wave_numbers!r} and {search!r}"
        )
    z1, r1 = fit_wave_numbers(first, x, [k, -k], min_eigenvalue)
    z2, r2 = fit_wave_numbers(second, x, [2.0 * k, k2], min_eigenvalue)
    k_first, k_free = k, k2
    if measure_wave_numbers:
        k_first = _best_wave_number(first, x, lambda q: [q, -q], k, search)
        k_free = _best_wave_number(second, x, lambda q: [2.0 * k_first, q], k2, search)
        z1, r1 = _lstsq(first, x, np.array([k_first, -k_first]))
        z2, r2 = _lstsq(second, x, np.array([2.0 * k_first, k_free]))
    return Harmonics(
        frequency=float(frequency),
        depth=float(depth),
        k=k,
        k2=k2,
        incident=complex(z1[0]),
        reflected=complex(z1[1]),
        bound=complex(z2[0]),
        free=complex(z2[1]),
        k_first=k_first,
        k_free=k_free,
        misfit=(r1, r2),
    )


def _complex_amplitudes(
    t: NDArray[np.float64], eta: NDArray[np.float64], frequency: float
) -> NDArray[np.complex128]:
    """B_p = A_p e^(i phi_p) (m) of the fit eta_p = c_p + A_p cos(2 pi f t + phi_p)."""
    amp, phase = harmonic(t, eta, frequency)
    return np.asarray(amp) * np.exp(1j * np.asarray(phase))
