"""The measurements of each propagation-only run (``prop_``, ``propp_``, ``propcol_``: a
:class:`sphwave.SolitaryWave` in a flat tank), from its file: one :class:`PropRow` per run.

Besides the crest kept and the mean celerity against the theory's speed, whether the wave has
settled into a solitary wave along its path: the celerity over each half of the path, and the
fitted width against the width of the theory's wave of the same amplitude (a placed wave that
is too wide for its height is still reshaping itself, and moves faster than c(A) meanwhile).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from _sphwave import GRAVITY, THEORIES, crest, propagation, solitary, theory_celerity


@dataclass
class PropRow:
    """The measurements of one propagation-only run (``prop_``/``propp_``, a
    :class:`sphwave.SolitaryWave` in a flat tank): ``h_first`` H(x1)/H at the first gauge,
    ``h_lost`` 1 - H(x_last)/H(x1) over the 20 d of travel on the least-squares line through
    every gauge's crest height (:func:`sphwave.measure.propagation.height_lost`; one gauge's fit
    scatters by about 1 %), ``h_lost_ends`` the same from the first and last gauges' fits
    alone (the study's measure before 18 Dec), ``c_ratio`` the mean celerity over
    the speed at the mean measured amplitude of the initial state's ``theory`` (Grimshaw's c3
    or the exact wave's, the run's attribute) times the weakly compressible column's
    c_wc/sqrt(g d), ``c_compressible`` that factor, ``energy_kept`` E(end)/E(0);
    ``fit_bias`` the crest fit's A/H on the theory's own wave at the measured amplitude
    (:func:`fit_bias`) and ``c_ratio_fit`` the celerity over the speed at the fitted amplitude
    itself, uncorrected (``c_ratio`` takes the amplitude as A / fit_bias); ``c_ratio_halves``
    c_ratio over the first and the second half of the gauges (:func:`halves`);
    ``width_ends`` the fitted wave number over the theory's wave's of the same amplitude at the
    first and the last gauge (:func:`width_ratio`: 1 for a settled solitary wave);
    ``c_ratio_lag`` the celerity by the records' time lags (:func:`lag_celerity`, no crest
    fit) over the same speed; ``energy_peak`` the largest E(t)/E(0) and ``energy_peak_t`` its
    time (s): the placed wave's energy rises over its first second or two before it decays
    (the surface's E_p rises, E_k does not), by an excess that halves with dp."""

    name: str
    scheme: str
    theory: str
    ratio: float
    resolution: float
    h_first: float
    h_lost: float
    c_ratio: float
    c_compressible: float
    energy_kept: float
    attrs: dict[str, Any]
    fit_bias: float = math.nan
    c_ratio_fit: float = math.nan
    c_ratio_halves: tuple[float, float] = (math.nan, math.nan)
    width_ends: tuple[float, float] = (math.nan, math.nan)
    h_lost_ends: float = math.nan
    c_ratio_lag: float = math.nan
    energy_peak: float = math.nan
    energy_peak_t: float = math.nan


@functools.lru_cache(maxsize=256)
def _theory_fits(theory: str, ratio: float, depth: float, interval: float) -> tuple[float, float]:
    """The crest fit (:func:`sphwave.measure.crest.crest_fit`, A sech^2(w (t - t0)) + b)
    applied to the ``theory``'s own wave of H/d = ``ratio`` (a key of
    :data:`sphwave.cases.solitary.case.THEORIES`) passing 11 gauges 2 d apart, sampled every
    ``interval`` (s) as a run's records are: the mean A / H and the mean wave number w / c
    (1/m, c the theory's celerity) that the fit reads on a wave whose amplitude is known."""
    surface, celerity = THEORIES[theory][0], THEORIES[theory][3]
    h = ratio * depth
    c = float(celerity(h, depth, GRAVITY))
    xs = 2.0 * depth * np.arange(11)
    t = np.arange(0.0, (xs[-1] + 12.0 * depth) / c, interval)
    lead = 6.0 * depth / c  # the crest reaches x = 0 at t = lead
    amps, ks = [], []
    for x in xs:
        fit = crest.crest_fit(t, np.asarray(surface(x - c * (t - lead), h, depth), dtype=float))
        amps.append(fit.amplitude if fit else math.nan)
        ks.append(fit.w / c if fit else math.nan)
    return float(np.nanmean(amps)) / h, float(np.nanmean(ks))


def fit_bias(theory: str, ratio: float, depth: float, interval: float) -> float:
    """A / H of the crest fit on the ``theory``'s own wave (:func:`_theory_fits`). The exact
    wave's crest is sharper than sech^2, so the fit reads it low: 0.998 at H/d 0.1, 0.983 at
    0.5, 0.975 at 0.6 (d = 0.3 m, 0.02 s); the speed at that amplitude is then too low and
    c / c(A) too high by up to 0.4 %."""
    return _theory_fits(theory, ratio, depth, interval)[0]


def theory_wave_number(theory: str, ratio: float, depth: float, interval: float) -> float:
    """The wave number k = w / c (1/m) that the crest fit reads on the ``theory``'s own wave
    of H/d = ``ratio`` (:func:`_theory_fits`): what a run's gauge would read on a settled
    solitary wave of that amplitude."""
    return _theory_fits(theory, ratio, depth, interval)[1]


def width_ratio(fit: Any, celerity: float, bias: float, theory: str, d: float, dt: float) -> float:
    """The wave number a gauge's crest ``fit`` reads (w / ``celerity``) over
    :func:`theory_wave_number` at the fit's amplitude over its ``bias``: below 1 the crest is
    wider than a solitary wave of its height (k ~ sqrt(A), so the ratio squared is about the
    amplitude the width belongs to, over the amplitude)."""
    if fit is None or not math.isfinite(celerity) or not math.isfinite(bias):
        return math.nan
    k = theory_wave_number(theory, round(fit.amplitude / (bias * d), 3), d, dt)
    return float(fit.w / celerity / k)


def halves(p: Any, reference: Any) -> tuple[float, float]:
    """The celerity over the gauges of the first and of the second half of the path (the
    middle gauge in both) over ``reference`` (m/s) at each half's mean amplitude (m)."""
    mid = p.x.size // 2
    out = []
    for sl in (slice(0, mid + 1), slice(mid, None)):
        c = crest.celerity_fit(p.x[sl], p.t0[sl])
        out.append(float(c / reference(float(np.nanmean(p.height[sl])))))
    return out[0], out[1]


def _matched(window: Any, segment: Any) -> float:
    """The window's correlation with a segment of another record, over the segment's norm:
    largest, by Cauchy-Schwarz, where the segment is the window shifted and scaled."""
    norm = float(np.sqrt(np.dot(segment, segment)))
    return float(np.dot(window, segment)) / norm if norm > 0.0 else 0.0


def lag_celerity(t: Any, eta: Any, xs: Any) -> float:
    """The celerity (m/s) by the records' time lags, independent of the crest fit: the lag of
    each gauge's record behind the first gauge's at the largest normalised cross-correlation
    (:func:`_matched`) of the first gauge's crest (its samples above FIT_LEVEL of its maximum,
    less its datum) with the gauge's record, refined by :func:`crest.peak`'s parabola over
    integer lags; the least-squares slope of x against lag. NaN where a lag cannot be read."""
    t, eta, xs = np.asarray(t, float), np.asarray(eta, float), np.asarray(xs, float)
    dt = float(t[1] - t[0])
    base = np.nan_to_num(eta - np.nanmedian(eta[: max(5, t.size // 10)], axis=0))
    a = base[:, 0]
    i0 = int(np.argmax(a))
    lo, hi = i0, i0
    while lo > 0 and a[lo - 1] > crest.FIT_LEVEL * a[i0]:
        lo -= 1
    while hi < a.size - 1 and a[hi + 1] > crest.FIT_LEVEL * a[i0]:
        hi += 1
    window = a[lo : hi + 1]
    lags = [0.0]
    for j in range(1, xs.size):
        b = base[:, j]
        guess = int(np.argmax(b)) - i0
        reach = max(5, (hi - lo) // 4)  # a wide, low crest's largest sample wanders
        shifts = np.arange(guess - reach, guess + reach + 1)
        if lo + shifts[0] < 0 or hi + shifts[-1] >= b.size:
            return math.nan
        r = np.array([_matched(window, b[lo + s : hi + 1 + s]) for s in shifts])
        k = int(np.argmax(r))
        if k in (0, r.size - 1):
            return math.nan
        lags.append(crest.peak(shifts * dt, r, k)[1])
    return crest.celerity_fit(xs, np.array(lags))


def measure_propagation(name: str, ds: Any) -> PropRow:
    """The :class:`PropRow` of a propagation-only run's Dataset."""
    a = ds.attrs
    d = float(a["depth"])
    h = float(a.get("wave_height", float(a.get("H_over_d", math.nan)) * d))
    p = propagation(ds)
    g = float(a.get("gravity", GRAVITY))
    c_wc = solitary.long_wave_speed_compressible(d, float(a["c0"]), float(a["gamma"]), g)
    factor = float(c_wc / math.sqrt(g * d))
    a_mean = float(np.nanmean(p.height)) if np.isfinite(p.height).any() else math.nan
    theory = str(a.get("theory", "grimshaw"))  # files written before the option: Grimshaw's
    bias = math.nan
    if math.isfinite(a_mean) and a_mean > 0:  # the fit's bias at the wave's own amplitude
        bias = fit_bias(theory, round(a_mean / d, 3), d, float(a["output_interval"]))
        bias = fit_bias(theory, round(a_mean / (bias * d), 3), d, float(a["output_interval"]))
    c_fit = theory_celerity(theory, a_mean, d, g) * factor
    c_ref = theory_celerity(theory, a_mean / bias, d, g) * factor
    e0 = float(p.energy[0]) if p.energy.size else math.nan
    peak = int(np.nanargmax(p.energy)) if np.isfinite(p.energy).any() else -1
    dt = float(a["output_interval"])
    t, eta = ds["time"].values, ds["eta"].values
    ends = tuple(
        width_ratio(crest.crest_fit(t, eta[:, j]), p.celerity_mean, bias, theory, d, dt)
        for j in (0, p.x.size - 1)
    )
    return PropRow(
        name=name,
        scheme=str(a.get("scheme", "unknown")),
        theory=theory,
        ratio=h / d,
        resolution=d / float(a["dp"]),
        h_first=float(p.height[0] / h),
        h_lost=p.height_lost,
        c_ratio=float(p.celerity_mean / c_ref),
        c_compressible=factor,
        energy_kept=float(p.energy[-1] / e0) if e0 else math.nan,
        attrs=dict(a),
        fit_bias=bias,
        c_ratio_fit=float(p.celerity_mean / c_fit),
        c_ratio_halves=halves(p, lambda amp: theory_celerity(theory, amp / bias, d, g) * factor),
        width_ends=(ends[0], ends[1]),
        h_lost_ends=float(1.0 - p.height[-1] / p.height[0]),
        c_ratio_lag=float(lag_celerity(t, eta, p.x) / c_ref),
        energy_peak=float(p.energy[peak] / e0) if peak >= 0 and e0 else math.nan,
        energy_peak_t=float(p.time[peak]) if peak >= 0 else math.nan,
    )


def pick_propagation(rows: dict[str, PropRow], prefix: str, res: float) -> list[PropRow]:
    """The propagation runs ``<prefix>_Hd..._dpd<res>`` (``prop`` default, ``propp`` paper)."""
    suffix = f"_dpd{res:g}"
    picked = (r for n, r in rows.items() if n.startswith(f"{prefix}_Hd") and n.endswith(suffix))
    return sorted(picked, key=lambda r: r.ratio)
