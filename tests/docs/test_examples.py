"""The gallery's scripts (``examples/``) run, at the tiny size of their fast mode
(``SPHWAVE_EXAMPLES_FAST=1``: coarse, short runs of a few seconds each), and make what they
say they make: their figure and the numbers they print; for the wave-type examples, one
physical number of the fast run is checked too (from the script's own variables)."""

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
    "regular_waves_flume.py": ("regular_waves_flume.png", "reflection coefficient Kr ="),
    "irregular_waves.py": ("irregular_waves.png", "Hm0 = "),
    "solitary_propagation.py": ("solitary_propagation.png", "E(end)/E(0) ="),
    "breaking.py": ("breaking.png", "broke: yes, at x ="),
}

# and another line, for a script with two things to show
ALSO_PRINTS = {"sweep.py": "2 cases on 1 Dask worker:"}


def regular_period(g):
    """The waves' period at the first of the three gauges within 3 % of the paddle's (-0.5 %
    measured in the fast run, 2026-12-17)."""
    return g["waves"].mean_period / g["T"] == pytest.approx(1.0, abs=0.03)


def irregular_hm0(g):
    """Hm0 of the gauge's record within 30 % of the target's over the paddle's band (1.15
    measured in the fast run: 2.8 s of a sea, about three waves)."""
    return g["measured"].hm0 / g["target"].hm0 == pytest.approx(1.0, abs=0.3)


def solitary_energy(g):
    """The wave's energy (kinetic + potential above the still state) kept within 1 % over the
    fast run (E(end)/E(0) = 1.0028 measured with h = 2 dp, 1.0144 with the default h = 2.5 dp,
    2026-12-17, exact initial state: a known miss, below). Its celerity is
    not checked here: the fast run's gauges lie within 3/alpha of the start, where each record
    begins inside the wave and the crest fits read the speed 8 % high (the study's gauges
    start 3/alpha ahead for that reason)."""
    return g["p"].energy[-1] / g["p"].energy[0] == pytest.approx(1.0, abs=0.01)


def breaking_detected(g):
    """The break detected on the beach, shoreward of the toe (x = 2 m) and short of the still
    shoreline (x = 5 m): x = 4.68 m at t = 2.60 s in the fast run."""
    attrs = g["ds"].attrs
    return bool(attrs["broke"]) and 3.0 < attrs["break_x"] < 5.0


# each wave-type example: a physical number of its fast run that can fail
PHYSICS = {
    "regular_waves_flume.py": regular_period,
    "irregular_waves.py": irregular_hm0,
    "solitary_propagation.py": solitary_energy,
    "breaking.py": breaking_detected,
}


# a physical number that the default scheme is known to miss in the fast run: its check must
# fail (a strict xfail of that number only; the run, its figure and its print stay checked),
# so that a fix is noticed and this entry removed
KNOWN_MISSES = {
    "solitary_propagation.py": "with h = 2.5 dp the exact wave's energy rises in its first "
    "second at coarse d/dp (E/E0 1.016 at 1 s, 1.0144 at 1.6 s at d/dp = 10; 1.013 at d/dp = "
    "15; h = 2 dp: 1.006 and 1.0028 at d/dp = 10): issue 13, unexplained",
}


def test_every_example_is_run_here():
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(MAKES)


@pytest.mark.parametrize("name", sorted(MAKES))
def test_example_runs_in_fast_mode(name, core, tmp_path, monkeypatch, capsys):
    figure, line = MAKES[name]
    monkeypatch.setenv("SPHWAVE_EXAMPLES_FAST", "1")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", [str(EXAMPLES / name)])
    script = runpy.run_path(str(EXAMPLES / name), run_name="__main__")
    out = capsys.readouterr().out
    assert line in out, out
    assert ALSO_PRINTS.get(name, "") in out, out
    assert (tmp_path / figure).stat().st_size > 5_000
    if name in KNOWN_MISSES:
        assert not PHYSICS[name](script), f"now met, remove the known miss: {KNOWN_MISSES[name]}"
    elif name in PHYSICS:
        assert PHYSICS[name](script), f"{PHYSICS[name].__doc__}\n{out}"


def test_the_sweep_example_names_the_dask_extra_when_it_is_missing(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed: ImportError
    monkeypatch.setenv("SPHWAVE_EXAMPLES_FAST", "1")
    import sphwave

    with pytest.raises(sphwave.MissingExtraError, match=r"pip install 'sphwave\[dask\]'"):
        runpy.run_path(str(EXAMPLES / "sweep.py"), run_name="__main__")
