"""Regular waves from the piston along a flat flume (issue 16, "Targets"): the height two
wavelengths from the paddle against the target, its change over the next four, the period, the
profile against Stokes' second order, and the free second harmonic of first- and second-order
generation (Madsen 1971).

The tank: a flat bed of depth d = 0.2 m ending in a vertical wall behind a damping zone of 1.5 L
from x = 6.25 L (strength 10 s-1, the default; benches/damping_zone.py: Kr < 1 % from 1.5 L);
regular waves of steepness H/L = 0.02 at the chosen kd (T from the dispersion relation,
H = 0.02 L), ramped over 2 periods, first order or Madsen's second order; resolution H/dp.
The default scheme (leapfrog at CFL 0.3), one thread. Gauges every L/8 from L/4 to 6 L, sampled
every T/20. At fixed kd, H/L and H/dp the cost does not depend on the depth: d/dp =
(kd / (2 pi H/L)) H/dp = 7.96 kd H/dp, the flume is (7.75 / kd) 2 pi d long, so the particle
count (about 7.75 L d / dp^2) and the steps per period (T / dt, dt ~ h / c0 ~ dp / sqrt(g d))
are fixed; d = 0.2 m is only a choice of units.

The analysis (``analyse``), over a window of whole periods [t0, t0 + 4 T] starting once linear
theory's record of the same ramped paddle (``linear_train``) holds the first harmonic within
0.5 % of H at every gauge from 2 L to 6 L (``window_start``: 10 T at kd 0.6, 13 T at kd 1,
17 T at kd 1.6; the group speed's front plus one period, the rule before 18 Dec, gave 10, 11
and 13 T, where the dispersive front still reads 1 % high at 6 L at kd 1 and 3.5 % at kd 1.6):

- the height at x = 2 L: the mean zero-down-crossing height (``crossing.zero_down_crossing``)
  and twice the local first-harmonic amplitude (``crossing.harmonic``) there, over H; beside
  them the incident first harmonic 2 |A_1| / H and the zone's reflection |R_1 / A_1| from the
  least-squares fit of an incident and a reflected wave through the gauges from L to 6 L
  (``harmonics.harmonics``);
- the height change from 2 L to 6 L: (H(6 L) - H(2 L)) / H(2 L) on the least-squares line
  through the local first-harmonic heights (and through the zero-crossing heights) at the
  gauges 2 L <= x_p <= 6 L;
- the period: the mean zero-crossing period at 2 L over T;
- the profile: the bound (wave number 2 k) and free (k2, the dispersion relation's at 2 omega)
  second harmonics separated by least squares along the gauges from L/2 (``harmonics``), the bound
  amplitude against Stokes' a2 (``physics.wavemaker.stokes_second_harmonic``) at the measured
  first-harmonic height, and the mean crest and trough heights at 2 L against Stokes' H/2 + a2
  and H/2 - a2; the free second harmonic travels at its own group speed (about 0.34 c at kd 1),
  so only the gauges its front has passed by t0 (after the ramp) enter that fit.

Commands (each ``run`` writes DIR/kd<kd>_o<order>_r<H/dp>.nc; ``analyse`` appends one JSON line
per file to benches/regular_waves.jsonl and prints it, and the ratio of the free second
harmonics of a first- and a second-order run given together):

    nice -n 10 python benches/regular_waves.py run DIR 1.0 1 2     (kd, order, H/dp[, threads])
    nice -n 10 python benches/regular_waves.py run DIR 1.0 2 2
    python benches/regular_waves.py analyse DIR/kd1_o1_r2.nc DIR/kd1_o2_r2.nc

A ``run`` stopped before its end resumes from the checkpoint beside its file when the same
command is given again (with any thread count); a checkpoint another core wrote is refused with
a CheckpointError that says so: delete it to start afresh.

Measured (18 Dec 2026, main 1824daa's core, one thread each, two runs at once on the loaded
2-core guest; rows in benches/regular_waves.jsonl, the kd 1 ones re-read in the window of
``window_start``, 13-17 T) at resolutions far below the issue's H/dp >= 8 (kd 0.6 at H/dp 2.1:
the tank wants d/dp >= 10, and d/dp = 7.96 kd H/dp):

| kd | H/dp (d/dp) | order | Hzc/H | 2B1/H | dH 2-6L | Tzc/T | bound/a2 | free (m) | free/a2 |
|---|---|---|---|---|---|---|---|---|---|
| 1.0 | 2 (15.9) | 1 | 0.955 | 0.957 | -5.8 % | 0.9988 | 1.02 (0.04 rad) | 2.19e-4 | 0.23 |
| 1.0 | 2 (15.9) | 2 | 0.960 | 0.955 | -5.8 % | 1.0008 | 1.04 (0.05 rad) | 1.67e-4 | 0.18 |
| 1.0 | 3 (23.9) | 1 | 0.969 | 0.969 | -4.7 % | 0.9993 | 1.04 (0.03 rad) | 4.35e-4 | 0.45 |
| 0.6 | 2.1 (10.0) | 1 | 0.906 | 0.888 | -17.5 % | 1.0020 | 0.95 (0.06 rad) | 2.14e-3 | 0.54 |
| 0.6 | 2.1 (10.0) | 2 | 0.951 | 0.884 | -16.0 % | 1.0013 | 0.91 (0.06 rad) | 4.35e-4 | 0.11 |

(Hzc the zero-crossing height at 2 L, 2B1 the local first-harmonic height there; dH the change
on the line through the first-harmonic heights; Tzc the zero-crossing period at 2 L over the
record from t0 to the end, 9 waves at kd 1, 7 at kd 0.6; bound and free from the theory's wave
numbers, a2 Stokes' at the measured height.) Ratio of the free second harmonics, first / second
order: **1.31 at kd 1.0** (1.18 with the measured wave numbers), **4.92 at kd 0.6** (3.74).
Madsen's approximation puts the first-order free harmonic at 1.56e-4 m (0.14 a2) at kd 1.0, near
the zero of his X2 at kd = 1.157, and 3.87e-3 m (0.67 a2) at kd 0.6: at kd 1 there is little for
the second order to remove, and the misfit at 2 omega (1.9-3.9e-4 m) is as large as the free
harmonics; kd 0.6 is where the issue's factor 5 can be read. Against the targets: the height at
2 L misses 3 % (-4 to -4.5 % at kd 1, d/dp 16; -5 to -12 % at d/dp 10), its change over 4 L is
under 5 % at kd 1, H/dp 3 only (-5.8 % at H/dp 2, -4.7 % at 3; -16 to -18 % at d/dp 10, the
damping of 10 particles across the depth), the period is the paddle's within 0.2 % at 2 L (0.4 %
at d/dp 10, averaged over the gauges 2-6 L), the bound harmonic is Stokes' within 4 % (kd 1) and
9 % (kd 0.6) in amplitude and 0.06 rad in phase. Crest and trough at 2 L, kd 1, first order:
0.01302 and 0.01080 m against Stokes' 0.01301 and 0.01103 m at the measured first harmonic. The
wave numbers the fit measures: the first harmonic's 0.991 k at kd 1 (0.983 k at kd 0.6: Stokes'
third order makes the wave faster), the free harmonic's 1.04-1.05 k2 at kd 1 (0.41 m, 33 dp
long: the coarse resolution slows it), 1.00-1.02 k2 at kd 0.6. At H/dp 3 (kd 1, first order
only: the second-order run was stopped for time) the height at 2 L comes to 0.969 H, its change
over 4 L to -4.7 % (from -5.8 %), the free harmonic travels at k2 (1.003 k2) and is 4.35e-4 m,
2.8 times Madsen's estimate (the misfit at 2 omega falls to 1.6e-4 m): the H/dp 2 runs
under-read it (2.2e-4 m at 1.04 k2), so their ratio 1.3 says little.

At the issue's resolution, kd 0.6, H/dp 8 (d/dp 38.2), first order, DBC (18 Dec, main 164310b's
core, one thread, 8,566 s wall beside other runs; 134,220 particles, 115,109 steps, 1.54e10
particle-steps, 7,806 s of CPU: 2.0e6 per CPU second): the zero-crossing height at 2 L is
**1.006 H** (target within 3 %: met) and its line changes **-3.75 %** from 2 L to 6 L (< 5 %:
met); the first harmonic alone reads 0.948 H at 2 L and -5.3 % (missed), because at kd 0.6 the
free second harmonic that first-order generation leaves (3.28e-3 m, 0.67 a2, Madsen's 3.87e-3
m) trades height with the first along the flume: the first harmonic at L/4, L/2, L, 2 L, 4 L,
6 L reads 0.966, 0.943, 0.889, 0.948, 0.901, 0.880 H, with the zone's reflection only 0.5 %;
the line through it from L to 6 L falls only 0.31 % per L. The period is T within 0.1 % over
the record (0.45 % in the 4-period window), the bound harmonic Stokes' within 0.03 % and 0.027
rad. Madsen's second order at H/dp 8 (the same 2 h) is what would separate the two readings.

Second order at kd 0.6, H/dp 8, DBC, the same tank (18 Dec, run on a9b3db9:
the flat flume is the one above but for the vertical wall's corner behind the zone, rebuilt
since; one thread, 8,517 s wall, 7,292 s CPU, 115,147 steps): the free second harmonic is
2.31e-4 m (0.045 a2), **14.2 times smaller** than the first order's 3.28e-3 m (17.5 with the
measured wave numbers: target 5, met); the zero-crossing height at 2 L 1.016 H, its change
over 4 L -4.1 %; the first harmonic 0.947 H and -2.7 %; period within 0.1 % over the record;
bound harmonic 0.989 of Stokes' a2, 0.011 rad. The first harmonic stays where the first
order left it (0.948 H): the free harmonic's trade was not its deficit. Crest plus trough at
2 L is 0.0424 m (1.012 H) against 2 B1 = 0.0397 m: a third harmonic of about 1.3 mm carries
the difference (Stokes' third order k^2 a^3 B33, B33 = 3 (8 cosh^6 kd + 1) / (64 sinh^6 kd) =
16.4, gives 1.15 mm at a = B1; the Ursell number is 23).

Cost: 16,660 particles and 38,505 steps for 22.0 T at kd 1, H/dp 2 (6.4e8 particle-steps, 308 s
of CPU: 2.1e6 particle-steps per CPU second on one thread); 34,233 particles and 58,760 steps
at H/dp 3 (2.0e9, 1,056 s: 1.9e6 per CPU second); 12,510 particles and 29,480 steps at kd 0.6,
H/dp 2.1 (165 s). At the issue's H/dp = 8 (``sphwave.estimate`` of this tank, its
step count 10-12 % short of a run's at H/dp 2): kd 0.6 134,220 particles, 99k-110k steps for
17 T, 1.3-1.5e10 particle-steps; kd 1.0 215,200 particles, 139k-153k steps for 22 T,
3.0-3.3e10; kd 1.6 333,560 particles, 189k-208k steps for 26 T, 6.3-6.9e10; at the core's
4.6e6 particle-steps/s on 2 threads of an idle guest (benches/RESULTS.md, the default scheme)
about 0.9, 2.0 and 4.2 h per run (2.0, 4.4 and 9.2 h on one thread at this run's rate), twice
that for the pair of orders. Most of the duration waits for the slow free harmonic (group
speed 0.34 c at kd 1, 0.27 c at 1.6) to cross 5 L; the first-harmonic targets alone need 15 T
at kd 1.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

import sphwave
from sphwave.analysis.waves.crossing import harmonic, zero_down_crossing
from sphwave.analysis.waves.harmonics import harmonics
from sphwave.physics.constants import GRAVITY
from sphwave.physics.dispersion import wave_number
from sphwave.physics.wavemaker import (
    madsen_second_order_stroke,
    piston_transfer,
    stokes_second_harmonic,
)

DEPTH = 0.2
STEEPNESS = 0.02
ZONE_START, ZONE_LENGTH = 6.25, 1.5  # wavelengths
GAUGE_STEP, GAUGE_FIRST, GAUGE_LAST = 1.0 / 8.0, 0.25, 6.0  # wavelengths
SAMPLES_PER_PERIOD = 20
RAMP_PERIODS = 2.0
WINDOW_PERIODS = 4
WINDOW_TOL = 0.005  # the linear train's first harmonic in the window, every gauge 2-6 L
OUT = Path(__file__).with_name("regular_waves.jsonl")


def design(kd: float) -> dict[str, float]:
    """k (rad/m), omega (rad/s), T (s), L (m), H (m), c_g (m/s) at kd in DEPTH."""
    k = kd / DEPTH
    omega = float(np.sqrt(GRAVITY * k * np.tanh(kd)))
    cg = 0.5 * omega / k * (1.0 + 2.0 * kd / np.sinh(2.0 * kd))
    length = 2.0 * np.pi / k
    return {
        "k": k,
        "omega": omega,
        "T": 2.0 * np.pi / omega,
        "L": length,
        "H": STEEPNESS * length,
        "cg": float(cg),
    }


def linear_train(kd: float, x: np.ndarray, t: np.ndarray) -> np.ndarray:
    """eta[x, t] (m) of linear theory for the bench's first-order paddle at kd: the half-cosine
    ramped stroke r(t) (H / (2 m1)) sin(omega t) (``sphwave.waves.Regular``'s first component),
    each frequency of its spectrum sent at Biesel's transfer m1(k d) and carried at the
    dispersion relation's k (the progressive waves; the evanescent modes, below 1e-4 of the wave
    from x = L/4 on, are left out). Computed by FFT of the stroke over a record of 512 T
    sampled at T/40, the stroke stopped after 64 T: the fastest linear wave (sqrt(g d)) brings
    the stop to x only after 64 T, and t must end before (checked)."""
    w = design(kd)
    period = w["T"]
    x, t = np.asarray(x, dtype=float), np.asarray(t, dtype=float)
    if t.size and float(t.max()) > 64.0 * period:
        raise ValueError(f"t must end by 64 T = {64.0 * period:.4g} s, got {float(t.max())!r} s")
    wave = sphwave.waves.Regular(height=w["H"], period=period, ramp_periods=RAMP_PERIODS)
    amps, omegas, _ = wave.paddle_components(DEPTH)
    dt = period / 40.0
    n = 512 * 40
    tt = np.arange(n) * dt
    ramp_t = RAMP_PERIODS * period
    r = np.where(tt < ramp_t, 0.5 * (1.0 - np.cos(np.pi * tt / ramp_t)), 1.0)
    stroke = np.where(tt <= 64.0 * period, r * amps[0] * np.sin(omegas[0] * tt), 0.0)
    om = 2.0 * np.pi * np.fft.rfftfreq(n, dt)
    k = np.array([wave_number(o, DEPTH) if o > 0.0 else 0.0 for o in om])
    gain = np.where(k > 0.0, piston_transfer(np.maximum(k, 1e-12) * DEPTH), 0.0)
    spectrum = np.fft.rfft(stroke) * gain
    out = np.empty((x.size, t.size))
    for i, xi in enumerate(x):
        out[i] = np.interp(t, tt, np.fft.irfft(spectrum * np.exp(-1j * k * xi), n))
    return out


def window_start(kd: float) -> float:
    """t0 (s) of the first harmonic's window [t0, t0 + 4 T): the first whole number of periods,
    from the one after the train's front (c_g, from the end of the ramp) plus one period has
    passed x = 6 L, at which :func:`linear_train` holds the first-harmonic height within
    WINDOW_TOL of H at every gauge from 2 L to 6 L. The front of a dispersive train overshoots
    behind its group-speed position (at kd 1.6, 3.5 % at 6 L a period after it), so the group
    speed alone starts the window too early there."""
    w = design(kd)
    period = w["T"]
    t0 = RAMP_PERIODS * period + GAUGE_LAST * w["L"] / w["cg"] + period
    start = int(np.ceil(t0 / period - 1e-9))
    xs = np.array([x for x in gauges(kd) if x >= 2.0 * w["L"] - 1e-9])
    t = np.arange(0.0, 64.0 * period, period / SAMPLES_PER_PERIOD)
    eta = linear_train(kd, xs, t)
    while start + WINDOW_PERIODS < 64:
        win = _window(t, start * period, period)
        amp, _ = harmonic(t[win], eta[:, win], 1.0 / period)
        if float(np.max(np.abs(2.0 * amp / w["H"] - 1.0))) <= WINDOW_TOL:
            return float(start * period)
        start += 1
    raise ValueError(f"the linear train at kd {kd:g} does not settle within 64 periods")


def free_window_start(kd: float) -> float:
    """t0 (s) of the second harmonics' window: a whole number of periods once the front of the
    free second harmonic (group speed at 2 omega, from the end of the ramp) plus one period has
    passed 5 L (the gauges it has not passed are left out of that fit, :func:`free_reach`)."""
    w = design(kd)
    t0 = RAMP_PERIODS * w["T"] + 5.0 * w["L"] / free_group_speed(kd) + w["T"]
    return float(max(np.ceil(t0 / w["T"] - 1e-9) * w["T"], window_start(kd)))


def free_group_speed(kd: float) -> float:
    """c_g (m/s) of the free wave at 2 omega (wave number k2 of the dispersion relation)."""
    w = design(kd)
    k2 = wave_number(2.0 * w["omega"], DEPTH)
    return float(w["omega"] / k2 * (1.0 + 2.0 * k2 * DEPTH / np.sinh(2.0 * k2 * DEPTH)))


def free_reach(kd: float, t0: float) -> float:
    """x (m) the free second harmonic's front had passed at t0 - T (from the end of the ramp)."""
    w = design(kd)
    return float(free_group_speed(kd) * (t0 - (RAMP_PERIODS + 1.0) * w["T"]))


def gauges(kd: float) -> list[float]:
    """Gauge positions x (m): every L/8 from L/4 to 6 L."""
    w = design(kd)
    n = round((GAUGE_LAST - GAUGE_FIRST) / GAUGE_STEP)
    return [float((GAUGE_FIRST + i * GAUGE_STEP) * w["L"]) for i in range(n + 1)]


def case(kd: float, order: int, h_over_dp: float) -> sphwave.Case:
    """The flume at kd, generation order 1 or 2, resolution H/dp."""
    if order not in (1, 2):
        raise ValueError(f"order must be 1 or 2, got {order!r}")
    w = design(kd)
    dt_out = w["T"] / SAMPLES_PER_PERIOD
    duration = free_window_start(kd) + WINDOW_PERIODS * w["T"]
    return sphwave.Case(
        depth=DEPTH,
        dp=w["H"] / h_over_dp,
        flat_length=(ZONE_START + ZONE_LENGTH) * w["L"],
        slope=90.0,
        duration=duration + 0.5 * dt_out,
        gauges=gauges(kd),
        output_interval=dt_out,
        checkpoint_interval=2 * SAMPLES_PER_PERIOD * dt_out,
        wave=sphwave.waves.Regular(
            height=w["H"], period=w["T"], second_order=order == 2, ramp_periods=RAMP_PERIODS
        ),
        absorber=sphwave.DampingZone(length=ZONE_LENGTH * w["L"]),
        threads=1,
    )


def run(directory: str, kd: float, order: int, h_over_dp: float, threads: int = 1) -> Path:
    """Run the flume on ``threads`` threads; the gauges' records go to
    DIR/kd<kd>_o<order>_r<H/dp>.nc. A run stopped before its end (the checkpoint beside it is
    written every two periods) resumes from DIR/kd<kd>_o<order>_r<H/dp>.ckpt when the same
    command is given again, with any thread count: the records are bit-identical to an
    uninterrupted run's."""
    path = Path(directory) / f"kd{kd:g}_o{order}_r{h_over_dp:g}.nc"
    path.parent.mkdir(parents=True, exist_ok=True)
    c = dataclasses.replace(case(kd, order, h_over_dp), threads=threads)
    checkpoint = path.with_suffix(".ckpt")
    restart = checkpoint if checkpoint.exists() else None
    est = sphwave.estimate(c)
    print(est.text(), flush=True)
    if restart is not None:
        print(f"resuming from {restart}", flush=True)
    start = time.process_time()
    sphwave.simulate(c, output=path, progress=False, overwrite=True, restart=restart)
    print(f"{path}: {time.process_time() - start:.0f} s of CPU", flush=True)
    return path


def madsen_free(kd: float) -> float:
    """The free second harmonic's amplitude (m) that first-order generation leaves in Madsen's
    (1971) approximation: the wave Madsen's X2 would make, m1(k2 d) |X2| (the transfer
    function at 2 omega; X2 cancels it), for the bench's H at kd."""
    w = design(kd)
    k2 = wave_number(2.0 * w["omega"], DEPTH)
    x2 = madsen_second_order_stroke(w["H"], w["k"], DEPTH)
    return float(piston_transfer(k2 * DEPTH) * abs(x2))


def _window(t: np.ndarray, t0: float, period: float) -> np.ndarray:
    """The samples of [t0, t0 + WINDOW_PERIODS T): whole periods."""
    return (t >= t0 - 1e-6 * period) & (t < t0 + (WINDOW_PERIODS - 1e-6) * period)


def _line_change(x: np.ndarray, heights: np.ndarray, x0: float, x1: float) -> float:
    """(H(x1) - H(x0)) / H(x0) on the least-squares line through the heights at x0 <= x <= x1."""
    sel = (x >= x0 - 1e-9) & (x <= x1 + 1e-9)
    slope, icept = np.polyfit(x[sel], heights[sel], 1)
    return float(slope * (x1 - x0) / (icept + slope * x0))


def _crest_trough(t: np.ndarray, eta: np.ndarray) -> tuple[float, float]:
    """Mean crest elevation and trough depth (m) of the zero-down-crossing waves of a record,
    about its mean."""
    z = eta - eta.mean()
    starts = zero_down_crossing(t, eta).start
    crests, troughs = [], []
    for a, b in zip(starts[:-1], starts[1:], strict=True):
        seg = z[(t > a) & (t <= b)]
        crests.append(seg.max())
        troughs.append(-seg.min())
    return float(np.mean(crests)), float(np.mean(troughs))


def analyse(path: str) -> dict:
    """The row of one run's file (the module's text)."""
    ds = sphwave.open_dataset(path)
    c = sphwave.Case.from_dataset(path)
    wave = c.wave
    kd = round(wave_number(2.0 * np.pi / wave.period, c.depth) * c.depth, 9)
    w = design(kd)
    L, T, H, d = w["L"], w["T"], wave.height, c.depth
    t, eta, x = ds["time"].values, ds["eta"].values.T, ds["gauge_x"].values
    i2 = int(np.argmin(np.abs(x - 2.0 * L)))
    t0 = window_start(kd)
    win = _window(t, t0, T)
    tw, ew = t[win], eta[:, win]
    amp, _ = harmonic(tw, ew, 1.0 / T)
    zc = [zero_down_crossing(tw, e) for e in ew]
    crest, trough = _crest_trough(tw, ew[i2])
    late = t >= t0 - 1e-6 * T
    periods = [zero_down_crossing(t[late], e).mean_period for e in eta[:, late]]
    along = (x >= 2.0 * L - 1e-9) & (x <= 6.0 * L + 1e-9)
    a2_local = float(stokes_second_harmonic(2.0 * amp[i2], w["k"], d))
    far = x >= L - 1e-9
    first = harmonics(tw, ew[far], x[far], 1.0 / T, d)
    return {
        "kd": kd,
        "order": 2 if wave.second_order else 1,
        "H_over_dp": round(H / c.dp, 6),
        "d_over_dp": round(d / c.dp, 3),
        "H": H,
        "T": T,
        "L": L,
        "window_T": [round(t0 / T, 3), round(t0 / T) + WINDOW_PERIODS],
        "H_zc_2L_over_H": round(zc[i2].mean_height / H, 4),
        "H_1_2L_over_H": round(2.0 * amp[i2] / H, 4),
        "H_1_incident_over_H": round(first.height / H, 4),
        "Kr_first_harmonic": round(abs(first.reflected) / abs(first.incident), 4),
        "change_2L_6L_first_harmonic": round(_line_change(x, 2.0 * amp, 2 * L, 6 * L), 4),
        "change_2L_6L_zero_crossing": round(
            _line_change(x, np.array([z.mean_height for z in zc]), 2 * L, 6 * L), 4
        ),
        "T_zc_2L_over_T": round(zc[i2].mean_period / T, 5),
        "T_zc_2L_record_over_T": round(periods[i2] / T, 5),
        "T_zc_2L_6L_record_over_T": round(float(np.mean(np.array(periods)[along])) / T, 5),
        "record_T": [round(t0 / T, 3), round(float(t[-1]) / T, 2)],
        "crest_2L_m": round(crest, 6),
        "trough_2L_m": round(trough, 6),
        "stokes_crest_2L_m": round(amp[i2] + a2_local, 6),
        "stokes_trough_2L_m": round(amp[i2] - a2_local, 6),
        "particles": int(ds.attrs["n_particles"]),
        "steps": int(ds.attrs["steps"]),
        "wall_s": round(float(ds.attrs["wall_time"]), 1),
        "status": str(ds.attrs["status"]),
        **_second(t, eta, x, kd, d),
    }


def _second(t: np.ndarray, eta: np.ndarray, x: np.ndarray, kd: float, d: float) -> dict:
    """The second harmonics' part of a row; empty when the record ends before its window."""
    w = design(kd)
    L, T = w["L"], w["T"]
    tf = free_window_start(kd)
    fwin = _window(t, tf, T)
    if fwin.sum() < WINDOW_PERIODS * SAMPLES_PER_PERIOD:
        return {}
    sel = (x >= 0.5 * L - 1e-9) & (x <= free_reach(kd, tf))
    tw, ew = t[fwin], eta[sel][:, fwin]
    second = harmonics(tw, ew, x[sel], 1.0 / T, d)
    measured = harmonics(tw, ew, x[sel], 1.0 / T, d, measure_wave_numbers=True)
    return {
        "second_window_T": [round(tf / T, 3), round(tf / T) + WINDOW_PERIODS],
        "second_gauges_m": [round(float(x[sel][0]), 4), round(float(x[sel][-1]), 4)],
        "H_1_second_window_over_H": round(second.height / w["H"], 4),
        "bound_m": round(abs(second.bound), 7),
        "stokes_bound_m": round(second.stokes_bound, 7),
        "bound_over_stokes": round(second.bound_ratio, 4),
        "bound_phase_rad": round(second.bound_phase, 3),
        "free_m": round(abs(second.free), 7),
        "free_over_stokes_bound": round(abs(second.free) / second.stokes_bound, 4),
        "madsen_free_first_order_m": round(madsen_free(kd), 7),
        "misfit_2omega_m": round(second.misfit[1], 7),
        "measured_k_first_over_k": round(measured.k_first / measured.k, 5),
        "measured_k_free_over_k2": round(measured.k_free / measured.k2, 5),
        "measured_bound_over_stokes": round(measured.bound_ratio, 4),
        "measured_bound_phase_rad": round(measured.bound_phase, 3),
        "measured_free_m": round(abs(measured.free), 7),
        "measured_misfit_2omega_m": round(measured.misfit[1], 7),
    }


def main(args: list[str]) -> None:
    if args[:1] == ["run"] and len(args) in (5, 6):
        threads = int(args[5]) if len(args) == 6 else 1
        run(args[1], float(args[2]), int(args[3]), float(args[4]), threads)
    elif args[:1] == ["analyse"] and len(args) > 1:
        rows = [analyse(p) for p in args[1:]]
        with OUT.open("a") as f:
            for row in rows:
                f.write(json.dumps(row) + "\n")
                print(json.dumps(row), flush=True)
        for a in rows:
            for b in rows:
                if "free_m" not in a or "free_m" not in b:
                    continue
                if (a["order"], b["order"]) == (1, 2) and (a["kd"], a["H_over_dp"]) == (
                    b["kd"],
                    b["H_over_dp"],
                ):
                    ratio = a["free_m"] / b["free_m"]
                    ratio_m = a["measured_free_m"] / b["measured_free_m"]
                    print(
                        f"kd {a['kd']:g}, H/dp {a['H_over_dp']:g}: free second harmonic, "
                        f"first / second order = {ratio:.2f} (theory's k2), {ratio_m:.2f} "
                        "(measured wave numbers)"
                    )
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
