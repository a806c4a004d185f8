"""Files a user can trust when things go wrong: a full disk while the run writes, a kill during
a checkpoint's write, two sweeps into one directory."""

from __future__ import annotations

import errno
import os
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import sphwave
from sphwave.io import checkpoint as ck
from sphwave.io.netcdf import Recorder

TINY = dict(flat_length=2.0, dp=0.03, duration=0.3, output_interval=0.05, gauges=[0.5, 1.5])


def _disk_full_after(monkeypatch, n_samples):
    """Make the file's writes fail with ENOSPC from sample ``n_samples`` on."""
    write = Recorder._write

    def full(self, i):
        if i >= n_samples:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        write(self, i)

    monkeypatch.setattr(Recorder, "_write", full)


def test_full_disk_stops_the_run_and_keeps_the_file(fake_core, tmp_path, monkeypatch):
    _disk_full_after(monkeypatch, 3)
    path = tmp_path / "run.nc"
    with pytest.raises(OSError) as info:
        sphwave.simulate(output=path, progress=False, **TINY)
    assert info.value.errno == errno.ENOSPC
    text = str(info.value)
    assert f"writing {path} failed at the sample at t = 0.15 s" in text
    assert "No space left on device" in text and "samples up to t = 0.1 s" in text
    back = sphwave.open_dataset(path)
    np.testing.assert_allclose(back["time"], [0.0, 0.05, 0.1])
    assert np.isfinite(back["eta"].values).all()
    assert back.attrs["status"].startswith("failed: writing")


def test_full_disk_in_the_command_line_is_one_clear_error(fake_core, tmp_path, monkeypatch, capsys):
    from sphwave.cli import main

    _disk_full_after(monkeypatch, 1)
    path = tmp_path / "run.nc"
    sets = [a for k, v in TINY.items() for a in ("--set", f"{k}={v}")]
    assert main(["run", *sets, "-o", str(path), "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert "sphwave: error:" in err and "No space left on device" in err
    assert sphwave.open_dataset(path).sizes["time"] == 1


def test_full_disk_on_the_statistics_stops_too(fake_core, tmp_path, monkeypatch):
    """A failure of the attributes' write (synced at the end) is the same clear OSError."""
    import netCDF4

    calls = {"n": 0}
    setncatts = netCDF4.Dataset.setncatts

    def full(self, attrs):
        calls["n"] += 1
        if "steps" in attrs and calls["n"] > 4:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        setncatts(self, attrs)

    monkeypatch.setattr(netCDF4.Dataset, "setncatts", full)
    path = tmp_path / "run.nc"
    with pytest.raises(OSError, match="run's statistics.*No space left"):
        sphwave.simulate(output=path, progress=False, **TINY)
    assert sphwave.open_dataset(path).sizes["time"] >= 1


def _state(t):
    return {"time": t, "steps": 3, "x": np.arange(4.0)}


def _write(path, t):
    case = sphwave.Case(**TINY)
    ck.write_checkpoint(path, case, _state(t), np.array([0.0]), {"eta": np.zeros((1, 2))}, "v")


def test_kill_during_a_checkpoint_write_keeps_the_previous_one(tmp_path):
    """A process killed (os._exit, as by SIGKILL: no cleanup runs) when half of the new
    checkpoint is written leaves the previous checkpoint whole and loadable."""
    path = tmp_path / "run.ckpt"
    _write(path, 0.1)
    good = path.read_bytes()
    script = textwrap.dedent(
        f"""
        import os, sys
        import numpy as np
        sys.path.insert(0, {os.path.dirname(__file__)!r})
        import test_trust
        real = os.fdopen

        class Half:
            def __init__(self, f):
                self.f = f
            def __enter__(self):
                return self
            def __exit__(self, *a):
                return False
            def write(self, data):
                self.f.write(data[: len(data) // 2])
                self.f.flush()
                os._exit(9)

        os.fdopen = lambda fd, mode: Half(real(fd, mode))
        test_trust._write({str(path)!r}, 0.2)
        """
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 9, done.stderr
    assert path.read_bytes() == good
    assert ck.read_checkpoint(path).time == 0.1
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != "run.ckpt"]
    assert leftovers and all(n.startswith(".run.ckpt.") for n in leftovers)  # the half file
    _write(path, 0.3)  # the next checkpoint is written whole over it
    assert ck.read_checkpoint(path).time == 0.3


def test_failed_checkpoint_write_midway_keeps_the_previous_one(tmp_path, monkeypatch):
    path = tmp_path / "run.ckpt"
    _write(path, 0.1)
    good = path.read_bytes()
    real = os.replace

    def refuse(*args):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(OSError, match="No space"):
        _write(path, 0.2)
    monkeypatch.setattr(os, "replace", real)
    assert path.read_bytes() == good
    assert [p.name for p in tmp_path.iterdir()] == ["run.ckpt"]


def test_a_second_sweep_into_a_directory_in_use_is_refused(fake_core, tmp_path):
    """While a sweep (here: another process holding the directory's lock) runs, a second sweep
    into the same directory is refused before it runs anything; once the first process is
    killed (SIGKILL, no cleanup) the lock is free and the sweep runs."""
    ready = tmp_path / "ready"
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time, pathlib\n"
            "from sphwave.io.lock import locked_directory\n"
            "with locked_directory(sys.argv[1], 'sweep'):\n"
            "    pathlib.Path(sys.argv[2]).touch()\n"
            "    time.sleep(60)\n",
            str(tmp_path),
            str(ready),
        ]
    )
    try:
        for _ in range(200):
            if ready.exists():
                break
            holder.poll()
            assert holder.returncode is None, "the lock holder died"
            time.sleep(0.05)
        base = sphwave.Case(**TINY)
        with pytest.raises(BlockingIOError, match=f"directory {tmp_path} is in use by another"):
            sphwave.sweep(base, output_dir=tmp_path, progress=False, H_over_d=[0.2, 0.3])
        assert not list(tmp_path.glob("*.nc"))
    finally:
        holder.kill()
        holder.wait()
    ds = sphwave.sweep(base, output_dir=tmp_path, progress=False, H_over_d=[0.2, 0.3])
    assert list(ds["status"].values) == ["complete", "complete"]
