"""benches/regular_waves.py's linear theory of its ramped train (``linear_train``) and the
analysis window it sets (``window_start``): the window's first harmonic must be the steady
wave's at every gauge from 2 L to 6 L, or the height change along the flume reads the train's
front instead of the scheme's damping."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import regular_waves as rw  # noqa: E402

from sphwave.analysis.waves.crossing import harmonic  # noqa: E402


@pytest.mark.parametrize("kd", [0.6, 1.0, 1.6])
def test_the_settled_linear_train_is_the_target_wave(kd):
    """Long after the front, linear theory's record is the target: height H (the transfer
    function) and phase -k x (the dispersion relation), a wave travelling away from the paddle.
    Broken once (exp(+i k x)): the phase slope is +k and the test fails."""
    w = rw.design(kd)
    period, length = w["T"], w["L"]
    x = np.array([2.0, 2.25, 2.5]) * length
    t = np.arange(40.0 * period, 44.0 * period, period / rw.SAMPLES_PER_PERIOD)
    amp, phase = harmonic(t, rw.linear_train(kd, x, t), 1.0 / period)
    assert np.allclose(2.0 * amp / w["H"], 1.0, atol=2e-3)
    slope = np.diff(np.unwrap(phase)) / np.diff(x)
    assert np.allclose(slope, -w["k"], rtol=2e-3)


def test_the_window_waits_for_the_front_of_the_train():
    """kd 0.6: the group speed's window (10 T) is already settled; kd 1.6: the front still
    overshoots 3.5 % at 6 L a period after its group-speed time (13 T), and the window moves to
    17 T, where every gauge 2-6 L is within 0.5 %."""
    assert rw.window_start(0.6) == pytest.approx(10.0 * rw.design(0.6)["T"])
    w = rw.design(1.6)
    period = w["T"]
    t0 = rw.window_start(1.6)
    assert t0 == pytest.approx(17.0 * period)
    x = np.array([6.0]) * w["L"]
    t = np.arange(0.0, 30.0 * period, period / rw.SAMPLES_PER_PERIOD)
    eta = rw.linear_train(1.6, x, t)
    early = rw._window(t, 13.0 * period, period)
    amp, _ = harmonic(t[early], eta[:, early], 1.0 / period)
    assert 2.0 * amp[0] / w["H"] > 1.03
    late = rw._window(t, t0, period)
    amp, _ = harmonic(t[late], eta[:, late], 1.0 / period)
    assert abs(2.0 * amp[0] / w["H"] - 1.0) <= rw.WINDOW_TOL


def test_linear_train_refuses_a_record_past_the_stroke_stop():
    with pytest.raises(ValueError, match="t must end by 64 T"):
        rw.linear_train(1.0, np.array([1.0]), np.array([0.0, 70.0 * rw.design(1.0)["T"]]))
