"""Regular waves from the piston along a short flat flume: the fast version of
benches/regular_waves.py (issue 16, "Targets"), at the coarsest resolution the tank accepts.

kd = 1 in d = 0.2 m (T = 1.028 s, L = 1.257 m), H/L = 0.02 (H = 0.0251 m), first-order
generation ramped over 2 periods, dp = 0.02 m (d/dp = 10, H/dp = 1.26: far below the issue's
H/dp >= 8); a flume of 3 L ending in a vertical wall behind a damping zone of 1 L; gauges every
L/8 from L/4 to 2 L, read over 6-9 T, once the train's front (group speed 0.78 c) has passed
2 L. About 3,100 particles and 9,600 steps: 13 s of CPU on one thread.

What this resolution can assert (measured at this commit, then the tolerances):

- the period, the paddle's, is exact: the zero-crossing period, mean over the gauges from L to
  2 L, is 0.99883 T (each gauge within 0.42 %: crossings interpolated between samples T/20
  apart; 0.99988 T and 0.25 % before the end wall's corner was rebuilt); asserted within
  0.2 % (each gauge 0.5 %);
- the first harmonic (incident, least squares over the gauges from L/2) is 0.943 H: 10
  particles across the depth damp it (the bench at H/dp 2, d/dp 16: 0.95 at 2 L). Asserted
  in [0.90, 0.99] H. Broken once: 0.9 H sent at a period 0.5 % long reads 0.851 H here and
  1.0043 T in the period test, and both fail;
- the zone reflects 1.7 % of the first harmonic; asserted below 5 %;
- the bound second harmonic is Stokes' in phase (0.03 rad) and 1.08 a2 in amplitude: the free
  harmonic's front (group speed 0.34 c) has passed only about L by 6 T, so the separation over
  L/2-2 L mixes in its arrival; asserted within 0.3 rad and 25 %, a check that the crests are
  sharpened as Stokes' (a linear wave has none, a wrong sign is pi off).

Not asserted: the free second harmonic of second- against first-order generation. At kd = 1
Madsen's first-order free harmonic is small (0.14 a2, near the zero of his X2 at kd 1.157), and
in the bench's 6 L flume at H/dp 2 the two orders' free harmonics differ by 1.18-1.31x, within
the fit's misfit at 2 omega (benches/regular_waves.jsonl); this short flume does not hold one
beat length of the free wave behind its front within a short run.
"""

from __future__ import annotations

import numpy as np
import pytest

import sphwave
from sphwave.analysis.waves.crossing import zero_down_crossing
from sphwave.analysis.waves.harmonics import harmonics
from sphwave.physics import dispersion

D, KD, STEEPNESS = 0.2, 1.0, 0.02


def flume_run(sent: float = 1.0):
    """(t, x, eta, T, L, H) of the short flume; ``sent`` scales the height sent (1: H)."""
    k = KD / D
    period = 2 * np.pi / dispersion.angular_frequency(k, D)
    length = 2 * np.pi / k
    height = STEEPNESS * length
    xs = [float((0.25 + i / 8) * length) for i in range(15)]
    case = sphwave.Case(
        depth=D,
        dp=0.02,
        flat_length=3 * length,
        slope=90.0,
        duration=9 * period + 0.01,
        gauges=xs,
        output_interval=period / 20,
        wave=sphwave.waves.Regular(height=sent * height, period=period),
        absorber=sphwave.DampingZone(length=length),
        threads=1,
    )
    ds = sphwave.simulate(case, output=None, progress=False)
    t = ds["time"].values
    win = (t >= 6 * period - 1e-6) & (t < 9 * period - 1e-6)
    return t[win], np.array(xs), ds["eta"].values.T[:, win], period, length, height


@pytest.fixture(scope="module")
def run(core):
    return flume_run()


def test_period_is_the_paddles(run):
    t, x, eta, period, length, _ = run
    periods = np.array([zero_down_crossing(t, e).mean_period for e in eta[x >= length - 1e-9]])
    assert np.mean(periods) == pytest.approx(period, rel=0.002)
    assert np.all(np.abs(periods / period - 1) < 0.005)


def test_first_harmonic_height_and_the_zones_reflection(run):
    t, x, eta, period, length, height = run
    sel = x >= 0.5 * length - 1e-9
    h = harmonics(t, eta[sel], x[sel], 1 / period, D)
    assert 0.90 < h.height / height < 0.99
    assert abs(h.reflected) < 0.05 * abs(h.incident)


def test_bound_second_harmonic_is_stokes_in_phase(run):
    t, x, eta, period, length, _ = run
    sel = x >= 0.5 * length - 1e-9
    h = harmonics(t, eta[sel], x[sel], 1 / period, D)
    assert abs(h.bound_phase) < 0.3
    assert h.bound_ratio == pytest.approx(1.0, abs=0.25)
