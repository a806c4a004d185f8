"""Active absorption at the paddle with the compiled engine (the patterns of test_restart.py): a
run restarted from a checkpoint in a new process is bit-identical to the uninterrupted one, the
controller's state (correction displacement and velocity, drift filter) carried by the
checkpoint; restarted without it, the engine refuses the state."""

from __future__ import annotations

import numpy as np
import pytest
from ncompare import assert_same_variables
from test_restart import assert_same_state, continue_in_new_process

import sphwave
from sphwave.io.checkpoint import read_checkpoint

pytestmark = pytest.mark.usefixtures("core")

TOML = (
    "flat_length = 1.0\ndp = 0.03\ngauges = [0.4, 0.8]\noutput_interval = 0.05\n"
    "checkpoint_interval = 0.25\nthreads = 2\n"
    'wave = {type = "regular", height = 0.03, period = 0.6, ramp_periods = 0.5}\n'
    'absorption = {type = "awas"}\n'
)
T = 0.5
"""Half the run (s): the straight run goes to 2T, the first leg to T."""


@pytest.fixture(scope="module")
def legs(tmp_path_factory):
    d = tmp_path_factory.mktemp("restart_awas")
    case = d / "case.toml"
    case.write_text(TOML)
    sphwave.simulate(case, output=d / "straight.nc", duration=2 * T, progress=False)
    sphwave.simulate(case, output=d / "first.nc", duration=T, progress=False)
    return d, case


def test_the_checkpoint_carries_the_controller(legs):
    d, _ = legs
    state = read_checkpoint(d / "first.ckpt").state
    assert state["awas"].shape == (4,)
    assert state["awas"][0] != 0.0 and state["awas"][3] == 1.0  # moved, calibrated


def test_restart_in_a_new_process_is_bit_identical(legs):
    d, case = legs
    continue_in_new_process(case, d / "first.ckpt", 2 * T, d / "second.nc", timeout=600)
    assert_same_variables(d / "straight.nc", d / "second.nc")
    assert_same_state(d / "straight.ckpt", d / "second.ckpt")


def test_a_state_without_the_controller_is_refused(legs, core):
    d, case = legs
    from sphwave.cases.tank.probe import tank_scenario

    scenario = tank_scenario(sphwave.load_case(case))
    engine = core.Engine(**scenario.particles.engine_arrays(), **scenario.engine_kwargs)
    state = dict(read_checkpoint(d / "first.ckpt").state)
    state["awas"] = np.zeros(0)
    with pytest.raises(ValueError, match=r"state.awas.*active absorption is on"):
        engine.set_state(state)


@pytest.fixture(scope="module")
def legs_full(tmp_path_factory):
    d = tmp_path_factory.mktemp("restart_awas_full")
    case = d / "case.toml"
    case.write_text(TOML.replace('{type = "awas"}', '{type = "awas", target = "full"}'))
    sphwave.simulate(case, output=d / "straight.nc", duration=2 * T, progress=False)
    sphwave.simulate(case, output=d / "first.nc", duration=T, progress=False)
    return d, case


def test_restart_with_the_near_field_in_the_target_is_bit_identical(legs, legs_full):
    # the near field is a function of time alone: no state; the runs differ from the
    # progressive target's
    d, case = legs_full
    continue_in_new_process(case, d / "first.ckpt", 2 * T, d / "second.nc", timeout=600)
    assert_same_variables(d / "straight.nc", d / "second.nc")
    assert_same_state(d / "straight.ckpt", d / "second.ckpt")
    a, b = sphwave.open_dataset(legs[0] / "straight.nc"), sphwave.open_dataset(d / "straight.nc")
    assert not np.array_equal(a["paddle_x"].values, b["paddle_x"].values)
