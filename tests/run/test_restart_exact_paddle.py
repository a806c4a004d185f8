"""The exact paddle law (a tabulated motion rebuilt from the case) with the compiled engine:
the paddle moves as paddle.motion("exact", ...), a second run is the same bit for bit, and a
run restarted from a checkpoint in a new process (which rebuilds the table from scratch) is
bit-identical to the uninterrupted one (the patterns of test_restart.py)."""

from __future__ import annotations

import pytest
from ncompare import assert_same_variables
from test_restart import assert_same_state, continue_in_new_process

import sphwave
from sphwave.physics import paddle

pytestmark = pytest.mark.usefixtures("core")

TOML = (
    'flat_length = 1.0\ndp = 0.03\nH_over_d = 0.5\npaddle = "exact"\ngauges = [0.4, 0.8]\n'
    "output_interval = 0.05\ncheckpoint_interval = 0.25\nthreads = 1\n"
)
T = 0.5
"""Half the run (s): the straight run goes to 2T, the first leg to T; by 2T the paddle has
started to move (eta at the paddle about 0.05 H)."""


@pytest.fixture(scope="module")
def legs(tmp_path_factory):
    d = tmp_path_factory.mktemp("restart_exact")
    case = d / "case.toml"
    case.write_text(TOML)
    sphwave.simulate(case, output=d / "straight.nc", duration=2 * T, progress=False)
    sphwave.simulate(case, output=d / "again.nc", duration=2 * T, progress=False)
    sphwave.simulate(case, output=d / "first.nc", duration=T, progress=False)
    return d, case


def test_the_paddle_follows_the_exact_law(legs):
    d, _ = legs
    ds = sphwave.open_dataset(d / "straight.nc")
    h, depth = ds.attrs["wave_height"], ds.attrs["depth"]
    assert ds.attrs["paddle"] == "exact"
    # the record's times are the output times; the engine's own is within round-off of them
    records = (ds["time"].values, ds["paddle_x"].values, ds["paddle_u"].values)
    for t, x, u in zip(*records, strict=True):
        assert (x, u) == pytest.approx(paddle.motion("exact", float(t), h, depth), rel=1e-12)
    assert ds["paddle_x"].values[-1] > 1e-3  # it has moved (m)


def test_a_second_run_is_the_same(legs):
    d, _ = legs
    assert_same_variables(d / "straight.nc", d / "again.nc")


def test_restart_in_a_new_process_is_bit_identical(legs):
    d, case = legs
    continue_in_new_process(case, d / "first.ckpt", 2 * T, d / "second.nc", timeout=600)
    assert_same_variables(d / "straight.nc", d / "second.nc")
    assert_same_state(d / "straight.ckpt", d / "second.ckpt")
