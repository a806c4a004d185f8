"""The command line: run, cases, table1, bad keys; python -m sphwave."""

from __future__ import annotations

import subprocess
import sys

import pytest

import sphwave
from sphwave.cli import main

TINY = [
    "--set",
    "flat_length=1.0",
    "--set",
    "dp=0.03",
    "--set",
    "duration=0.1",
    "--set",
    "gauges=[0.5]",
]


def test_run_tiny_case_writes_a_file(core, tmp_path, capsys):
    out = tmp_path / "out.nc"
    assert main(["run", *TINY, "-o", str(out), "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "max eta per gauge" in text and "max run-up" in text and "wall time" in text
    ds = sphwave.open_dataset(out)
    assert ds.sizes["time"] == 3 and ds.attrs["status"] == "complete"


def test_run_toml_file_and_preset(core, tmp_path, capsys):
    f = tmp_path / "dam.toml"
    f.write_text('type = "dambreak"\nwidth = 0.5\nheight = 1.0\ndp = 0.05\nduration = 0.02\n')
    assert main(["run", str(f), "--no-progress"]) == 0
    assert "final front x" in capsys.readouterr().out
    assert main(["run", "dambreak", "--set", "dp=0.1", "--set", "duration=0.01"]) == 0


def test_bad_key_exits_nonzero_with_the_message(capsys):
    assert main(["run", "--set", "wave_hieght=0.06"]) == 1
    err = capsys.readouterr().err
    assert "unknown key 'wave_hieght'" in err and "did you mean 'wave_height'" in err


def test_bad_value_exits_nonzero(capsys):
    assert main(["run", "--set", "dp=0.2"]) == 1
    assert "too coarse" in capsys.readouterr().err
    assert main(["run", "missing.toml"]) == 1
    assert "missing.toml" in capsys.readouterr().err


def test_cases_and_table1(capsys):
    assert main(["cases"]) == 0
    out = capsys.readouterr().out
    assert "paper:0.3" in out and "paper_breaking:0.794" in out and "dambreak" in out
    assert main(["table1"]) == 0
    out = capsys.readouterr().out
    assert "6.8829" in out and "2.6015" in out


def test_python_dash_m_is_the_same_command():
    r = subprocess.run(
        [sys.executable, "-m", "sphwave", "run", "--set", "depht=0.3"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 1 and "did you mean 'depth'" in r.stderr
    r = subprocess.run(
        [sys.executable, "-m", "sphwave", "cases"], capture_output=True, text=True, timeout=120
    )
    assert r.returncode == 0 and "paper:0.7" in r.stdout


def test_console_script_is_declared():
    from importlib.metadata import entry_points

    eps = [e for e in entry_points(group="console_scripts") if e.name == "sphwave"]
    if not eps:
        pytest.skip("sphwave is not installed")
    assert eps[0].value == "sphwave.cli:main"
