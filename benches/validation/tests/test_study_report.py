"""The validation plan, and the whole report machinery once on a real run of the core.

The run is the paper's tank at H/d = 0.5 and d/dp = 10 (the study's coarsest resolution) with
the flat cut from 9.7 m to 5 m and gauges every 0.5 m from 2 to 4 m, run for 3.5 s: the crest
and its back half pass x = 4 m (at about 2.8 s) before the wave reflected by the beach can
return (the report's cutoff, T/2 + x_shore/c = 3.53 s). About 2,500 particles, 9,000 steps: some
10 s of one core. It is run by the study's own ``execute`` and reported by ``write_report``;
the numbers of the report's table are then checked against an independent fit of the raw gauge
records written here (a grid search, no scipy).
"""

from __future__ import annotations

import math
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from _sphwave import Case, open_dataset
from plan import Run, plan
from report import write_report
from validate import execute

NAME = "hd_goring_Hd0.500_dpd10"
GAUGES = (2.0, 2.5, 3.0, 3.5, 4.0)
VALIDATE = Path(__file__).resolve().parents[1] / "validate.py"


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """(report text, the run's Dataset, the docs folder) of one real tiny run."""
    top = tmp_path_factory.mktemp("study")
    runs, docs = top / "runs", top / "docs"
    runs.mkdir()
    case = Case(
        H_over_d=0.5,
        flat_length=5.0,
        dp=0.03,
        duration=3.5,
        gauges=GAUGES,
        output_interval=0.02,
        threads=1,
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # two-gauge celerity pairs past 4 m are 0/0 (n/a)
        execute(Run("hd", NAME, case, 1), runs, "test-commit")
        out = write_report(runs, docs, 10.0, [10.0], "test")
    return out.read_text(), open_dataset(runs / f"{NAME}.nc"), docs


def table_row(text: str, header: str, first: str) -> dict[str, str]:
    """The row of the Markdown table whose header line starts with ``header`` and whose first
    cell is ``first``, as {column: cell}."""
    lines = text.splitlines()
    top = next(i for i, line in enumerate(lines) if line.startswith(header))
    names = [c.strip() for c in lines[top].strip("|").split("|")]
    for line in lines[top + 2 :]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells[0] == first:
            return dict(zip(names, cells, strict=True))
    raise AssertionError(f"no row {first!r} in the table {header!r}")


def sech2_fit(t: np.ndarray, eta: np.ndarray, level: float = 0.3) -> tuple[float, float, float]:
    """(A, w, t0) of eta = A sech^2(w (t - t0)) by least squares over the contiguous samples
    above ``level`` of the largest one (the report's definition of a crest's height and time),
    computed independently of the report's scipy fit: a grid over (w, t0), refined ten-fold
    eight times, with the best A in closed form, A = sum(eta s) / sum(s^2)."""
    i = int(np.argmax(eta))
    lo, hi = i, i
    while lo > 0 and eta[lo - 1] > level * eta[i]:
        lo -= 1
    while hi < len(eta) - 1 and eta[hi + 1] > level * eta[i]:
        hi += 1
    ts, ys = t[lo : hi + 1], eta[lo : hi + 1]
    # sech^2(w dt) = level at the window's ends: the first guess of w
    w, t0 = 2.0 * math.acosh(1.0 / math.sqrt(level)) / (ts[-1] - ts[0]), 0.5 * (ts[0] + ts[-1])
    dw, dt, a = 0.5 * w, 0.1, math.nan
    for _ in range(8):
        ws, t0s = np.meshgrid(w + np.linspace(-dw, dw, 81), t0 + np.linspace(-dt, dt, 81))
        s = 1.0 / np.cosh(ws[..., None] * (ts - t0s[..., None])) ** 2
        amp = (s * ys).sum(-1) / (s * s).sum(-1)
        best = np.unravel_index(np.argmin(((amp[..., None] * s - ys) ** 2).sum(-1)), amp.shape)
        w, t0, a = float(ws[best]), float(t0s[best]), float(amp[best])
        dw, dt = dw / 10.0, dt / 10.0
    return a, w, t0


def datum_fit(t: np.ndarray, eta: np.ndarray) -> tuple[tuple[float, float, float], float, float]:
    """(A, w, t0) of :func:`sech2_fit` of eta - datum, the datum (m: the mean, before t0 - 3/w,
    of eta less a first fit A sech^2(w (t - t0)) of the raw record) and the shelf (m: that
    mean after t0 + 3/w, less the datum), the report's definitions, by this file's own fit."""
    a, w, t0 = sech2_fit(t, eta)
    rest = eta - a / np.cosh(w * (t - t0)) ** 2  # the levels without the crest's tail
    datum = float(rest[t < t0 - 3.0 / w].mean())
    after = rest[t > t0 + 3.0 / w]
    shelf = float(after.mean()) - datum if after.size else math.nan
    return sech2_fit(t, eta - datum), datum, shelf


def test_plan_covers_the_study():
    names = [r.name for r in plan(30.0, [15.0, 30.0, 60.0])]
    for law in ("goring", "rayleigh"):
        for ratio in (0.1, 0.4, 0.7):
            assert f"hd_{law}_Hd{ratio:.3f}_dpd30" in names
    assert "hd_goring_Hd0.300_dpd60" in names and "breaking_Hd0.794_dpd30" in names
    assert "breaking_Hd2.000_dpd30" in names and len(names) == len(set(names))
    assert [r.priority for r in plan(15.0, [10.0])][0] == 0  # breaking first


def test_report_from_a_real_run_says_what_is_not_measured(study):
    text, ds, docs = study
    assert "# Validation of the sphwave wave tank" in text
    assert (
        "| crest decay 2 -> 8 m < 2 % (Rayleigh, H/d <= 0.5) | hd_rayleigh_, d/dp = 10 | "
        "no measured runs (0 of 5) | not measured |"
    ) in text
    assert "No breaking run finished" in text
    row = table_row(text, "| run | d/dp |", NAME)
    assert row["d/dp"] == "10" and row["commit"] == "test-commit"
    assert row["fluid"] == str(ds.attrs["n_fluid"]) and row["steps"] == str(ds.attrs["steps"])
    for png in ("gauges_goring_dpd10.png", "runup_dpd10.png", "decay_dpd10.png"):
        assert (docs / "validation" / png).stat().st_size > 0


def test_report_numbers_match_an_independent_fit_of_the_gauges(study):
    """H(x)/H, decay, celerity and k_fit/k1 of the report's H/d table against the same
    quantities from :func:`sech2_fit` of the raw records.

    The table prints 3 decimals (+-0.0005); the two fits agreed to 1e-6 on this run when the
    test was written, but may differ by one sample at the window's edge (the report's threshold
    is 0.3 of the parabola-refined crest, ours 0.3 of the largest sample). 0.002 allows that and
    still catches a wrong gauge (H(3.5)/H = 0.887 here against H(4)/H = 0.922), the largest
    sample in place of the fit (0.928 at 4 m, 0.963 at 2 m against 0.910), the first-order
    sqrt(g d) for sqrt(g (d + H)) (a factor 1.22) or k1 of the target H for that of the
    measured height (a factor sqrt(H/H4) = 1.04).
    """
    text, ds, _ = study
    h, d = float(ds.attrs["wave_height"]), float(ds.attrs["depth"])
    t, xs = ds["time"].values, ds["gauge_x"].values
    t = t[t <= 3.5251358]  # the report's incident cutoff (the whole 3.5 s record here)
    fits = [datum_fit(t, ds["eta"].values[:, j])[0] for j in range(xs.size)]
    heights = np.array([f[0] for f in fits])
    c = float(np.polyfit([f[2] for f in fits], xs, 1)[0])  # slope of x against crest time
    row = table_row(text, "| H/d | H(2)/H |", "0.5")
    assert float(row["H(2)/H"]) == pytest.approx(heights[0] / h, abs=0.002)
    assert float(row["H(4)/H"]) == pytest.approx(heights[-1] / h, abs=0.002)
    assert row["H(6)/H"] == row["H(8)/H"] == "n/a"  # no gauge there: said, not invented
    slope, icept = np.polyfit(xs, heights, 1)  # the report's decay: the line's 1 - H(8)/H(2)
    decay = 1.0 - (icept + 8.0 * slope) / (icept + 2.0 * slope)
    assert float(row["decay 2-8 m"].rstrip(" %")) == pytest.approx(100 * decay, abs=0.1)
    assert float(row["c/sqrt(g(d+H))"]) == pytest.approx(c / math.sqrt(9.81 * (d + h)), abs=0.002)
    h_m = float(np.mean(heights))  # the mean fitted height over the gauges from 2 to 8 m
    c_local = c / math.sqrt(9.81 * (d + h_m))
    assert float(row["c/sqrt(g(d+H_m))"]) == pytest.approx(c_local, abs=0.002)
    # k_fit = w / c at 4 m, against Boussinesq's k1 = sqrt(3 H4 / (4 d^3)) of the measured H4
    k1 = math.sqrt(3.0 * heights[-1] / (4.0 * d**3))
    assert float(row["k_fit/k1"]) == pytest.approx(fits[-1][1] / c / k1, abs=0.002)
    # Synolakis (1987) at H/d = 0.5 on 45 degrees: 2.831 sqrt(cot 45) 0.5^(5/4)
    # = 2.831 * 1 * 0.420448 = 1.190289
    assert row["R/d Synolakis"] == "1.190"
    assert row["lost"] == str(int(ds.attrs["n_lost"])) and row["break"] == "none"


def test_the_entry_point_runs_as_a_script(tmp_path):
    """``python benches/validation/validate.py`` from any directory, as the docs say."""
    runs, docs = tmp_path / "runs", tmp_path / "docs"
    runs.mkdir()
    cmd = [sys.executable, str(VALIDATE), "--report-only", "--runs", str(runs), "--docs", str(docs)]
    subprocess.run(cmd, cwd=tmp_path, check=True, capture_output=True, timeout=300)
    text = (docs / "validation.md").read_text()
    assert f"Written by `python benches/validation/validate.py --report-only --runs {runs}" in text
    n = len(plan(30.0, [15.0, 30.0]))  # the full study's runs (its default), none finished
    assert f"- Runs of the study not finished ({n}): " in text


def test_speed_table_against_the_exact_speed_and_the_levels(study):
    """The "Celerity and levels" table of the report against this file's own fits: c over
    Grimshaw's third-order speed at the mean fitted A (2 to 4 m here), the weakly compressible
    fluid's long-wave speed at coef_sound 10 (0.9976, by hand in tests/physics), and the
    datum at 2 m and the shelf at 4 m over H."""
    text, ds, _ = study
    h, d = float(ds.attrs["wave_height"]), float(ds.attrs["depth"])
    t, xs = ds["time"].values, ds["gauge_x"].values
    got = [datum_fit(t, ds["eta"].values[:, j]) for j in range(xs.size)]
    amps = np.array([g[0][0] for g in got])
    c = float(np.polyfit([g[0][2] for g in got], xs, 1)[0])
    e = float(np.mean(amps)) / d
    c3 = math.sqrt(9.81 * d * (1 + e - e**2 / 20 - 3 * e**3 / 70))
    row = table_row(text, "| H/d | A_m/H |", "0.5")
    assert float(row["A_m/H"]) == pytest.approx(np.mean(amps) / h, abs=0.002)
    assert float(row["c/c3(A_m)"]) == pytest.approx(c / c3, abs=0.002)
    seg = [float(v) for v in row["c/c3(A) 2-4, 4-6, 6-8 m"].split(", ")[:1]]
    assert seg[0] == pytest.approx(c / c3, abs=0.002)  # the gauges 2-4 m are the whole span
    assert row["c/c3(A) 2-4, 4-6, 6-8 m"].endswith("n/a, n/a")
    assert row["c_wc/sqrt(gd)"] == "0.9976"
    assert float(row["datum(2)/H"]) == pytest.approx(got[0][1] / h, abs=2e-4)
    shelf = got[-1][2]
    cell = row["shelf(4)/H"]
    assert cell == "n/a" if math.isnan(shelf) else float(cell) == pytest.approx(shelf / h, abs=2e-4)
