"""Individual waves of a record by zero down-crossing, and the amplitude and phase of one
frequency along the flume (docs/formulation.md, "Measurements").

- Zero down-crossing (IAHR 1989, List of sea-state parameters, J. Waterway Port Coastal Ocean
  Eng. 115(6), 793-808; Goda 2000, Random Seas and Design of Maritime Structures, sec. 2.1): a
  wave runs from one down-crossing of the mean level to the next; its height H is the crest
  maximum minus the trough minimum between them, its period T the time between them, each
  crossing time interpolated linearly between the two samples around it.
- Harmonic amplitude and phase: the least-squares fit eta = c + A cos(omega t + phi) (the
  discrete Fourier coefficient at omega for a record of whole periods; unbiased by a partial
  last period otherwise), for a progressive wave eta = A cos(omega t - k x) the phase is
  phi = -k x along the flume.
- The amplitudes of a generated sea's own components (:func:`component_amplitudes`): that fit
  at each of its frequencies, over a record of a whole number of the sea's repeat periods
  (2 / df for :class:`sphwave.waves.Irregular`'s band centres), where each component is one
  Fourier bin with no leakage and no window: a linear sea's amplitudes come back exactly, so
  what differs is the tank's (generation, damping, nonlinearity), not a spectral estimate's
  chi-squared scatter.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Waves:
    """The individual waves of a record, in order."""

    height: NDArray[np.float64]
    """Height H of each wave, crest maximum minus trough minimum (m)."""
    period: NDArray[np.float64]
    """Period T of each wave, time between its down-crossings (s)."""
    start: NDArray[np.float64]
    """Time of each wave's first down-crossing (s)."""

    @property
    def mean_height(self) -> float:
        """Mean height H_mean (m); NaN without waves."""
        return float(np.mean(self.height)) if self.height.size else float("nan")

    @property
    def mean_period(self) -> float:
        """Mean zero-crossing period T_z (s); NaN without waves."""
        return float(np.mean(self.period)) if self.period.size else float("nan")

    @property
    def significant_height(self) -> float:
        """H_1/3 (m): the mean of the highest third of the waves (Goda 2000, sec. 2.1); NaN
        with fewer than three waves."""
        n = self.height.size // 3
        return float(np.mean(np.sort(self.height)[-n:])) if n else float("nan")


def _check_record(t: Any, eta: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    if t.ndim != 1 or t.size < 3:
        raise ValueError(f"t must be a 1-D array of at least 3 times (s), got shape {t.shape}")
    if eta.shape[-1] != t.size:
        raise ValueError(f"eta's last axis must match t ({t.size} samples), got {eta.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.diff(t) > 0.0)):
        raise ValueError("t must be finite and strictly increasing (s)")
    if not np.all(np.isfinite(eta)):
        raise ValueError("eta must be finite (a gauge that lost the surface gives NaN)")
    return t, eta


def zero_down_crossing(t: Any, eta: Any) -> Waves:
    """The individual waves of a record eta(t) (m, 1-D) at times t (s) by zero down-crossing of
    its mean level (IAHR 1989; Goda 2000, sec. 2.1). A down-crossing is a sample pair with
    eta_i >= mean > eta_(i+1); its time is interpolated linearly. The parts before the first
    and after the last down-crossing are not waves."""
    t, eta = _check_record(t, eta)
    if eta.ndim != 1:
        raise ValueError(f"eta must be 1-D, got shape {eta.shape}")
    z = eta - eta.mean()
    i = np.nonzero((z[:-1] >= 0.0) & (z[1:] < 0.0))[0]
    tc = t[i] + (t[i + 1] - t[i]) * z[i] / (z[i] - z[i + 1])
    heights = np.array(
        [
            z[a + 1 : b + 1].max() - z[a + 1 : b + 1].min()
            for a, b in zip(i[:-1], i[1:], strict=True)
        ]
    )
    return Waves(height=heights.reshape(-1), period=np.diff(tc), start=tc[:-1])


def harmonic(t: Any, eta: Any, frequency: float) -> tuple[Any, Any]:
    """Amplitude A (m) and phase phi (rad, in (-pi, pi]) of the least-squares fit
    eta = c + A cos(2 pi f t + phi) to records eta[..., n] (m) at times t (s, 1-D), for the
    frequency f (Hz). Along a flume (one record per gauge) A is half the local wave height
    and phi = -k x (+ a constant) for a progressive wave; ``np.unwrap`` over x gives k."""
    t, eta = _check_record(t, eta)
    if not (np.isfinite(frequency) and frequency > 0.0):
        raise ValueError(f"frequency must be a finite number > 0 (Hz), got {frequency!r}")
    w = 2.0 * np.pi * frequency
    basis = np.stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)], axis=1)
    flat = eta.reshape(-1, t.size).T
    coef, *_ = np.linalg.lstsq(basis, flat, rcond=None)
    # c + a cos + b sin = c + A cos(w t + phi) with A cos phi = a, A sin phi = -b
    amp = np.hypot(coef[1], coef[2]).reshape(eta.shape[:-1])
    phase = np.arctan2(-coef[2], coef[1]).reshape(eta.shape[:-1])
    if amp.ndim == 0:
        return float(amp), float(phase)
    return amp, phase


def component_amplitudes(t: Any, eta: Any, frequencies: Any) -> NDArray[np.float64]:
    """Amplitudes a_i (m) of the components of frequencies f_i (Hz, below Nyquist) in one
    record eta (m) at equally spaced times t (s): :func:`harmonic` at each f_i. Exact for a
    sum of those components when the record holds a whole number of periods of each (e.g. a
    whole number of repeat periods of the sea): then a_i = (2 / N) |sum_n (eta_n - mean)
    exp(-2 pi i f_i t_n)| and S(f_i) = a_i^2 / (2 df) is the variance density over a band df
    around f_i."""
    t, eta = _check_record(t, eta)
    f = np.asarray(frequencies, dtype=float)
    nyquist = 0.5 / float(t[1] - t[0])
    if eta.ndim != 1 or f.ndim != 1 or not np.all((f > 0.0) & (f < nyquist)):
        raise ValueError(
            f"eta must be one record and frequencies a 1-D array in (0, {nyquist:g}) Hz "
            f"(below Nyquist), got eta of shape {eta.shape} and frequencies {f!r}"
        )
    return np.array([harmonic(t, eta, fi)[0] for fi in f])
