"""Checkpoint files: round trip, atomic replacement, and refusal of anything but an intact
checkpoint of this version and this case (no compiled core needed)."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

import sphwave
from sphwave.io import checkpoint as ck
from sphwave.options import case_hash

CASE = sphwave.Case(flat_length=1.0, dp=0.03, duration=0.1, gauges=[0.5])
CORE = "9.9.9"


def _state(n: int = 7) -> dict:
    rng = np.random.default_rng(3)
    return {
        "time": 0.1,
        "steps": 42,
        "dt_last": 2.5e-4,
        "dt_min": 2.4e-4,
        "dt_max": 2.6e-4,
        "n_lost": 1,
        "x": rng.normal(size=n),
        "rho": 1000 + rng.random(n),
        "kind": np.arange(n, dtype=np.uint8) % 3,
        "id": np.arange(n, dtype=np.uint32)[::-1].copy(),
        "lost": np.arange(n) == 2,
    }


def _write(path, case=CASE, state=None, core=CORE):
    times = np.array([0.0, 0.05, 0.1])
    records = {"eta": np.array([[0.0], [np.nan], [0.01]]), "runup": np.array([0.0, 0.1, 0.2])}
    ck.write_checkpoint(path, case, state or _state(), times, records, core)
    return times, records


def test_round_trip_is_exact(tmp_path):
    path = tmp_path / "run.ckpt"
    times, records = _write(path)
    got = ck.read_checkpoint(path)
    ck.check_compatible(got, CASE, CORE, str(path))
    want = _state()
    assert set(got.state) == set(want)
    for key, value in want.items():
        if isinstance(value, np.ndarray):
            assert got.state[key].dtype == value.dtype
            np.testing.assert_array_equal(got.state[key], value)
        else:
            assert got.state[key] == value and type(got.state[key]) is type(value)
    np.testing.assert_array_equal(got.times, times)
    for key, value in records.items():
        np.testing.assert_array_equal(got.records[key], value)
    assert got.time == 0.1 and got.header["steps"] == 42
    assert got.header["sphwave_version"] == sphwave.__version__
    # no temporary file is left beside it
    assert [p.name for p in tmp_path.iterdir()] == ["run.ckpt"]


def test_truncated_file_is_refused(tmp_path):
    path = tmp_path / "run.ckpt"
    _write(path)
    data = path.read_bytes()
    for cut in (len(data) - 1, len(data) // 2, len(ck.MAGIC) + 3, 5, 0):
        path.write_bytes(data[:cut])
        with pytest.raises(ck.CheckpointError, match="truncated|not a sphwave checkpoint"):
            ck.read_checkpoint(path)


def test_corrupted_byte_is_refused(tmp_path):
    path = tmp_path / "run.ckpt"
    _write(path)
    data = bytearray(path.read_bytes())
    for i in (len(ck.MAGIC) + 2, len(ck.MAGIC) + 20, len(data) // 2, len(data) - 40):
        bad = bytearray(data)
        bad[i] ^= 0x01
        path.write_bytes(bytes(bad))
        with pytest.raises(ck.CheckpointError, match="corrupted"):
            ck.read_checkpoint(path)


def test_other_files_are_refused(tmp_path):
    for name, content in [("a.nc", b"\x89HDF\r\n\x1a\n" + bytes(100)), ("b.toml", b"dp = 0.02\n")]:
        path = tmp_path / name
        path.write_bytes(content)
        with pytest.raises(ck.CheckpointError, match="not a sphwave checkpoint"):
            ck.read_checkpoint(path)
    with pytest.raises(ck.CheckpointError, match="cannot read"):
        ck.read_checkpoint(tmp_path / "missing.ckpt")


def test_valid_digest_with_garbage_payload_is_refused(tmp_path):
    path = tmp_path / "run.ckpt"
    header = {"format": ck.FORMAT, "sphwave_version": sphwave.__version__}
    path.write_bytes(ck.pack(header, b"not an npz archive"))
    with pytest.raises(ck.CheckpointError, match="unreadable payload"):
        ck.read_checkpoint(path)
    path.write_bytes(ck.pack({"format": 99}, b""))
    with pytest.raises(ck.CheckpointError, match="format 99"):
        ck.read_checkpoint(path)


def _rewrite_header(path, **changes):
    header, payload = ck.unpack(path.read_bytes(), str(path))
    header.update(changes)
    path.write_bytes(ck.pack(header, payload))


def test_other_version_is_refused(tmp_path):
    path = tmp_path / "run.ckpt"
    _write(path)
    _rewrite_header(path, sphwave_version="0.0.1")
    with pytest.raises(ck.CheckpointError, match="sphwave version '0.0.1'"):
        ck.check_compatible(ck.read_checkpoint(path), CASE, CORE, str(path))
    _write(path)
    with pytest.raises(ck.CheckpointError, match="core version '9.9.9'"):
        ck.check_compatible(ck.read_checkpoint(path), CASE, "1.0.0", str(path))


def test_core_of_another_build_is_refused(tmp_path):
    """The core version carries a fingerprint of the core's sources: a checkpoint written by
    another commit's core (same version number) is refused, naming both builds."""
    from sphwave import _core
    from sphwave.run.restart import core_version

    build = _core.__build__
    assert len(build) == 16 and int(build, 16) >= 0
    mine = core_version(_core)
    assert mine == f"{_core.__version__}+{build}"
    other = f"{_core.__version__}+{'0' * 16 if build != '0' * 16 else '1' * 16}"
    path = tmp_path / "run.ckpt"
    _write(path, core=other)
    with pytest.raises(ck.CheckpointError, match=r"core version .*\+0{16}|\+1{16}"):
        ck.check_compatible(ck.read_checkpoint(path), CASE, mine, str(path))
    _write(path, core=mine)
    ck.check_compatible(ck.read_checkpoint(path), CASE, mine, str(path))


def test_other_case_is_refused_naming_the_difference(tmp_path):
    path = tmp_path / "run.ckpt"
    _write(path)
    got = ck.read_checkpoint(path)
    with pytest.raises(ck.CheckpointError, match=r"another case \(dp: 0.03 != 0.025"):
        ck.check_compatible(got, CASE.replace(dp=0.025), CORE, str(path))
    with pytest.raises(ck.CheckpointError, match="another case"):
        ck.check_compatible(got, sphwave.DamBreak(), CORE, str(path))
    # duration, checkpoint and snapshot intervals and threads may change on restart
    same = CASE.replace(duration=5.0, threads=1, checkpoint_interval=0.05, snapshot_interval=0.05)
    ck.check_compatible(got, same, CORE, str(path))


def test_failed_write_keeps_the_last_good_checkpoint(tmp_path, monkeypatch):
    path = tmp_path / "run.ckpt"
    _write(path)
    good = path.read_bytes()

    def broken(*_):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", broken)
    with pytest.raises(OSError, match="No space"):
        _write(path, state=dict(_state(), time=0.2))
    assert path.read_bytes() == good
    assert [p.name for p in tmp_path.iterdir()] == ["run.ckpt"]


def test_header_is_json_naming_case_and_version(tmp_path):
    path = tmp_path / "run.ckpt"
    _write(path)
    data = path.read_bytes()
    n = int.from_bytes(data[len(ck.MAGIC) : len(ck.MAGIC) + 8], "little")
    header = json.loads(data[len(ck.MAGIC) + 8 : len(ck.MAGIC) + 8 + n])
    assert header["case"]["dp"] == 0.03 and header["case"]["type"] == "Case"
    assert header["case_hash"] == case_hash(CASE, ck.UNHASHED) and header["core_version"] == CORE


@pytest.mark.parametrize("bad", [0.0, -0.1, 0.03, float("nan"), float("inf"), "1", True])
def test_checkpoint_interval_is_validated(bad):
    with pytest.raises(ValueError, match="checkpoint_interval"):
        CASE.replace(checkpoint_interval=bad)
    assert CASE.replace(checkpoint_interval=0.1).checkpoint_interval == 0.1
