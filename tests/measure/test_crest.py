"""The crest fit at a gauge (sphwave.measure.crest.crest_fit) on synthetic records built from
exact formulas: the datum, the sech^2 + b fit and the shelf behind the crest."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sphwave.measure.crest import crest_fit

A, W, T0, Z0 = 0.03, 5.0, 5.0, 0.002
T = np.arange(0.0, 10.0, 0.02)


def sech2(t, w=W, t0=T0):
    return 1.0 / np.cosh(w * (t - t0)) ** 2


def test_datum_is_the_level_before_the_wave():
    """eta = z0 + A sech^2(w (t - t0)): the datum is z0, A, w and t0 are those of the wave, and
    no shelf is left, within 1.5e-4 A. The first fit (of the raw record, z0 = 0.067 A
    included) leaves its error in the tail it removes: were the tail kept, its mean over the
    record before t0 - 3/w, (1 - tanh 3) / (w 4.4 s) A = 2.3e-4 A, would be read as level."""
    fit = crest_fit(T, Z0 + A * sech2(T))
    assert fit is not None
    assert abs(fit.datum - Z0) < 1.5e-4 * A
    assert fit.amplitude == pytest.approx(A, rel=1.5e-4)
    assert fit.w == pytest.approx(W, rel=1.5e-4) and fit.t0 == pytest.approx(T0, abs=1e-7)
    assert abs(fit.shelf) < 1.5e-4 * A


def test_no_datum_where_the_record_starts_inside_the_wave():
    """Only the crest is recorded: the datum is NaN (the fit takes 0), so is the shelf, and A
    is that of the raw record."""
    t = np.arange(T0 - 0.15, T0 + 0.15, 0.01)
    fit = crest_fit(t, A * sech2(t))
    assert fit is not None and math.isnan(fit.datum) and math.isnan(fit.shelf)
    assert fit.amplitude == pytest.approx(A, rel=1e-9)


def test_shelf_behind_the_crest_is_measured_over_the_datum():
    """A level S = 0.15 A that rises under the crest and stays behind it, S (1 + tanh(w (t -
    t0))) / 2: the shelf reads S (the step's rest over t > t0 + 3/w is below 0.3 % of S), the
    datum z0; A takes part of the step under the crest (S/2 at t0): between A and A + S."""
    s = 0.15 * A
    eta = Z0 + A * sech2(T) + 0.5 * s * (1.0 + np.tanh(W * (T - T0)))
    fit = crest_fit(T, eta)
    assert fit is not None
    assert fit.shelf == pytest.approx(s, rel=3e-3)
    assert fit.datum == pytest.approx(Z0, abs=2e-5)
    assert A < fit.amplitude < A + s
