"""The piston laws of sphwave.physics.paddle: the core's Goring law against the tests' own
pure-Python Newton solve, the sech^2 laws' shape parameters, strokes and durations, and the
exact law's place among them (its own tests: test_paddle_exact.py)."""

from __future__ import annotations

import math

import goring_closed_form
import numpy as np
import pytest

from sphwave.physics import paddle, solitary


@pytest.mark.parametrize("ratio", [0.1, 0.3, 0.7, 2.0])
def test_core_goring_is_the_closed_form_to_1e15(core, ratio):
    d = 0.3
    h = ratio * d
    scale = solitary.celerity(h, d) * ratio  # the law's velocity scale c H / d (m/s)
    for t in np.linspace(0.0, 2.0 * paddle.motion_duration("goring", h, d), 201):
        x, u = goring_closed_form.motion(t, h, d)
        cx, cu = core.goring_motion(t, h, d)
        assert abs(cx - x) <= 1e-15, (t, cx, x)
        assert abs(cu - u) <= 1e-15 * scale, (t, cu, u)


SECH2_LAWS = ("goring", "rayleigh")
"""The laws of a sech^2 wave, with a shape parameter and a closed form in the core."""


@pytest.mark.parametrize("law", SECH2_LAWS)
def test_motion_is_the_cores(core, law):
    laws = {"goring": core.goring_motion, "rayleigh": core.rayleigh_motion}
    for t in (0.0, 0.4, 1.3, 5.0):
        assert paddle.motion(law, t, 0.12, 0.3) == laws[law](t, 0.12, 0.3)
    with pytest.raises(ValueError, match="paddle law must be one of"):
        paddle.motion("kdv", 0.1, 0.12, 0.3)


@pytest.mark.parametrize("law", SECH2_LAWS)
def test_stroke_and_duration_follow_from_the_laws_k(law):
    h, d = 0.15, 0.3
    k = paddle.shape_parameter(law, h, d)
    assert paddle.stroke(law, h, d) == pytest.approx(2.0 * h / (k * d), rel=1e-14)
    c = math.sqrt(9.81 * (d + h))
    assert paddle.motion_duration(law, h, d) == pytest.approx(2 * (3.8 + h / d) / (k * c))
    # Rayleigh's stroke is sqrt(1 + H/d) times Goring's (docs/formulation.md, "Wave makers")
    ratio = paddle.stroke("rayleigh", h, d) / paddle.stroke("goring", h, d)
    assert ratio == pytest.approx(math.sqrt(1.0 + h / d), rel=1e-14)


def test_the_exact_law_is_a_law_of_its_own(core):
    h, d = 0.15, 0.3
    assert paddle.LAWS == ("goring", "rayleigh", "exact")
    spec = paddle.motion_spec("exact", h, d)
    for t in (0.0, 0.4, 1.3, 5.0):
        args = (spec["time"], spec["displacement"], spec["velocity"])
        assert paddle.motion("exact", t, h, d) == core.table_motion(t, *args)
    with pytest.raises(ValueError, match="no sech\\^2 shape parameter"):
        paddle.shape_parameter("exact", h, d)
    # between Goring's stroke sqrt(16 H d / 3) and Rayleigh's sqrt(1 + H/d) times longer
    assert paddle.stroke("goring", h, d) < paddle.stroke("exact", h, d)
    assert paddle.stroke("exact", h, d) < paddle.stroke("rayleigh", h, d)


def test_grimshaw_tends_to_first_order_for_small_waves():
    d = 0.3
    for eps in (1e-4, 1e-3):
        h = eps * d
        assert solitary.k_grimshaw(h, d) == pytest.approx(solitary.k_boussinesq(h, d), rel=2 * eps)
        assert solitary.celerity_grimshaw(h, d) == pytest.approx(
            solitary.celerity(h, d), rel=eps**2
        )
    # the third-order celerity is below the first-order one by eps^2/40 at small eps
    h = 0.3 * d
    assert solitary.celerity_grimshaw(h, d) < solitary.celerity(h, d)
