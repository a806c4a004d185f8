"""Target wave spectra and the significant height of a spectrum (docs/formulation.md, "Wave
makers").

One-sided variance density spectra S(f) (m^2/Hz) of the surface elevation, f the frequency (Hz),
parametrised by the spectral significant wave height Hm0 (m) and the peak period Tp = 1/fp (s):

- :func:`significant_height`: Hm0 = 4 sqrt(m0), m0 = integral of S df (m^2) (Holthuijsen 2007,
  Waves in Oceanic and Coastal Waters, Cambridge, sec. 4.2.2);
- :func:`pierson_moskowitz`: S = (5/16) Hm0^2 fp^4 f^-5 exp(-5/4 (fp/f)^4) (Pierson &
  Moskowitz 1964, J. Geophys. Res. 69(24), 5181-5190, in the Hm0-Tp form of Bretschneider
  1959; Goda 2000, Random Seas and Design of Maritime Structures, World Scientific);
- :func:`jonswap`: the peak enhanced by gamma^r, r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)),
  sigma = 0.07 below fp and 0.09 above (Hasselmann et al. 1973, Dt. Hydrogr. Z. A8(12)),
  renormalised to the same Hm0.

Both spectra have m0 = Hm0^2 / 16 exactly (the Pierson-Moskowitz shape in closed form, the
JONSWAP normalisation by quadrature).
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
from scipy import integrate

SIGMA_BELOW = 0.07
"""JONSWAP peak width sigma for f <= fp (dimensionless; Hasselmann et al. 1973)."""

SIGMA_ABOVE = 0.09
"""JONSWAP peak width sigma for f > fp (dimensionless; Hasselmann et al. 1973)."""

GAMMA_RANGE = (1.0, 20.0)
"""Allowed peak enhancement factors gamma (dimensionless): 1 is Pierson-Moskowitz, 3.3 the
mean JONSWAP sea; values above 10 are outside any measured sea."""


def significant_height(m0: Any) -> Any:
    """Spectral significant wave height Hm0 = 4 sqrt(m0) (m) of a spectrum of zeroth moment m0
    (m^2) (Holthuijsen 2007, sec. 4.2.2)."""
    return 4.0 * np.sqrt(m0)


def _check(hm0: float, tp: float) -> None:
    if not (math.isfinite(hm0) and hm0 > 0.0):
        raise ValueError(f"hm0 must be a finite number > 0 (m), got {hm0!r}")
    if not (math.isfinite(tp) and tp > 0.0):
        raise ValueError(f"tp must be a finite number > 0 (s), got {tp!r}")


def _pm_shape(nu: Any) -> Any:
    """(5/16) nu^-5 exp(-5/4 nu^-4), nu = f/fp: the Pierson-Moskowitz spectrum in units of
    Hm0^2 / fp (its integral over nu is 1/16); 0 at nu <= 0."""
    nu = np.asarray(nu, dtype=float)
    out = np.zeros_like(nu)
    pos = nu > 0.0
    inv4 = nu[pos] ** -4
    out[pos] = 0.3125 * inv4 / nu[pos] * np.exp(-1.25 * inv4)
    return out


def _peak_enhancement(nu: Any, gamma: float) -> Any:
    """gamma^r, r = exp(-(nu - 1)^2 / (2 sigma^2)), sigma 0.07 (nu <= 1) or 0.09 (nu > 1)."""
    nu = np.asarray(nu, dtype=float)
    sigma = np.where(nu <= 1.0, SIGMA_BELOW, SIGMA_ABOVE)
    return gamma ** np.exp(-((nu - 1.0) ** 2) / (2.0 * sigma**2))


@functools.lru_cache(maxsize=64)
def jonswap_normalisation(gamma: float) -> float:
    """C(gamma) = m0(Pierson-Moskowitz) / integral of S_PM gamma^r df (dimensionless), the factor
    that keeps Hm0 when the peak is enhanced; by adaptive quadrature (scipy.integrate.quad,
    split at the peak, relative error below 1e-10). Goda's (1988) fit 1 - 0.287 ln gamma is
    within 1 % of it for 1 <= gamma <= 5 (1.8 % at 7). C(1) = 1."""
    if not (math.isfinite(gamma) and GAMMA_RANGE[0] <= gamma <= GAMMA_RANGE[1]):
        raise ValueError(f"gamma must be in [{GAMMA_RANGE[0]}, {GAMMA_RANGE[1]}], got {gamma!r}")

    def integrand(nu: float) -> float:
        return float(_pm_shape(nu) * _peak_enhancement(nu, gamma))

    parts = [(0.0, 0.5), (0.5, 1.0), (1.0, 1.5), (1.5, 4.0), (4.0, np.inf)]
    total = sum(integrate.quad(integrand, a, b, epsabs=0.0, epsrel=1e-12)[0] for a, b in parts)
    return (1.0 / 16.0) / total


def pierson_moskowitz(f: Any, hm0: float, tp: float) -> Any:
    """Pierson-Moskowitz spectrum S(f) = (5/16) Hm0^2 fp^4 f^-5 exp(-5/4 (fp/f)^4) (m^2/Hz) at
    frequencies f (Hz), fp = 1/tp (Pierson & Moskowitz 1964; Bretschneider 1959). Its integral is
    Hm0^2 / 16 (substitute u = 5/4 (fp/f)^4); S = 0 at f <= 0."""
    _check(hm0, tp)
    fp = 1.0 / tp
    return hm0**2 / fp * _pm_shape(np.asarray(f, dtype=float) / fp)


def jonswap(
    f: Any,
    hm0: float,
    tp: float,
    gamma: float = 3.3,
) -> Any:
    """JONSWAP spectrum S(f) = C(gamma) S_PM(f) gamma^r (m^2/Hz), r = exp(-(f - fp)^2 /
    (2 sigma^2 fp^2)), sigma = 0.07 (f <= fp) or 0.09 (f > fp) (Hasselmann et al. 1973), S_PM
    the :func:`pierson_moskowitz` spectrum of the same hm0 (m) and tp (s), C the
    :func:`jonswap_normalisation` that keeps m0 = Hm0^2 / 16. gamma (dimensionless, in
    :data:`GAMMA_RANGE`) = 1 is Pierson-Moskowitz."""
    _check(hm0, tp)
    c = jonswap_normalisation(float(gamma))
    nu = np.asarray(f, dtype=float) * tp
    return c * pierson_moskowitz(f, hm0, tp) * _peak_enhancement(nu, float(gamma))
