"""The report's measurements and target statuses on exact waves, built here (no core, < 1 s).

Each stand-in run is a record of eta(x, t) = A(x) sech^2(w (t - t_a - x / c)) at the study's
gauges (every 0.5 m from 1 to 9.5 m), sampled every 0.02 s like the study: a wave of chosen
speed c = r sqrt(g (d + H)) whose height A(x) falls linearly from a2 H at x = 2 m to a8 H at
x = 8 m. So the report's numbers are known exactly: c/sqrt(g(d+H)) = r, H(4)/H = (2 a2 + a8)/3,
decay 2-8 m = 1 - a8/a2, and each target's status follows from them.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import xarray as xr

from _sphwave import GRAVITY, PAPER_RATIOS, solitary
from measurements import Row, measure
from plan import STUDY_GAUGES
from text_targets import target_lines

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


def study(law: str = "goring", changed: dict | None = None, ratios=PAPER_RATIOS) -> dict:
    """Rows of an H/d study in which every wave has r = 0.98, a2 = 1.03, a8 = 1.00 (celerity
    2 % slow, H(4)/H = 1.02, decay 1 - 1/1.03 = 2.9 %: every target met), but those in
    ``changed`` (H/d -> (r, a2, a8))."""
    changed = changed or {}
    rows = [exact_row(law, v, *changed.get(v, (0.98, 1.03, 1.00))) for v in ratios]
    return {row.name: row for row in rows}


def line(lines: list[str], start: str, law: str = "goring") -> str:
    """The target line that starts with ``start`` for ``law``."""
    return next(s for s in lines if s.startswith(f"| {start}") and f"| {law} |" in s)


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
    toe: the last gauge on the flat, x = 9.5 m, A = 1.06 - 0.12 * 7.5 / 6 = 0.91 H; run-up by
    Synolakis at it, 2.831 (0.91 * 0.4)^1.25 = 2.831 * 0.364 * 0.364^0.25 = 2.831 * 0.364 *
    0.776739 = 0.800418 d; the WCSPH column 0.997601."""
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
    assert row.toe_x == 9.5 and row.toe_height / h == pytest.approx(0.91, rel=1e-6)
    assert row.runup_theory_toe / DEPTH == pytest.approx(0.800418, rel=1e-5)
    assert row.c_compressible_ratio == pytest.approx(0.997601, abs=1e-6)


def test_every_target_met():
    lines = target_lines(study(), 30.0, laws=("goring",))
    celerity = line(lines, "celerity")  # every H/d is 2.0 % slow: any is the worst
    assert "| goring | worst 2.0 % (H/d = " in celerity
    assert celerity.endswith("; 7 of 7 H/d run) | **met** |")
    assert line(lines, "crest at x = 4 m").endswith("| goring | worst 2.0 % | **met** |")
    assert line(lines, "H/d = 0.1").endswith("| 2.0 % at d/dp = 30 | **met** at this d/dp |")
    decay = line(lines, "crest decay")
    assert "0.1: 2.9 %, 0.2: 2.9 %" in decay and decay.endswith("| **met** |")


def test_one_slow_wave_misses_the_celerity_target():
    lines = target_lines(study(changed={0.4: (0.96, 1.03, 1.00)}), 30.0, laws=("goring",))
    assert line(lines, "celerity").endswith(
        "| goring | worst 4.0 % (H/d = 0.4; 7 of 7 H/d run) | **missed** |"
    )
    assert line(lines, "crest at x = 4 m").endswith("| **met** |")  # the others unchanged


def test_a_low_decaying_crest_misses_height_and_decay():
    # H/d = 0.6: a2 = 0.90, a8 = 0.84: H(4)/H = (1.80 + 0.84)/3 = 0.88 (12 % low, outside 10 %),
    # decay 1 - 0.84/0.90 = 6.7 % (above 5 %)
    lines = target_lines(study(changed={0.6: (0.98, 0.90, 0.84)}), 30.0, laws=("goring",))
    assert line(lines, "crest at x = 4 m").endswith(
        "| goring | worst 12.0 %; outside: H/d = 0.6 | **missed** |"
    )
    decay = line(lines, "crest decay")
    assert "0.6: 6.7 %" in decay and decay.endswith("| **missed** |")
    assert line(lines, "celerity").endswith("| **met** |")


def test_an_incomplete_study_is_not_measured_and_a_law_without_runs_says_so():
    rows = study(ratios=(0.2, 0.3, 0.4))  # 3 of 7 H/d, all within the targets
    lines = target_lines(rows, 30.0)
    assert line(lines, "celerity").endswith("; 3 of 7 H/d run) | not measured |")
    assert line(lines, "crest at x = 4 m").endswith("| not measured |")
    assert line(lines, "crest decay").endswith("| not measured |")
    assert "| all | rayleigh | no runs | not measured |" in lines
    # a miss is a miss even with H/d missing
    slow = study(changed={0.3: (0.95, 1.03, 1.00)}, ratios=(0.2, 0.3, 0.4))
    assert line(target_lines(slow, 30.0), "celerity").endswith("| **missed** |")


def test_a_growing_crest_misses_the_decay_target_too():
    # the target is |decay| < 5 %: H/d = 0.2 growing from 0.95 H to 1.01 H, 1 - 1.01/0.95 = -6.3 %
    lines = target_lines(study(changed={0.2: (0.98, 0.95, 1.01)}), 30.0, laws=("goring",))
    decay = line(lines, "crest decay")
    assert "0.2: -6.3 %" in decay and decay.endswith("| **missed** |")
