"""A fast run of Synolakis' (1987) laboratory beach against his measured run-up.

Synolakis, C. E. (1987), "The runup of solitary waves", J. Fluid Mech. 185, 523-545: laboratory
run-ups of solitary waves on a 1:19.85 plane beach (``examples/data/synolakis1987``). The study
(``synolakis_beach.py``, docs/validation-synolakis.md) runs H/d = 0.1-0.4 at d/dp = 20 and
H/d = 0.3 at d/dp = 10, 20 and 30; this is its H/d = 0.3 case at d/dp = 10 with a shorter flat
(4 d before X1) and to t sqrt(g/d) = 46 (the run-up's maximum is at 42-43 in the study), about a
minute of one core.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import synolakis_beach as syn
from _sphwave import simulate
from synolakis_report import lab_at, lab_runup

TOLERANCE = 0.10
"""|R_SPH / R_lab - 1| allowed at d/dp = 10, H/d = 0.3 (the wet line): the study measures
0.98 at d/dp = 20 and 0.95 at d/dp = 10 (docs/validation-synolakis.md); the lab's own scatter
about its local fit is 3 %."""


@pytest.fixture(scope="module")
def measured(tmp_path_factory):
    path = tmp_path_factory.mktemp("synolakis") / "syn_Hd0.300_dpd10.nc"
    case = syn.case(0.3, 10.0, lead=4.0, t_end=46.0, snapshot_interval=0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        simulate(case, output=path, progress=False)
    return syn.measure(path)


def test_lab_fit_passes_through_the_lab_points():
    """The local power law gives the lab's run-up where the points are (H/d = 0.3: 0.54)."""
    lab = lab_runup()
    assert lab.shape == (77, 3)
    r, n, rms = lab_at(0.3, lab)
    near = np.abs(lab[:, 0] - 0.3) < 0.01
    assert r == pytest.approx(lab[near, 1].mean(), rel=0.03)
    assert n >= 10 and rms < 0.05


def test_wave_reaches_x1_at_its_height(measured):
    """The exact paddle's wave is at its height when it passes X1 (Synolakis' t = 0), within
    a quarter of sqrt(d/g) of theory's time."""
    assert measured["H_measured"] == pytest.approx(0.3, rel=0.03)
    assert abs(measured["t0_shift"]) < 0.25


def test_runup_matches_synolakis_lab(measured):
    """The maximum run-up (the wet line, from the snapshots) within TOLERANCE of the lab's
    (Synolakis 1987) at the measured height, and reached before the run ends."""
    lab, _, _ = lab_at(measured["H_measured"])
    assert measured["R_wetline"] / lab == pytest.approx(1.0, abs=TOLERANCE)
    assert measured["t_wet"] < 46.0 - 1.0
    assert math.isfinite(measured["R_detector"])
