"""The crest of a solitary wave at a gauge and its celerity, from a run's records
(docs/formulation.md, "Measurements"): one picker, one fit and one celerity for
:func:`sphwave.summarize`, the gauge figure and the validation study.

- :func:`peak`: the vertex of the parabola through a maximum sample and its two neighbours;
- :func:`incident_crest_index`: the incident crest, the highest sample of the first stretch of
  record above a threshold (a reflected wave comes later); :func:`incident_crest` refines it
  by :func:`peak`;
- :func:`fit_sech2`: the amplitude A and centre t0 of eta(t) = A sech^2(w (t - t0)) fitted over
  the crest; on a particle-resolved crest the largest sample is biased up by the surface's
  sample-to-sample noise (about dp/4) and its time is noisy, the fit averages both;
- :func:`crest_fit`: the study's fit at a gauge: the datum (the level before the wave
  arrives), A sech^2(w (t - t0)) above it, and the shelf (the level left behind the crest,
  over the datum);
- :func:`celerity_fit`: least-squares slope of gauge x against crest time;
- :func:`crests` (the study's incident crests at every gauge, before the beach's reflection can
  arrive) and :func:`shape_fit` (the crest's shape against the target profile).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import curve_fit  # type: ignore[import-untyped]

from ..physics import paddle
from ..physics.solitary import celerity, k_boussinesq, profile

CREST_THRESHOLD = 0.25
"""The incident crest at a gauge is the highest sample of the first stretch of record where
eta exceeds this fraction of the target H (dimensionless); a reflected wave comes later."""

FIT_LEVEL = 0.3
"""The sech^2 fit uses the contiguous samples around the crest with eta above this fraction of
the crest height."""

DATUM_LEAD = 3.0
"""The datum of a gauge is the mean level over the record before t0 - DATUM_LEAD / w, where the
fitted sech^2 is below sech^2(3) = 1 % of the crest; the shelf is the mean level over the
record after t0 + DATUM_LEAD / w, minus the datum (dimensionless, in units of 1/w). Both are
taken on the record less the fitted sech^2, so that its tail does not count as a level."""

Array = NDArray[np.float64]


def peak(t: Array, eta: Array, i: int) -> tuple[float, float]:
    """(height (m), time (s)) of the vertex of the parabola through the samples i - 1, i, i + 1
    of ``eta`` over ``t``, sample i being a maximum of the three; the sample itself at an end of
    the record, beside a NaN, or where the three are not strictly concave."""
    if i == 0 or i == len(eta) - 1 or not np.isfinite(eta[i - 1 : i + 2]).all():
        return float(eta[i]), float(t[i])
    y0, y1, y2 = eta[i - 1 : i + 2]
    den = y0 - 2.0 * y1 + y2
    if not den < 0.0:
        return float(y1), float(t[i])
    s = 0.5 * (y0 - y2) / den  # in [-1/2, 1/2] samples, as y1 is the largest of the three
    dt = t[i + 1] - t[i] if s > 0 else t[i] - t[i - 1]
    return float(y1 - 0.25 * (y0 - y2) * s), float(t[i] + s * dt)


def crest(t: Array, eta: Array) -> tuple[float, float]:
    """(height (m), time (s)) of the maximum of ``eta``, refined by :func:`peak`; NaN if the
    series has no finite maximum."""
    if not np.isfinite(eta).any():
        return math.nan, math.nan
    return peak(t, eta, int(np.nanargmax(eta)))


def incident_crest_index(eta: Array, threshold: float) -> int | None:
    """Index of the incident crest in ``eta``: the highest sample of the first stretch above
    ``threshold`` (m; :data:`CREST_THRESHOLD` times the target H); None if there is none."""
    if not np.isfinite(threshold):
        return None
    above = np.nan_to_num(eta, nan=-np.inf) > threshold
    if not above.any():
        return None
    start = int(np.argmax(above))
    after = np.flatnonzero(~above[start:])
    stop = start + int(after[0]) if after.size else above.size
    return start + int(np.argmax(eta[start:stop]))


def incident_crest(t: Array, eta: Array, threshold: float) -> tuple[float, float]:
    """(height (m), time (s)) of the incident crest (:func:`incident_crest_index`) refined by
    :func:`peak`; NaN, NaN if there is none, or if it is the record's first or last sample (the
    crest has not passed the gauge yet)."""
    k = incident_crest_index(eta, threshold)
    if k is None or k == 0 or k == eta.size - 1:
        return math.nan, math.nan
    return peak(t, eta, k)


def celerity_fit(xs: Array, times: Array) -> float:
    """Celerity (m/s): the least-squares slope of gauge x (m) against crest time (s) over the
    gauges with both finite (for two: distance over time); NaN with fewer than two."""
    ok = np.isfinite(xs) & np.isfinite(times)
    if ok.sum() < 2:
        return math.nan
    x, t = xs[ok], times[ok]
    var = float(np.sum((t - t.mean()) ** 2))
    if var <= 0.0:
        return math.nan
    return float(np.sum((t - t.mean()) * (x - x.mean())) / var)


def fit_sech2(t: Array, eta: Array) -> tuple[float, float, float, NDArray[np.bool_]] | None:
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

    def model(x: Array, a: float, w: float, t0: float) -> Array:
        return profile(x, a, w, t0)

    try:
        (a, w, t0), _ = curve_fit(model, t[mask], eta[mask], p0=(height, 1.0 / width, tc))
    except (RuntimeError, ValueError, TypeError):
        return None
    return float(a), abs(float(w)), float(t0), mask


@dataclass
class CrestFit:
    """The crest at one gauge (:func:`crest_fit`): eta(t) - datum = A sech^2(w (t - t0)) near
    the crest. ``amplitude`` A (m), ``w`` (1/s), ``t0`` (s), ``datum`` (m above still water;
    NaN where the record starts inside the wave, the fit then takes 0), ``shelf`` (m above the
    datum, NaN with no record after the crest), ``used`` the mask of the samples fitted."""

    amplitude: float
    w: float
    t0: float
    datum: float
    shelf: float
    used: NDArray[np.bool_]


def _level(eta: Array, where: NDArray[np.bool_]) -> float:
    """Mean of the finite ``eta`` samples selected by ``where``; NaN if there are none."""
    vals = eta[where & np.isfinite(eta)]
    return float(vals.mean()) if vals.size else math.nan


def crest_fit(t: Array, eta: Array) -> CrestFit | None:
    """The crest at a gauge, in two passes: :func:`fit_sech2` of the raw record places the
    wave (A1, t0, w); the datum is the mean of eta - A1 sech^2(w (t - t0)) (the record less
    that fit's tail) before t0 - DATUM_LEAD / w, and the shelf its mean after t0 + DATUM_LEAD /
    w less the datum; then :func:`fit_sech2` of eta - datum gives A, w and t0. None where
    either fit fails.

    No constant b is fitted beside A: over the crest's samples (eta > 0.3 of it) b is nearly
    degenerate with A and absorbs the crest's departure from sech^2 (at d/dp = 10, H/d = 0.5,
    b took 0.15-0.26 H and lowered A by as much, and moved with the window: 0.02-0.12 H for
    samples above 0.05 of the crest); the datum and the shelf measure the levels instead."""
    first = fit_sech2(t, eta)
    if first is None:
        return None
    a1, w1, t01, _ = first
    lead = DATUM_LEAD / w1
    rest = eta - profile(t, a1, w1, t01)  # without the first fit's sech^2 tail
    datum = _level(rest, t < t01 - lead)
    base = datum if math.isfinite(datum) else 0.0
    shelf = _level(rest, t > t01 + lead) - base
    second = fit_sech2(t, eta - base)
    if second is None:
        return None
    a, w, t0, used = second
    return CrestFit(a, w, t0, datum, shelf, used)


def incident_cutoff(ds: Any) -> float:
    """Time (s) after which a gauge on the flat may see the wave reflected by the beach: the
    target crest's arrival at the shoreline, T/2 + x_shore / c, with T the duration of Goring's
    paddle motion and c = sqrt(g (d + H)) for the target H (:mod:`sphwave.physics`)."""
    a = ds.attrs
    h, d = float(a["wave_height"]), float(a["depth"])
    half_motion = 0.5 * paddle.motion_duration("goring", h, d)
    return half_motion + float(a["shoreline_x"]) / celerity(h, d)


def gauge_fits(ds: Any) -> tuple[Array, list[CrestFit | None], Array]:
    """Gauge x (m), :func:`crest_fit` at every gauge of a tank run's Dataset over the record
    before :func:`incident_cutoff`, and the largest eta sample refined by :func:`peak` (m)."""
    t = ds["time"].values
    keep = t <= incident_cutoff(ds)
    eta = ds["eta"].values[keep]
    xs = ds["gauge_x"].values
    fits = [crest_fit(t[keep], eta[:, j]) for j in range(xs.size)]
    maxima = np.array([crest(t[keep], eta[:, j])[0] for j in range(xs.size)])
    return xs, fits, maxima


def crests(ds: Any) -> tuple[Array, Array, Array, Array]:
    """Gauge x (m), incident crest height (m, fitted A of :func:`crest_fit`, over the datum)
    and time (s, fitted t0), and the largest eta sample refined by :func:`peak` (m), at
    every gauge of a tank run's Dataset, before :func:`incident_cutoff` (the peak's height
    and time where the fit fails)."""
    t = ds["time"].values
    keep = t <= incident_cutoff(ds)
    xs, fits, maxima = gauge_fits(ds)
    peaks = [crest(t[keep], ds["eta"].values[keep, j]) for j in range(xs.size)]
    heights = [f.amplitude if f else p[0] for f, p in zip(fits, peaks, strict=True)]
    times = [f.t0 if f else p[1] for f, p in zip(fits, peaks, strict=True)]
    return xs, np.array(heights), np.array(times), maxima


@dataclass
class Shape:
    """The crest's shape at one gauge: the fitted A (m) and k (1/m), the rms misfit of that fit
    and of the target profile near the crest, both over the target H (dimensionless)."""

    amplitude: float
    k: float
    fit_rms: float
    target_rms: float


def shape_fit(t: Array, eta: Array, c: float, wave_height: float, depth: float) -> Shape:
    """Fit eta(t) = datum + A sech^2(k c (t - t0)) to the crest (:func:`crest_fit`);
    ``c`` (m/s) turns time into distance. ``target_rms`` is the rms of eta - H sech^2(k1 c
    (t - t0)) over |t - t0| < 1 / (k1 c), with Boussinesq's k1 = sqrt(3 H / (4 d^3)) of the
    target H (m)."""
    fit = crest_fit(t, eta)
    if fit is None or not math.isfinite(c):
        return Shape(math.nan, math.nan, math.nan, math.nan)
    a, w, t0, used = fit.amplitude, fit.w, fit.t0, fit.used
    base = fit.datum if math.isfinite(fit.datum) else 0.0
    fit_rms = float(np.sqrt(np.mean((profile(t[used], a, w, t0) + base - eta[used]) ** 2)))
    k1 = k_boussinesq(wave_height, depth)
    near = np.abs(t - t0) < 1.0 / (k1 * c)
    target = profile(c * t[near], wave_height, k1, c * t0)
    target_rms = float(np.sqrt(np.nanmean((eta[near] - target) ** 2)) / wave_height)
    return Shape(a, w / c, fit_rms / wave_height, target_rms)
