"""Incident and reflected waves from three gauges: the least-squares method of Mansard & Funke
(1980), Proc. 17th Int. Conf. Coastal Eng., ASCE, 154-172 (docs/formulation.md,
"Measurements").

At each frequency f_n of the records' discrete Fourier transform, the complex amplitude at
gauge p (position x_p, m) is modelled as an incident wave travelling towards +x and a reflected
one towards -x, each with the wave number k_n of the linear dispersion relation:

    B_p = Z_I exp(-i k x_p) + Z_R exp(+i k x_p) + noise_p,        p = 1, 2, 3

(eta = Re sum Z exp(i (omega t -+ k x)); numpy's FFT sign convention). Z_I and Z_R minimise
sum_p |noise_p|^2, i.e. they solve the 2 x 2 normal equations

    [ 3               sum e^(2ikx_p) ] [Z_I]   [ sum B_p e^(+ikx_p) ]
    [ sum e^(-2ikx_p) 3              ] [Z_R] = [ sum B_p e^(-ikx_p) ],

Mansard & Funke's least-squares equations written with absolute positions instead of the
spacings x_12, x_13 (the same solution; the phases of Z are referred to x = 0). The determinant,
9 - |sum e^(2ikx_p)|^2, vanishes when all spacings are multiples of half a wavelength; the
authors recommend x_12 = L/10, L/6 < x_13 < L/3, x_13 != L/5 and 3L/10, L the wavelength of
the peak. Frequencies with a determinant below ``min_determinant`` are left out (NaN). The
reflection coefficient is Kr = sqrt(E_R / E_I), E = sum of |Z|^2 over the frequencies kept.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...physics.constants import GRAVITY
from ...physics.dispersion import wave_number
from ...physics.spectra import significant_height


@dataclass(frozen=True)
class Reflection:
    """The decomposition of three gauge records into incident and reflected waves."""

    frequency: NDArray[np.float64]
    """Frequencies f_n (Hz) of the discrete Fourier transform kept (in the band, well posed)."""
    incident: NDArray[np.complex128]
    """Incident complex amplitude Z_I (m) at each frequency, phase referred to x = 0:
    the incident wave is |Z_I| cos(2 pi f t - k x + arg Z_I)."""
    reflected: NDArray[np.complex128]
    """Reflected complex amplitude Z_R (m) at each frequency: |Z_R| cos(2 pi f t + k x +
    arg Z_R)."""

    @property
    def coefficient(self) -> float:
        """Reflection coefficient Kr = sqrt(sum |Z_R|^2 / sum |Z_I|^2) (dimensionless) over the
        frequencies kept."""
        energy_r = np.sum(np.abs(self.reflected) ** 2)
        return float(np.sqrt(energy_r / np.sum(np.abs(self.incident) ** 2)))

    @property
    def incident_hm0(self) -> float:
        """Incident Hm0 = 4 sqrt(m0) (m), m0 = sum |Z_I|^2 / 2 the incident variance: for a
        regular wave of height H on a Fourier bin, sqrt(2) H."""
        return float(significant_height(np.sum(np.abs(self.incident) ** 2) / 2.0))

    @property
    def reflected_hm0(self) -> float:
        """Reflected Hm0 (m), as :attr:`incident_hm0`."""
        return float(significant_height(np.sum(np.abs(self.reflected) ** 2) / 2.0))


def _amplitudes(eta: NDArray[np.float64]) -> NDArray[np.complex128]:
    """One-sided complex amplitudes of records eta[..., n] (m): a cos(2 pi f t + phi) on a
    Fourier bin gives a e^(i phi) (the mean and the Nyquist bin are not waves; they are kept
    but never in a band above 0)."""
    n = eta.shape[-1]
    return 2.0 * np.fft.rfft(eta - eta.mean(axis=-1, keepdims=True), axis=-1) / n


def mansard_funke(
    eta: Any,
    positions: Any,
    dt: float,
    depth: float,
    band: tuple[float, float] | None = None,
    min_determinant: float = 0.1,
    gravity: float = GRAVITY,
) -> Reflection:
    """Split three gauge records into incident and reflected waves (Mansard & Funke 1980).

    ``eta`` (m): shape (3, n), the surface elevation at the three gauges, sampled every ``dt``
    (s) over the same instants (a record of a whole number of periods of each component is
    exact; otherwise leakage between Fourier bins limits the accuracy). ``positions`` (m): the
    three gauges' x, increasing away from the paddle or not, distinct. ``depth`` (m): the
    still-water depth at the gauges. ``band`` (Hz): the frequencies analysed, (f_min, f_max),
    default all frequencies above 0 (excluding the Nyquist one). ``min_determinant``
    (dimensionless, in (0, 9)): frequencies whose normal equations' determinant is below it are
    left out (see the module's text).
    """
    eta = np.asarray(eta, dtype=float)
    x = np.asarray(positions, dtype=float)
    if eta.ndim != 2 or eta.shape[0] != 3 or eta.shape[1] < 4:
        raise ValueError(f"eta must have shape (3, n) with n >= 4, got {eta.shape}")
    if not np.all(np.isfinite(eta)):
        raise ValueError("eta must be finite (a gauge that lost the surface gives NaN)")
    if x.shape != (3,) or not np.all(np.isfinite(x)) or len(set(x.tolist())) != 3:
        raise ValueError(f"positions must be three distinct finite x (m), got {positions!r}")
    if not (np.isfinite(dt) and dt > 0.0):
        raise ValueError(f"dt must be a finite number > 0 (s), got {dt!r}")
    if not (0.0 < min_determinant < 9.0):
        raise ValueError(f"min_determinant must be in (0, 9), got {min_determinant!r}")
    n = eta.shape[1]
    f = np.fft.rfftfreq(n, dt)
    lo, hi = band if band is not None else (0.0, np.inf)
    if not (0.0 <= lo < hi):
        raise ValueError(f"band must be (f_min, f_max) with 0 <= f_min < f_max (Hz), got {band!r}")
    keep = (f > lo) & (f <= hi) & (f > 0.0) & (np.arange(f.size) < n / 2)
    f = f[keep]
    b = _amplitudes(eta)[:, keep]
    k = wave_number(2.0 * np.pi * f, depth, gravity) if f.size else np.zeros(0)
    e = np.exp(1j * np.outer(x, k))  # e^(+ikx_p), shape (3, m)
    s2 = np.sum(e**2, axis=0)  # sum e^(2ikx_p)
    det = 9.0 - np.abs(s2) ** 2
    r1 = np.sum(b * e, axis=0)  # sum B_p e^(+ikx_p)
    r2 = np.sum(b * np.conj(e), axis=0)  # sum B_p e^(-ikx_p)
    ok = det >= min_determinant
    with np.errstate(divide="ignore", invalid="ignore"):
        zi = (3.0 * r1 - s2 * r2) / det
        zr = (3.0 * r2 - np.conj(s2) * r1) / det
    return Reflection(frequency=f[ok], incident=zi[ok], reflected=zr[ok])
