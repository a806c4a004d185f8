"""Measurements of a generated solitary wave from a tank run's Dataset (the validation's numbers).

- crest height and time at a gauge: the amplitude A and centre t0 of eta(t) =
  A sech^2(w (t - t0)) fitted over the incident crest (:func:`fit_sech2`); the largest sample
  (refined by a parabola, :func:`crest`) is kept too, but on a particle-resolved crest it is
  biased up by the surface's sample-to-sample noise (about dp/4), and its time is noisy;
- celerity: least-squares slope of gauge x against crest time (:func:`celerity_fit`);
- shape: the best fit of eta(t) = A sech^2(k c (t - t0)) near the crest, and the rms misfit of
  the target profile H sech^2(k1 (x - c t)) aligned on the measured crest (:func:`shape_fit`);
- decay: crest height at the last gauge over that at the first;
- run-up: the largest recorded run-up; mass, volume and lost particles from the records.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import curve_fit  # type: ignore[import-untyped]

from .physics import solitary as theory
from .physics.paddle import DECAY

FIT_LEVEL = 0.3
"""The sech^2 fit uses the contiguous samples around the crest with eta above this fraction of
the crest height."""


def crest(t: NDArray[np.float64], eta: NDArray[np.float64]) -> tuple[float, float]:
    """(height (m), time (s)) of the maximum of ``eta``, refined by a parabola through the
    samples either side of it; NaN if the series has no finite maximum."""
    if not np.isfinite(eta).any():
        return math.nan, math.nan
    i = int(np.nanargmax(eta))
    if i == 0 or i == len(eta) - 1 or not np.isfinite(eta[i - 1 : i + 2]).all():
        return float(eta[i]), float(t[i])
    y0, y1, y2 = eta[i - 1 : i + 2]
    den = y0 - 2.0 * y1 + y2
    if den >= 0.0:
        return float(y1), float(t[i])
    s = 0.5 * (y0 - y2) / den
    dt = t[i + 1] - t[i]
    return float(y1 - 0.25 * (y0 - y2) * s), float(t[i] + s * dt)


def incident_cutoff(ds: Any) -> float:
    """Time (s) after which a gauge on the flat may see the wave reflected by the beach: the
    target crest's arrival at the shoreline, T/2 + x_shore / c (T the paddle's motion time)."""
    a = ds.attrs
    h, d = float(a["wave_height"]), float(a["depth"])
    c = theory.celerity(h, d)
    k = theory.k_boussinesq(h, d)
    half_motion = (DECAY + h / d) / (k * c)
    return half_motion + float(a["shoreline_x"]) / c


def crests(
    ds: Any,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Gauge x (m), incident crest height (m, fitted A) and time (s, fitted t0), and the
    largest eta sample (m), at every gauge (the parabola's values where the fit fails)."""
    t = ds["time"].values
    keep = t <= incident_cutoff(ds)
    xs = ds["gauge_x"].values
    eta = ds["eta"].values
    heights, times, maxima = [], [], []
    for j in range(xs.size):
        h, tc = crest(t[keep], eta[keep, j])
        fit = fit_sech2(t[keep], eta[keep, j])
        maxima.append(h)
        heights.append(fit[0] if fit is not None else h)
        times.append(fit[2] if fit is not None else tc)
    return xs, np.array(heights), np.array(times), np.array(maxima)


def fit_sech2(
    t: NDArray[np.float64], eta: NDArray[np.float64]
) -> tuple[float, float, float, NDArray[np.bool_]] | None:
    """Fit eta(t) = A sech^2(w (t - t0)) over the samples above FIT_LEVEL of the crest that are
    contiguous with it: (A (m), w (1/s), t0 (s), mask of the samples used), None on failure."""
    height, tc = crest(t, eta)
    if not math.isfinite(height) or height <= 0:
        return None
    i = int(np.nanargmax(eta))
    lo, hi = i, i
    while lo > 0 and eta[lo - 1] > FIT_LEVEL * height:
        lo -= 1
    while hi < len(eta) - 1 and eta[hi + 1] > FIT_LEVEL * height:
        hi += 1
    if hi - lo < 3:
        return None
    mask = np.zeros(len(eta), dtype=bool)
    mask[lo : hi + 1] = True
    width = (t[hi] - t[lo]) / 2.0

    def model(x: NDArray[np.float64], a: float, w: float, t0: float) -> NDArray[np.float64]:
        return theory.profile(x, a, w, t0)

    try:
        (a, w, t0), _ = curve_fit(model, t[mask], eta[mask], p0=(height, 1.0 / width, tc))
    except (RuntimeError, ValueError, TypeError):
        return None
    return float(a), abs(float(w)), float(t0), mask


def celerity_fit(xs: NDArray[np.float64], times: NDArray[np.float64]) -> float:
    """Celerity (m/s): the least-squares slope of x against crest time; NaN with < 2 gauges."""
    ok = np.isfinite(xs) & np.isfinite(times)
    if ok.sum() < 2:
        return math.nan
    return float(np.polyfit(times[ok], xs[ok], 1)[0])


@dataclass
class Shape:
    """The crest's shape at one gauge: the fitted A (m) and k (1/m), the rms misfit of that fit
    and of the target profile near the crest, both over the target H (dimensionless)."""

    amplitude: float
    k: float
    fit_rms: float
    target_rms: float


def shape_fit(
    t: NDArray[np.float64], eta: NDArray[np.float64], c: float, wave_height: float, depth: float
) -> Shape:
    """Fit eta(t) = A sech^2(k c (t - t0)) to the crest (:func:`fit_sech2`); ``c`` (m/s) turns
    time into distance. ``target_rms`` is the rms of eta - H sech^2(k1 c (t - t0)) over
    |t - t0| < 1 / (k1 c), with Boussinesq's k1 = sqrt(3 H / (4 d^3)) of the target H (m)."""
    fit = fit_sech2(t, eta)
    if fit is None or not math.isfinite(c):
        return Shape(math.nan, math.nan, math.nan, math.nan)
    a, w, t0, used = fit
    fit_rms = float(np.sqrt(np.mean((theory.profile(t[used], a, w, t0) - eta[used]) ** 2)))
    k1 = theory.k_boussinesq(wave_height, depth)
    near = np.abs(t - t0) < 1.0 / (k1 * c)
    target = theory.profile(c * t[near], wave_height, k1, c * t0)
    target_rms = float(np.sqrt(np.nanmean((eta[near] - target) ** 2)) / wave_height)
    return Shape(a, w / c, fit_rms / wave_height, target_rms)


def conservation(ds: Any) -> dict[str, float]:
    """``mass`` (fluid mass in the domain at the end over the start: particles of fixed mass, so
    1 - lost/n_fluid), ``volume_drift`` (largest |V(t) - V(0)| / V(0) of sum m/rho) and
    ``lost`` (particles lost at the end)."""
    lost = float(ds["n_lost"].values[-1]) if "n_lost" in ds else float(ds.attrs["n_lost"])
    n = float(ds.attrs["n_fluid"])
    drift = math.nan
    if "fluid_volume" in ds:
        v = ds["fluid_volume"].values
        drift = float(np.nanmax(np.abs(v - v[0])) / v[0])
    return {"mass": (n - lost) / n, "volume_drift": drift, "lost": lost}


def max_runup(ds: Any) -> float:
    """Largest recorded run-up R (m), NaN if none was recorded."""
    r = ds["runup"].values
    return float(np.nanmax(r)) if np.isfinite(r).any() else math.nan
