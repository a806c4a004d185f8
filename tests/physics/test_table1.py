"""Table 1 of the paper (2 pi / k row) and the piston laws (Goring; Rayleigh after Guizien &
Barthelemy) against their closed forms, written out here independently of the core."""

from __future__ import annotations

import math

import goring_closed_form as goring
import numpy as np
import pytest
import rayleigh_closed_form as rayleigh

import sphwave

# Ghadimi, Abtahi & Dashtimanesh (2012), Table 1: H/d, H (m), d (m) and the unlabelled row,
# 2 pi / k (m), printed truncated to 3 decimals.
PAPER_H = [0.03, 0.06, 0.09, 0.12, 0.15, 0.18, 0.21]
PAPER_2PI_OVER_K = [6.882, 4.866, 3.973, 3.441, 3.078, 2.809, 2.601]


def test_table1_reproduces_the_paper_to_3_decimals():
    t = sphwave.table1()
    np.testing.assert_allclose(t["H_over_d"], [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    np.testing.assert_allclose(t["H"], PAPER_H, atol=1e-12)
    np.testing.assert_allclose(t["d"], 0.3)
    truncated = np.floor(t["two_pi_over_k"].values * 1000) / 1000
    np.testing.assert_array_equal(np.round(truncated, 3), PAPER_2PI_OVER_K)
    assert t["two_pi_over_k"].attrs["units"] == "m"


@pytest.mark.parametrize("ratio", [0.1, 0.3, 0.7, 2.0])
def test_goring_solves_its_implicit_equation(ratio):
    d = 0.3
    h = ratio * d
    k = math.sqrt(3 * h / (4 * d**3))
    c = math.sqrt(9.81 * (d + h))
    lam = 3.8 / k
    for t in np.linspace(0, 2 * goring.motion_duration(h, d), 41):
        x, u = goring.motion(t, h, d)
        theta = k * (c * t - x - lam)
        assert x == pytest.approx(h / (k * d) * (math.tanh(theta) + math.tanh(k * lam)), abs=1e-14)
        assert u == pytest.approx((c * h / d) / (math.cosh(theta) ** 2 + h / d), rel=1e-14)
        eps = 1e-6  # U is dX/dt
        du = (goring.motion(t + eps, h, d)[0] - goring.motion(t - eps, h, d)[0]) / (2 * eps)
        assert u == pytest.approx(du, rel=1e-6, abs=1e-9)


def test_goring_stroke_and_duration():
    h, d = 0.09, 0.3
    assert goring.stroke(h, d) == pytest.approx(math.sqrt(16 * h * d / 3))
    end = goring.motion(10 * goring.motion_duration(h, d), h, d)[0]
    # X_p(inf) = (S / 2) (1 + tanh(3.8)): the stroke S up to the truncated tail
    assert end == pytest.approx(goring.stroke(h, d) * (1 + math.tanh(3.8)) / 2, rel=1e-12)
    assert goring.motion(0.0, h, d)[0] == pytest.approx(0.0, abs=1e-3 * goring.stroke(h, d))


def test_core_goring_matches_the_closed_form(core):
    h, d = 0.09, 0.3
    for t in np.linspace(0, 5, 51):
        x, u = goring.motion(t, h, d)
        cx, cu = core.goring_motion(t, h, d)
        assert cx == pytest.approx(x, rel=1e-12, abs=1e-15)
        assert cu == pytest.approx(u, rel=1e-12, abs=1e-15)
    assert core.goring_stroke(h, d) == pytest.approx(goring.stroke(h, d), rel=1e-14)


def test_paddle_particles_follow_goring(core):
    """In a running engine the paddle's particles sit at their rest position + X_p(t)."""
    from sphwave.cases.particles import MOVING
    from sphwave.cases.tank.probe import tank_scenario

    case = sphwave.Case(flat_length=1.0, dp=0.03, gauges=[0.5], paddle="goring")
    sc = tank_scenario(case)
    p = sc.particles
    engine = core.Engine(**p.engine_arrays(), **sc.engine_kwargs)
    engine.advance(0.5)
    x, u = goring.motion(engine.time, case.wave_height, case.depth)
    paddle = p.kind == MOVING
    pos, vel = engine.positions(), engine.velocities()
    np.testing.assert_allclose(pos[paddle, 0], p.x[paddle] + x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(pos[paddle, 1], p.z[paddle], rtol=0, atol=1e-12)
    np.testing.assert_allclose(vel[paddle, 0], u, rtol=1e-12)
    dx, dz, pu, pw = engine.motion_at(0, engine.time)
    assert (dx, dz, pw) == (pytest.approx(x, abs=1e-15), 0.0, 0.0)
    assert pu == pytest.approx(u, rel=1e-12)


def test_core_rayleigh_matches_the_closed_form(core):
    for ratio in (0.1, 0.5, 0.7):
        h, d = ratio * 0.3, 0.3
        for t in np.linspace(0, 8, 41):
            x, u = rayleigh.motion(t, h, d)
            cx, cu = core.rayleigh_motion(t, h, d)
            assert cx == pytest.approx(x, rel=1e-12, abs=1e-15)
            assert cu == pytest.approx(u, rel=1e-12, abs=1e-15)


def test_paddle_particles_follow_rayleigh(core):
    """Case(paddle="rayleigh"): in a running engine the paddle's particles sit at their rest
    position + the Rayleigh law's X_p(t) (tests/rayleigh_closed_form.py), with its velocity.
    Catches motion_spec handing the core Goring's law for "rayleigh" (another X_p at t = 1 s)."""
    from sphwave.cases.particles import MOVING
    from sphwave.cases.tank.probe import tank_scenario

    case = sphwave.Case(H_over_d=0.5, paddle="rayleigh", flat_length=1.0, dp=0.03, gauges=[0.5])
    sc = tank_scenario(case)
    p = sc.particles
    engine = core.Engine(**p.engine_arrays(), **sc.engine_kwargs)
    engine.advance(1.0)
    x, u = rayleigh.motion(engine.time, case.wave_height, case.depth)
    assert x > 0.1  # m: the paddle is mid-stroke
    paddle = p.kind == MOVING
    pos, vel = engine.positions(), engine.velocities()
    np.testing.assert_allclose(pos[paddle, 0], p.x[paddle] + x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(pos[paddle, 1], p.z[paddle], rtol=0, atol=1e-12)
    np.testing.assert_allclose(vel[paddle, 0], u, rtol=1e-12)
    np.testing.assert_array_equal(vel[paddle, 1], 0.0)
