"""Case: defaults, presets, TOML, overrides and every bad input of issue 3."""

from __future__ import annotations

import math
import warnings

import pytest

import sphwave
from sphwave import BreakingWaveWarning, Case, DamBreak
from sphwave.cases.casefile import load_case, parse_assignment


def test_defaults_are_the_papers_tank_at_h_over_d_0_3():
    c = Case()
    assert (c.depth, c.flat_length, c.slope, c.duration) == (0.3, 9.7, 45.0, 10.0)
    assert c.H_over_d == pytest.approx(0.3)
    assert c.wave_height == pytest.approx(0.09)
    assert c.gauges == (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)
    assert (c.alpha, c.coef_h, c.cfl, c.shepard_every, c.kernel, c.threads) == (
        0.01,
        2.5,
        0.3,
        0,
        "wendland",
        None,
    )
    assert c.c0 == pytest.approx(c.coef_sound * math.sqrt(9.81 * 0.3))
    assert c.h == pytest.approx(2.5 * c.dp)
    # the default scheme (low_damping): delta-SPH, laminar viscosity, walls as viscous as the
    # fluid; the paper's by one name
    assert (c.scheme, c.delta, c.viscosity, c.alpha_boundary_factor) == (
        "low_damping",
        0.1,
        "laminar",
        1.0,
    )
    p = Case(scheme="paper")
    assert (p.kernel, p.coef_h, p.viscosity, p.delta, p.shepard_every) == (
        "cubic",
        1.3,
        "artificial",
        0.0,
        30,
    )
    assert p.h == pytest.approx(1.3 * p.dp)


def test_a_setting_given_wins_over_its_scheme_and_replace_follows_the_new_scheme():
    c = Case(scheme="paper", kernel="wendland")
    assert (c.kernel, c.coef_h, c.shepard_every) == ("wendland", 1.3, 30)
    d = c.replace(scheme="low_damping")  # the given kernel stays, the rest follow
    assert (d.kernel, d.coef_h, d.shepard_every, d.viscosity) == ("wendland", 2.5, 0, "laminar")
    e = Case().replace(scheme="paper")
    assert e == Case(scheme="paper")
    assert Case(kernel="wendland", coef_h=2.5) == Case()  # the same run, the same hash
    with pytest.raises(ValueError, match=r"scheme must be one of \('low_damping', 'paper'\)"):
        Case(scheme="dualsphysics")


def test_case_is_immutable():
    with pytest.raises(AttributeError):
        Case().depth = 0.5  # type: ignore[misc]


def test_wave_height_or_ratio():
    assert Case(wave_height=0.06).H_over_d == pytest.approx(0.2)
    assert Case(H_over_d=0.5).wave_height == pytest.approx(0.15)
    assert Case(wave_height=0.06, H_over_d=0.2).wave_height == pytest.approx(0.06)
    with pytest.raises(ValueError, match="disagree"):
        Case(wave_height=0.06, H_over_d=0.3)


def test_slope_ratio_string():
    assert Case(slope="1:10").slope == pytest.approx(math.degrees(math.atan(0.1)))
    assert Case(slope="1:10").slope == pytest.approx(5.7106, abs=1e-4)


def test_presets():
    p = Case.paper(0.5)
    assert (p.depth, p.flat_length, p.slope, p.H_over_d) == (0.3, 9.7, 45.0, pytest.approx(0.5))
    b = Case.paper_breaking(0.794)
    assert b.flat_length == 2.0 and b.slope == pytest.approx(5.7106, abs=1e-4)
    assert b.gauges == (1.0, 2.0, 3.0, 4.0)  # shoreline at 2 + 0.3 * 10 = 5 m
    with pytest.warns(BreakingWaveWarning, match="cannot exist"):
        b2 = Case.paper_breaking(2.0)
    assert b2.flat_length == 1.0 and b2.gauges == (1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match="0.794 or 2.0"):
        Case.paper_breaking(0.5)


def test_crest_is_above_expected_runup_with_margin():
    for r in (0.1, 0.4, 0.7):
        c = Case.paper(r)
        assert c.crest_z - c.depth >= max(2 * c.wave_height, 1.5 * c.runup_estimate) - 1e-12
    assert not Case.paper(0.3).breaks
    assert Case.paper_breaking(0.794).breaks


def test_replace_and_overrides():
    c = Case().replace(dp=0.015, wave_height=0.06)
    assert (c.dp, c.wave_height) == (0.015, 0.06)
    assert Case().replace(depth=0.4).wave_height == pytest.approx(0.09)  # H kept, H/d follows
    assert Case().replace(H_over_d=0.5).wave_height == pytest.approx(0.15)
    short = Case().replace(flat_length=3.0)  # default gauges follow the geometry
    assert short.gauges == (1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match=r"unknown key 'wave_hieght'.*did you mean 'wave_height'"):
        Case().replace(wave_hieght=0.06)


def test_toml_round(tmp_path):
    f = tmp_path / "case.toml"
    f.write_text('depth = 0.4\nH_over_d = 0.2\nslope = "1:10"\ngauges = [1.0, 2.5]\ndp = 0.02\n')
    c = Case.from_toml(f)
    assert c.depth == 0.4 and c.wave_height == pytest.approx(0.08)
    assert c.gauges == (1.0, 2.5)
    d = tmp_path / "dam.toml"
    d.write_text('type = "dambreak"\nwidth = 0.5\nheight = 1.0\ndp = 0.05\n')
    assert isinstance(load_case(d), DamBreak)


def test_toml_unknown_key_names_it_and_suggests(tmp_path):
    f = tmp_path / "case.toml"
    f.write_text("depht = 0.3\n")
    with pytest.raises(ValueError, match=r"unknown key 'depht'.*did you mean 'depth'"):
        Case.from_toml(f)
    f.write_text('type = "tnak"\n')
    with pytest.raises(ValueError, match="did you mean 'tank'"):
        load_case(f)


def test_parse_assignment():
    assert parse_assignment("dp=0.015") == ("dp", 0.015)
    assert parse_assignment("gauges=[1, 2]") == ("gauges", [1, 2])
    assert parse_assignment("slope=1:10") == ("slope", "1:10")
    assert parse_assignment("kernel=wendland") == ("kernel", "wendland")
    with pytest.raises(ValueError, match="key=value"):
        parse_assignment("dp")


@pytest.mark.parametrize(
    "name", ["depth", "wave_height", "H_over_d", "dp", "duration", "output_interval", "flat_length"]
)
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_non_positive_is_refused(name, value):
    with pytest.raises(ValueError, match=rf"{name} must be .*> 0.*\(0, inf\)"):
        Case(**{name: value})


def test_dp_too_coarse():
    with pytest.raises(ValueError, match=r"dp=0.05 m is too coarse.*dp <= depth/10 = 0.03"):
        Case(dp=0.05)
    Case(dp=0.03)  # exactly 10 across: accepted


def test_dp_too_fine_for_memory():
    with pytest.raises(ValueError, match=r"dp is too fine.*would need about [0-9.]+ GiB"):
        Case(dp=1e-5)


@pytest.mark.parametrize("slope", [0.0, 90.0001, -5.0, 120.0])
def test_slope_out_of_range(slope):
    with pytest.raises(ValueError, match=r"slope must be in \(0, 90\]"):
        Case(slope=slope)


@pytest.mark.parametrize("slope", ["1:0", "0:1", "steep", "1:x"])
def test_bad_slope_ratio(slope):
    with pytest.raises(ValueError, match="slope"):
        Case(slope=slope)


@pytest.mark.parametrize("x", [0.0, -1.0, 10.0, 12.0])
def test_gauges_outside_the_wet_tank(x):
    # shoreline of the default tank: 9.7 + 0.3 / tan(45 deg) = 10.0 m
    with pytest.raises(ValueError, match=r"gauges\[1\] must be in \(0, 10\)"):
        Case(gauges=[1.0, x])


def test_solver_parameters_checked():
    for kw, msg in [
        ({"alpha": -0.1}, r"alpha must be in \[0, 1\]"),
        ({"coef_h": 0.1}, r"coef_h must be in \[0.5, 3\]"),
        ({"alpha_boundary_factor": -0.5}, r"alpha_boundary_factor must be in \[0, 10\]"),
        ({"delta": 2.0}, r"delta must be in \[0, 1\]"),
        ({"coef_sound": 0.0}, r"coef_sound must be in \[2, 100\]"),
        ({"cfl": 0.0}, r"cfl must be in \[0.01, 1\]"),
        ({"cfl": 1.5}, r"cfl must be in \[0.01, 1\]"),
        ({"shepard_every": -1}, r"shepard_every must be an integer in \[0, 1e\+09\]"),
        ({"shepard_every": 1.5}, "shepard_every must be an integer in"),
        ({"kernel": "gauss"}, "kernel must be one of"),
        ({"threads": 0}, "threads must be None"),
        ({"depth": "deep"}, "depth must be a number"),
    ]:
        with pytest.raises(ValueError, match=msg):
            Case(**kw)


def test_breaking_height_warns_but_builds():
    with pytest.warns(BreakingWaveWarning, match=r"H/d = 0.9 .*McCowan"):
        c = Case(H_over_d=0.9, paddle="goring")
    assert c.H_over_d == pytest.approx(0.9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Case(H_over_d=0.7)


def test_the_paddle_law_is_the_schemes_unless_given():
    """The default scheme's piston makes the exact wave, the paper's scheme Goring's, a
    replace() that changes the scheme takes the new one's, and a law given stays. Above the
    exact wave's H/d the default refuses, naming H_over_d and the first-order laws."""
    assert Case().paddle == "exact" and Case(scheme="paper").paddle == "goring"
    assert Case().replace(scheme="paper").paddle == "goring"
    assert Case(scheme="paper").replace(scheme="low_damping").paddle == "exact"
    assert Case(paddle="rayleigh").replace(scheme="paper").paddle == "rayleigh"
    assert Case().motion_spec()["law"] == "table"
    assert Case(scheme="paper").motion_spec()["law"] == "goring"
    with pytest.raises(ValueError, match=r"H_over_d = .* 0.9 is outside \[0.001, 0.8\].*goring"):
        Case(H_over_d=0.9)
    with pytest.raises(ValueError, match=r"paddle 'exact' needs"):
        Case(H_over_d=0.9, paddle="exact")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # above McCowan's limit
        assert Case.paper_breaking(2.0).paddle == "goring"
        assert Case.paper_breaking(0.794).paddle == "exact"


def test_simulate_refuses_bad_input_before_compute(fake_core):
    calls = []
    fake_core.Engine = lambda *a, **k: calls.append(1)  # would record any compute
    with pytest.raises(ValueError, match="did you mean 'dp'"):
        sphwave.simulate(dpp=0.02)
    with pytest.raises(ValueError, match="depth must be"):
        sphwave.simulate(depth=-1)
    with pytest.raises(ValueError, match="did you mean 'width'"):
        sphwave.simulate(DamBreak(), widht=1.0)
    assert calls == []


def test_dambreak_bad_input():
    for kw, msg in [
        ({"width": 0.0}, "width must be"),
        ({"height": -1.0}, "height must be"),
        ({"dp": 0.2}, "too coarse"),
        ({"width": 5.0}, r"width must be in \(0, tank_length=4\)"),
        ({"height": 4.0}, r"height must be in \(0, tank_height=3\]"),
        ({"duration": 0.0}, "duration must be"),
        ({"c0": -3.0}, "c0 must be"),
        ({"dp": 1e-5}, "too fine"),
    ]:
        with pytest.raises(ValueError, match=msg):
            DamBreak(**kw)
    assert DamBreak(c0=50.0).sound_speed == 50.0
    d = DamBreak(0.5, 1.0, 2.0, 1.5, 0.05, 0.3)  # the positional order
    assert (d.width, d.height, d.tank_length, d.tank_height, d.dp, d.duration) == (
        0.5,
        1.0,
        2.0,
        1.5,
        0.05,
        0.3,
    )
    assert DamBreak().sound_speed == pytest.approx(20 * math.sqrt(9.81 * 2.0))
