"""The variance density spectrum of an irregular record and its parameters (docs/formulation.md,
"Measurements").

- Welch's (1967, IEEE Trans. Audio Electroacoust. 15(2), 70-73) estimate: the record is cut
  into segments of ``segment`` samples overlapping by half, each detrended (mean) and Hann
  windowed; the one-sided periodograms are averaged (scipy.signal.welch, density scaling, so
  that the integral of S df is the record's variance). ``segment`` equal to the record's length
  gives the single (windowed) periodogram.
- Spectral moments m_n = integral of f^n S df (m^2 Hz^n) by the trapezoidal rule,
  Hm0 = 4 sqrt(m0) (:func:`sphwave.physics.spectra.significant_height`), the peak period
  Tp = 1/fp with fp the frequency of the spectrum's maximum (IAHR 1989; Goda 2000, sec. 2.2),
  and the mean period Tm01 = m0/m1.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import integrate, signal

from ...physics.spectra import significant_height


@dataclass(frozen=True)
class Spectrum:
    """A one-sided variance density spectrum."""

    frequency: NDArray[np.float64]
    """Frequencies f (Hz), from 0 in steps of 1 / (segment dt)."""
    density: NDArray[np.float64]
    """Variance density S(f) (m^2/Hz)."""

    def moment(self, n: int, band: tuple[float, float] | None = None) -> float:
        """Spectral moment m_n = integral of f^n S(f) df (m^2 Hz^n) over ``band`` (Hz; default
        all frequencies), trapezoidal rule."""
        f, s = self.frequency, self.density
        if band is not None:
            keep = (f >= band[0]) & (f <= band[1])
            f, s = f[keep], s[keep]
        return float(integrate.trapezoid(f**n * s, f))

    @property
    def hm0(self) -> float:
        """Spectral significant wave height Hm0 = 4 sqrt(m0) (m)."""
        return float(significant_height(self.moment(0)))

    @property
    def peak_frequency(self) -> float:
        """fp (Hz): the frequency of the largest S."""
        return float(self.frequency[int(np.argmax(self.density))])

    @property
    def tp(self) -> float:
        """Peak period Tp = 1/fp (s)."""
        return 1.0 / self.peak_frequency

    @property
    def tm01(self) -> float:
        """Mean period Tm01 = m0 / m1 (s)."""
        return self.moment(0) / self.moment(1)


def welch(eta: Any, dt: float, segment: int) -> Spectrum:
    """Welch's estimate of the spectrum of a record eta (m, 1-D, sampled every ``dt`` s) from
    Hann-windowed segments of ``segment`` samples overlapping by half (frequency resolution
    1 / (segment dt) Hz; about 2 n / segment - 1 segments averaged, each adding two degrees of
    freedom to the estimate's chi-squared distribution)."""
    eta = np.asarray(eta, dtype=float)
    if eta.ndim != 1 or eta.size < 8:
        raise ValueError(f"eta must be a 1-D record of at least 8 samples, got {eta.shape}")
    if not np.all(np.isfinite(eta)):
        raise ValueError("eta must be finite (a gauge that lost the surface gives NaN)")
    if not (np.isfinite(dt) and dt > 0.0):
        raise ValueError(f"dt must be a finite number > 0 (s), got {dt!r}")
    if not (isinstance(segment, (int, np.integer)) and 8 <= segment <= eta.size):
        raise ValueError(
            f"segment must be an integer number of samples in [8, {eta.size}], got {segment!r}"
        )
    f, s = signal.welch(
        eta,
        fs=1.0 / dt,
        window="hann",
        nperseg=int(segment),
        detrend="constant",
        scaling="density",
    )
    return Spectrum(frequency=f, density=s)
