"""Validation at CI scale (issue 4, level 1): shortened tanks at d/dp = 15 for H/d = 0.2 and 0.5.

The full study (``python benches/validation/validate.py``) runs the paper's 10 m tank; here the
flat is cut to 3.5 m and the run stops before the wave reflected by the beach returns to the
gauges, so the pair of runs costs about two minutes of CPU. Checks: crest height at the gauges
against the target H and its loss from gauge to gauge, celerity against sqrt(g (d + H)), mass
and volume conservation, no lost particles, no breaking detected, and the paddle record
following the chosen law. The measures this misses (decay from 2 to 8 m, H/d = 0.1) are strict
xfail tests in test_accuracy_targets.py.
"""

from __future__ import annotations

import numpy as np
import pytest

import sphwave
from sphwave.measure import conservation
from sphwave.measure import crest as analysis
from sphwave.physics import solitary as theory
from sphwave.physics.paddle import motion_spec

GAUGES = (1.0, 1.5, 2.0, 2.5)
SHORT = dict(flat_length=3.5, dp=0.02, output_interval=0.02, gauges=GAUGES)
DURATION = {0.2: 3.3, 0.5: 2.6}
"""Simulated time (s): the crest has passed x = 2.5 m, the beach's reflection has not."""


@pytest.fixture(scope="module", params=[0.2, 0.5])
def run(core, request):
    ratio = request.param
    case = sphwave.Case(H_over_d=ratio, duration=DURATION[ratio], **SHORT)
    return case, sphwave.simulate(case, progress=False)


CREST_TOLERANCE = {0.2: 0.10, 0.5: 0.05}
"""Relative tolerance on the fitted crest height at each gauge. H/d = 0.5: H is 7.5 dp and the
surface read fluctuates by about dp/4 = 3.3 % of H, so 5 % (measured at this commit: 0.970
to 0.979 H). H/d = 0.2: issue 4's 10 % target, not widened: measured 1.063 to 1.089 H, 1.1
points inside it. That excess does not fall with dp (1.027 to 1.070 H at d/dp = 20 in the
same tank, measured once), so it is not the read's resolution; the d/dp = 30 study's long
tank has 1.011 H at x = 2 m. Reported here, to be explained."""


def test_crest_height_at_the_gauges(run):
    case, ds = run
    xs, heights, _, maxima = analysis.crests(ds)
    # The crest height is the amplitude of a sech^2 fit over the crest, which averages the
    # surface's noise (tolerances: CREST_TOLERANCE). Ten times the viscosity (alpha 0.1)
    # gives 0.931 to 0.962 H at H/d = 0.5 and fails.
    np.testing.assert_allclose(
        heights, case.wave_height, rtol=CREST_TOLERANCE[round(case.H_over_d, 9)]
    )
    # The largest sample is biased up by that noise: H = 0.06 m is 3 dp at H/d = 0.2 and the
    # surface read on a particle-resolved crest fluctuates by about dp/4 (8 % of H there);
    # measured 1.07 to 1.12 H at H/d = 0.2, so 15 % for it.
    np.testing.assert_allclose(maxima, case.wave_height, rtol=0.15)


def test_crest_keeps_its_height_from_gauge_to_gauge(run):
    """The crest loses at most 4 % from x = 1 to 2.5 m: the d/dp = 30 study loses 10 % over
    the 6 m from 2 to 8 m (1.7 % a metre, 2.5 % over these 1.5 m). Measured at this commit:
    0.1 % (H/d = 0.2) and 0.7 % (0.5). Ten times the viscosity loses 9.1 % at H/d = 0.2 and
    fails."""
    case, ds = run
    _, heights, _, _ = analysis.crests(ds)
    assert heights[-1] / heights[0] >= 0.96, heights / case.wave_height


def test_celerity_between_gauges(run):
    case, ds = run
    xs, _, times, _ = analysis.crests(ds)
    c = analysis.celerity_fit(xs, times)
    # the d/dp = 30 target of 3 % holds here too (measured 0.3 % and 1.2 %), crest times being
    # the centres of sech^2 fits over a 1.5 m baseline
    assert c == pytest.approx(theory.celerity(case.wave_height, case.depth), rel=0.03)


def test_mass_volume_and_no_lost_particles(run):
    _, ds = run
    cons = conservation.conservation(ds)
    # particles carry fixed masses, so the fluid's mass is conserved exactly unless particles
    # leave the domain: none may, at any sample (the engine's own count; conservation's "mass" is
    # (n - lost) / n, the same number, so asserting it too would test nothing new)
    assert np.all(ds["n_lost"].values == 0) and cons["lost"] == 0
    # weakly compressible: the volume sum m/rho moves with the mean density error, of order
    # (U/c0)^2 ~ 1e-3 (measured 0.07 % and 0.10 %)
    assert cons["volume_drift"] < 0.005


def test_no_breaking_detected(run):
    _, ds = run
    assert ds.attrs["broke"] == 0 and np.isnan(ds.attrs["break_x"])
    assert np.all(np.isnan(ds["overhang_x"].values))


def test_rayleigh_paddle_follows_its_law(core):
    """Case.paddle = "rayleigh" drives the paddle by Guizien & Barthelemy's law: the record
    matches the law's closed form solved in the tests (tests/rayleigh_closed_form.py, not the
    core's function that moved the paddle) and the run records the law."""
    import rayleigh_closed_form as rayleigh

    case = sphwave.Case(
        H_over_d=0.5, paddle="rayleigh", flat_length=1.0, dp=0.03, duration=0.3, gauges=[0.5]
    )
    ds = sphwave.simulate(case, progress=False)
    assert ds.attrs["paddle"] == "rayleigh"
    assert ds.attrs["stroke"] == pytest.approx(np.sqrt(16 * 0.15 * 0.45 / 3))
    rec = zip(ds["time"].values, ds["paddle_x"].values, ds["paddle_u"].values, strict=True)
    for t, x, u in rec:
        rx, ru = rayleigh.motion(t, case.wave_height, case.depth)
        assert x == pytest.approx(rx, abs=1e-12) and u == pytest.approx(ru, abs=1e-12)


@pytest.mark.parametrize("law", ["goring", "rayleigh"])
def test_paddle_specs_name_the_cores_laws(law):
    assert motion_spec(law, 0.09, 0.3) == {
        "law": law,
        "wave_height": 0.09,
        "depth": 0.3,
        "gravity": 9.81,
    }


def test_bad_paddle_law_is_refused():
    with pytest.raises(ValueError, match="paddle must be one of"):
        sphwave.Case(paddle="kdv")
