"""The gallery's scripts (``examples/``) run, at the tiny size of their fast mode
(``SPHWAVE_EXAMPLES_FAST=1``: coarse, short runs of a few seconds each), and make what they
say they make: their figure and the numbers they print."""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

# each script: the figure it writes and a line of what it prints
MAKES = {
    "tank_gauges.py": ("tank_gauges.png", "crest at x = 0.5 m:"),
    "dambreak.py": ("dambreak.png", "(Martin & Moyce"),
    "probes.py": ("probes.png", "rho g (d - z) ="),
    "sweep.py": ("sweep_runup.png", "H/d = 0.3: measured/target H"),
    "runup_beach.py": ("runup_beach.png", "highest run-up"),
}


def test_every_example_is_run_here():
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(MAKES)


@pytest.mark.parametrize("name", sorted(MAKES))
def test_example_runs_in_fast_mode(name, core, tmp_path, monkeypatch, capsys):
    figure, line = MAKES[name]
    monkeypatch.setenv("SPHWAVE_EXAMPLES_FAST", "1")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", [str(EXAMPLES / name)])
    runpy.run_path(str(EXAMPLES / name), run_name="__main__")
    out = capsys.readouterr().out
    assert line in out, out
    assert (tmp_path / figure).stat().st_size > 5_000
