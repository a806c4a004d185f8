"""Synolakis' (1987) laboratory beach: a fast run against his measured free surface, and an
opt-in run at the study's resolution against his measured run-up.

Synolakis, C. E. (1987), "The runup of solitary waves", J. Fluid Mech. 185, 523-545: a solitary
wave of H/d = 0.30 on a 1:19.85 plane beach, its measured surface at t sqrt(g/d) = 15, 20, 25, 30
and 77 laboratory run-ups (``examples/data/synolakis1987``). The study (``synolakis_beach.py``,
docs/validation-synolakis.md) runs H/d = 0.3 at d/dp = 10, 20 and 30: the surface's rms misfit
is 0.047-0.059 d at d/dp 10, 0.029-0.060 d at d/dp 20, 0.022-0.053 d at d/dp 30; the maximum
run-up is 0.30, 0.98 and 1.24 of the lab's at d/dp 10, 20 and 30: not converged, the up-rush
being a layer of a few particles. So the fast test (d/dp = 10, the flat cut to 4 d before X1, to
t sqrt(g/d) = 32: under a minute of one core) checks the wave and its surface; the run-up test
(d/dp = 20, about 4 minutes, when SPHWAVE_FULL=1) holds the study's d/dp 20 result, which is
not a converged one.
"""

from __future__ import annotations

import os
import warnings

import pytest

import synolakis_beach as syn
from _sphwave import simulate
from synolakis_report import lab_at, lab_runup, profile_misfit

PROFILE_RMS = 0.08
"""Largest rms of eta_SPH - eta_lab (over d) at each lab time: the study's runs give 0.022-0.060
(the largest at t = 20, where the SPH bore runs 0.5-1.2 d ahead of the lab's); this shorter
case (4 d of flat before X1, snapshots every 0.06 s) gives 0.071 at t = 30 at d/dp 10."""

CREST_SHIFT = 1.0
"""Largest distance (over d) between the SPH and lab crests at t sqrt(g/d) = 15, before the
wave breaks (the study: 0.78 at d/dp 10, 0.43 at d/dp 20)."""

RUNUP_TOLERANCE = 0.10
"""|R_SPH / R_lab - 1| allowed at d/dp = 20, H/d = 0.3 (the wet line; the study: 0.98, with
0.30 at d/dp 10 and 1.24 at d/dp 30). The lab's own points scatter 3 % about the local fit;
the SPH run-up's tip is a clump of a few particles, and counting only the water with 10
particles beyond it lowers it by 9 % at d/dp 20."""


def run(tmp_path_factory, resolution: float, t_end: float, snapshots: float) -> dict:
    path = tmp_path_factory.mktemp("synolakis") / f"syn_Hd0.300_dpd{resolution:g}.nc"
    case = syn.case(0.3, resolution, lead=4.0, t_end=t_end, snapshot_interval=snapshots)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        simulate(case, output=path, progress=False)
    return syn.measure(path)


@pytest.fixture(scope="module")
def coarse(tmp_path_factory):
    return run(tmp_path_factory, 10.0, 32.0, 0.06)


def test_lab_fit_passes_through_the_lab_points():
    """The local power law gives the lab's run-up where the points are (H/d = 0.3: 0.54)."""
    lab = lab_runup()
    assert lab.shape == (77, 3)
    r, n, rms = lab_at(0.3, lab)
    assert r == pytest.approx(0.545, abs=0.01)
    assert n >= 10 and rms < 0.05


def test_wave_reaches_x1_at_its_height(coarse):
    """The exact paddle's wave passes X1 (Synolakis' t = 0) at its height, within a quarter of
    sqrt(d/g) of theory's time."""
    assert coarse["H_measured"] == pytest.approx(0.3, rel=0.03)
    assert abs(coarse["t0_shift"]) < 0.25


@pytest.mark.parametrize("t", syn.PROFILE_TIMES)
def test_surface_matches_synolakis_lab(coarse, t):
    """eta/d against the lab's at t sqrt(g/d) = 15 ... 30: rms within PROFILE_RMS at the lab
    points where the SPH water is, wet at most of them, the crest at t = 15 in place."""
    m = profile_misfit(coarse["profiles"][t], t)
    assert m["rms"] < PROFILE_RMS
    assert m["n"] >= 0.7 * (m["n"] + m["dry"])
    if t == 15.0:
        assert abs(m["x_crest_sph"] - m["x_crest_lab"]) < CREST_SHIFT


@pytest.mark.skipif(not os.environ.get("SPHWAVE_FULL"), reason="d/dp 20: set SPHWAVE_FULL=1")
def test_runup_matches_synolakis_lab(tmp_path_factory):
    """At d/dp = 20 the maximum run-up (the wet line) within RUNUP_TOLERANCE of the lab's
    (Synolakis 1987) at the measured height, reached before the run ends."""
    fine = run(tmp_path_factory, 20.0, 46.0, 0.04)
    lab, _, _ = lab_at(fine["H_measured"])
    assert fine["R_wetline"] / lab == pytest.approx(1.0, abs=RUNUP_TOLERANCE)
    assert fine["t_wet"] < 45.0
