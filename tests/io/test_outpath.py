"""Output paths are checked before the run: existing files are kept unless overwrite=True,
and a directory that cannot be written is refused at once (fake core: no computation)."""

from __future__ import annotations

import pytest

import sphwave
from sphwave.cli import main

TINY = dict(flat_length=1.0, dp=0.03, duration=0.1, gauges=[0.5], progress=False)


def test_existing_output_is_refused_unless_overwrite(fake_core, tmp_path):
    out = tmp_path / "run.nc"
    out.write_bytes(b"precious")
    with pytest.raises(FileExistsError, match=r"output: .*run\.nc exists; pass overwrite=True"):
        sphwave.simulate(output=out, **TINY)
    assert out.read_bytes() == b"precious"
    ds = sphwave.simulate(output=out, overwrite=True, **TINY)
    assert sphwave.open_dataset(out).sizes["time"] == ds.sizes["time"] == 3


def test_existing_checkpoint_is_refused_too(fake_core, tmp_path):
    (tmp_path / "run.ckpt").write_bytes(b"old")
    with pytest.raises(FileExistsError, match=r"checkpoint: .*run\.ckpt exists"):
        sphwave.simulate(output=tmp_path / "run.nc", checkpoint_interval=0.05, **TINY)
    assert not (tmp_path / "run.nc").exists()


@pytest.mark.parametrize(
    "where, error, match",
    [
        ("missing/run.nc", FileNotFoundError, "directory .*missing of .* does not exist"),
        ("file.txt/run.nc", NotADirectoryError, "is not a directory"),
        (".", IsADirectoryError, "is a directory"),
    ],
)
def test_bad_directories_are_refused_before_the_run(fake_core, tmp_path, where, error, match):
    (tmp_path / "file.txt").write_text("x")
    with pytest.raises(error, match=match):
        sphwave.simulate(output=tmp_path / where, **TINY)


def test_unwritable_directory_is_refused_before_the_run(fake_core, monkeypatch):
    built = []
    monkeypatch.setattr(sphwave.run.simulate, "scenario_of", lambda case: built.append(case))
    # /proc refuses new files even to root (a chmod'ed directory would not)
    with pytest.raises(PermissionError, match="output: cannot write files in directory /proc"):
        sphwave.simulate(output="/proc/run.nc", **TINY)
    assert built == []  # nothing was built or run


def test_checkpoints_need_an_output(fake_core):
    with pytest.raises(ValueError, match="checkpoint_interval is set but output is None"):
        sphwave.simulate(checkpoint_interval=0.05, **TINY)


def test_cli_overwrite_flag(fake_core, tmp_path, capsys):
    out = tmp_path / "run.nc"
    out.write_bytes(b"x")
    args = ["run", "--set", "flat_length=1.0", "--set", "dp=0.03", "--set", "duration=0.1"]
    args += ["--set", "gauges=[0.5]", "--no-progress", "-o", str(out)]
    assert main(args) == 1
    assert "exists; pass overwrite=True (sphwave run --overwrite)" in capsys.readouterr().err
    assert out.read_bytes() == b"x"
    assert main([*args, "--overwrite"]) == 0
    assert sphwave.open_dataset(out).attrs["status"] == "complete"
