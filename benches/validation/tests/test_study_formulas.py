"""The formulas behind the report's numbers, against values worked out by hand from the
published formulas (each comment shows the arithmetic), and the crest-shape fit on exact
profiles. No core, no run: milliseconds.

The theory module quotes: Grimshaw (1971) / Fenton (1972) to third order, Synolakis (1987),
Grilli, Svendsen & Subramanya (1997). The Grilli coefficients are checked here against the
formulas as the module quotes them, not against a copy of the paper (there is none here).
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from _sphwave import GRAVITY, beach, crest, solitary, tan_deg
from text_explain import explanation_lines, nu_art


@pytest.mark.parametrize(
    ("eps", "expected"),
    [
        # 1 + 0.3 - 0.3^2/20 - 3 * 0.3^3/70 = 1 + 0.3 - 0.0045 - 0.00115714 = 1.29434286
        (0.3, 1.2943428571),
        # 1 + 0.1 - 0.01/20 - 3 * 0.001/70 = 1 + 0.1 - 0.0005 - 0.00004286 = 1.09945714
        (0.1, 1.0994571429),
    ],
)
def test_grimshaw_celerity_third_order(eps, expected):
    """c^2 / (g d) = 1 + e - e^2/20 - 3 e^3/70 (Grimshaw 1971; Fenton 1972).

    The brief for this test quoted 1.29384 at e = 0.3; the formula it states gives 1.294343
    (1.29384 is near the value with a fourth-order term added, not the third-order one)."""
    d = 0.3
    c = solitary.celerity_grimshaw(eps * d, d)
    assert c**2 / (GRAVITY * d) == pytest.approx(expected, rel=1e-9)
    # the first-order speed sqrt(g (d + H)) is the same series cut after e: 1 + e
    assert solitary.celerity(eps * d, d) ** 2 / (GRAVITY * d) == pytest.approx(1 + eps, rel=1e-12)
    assert solitary.celerity_grimshaw(0.0, d) == pytest.approx(math.sqrt(GRAVITY * d), rel=1e-12)


def test_grimshaw_width_third_order():
    """alpha d = sqrt(3 e / 4) (1 - 5/8 e + 71/128 e^2), at e = 0.3, d = 0.3 m:
    sqrt(0.225) = 0.4743416; 1 - 0.1875 + 0.5546875 * 0.09 = 0.8624219;
    0.4743416 * 0.8624219 / 0.3 = 1.363609 1/m; Boussinesq's sqrt(3 H / (4 d^3)) =
    sqrt(0.27 / 0.108) = sqrt(2.5) = 1.581139 1/m."""
    assert solitary.k_grimshaw(0.09, 0.3) == pytest.approx(1.363609, rel=1e-6)
    assert solitary.k_boussinesq(0.09, 0.3) == pytest.approx(1.581139, rel=1e-6)
    # to first order in e the two agree: k_Grimshaw / k1 = 1 - 5/8 e + O(e^2)
    ratio = solitary.k_grimshaw(0.003, 0.3) / solitary.k_boussinesq(0.003, 0.3)
    assert ratio == pytest.approx(1 - 0.625 * 0.01, abs=1e-4)


def test_synolakis_runup():
    """R/d = 2.831 sqrt(cot beta) (H/d)^(5/4): at H/d = 0.3 on 45 degrees, 0.3^1.25 =
    0.3 * 0.3^0.25 = 0.3 * 0.740083 = 0.222025, R/d = 2.831 * 0.222025 = 0.628552; on 1:10
    (cot 10 = 10, beta = atan 0.1 = 5.7106 degrees) sqrt(10) = 3.162278 times that, 1.987643."""
    assert beach.synolakis_runup(0.3, tan_deg(45.0)) == pytest.approx(0.628552, rel=1e-5)
    slope = math.degrees(math.atan(0.1))
    assert beach.synolakis_runup(0.3, tan_deg(slope)) == pytest.approx(1.987643, rel=1e-5)


def test_grilli_slope_parameter_breaker_type_and_depth():
    """S0 = 1.521 tan(beta) / sqrt(H/d); the paper's breaking wave, H/d = 0.794 on 1:10:
    1.521 * 0.1 / 0.891067 = 0.170694, a plunging breaker (0.025 < S0 < 0.30), as the paper's
    figures and the README's run show; H/d = 0.6 on 45 degrees: 1.521 / 0.774597 = 1.963603,
    no breaking (S0 >= 0.37). Breaking depth h_b/d = 0.149 / S0^0.523 at S0 = 0.170694:
    ln S0 = -1.767881, times 0.523 = -0.924602, exp = 0.396689, 0.149 / 0.396689 = 0.375609."""
    s0 = beach.grilli_s0(0.794, 0.1)
    assert s0 == pytest.approx(0.170694, rel=1e-5)
    assert beach.grilli_breaker_type(s0) == "plunging"
    assert beach.grilli_s0(0.6, tan_deg(45.0)) == pytest.approx(1.963603, rel=1e-6)
    assert beach.grilli_breaker_type(1.963603) == "no breaking"
    bd = beach.grilli_breaking_depth(0.794, 0.1)
    assert bd == pytest.approx(0.375609, rel=1e-5)
    # the classification's bounds (Grilli et al. 1997): 0.025, 0.30, 0.37
    kinds = [beach.grilli_breaker_type(s) for s in (0.02, 0.03, 0.29, 0.31, 0.36, 0.38)]
    assert kinds == ["spilling", "plunging", "plunging", "surging", "surging", "no breaking"]


def test_artificial_viscosity_of_a_run():
    """nu = alpha h c0 / 8 (Monaghan 2005, 2D): alpha 0.01, h = 1.3 * 0.03 = 0.039 m,
    c0 = 17.155 m/s (coef_sound 10 at d = 0.3 m): 0.01 * 0.039 * 17.155 / 8 = 8.363e-4 m^2/s."""
    row = SimpleNamespace(attrs={"alpha": 0.01, "h": 0.039, "c0": 17.155174})
    assert nu_art(row) == pytest.approx(8.363e-4, rel=1e-4)


def test_the_viscosity_trend_reads_only_runs_with_the_artificial_viscosity():
    """The decay against Monaghan's nu = alpha h c0 / 8 is drawn only from runs that have that
    term: the default scheme's laminar runs carry an alpha they do not use (the report is asked
    for d/dp 60, where these stand-ins have no H/d study of their own)."""

    def run(res, viscosity):
        attrs = {"alpha": 0.01, "h": 2.5 * 0.3 / res, "c0": 17.155, "coef_sound": 10.0}
        return SimpleNamespace(
            name=f"hd_goring_Hd0.300_dpd{res:g}",
            law="goring",
            resolution=res,
            ratio=0.3,
            decay=0.05,
            c_ratio=0.99,
            runup=0.2,
            runup_theory_toe=math.nan,  # no run-up measured: no run-up line
            runup_linear_toe=math.nan,
            attrs={**attrs, "viscosity": viscosity},
        )

    laminar = {
        r.name: r for r in (run(10.0, "laminar"), run(15.0, "laminar"), run(30.0, "laminar"))
    }
    assert not any("artificial viscosity nu" in s for s in explanation_lines(laminar, 60.0))
    monaghan = {
        r.name: r
        for r in (run(10.0, "artificial"), run(15.0, "artificial"), run(30.0, "artificial"))
    }
    assert any("artificial viscosity nu" in s for s in explanation_lines(monaghan, 60.0))


def _record(amplitude: float, k: float, c: float, t0: float = 2.0):
    t = np.arange(0.0, 4.0, 0.002)
    return t, amplitude / np.cosh(k * c * (t - t0)) ** 2


def test_shape_fit_recovers_an_exact_crest_and_measures_the_target_misfit():
    """A record eta = 0.8 H sech^2(k1 c (t - t0)): the fit returns A = 0.8 H and k = k1 with no
    misfit; the target profile H sech^2 misses it by 0.2 H sech^2(tau) over |tau| < 1, whose
    rms is 0.2 sqrt(mean of sech^4) = 0.2 sqrt(tanh 1 - tanh^3 1 / 3) = 0.2 * 0.783802 =
    0.156760 (over H). A record 1.1 times narrower gives k = 1.1 k1."""
    h, d = 0.09, 0.3
    c, k1 = solitary.celerity(h, d), solitary.k_boussinesq(h, d)
    shape = crest.shape_fit(*_record(0.8 * h, k1, c), c, h, d)
    assert shape.amplitude == pytest.approx(0.8 * h, rel=1e-6)
    assert shape.k == pytest.approx(k1, rel=1e-6)
    assert shape.fit_rms < 1e-6
    assert shape.target_rms == pytest.approx(0.156760, rel=1e-3)  # 323 samples in the window
    narrow = crest.shape_fit(*_record(h, 1.1 * k1, c), c, h, d)
    assert narrow.k == pytest.approx(1.1 * k1, rel=1e-6)
    assert narrow.amplitude == pytest.approx(h, rel=1e-6)


def _theory_record(ratio, stretch=1.0, depth=0.3, interval=0.02):
    """The exact wave of H/d = ``ratio`` passing a gauge, its time axis ``stretch``ed (a wider
    hump of the same height above 1), as a run's record; the theory's celerity."""
    from _sphwave import GRAVITY, THEORIES

    surface, celerity = THEORIES["exact"][0], THEORIES["exact"][3]
    h = ratio * depth
    c = float(celerity(h, depth, GRAVITY))
    t = np.arange(0.0, 30.0 * depth / c, interval)
    eta = np.asarray(surface(-c * (t - 15.0 * depth / c) / stretch, h, depth), dtype=float)
    return t, eta, c


@pytest.mark.parametrize("ratio", [0.1, 0.6])
def test_the_width_ratio_is_one_on_a_settled_wave_and_reads_a_wider_one(ratio):
    """k/k(A) on the theory's own wave is 1; on the same crest 5 % wider it is 1/1.05, at the
    fitted amplitude taken over its bias. To 0.5 %: the fit's window takes whole samples, and
    at H/d 0.6 its k moves by up to 0.4 % with the sampling phase (0.02 % at H/d 0.1)."""
    from prop_rows import fit_bias, width_ratio

    d, dt = 0.3, 0.02
    bias = fit_bias("exact", ratio, d, dt)
    for stretch, expected in ((1.0, 1.0), (1.05, 1.0 / 1.05)):
        t, eta, c = _theory_record(ratio, stretch)
        fit = crest.crest_fit(t, eta)
        assert width_ratio(fit, c, bias, "exact", d, dt) == pytest.approx(expected, abs=0.005)


def test_the_halves_read_a_wave_that_slows_down():
    """A crest 1 % faster over the first half of the gauges than over the second: the halves
    read 1.01 and 1.00 of the reference (the middle gauge belongs to both)."""
    from prop_rows import halves

    x = np.arange(11) * 0.6
    speeds = np.where(np.arange(10) < 5, 2.02, 2.0)  # between gauges i and i + 1
    t0 = np.concatenate([[0.0], np.cumsum(0.6 / speeds)])
    p = SimpleNamespace(x=x, t0=t0, height=np.full(11, 0.03))
    first, second = halves(p, lambda amplitude: 2.0)
    assert first == pytest.approx(1.01, abs=1e-9) and second == pytest.approx(1.0, abs=1e-9)


def _propagation_dataset(ratio, loss=0.0, speed=1.0, bump=0.01, depth=0.3, interval=0.02):
    """A propagation run's file as the study reads it: the exact wave of H/d = ``ratio``
    passing 11 gauges 2 d apart at ``speed`` times its speed in the compressible fluid,
    its height falling linearly by ``loss`` over the path, and an energy series that rises
    by ``bump`` at t = 1 s before it returns to E(0)."""
    import xarray as xr

    from _sphwave import THEORIES

    surface, celerity = THEORIES["exact"][0], THEORIES["exact"][3]
    h = ratio * depth
    c0 = 10.0 * math.sqrt(GRAVITY * depth)
    factor = solitary.long_wave_speed_compressible(depth, c0, 7.0, GRAVITY) / math.sqrt(
        GRAVITY * depth
    )
    c = speed * float(celerity(h, depth, GRAVITY)) * factor
    xs = 2.0 * depth * np.arange(11)
    t = np.arange(0.0, (xs[-1] + 12.0 * depth) / c, interval)
    lead = 6.0 * depth / c
    eta = np.empty((t.size, xs.size))
    for j, x in enumerate(xs):
        scale = 1.0 - loss * x / xs[-1]  # the same shape, scaled: c is read from the times
        eta[:, j] = scale * np.asarray(surface(x - c * (t - lead), h, depth), dtype=float)
    ek = 10.0 * (1.0 + bump * np.exp(-(((t - 1.0) / 0.3) ** 2)))
    return xr.Dataset(
        {
            "eta": (("time", "gauge"), eta),
            "gauge_x": (("gauge",), xs),
            "energy_kinetic": (("time",), ek),
            "energy_potential": (("time",), np.full(t.size, 9.0)),
        },
        coords={"time": t},
        attrs={
            "depth": depth,
            "wave_height": h,
            "gravity": GRAVITY,
            "c0": c0,
            "gamma": 7.0,
            "output_interval": interval,
            "dp": depth / 30.0,
            "theory": "exact",
            "scheme": "low_damping",
        },
    )


@pytest.mark.parametrize(("ratio", "scatter"), [(0.1, 1e-3), (0.5, 5e-3)])
def test_a_propagation_run_is_measured_end_to_end(ratio, scatter):
    """:func:`prop_rows.measure_propagation` on a synthetic run file: the theory's own wave at
    its own speed reads c/c(A) = 1, nothing lost, settled halves; 0.5 % faster and 2 % lower
    at the end it reads 1.005 and a 2 % loss on the gauges' line; the energy's peak is the
    series' bump, at its time. The loss to ``scatter``: the crest fit's window takes whole
    samples, so its amplitude moves with the sampling phase from gauge to gauge (the line
    reads -0.38 % on the exact wave at H/d 0.5, 0.02 s)."""
    from prop_rows import measure_propagation

    exact = measure_propagation("prop_x", _propagation_dataset(ratio))
    assert exact.c_ratio == pytest.approx(1.0, abs=5e-4)
    assert exact.h_lost == pytest.approx(0.0, abs=scatter)
    assert exact.c_ratio_halves == pytest.approx((1.0, 1.0), abs=1e-3)
    assert exact.energy_peak == pytest.approx(1.0 + 10.0 * 0.01 / 19.0, rel=1e-6)
    assert exact.energy_peak_t == pytest.approx(1.0, abs=0.011)
    assert exact.energy_kept == pytest.approx(1.0, abs=1e-6)
    off = measure_propagation("prop_x", _propagation_dataset(ratio, loss=0.02, speed=1.005))
    # the crest moves at 1.005 c(H), its mean amplitude is 0.99 H: c(A) is below c(H)
    from _sphwave import theory_celerity

    slower = theory_celerity("exact", 0.99 * ratio * 0.3, 0.3, GRAVITY) / theory_celerity(
        "exact", ratio * 0.3, 0.3, GRAVITY
    )
    assert off.c_ratio == pytest.approx(1.005 / slower, abs=5e-4)
    # the records' lags, without the crest fit, read the same speeds
    assert exact.c_ratio_lag == pytest.approx(1.0, abs=5e-4)
    assert off.c_ratio_lag == pytest.approx(1.005 / slower, abs=5e-4)
    assert off.h_lost == pytest.approx(0.02, abs=scatter)
    assert off.h_lost_ends == pytest.approx(0.02, abs=2 * scatter)


def test_the_records_lags_read_a_lopsided_crest_that_keeps_its_shape():
    """:func:`prop_rows.lag_celerity` on records that are one lopsided hump (a sech^2 crest
    with a shelf behind it, as a placed wave sheds) shifted at 2 m/s and scaled down along the
    path: the normalised correlation reads 2 m/s (a raw dot product leans towards the larger
    part of the record and does not)."""
    from prop_rows import lag_celerity

    t = np.arange(0.0, 12.0, 0.02)
    xs = 0.6 * np.arange(11)

    def hump(tt):
        return 1.0 / np.cosh(2.0 * (tt - 2.0)) ** 2 + 0.4 / (1.0 + np.exp(4.0 * (tt - 2.4)))

    eta = np.stack([(1.0 - 0.03 * j) * hump(t - x / 2.0) for j, x in enumerate(xs)], axis=1)
    eta -= eta[0]  # the datum: the level before the hump (the shelf's tail reaches t = 0)
    # to 1e-4: the parabola through integer lags reads 2.00007 here; a raw dot product 1.99952
    assert lag_celerity(t, 0.03 * eta, xs) == pytest.approx(2.0, rel=1e-4)
