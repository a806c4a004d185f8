"""The report's measurements and target statuses on exact waves, built here (no core, < 1 s).

Each stand-in run is a record of eta(x, t) = A(x) sech^2(w (t - t_a - x / c)) at the study's
gauges (every 0.5 m from 1 to 9.5 m), sampled every 0.02 s like the study: a wave of chosen
speed c = r sqrt(g (d + H)) whose height A(x) falls linearly from a2 H at x = 2 m to a8 H at
x = 8 m. So the report's numbers are known exactly: c/sqrt(g(d+H)) = r, H(4)/H = (2 a2 + a8)/3,
decay 2-8 m = 1 - a8/a2, the targets' logic is tested in test_study_targets13.py.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import xarray as xr

from _sphwave import GRAVITY, solitary
from measurements import Row, crest_line, measure
from plan import STUDY_GAUGES

DEPTH = 0.3


@functools.cache
def exact_row(law: str, ratio: float, r: float, a2: float, a8: float, res: float = 30.0) -> Row:
    """The report's :class:`Row` of the stand-in run ``hd_<law>_Hd<ratio>_dpd<res>``."""
    h = ratio * DEPTH
    c = r * solitary.celerity(h, DEPTH)
    w = solitary.k_boussinesq(h, DEPTH) * c  # Boussinesq's width: k1 (x - c t) = k1 c (t - x/c)
    xs = np.array(STUDY_GAUGES)
    amp = h * (a2 + (a8 - a2) * (xs - 2.0) / 6.0)
    t = np.arange(0.0, 8.0, 0.02)
    # crest at x at 0.5 s + x / c: every crest and its back half (above 0.3 of it) have passed
    # x = 9.5 m before the report's cutoff T/2 + x_shore/c (5.3 s at H/d = 0.7, 7.9 s at 0.1)
    eta = amp / np.cosh(w * (t[:, None] - 0.5 - xs / c)) ** 2
    ds = xr.Dataset(
        {
            "eta": (("time", "gauge"), eta),
            "runup": ("time", np.full(t.size, np.nan)),
            "n_lost": ("time", np.zeros(t.size)),
        },
        coords={"time": t, "gauge_x": ("gauge", xs)},
        attrs={
            "wave_height": h,
            "depth": DEPTH,
            "dp": DEPTH / res,
            "paddle": law,
            "slope": 45.0,
            "shoreline_x": 10.0,
            "flat_length": 9.7,  # the last gauge before the toe is x = 9.5 m
            "c0": 10.0 * math.sqrt(GRAVITY * DEPTH),  # coef_sound 10
            "gamma": 7.0,
            "n_fluid": 1000,
            "n_lost": 0,
            "broke": 0,
            "break_t": math.nan,
        },
    )
    return measure(f"hd_{law}_Hd{ratio:.3f}_dpd{res:g}", ds)


def test_the_measurements_recover_the_exact_wave():
    row = exact_row("goring", 0.4, 0.97, 1.06, 0.94)
    assert row.c_ratio == pytest.approx(0.97, rel=1e-6)
    assert row.h4 == pytest.approx((2 * 1.06 + 0.94) / 3, rel=1e-6)  # 1.02
    assert row.decay == pytest.approx(1.0 - 0.94 / 1.06, rel=1e-5)  # 11.3 %
    assert row.heights[8.0] / row.attrs["wave_height"] == pytest.approx(0.94, rel=1e-6)
    # the shape at 4 m is Boussinesq's exactly: k_fit = k1 of the target H, and at H4 = 1.02 H
    # k1(H4) = sqrt(1.02) k1(H); the target profile H sech^2 differs from it only by 2 % of H
    h = row.attrs["wave_height"]
    assert row.shape.k == pytest.approx(solitary.k_boussinesq(h, DEPTH), rel=1e-5)
    assert row.shape.k / row.k1 == pytest.approx(1 / math.sqrt(1.02), rel=1e-5)
    # target_rms: the record is 1.02 H sech^2(tau), the target H sech^2(tau), over |tau| < 1:
    # 0.02 sqrt(mean of sech^4) = 0.02 sqrt(tanh 1 - tanh^3 1 / 3) = 0.02 * 0.783803 = 0.015676
    # (the integral; the report averages the 28 samples in the window: 1 % from it)
    assert row.shape.fit_rms < 1e-6
    assert row.shape.target_rms == pytest.approx(0.015676, rel=0.01)
    # Grimshaw's width at the measured H4 = 1.02 * 0.12 m (eps = 0.408), by hand:
    # sqrt(3 * 0.408 / 4) (1 - 5/8 0.408 + 71/128 0.408^2) / 0.3
    # = 0.553173 * (1 - 0.255 + 0.0923355) / 0.3 = 0.553173 * 0.8373355 / 0.3 = 1.54397 1/m
    assert row.kg == pytest.approx(1.54397, rel=1e-5)
    assert row.celerity == pytest.approx(0.97 * math.sqrt(GRAVITY * 0.42), rel=1e-6)  # d + H


def test_the_new_measures_on_the_exact_wave():
    """Issue 13, section 1, on the stand-in H/d = 0.4 run (r = 0.97, A from 1.06 H at 2 m to
    0.94 H at 8 m, linear in x, no level change): datum and shelf 0; A_m = 1.00 H (the mean
    over the 13 gauges from 2 to 8 m); c over Grimshaw's c3 at e = A_m/d = 0.4: c3^2/(g d) = 1
    + 0.4 - 0.008 - 3 * 0.064/70 = 1.3892571, c/c3 = 0.97 sqrt(1.4 / 1.3892571) = 0.973743;
    per 2 m segment, e = 1.04 * 0.4, 1.00 * 0.4, 0.96 * 0.4 (the segments' mean A); H at the
    toe: the 2-8 m crest line at the toe, x = 9.7 m, A = 1.06 - 0.12 * 7.7 / 6 = 0.906 H; run-up
    by Synolakis at it, 2.831 (0.906 * 0.4)^1.25 = 2.831 * 0.3624 * 0.3624^0.25 = 2.831 *
    0.3624 * 0.775888 = 0.796022 d; the WCSPH column 0.997601."""
    row = exact_row("goring", 0.4, 0.97, 1.06, 0.94)
    h = row.attrs["wave_height"]
    assert max(abs(v) for v in row.datums.values()) < 1e-12
    assert max(abs(v) for v in row.shelves.values() if math.isfinite(v)) < 1e-12
    assert row.h_mean / h == pytest.approx(1.0, rel=1e-6)
    assert row.c_grimshaw_ratio == pytest.approx(0.973743, rel=1e-6)
    for seg, a in zip(row.c_segment_ratios, (1.04, 1.00, 0.96), strict=True):
        e = a * 0.4
        c3 = math.sqrt(GRAVITY * DEPTH * (1 + e - e**2 / 20 - 3 * e**3 / 70))
        assert seg == pytest.approx(0.97 * math.sqrt(GRAVITY * 0.42) / c3, rel=1e-6)
    assert row.toe_x == 9.7 and row.toe_height / h == pytest.approx(0.906, rel=1e-6)
    assert row.runup_theory_toe / DEPTH == pytest.approx(0.796022, rel=1e-5)
    assert row.c_compressible_ratio == pytest.approx(0.997601, abs=1e-6)


def test_the_toe_height_is_the_incident_crest_line_not_the_gauge_by_the_beach():
    """H_toe comes from the 2-8 m crest line (measurements.crest_line): a gauge by the beach
    that reads incident and reflected wave at once (1.65 H at 9.5 m, as H/d = 0.1 at d/dp 15
    did) does not move it; nor does a failed fit (NaN)."""
    heights = {2.0 + 0.5 * i: 1.06 - 0.01 * i for i in range(13)}  # 1.06 at 2 m, 0.94 at 8 m
    heights |= {8.5: 1.2, 9.0: 1.4, 9.5: 1.65, 5.25: math.nan}
    line = crest_line(heights)
    assert line(9.7) == pytest.approx(1.06 - 0.02 * 7.7, rel=1e-12)
    assert crest_line({2.0: 1.0, 9.5: 1.65}) is None  # one gauge in 2-8 m: no line
