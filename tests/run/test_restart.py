"""Restart with the compiled engine: a run continued from a checkpoint in a new process is
bit-identical to the uninterrupted run (every NetCDF variable, every state array)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from ncompare import assert_same_variables

import sphwave
from sphwave.errors import CheckpointError
from sphwave.io.checkpoint import read_checkpoint

pytestmark = pytest.mark.usefixtures("core")

TOML = (
    "flat_length = 1.0\ndp = 0.03\ngauges = [0.4, 0.8]\noutput_interval = 0.02\n"
    "checkpoint_interval = 0.06\nthreads = 2\n"
)
T = 0.12
"""Half the run (s): the straight run goes to 2T, the first leg to T."""


def continue_in_new_process(case, checkpoint, duration, output, timeout=300) -> None:
    """Run ``sphwave run CASE --restart CHECKPOINT`` to ``duration`` (s) into ``output`` in a
    new Python process (nothing cached from the first leg), asserting that it succeeds."""
    cmd = [
        sys.executable,
        "-m",
        "sphwave",
        "run",
        str(case),
        "--set",
        f"duration={duration}",
        "--restart",
        str(checkpoint),
        "-o",
        str(output),
        "--no-progress",
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stderr


def assert_same_state(a, b) -> None:
    sa, sb = read_checkpoint(a), read_checkpoint(b)
    assert sa.state.keys() == sb.state.keys()
    for key in sa.state:
        np.testing.assert_array_equal(sa.state[key], sb.state[key], err_msg=key, strict=True)
    np.testing.assert_array_equal(sa.times, sb.times, strict=True)
    for key in sa.records:
        np.testing.assert_array_equal(sa.records[key], sb.records[key], err_msg=key)


@pytest.fixture(scope="module", params=["symplectic", "leapfrog"])
def legs(tmp_path_factory, request):
    """The straight run (0 .. 2T) and the first leg (0 .. T), with their checkpoints, for each
    integrator (the leapfrog's checkpoint carries its kept rates)."""
    d = tmp_path_factory.mktemp("restart")
    case = d / "case.toml"
    case.write_text(TOML + f'integrator = "{request.param}"\n')
    sphwave.simulate(case, output=d / "straight.nc", duration=2 * T, progress=False)
    sphwave.simulate(case, output=d / "first.nc", duration=T, progress=False)
    return d, case


def test_restart_in_a_new_process_is_bit_identical(legs):
    d, case = legs
    first = read_checkpoint(d / "first.ckpt")
    assert first.time == pytest.approx(T) and first.times.size == 7
    kept = first.state["ax"].size
    assert kept == (first.state["x"].size if "leapfrog" in case.read_text() else 0)
    continue_in_new_process(case, d / "first.ckpt", 2 * T, d / "second.nc")
    assert_same_variables(d / "straight.nc", d / "second.nc")
    assert_same_state(d / "straight.ckpt", d / "second.ckpt")
    a, b = sphwave.open_dataset(d / "straight.nc"), sphwave.open_dataset(d / "second.nc")
    for key in ("steps", "dt_min", "dt_max", "n_lost", "simulated_time"):
        assert a.attrs[key] == b.attrs[key], key
    assert b.attrs["status"] == "complete" and b.attrs["restart_time"] == first.time
    assert a.sizes["time"] == 13 and a.attrs["steps"] > first.header["steps"] > 100


def test_restart_rewrites_its_own_files_and_extends_the_run(legs, tmp_path):
    d, case = legs
    for name in ("first.nc", "first.ckpt"):
        (tmp_path / name).write_bytes((d / name).read_bytes())
    # restarting from run.ckpt may rewrite run.nc and run.ckpt without overwrite=True
    ds = sphwave.simulate(
        case, output=tmp_path / "first.nc", restart=tmp_path / "first.ckpt", duration=2 * T
    )
    assert_same_variables(d / "straight.nc", tmp_path / "first.nc")
    assert_same_state(d / "straight.ckpt", tmp_path / "first.ckpt")
    assert ds.sizes["time"] == 13


def test_restart_with_more_threads_is_still_identical(legs, tmp_path):
    d, case = legs
    sphwave.simulate(
        case,
        output=tmp_path / "t1.nc",
        restart=d / "first.ckpt",
        duration=2 * T,
        threads=1,
        progress=False,
    )
    assert_same_variables(d / "straight.nc", tmp_path / "t1.nc")


def test_restart_refuses_another_case_and_keeps_the_file(legs, tmp_path):
    d, case = legs
    out = tmp_path / "first.nc"
    out.write_bytes((d / "first.nc").read_bytes())
    (tmp_path / "first.ckpt").write_bytes((d / "first.ckpt").read_bytes())
    before = out.read_bytes()
    with pytest.raises(CheckpointError, match=r"another case \(dp"):
        sphwave.simulate(case, output=out, restart=tmp_path / "first.ckpt", dp=0.025)
    with pytest.raises(CheckpointError, match="another case"):
        sphwave.simulate(case, output=out, restart=tmp_path / "first.ckpt", alpha=0.02)
    with pytest.raises(CheckpointError, match="duration of at least"):
        sphwave.simulate(case, output=out, restart=tmp_path / "first.ckpt", duration=0.06)
    assert out.read_bytes() == before  # refused before the output was touched


def test_restart_from_the_end_of_an_off_grid_run_says_why_it_is_refused(legs, tmp_path):
    # the end sample of a run whose duration is not a multiple of output_interval is not one
    # of a longer run's sample times: the error says that, not "give a longer duration"
    d, case = legs
    sphwave.simulate(case, output=tmp_path / "odd.nc", duration=T + 0.01, progress=False)
    with pytest.raises(CheckpointError, match=r"not a whole number of output intervals"):
        sphwave.simulate(
            case, output=tmp_path / "odd.nc", restart=tmp_path / "odd.ckpt", duration=2 * T
        )


def test_cli_refuses_a_corrupted_checkpoint(legs, tmp_path, capsys):
    from sphwave.cli import main

    d, case = legs
    bad = tmp_path / "bad.ckpt"
    data = bytearray((d / "first.ckpt").read_bytes())
    data[len(data) // 3] ^= 0xFF
    bad.write_bytes(bytes(data))
    out = tmp_path / "x.nc"
    code = main(["run", str(case), "--restart", str(bad), "--no-progress", "-o", str(out)])
    assert code == 1
    assert "corrupted" in capsys.readouterr().err
    assert not out.exists()
