"""The command line and the API explain themselves: --version, --help with every parameter,
presets with any H/d, -v/-q anywhere, one-line warnings, every bad parameter at once, the
estimate before a run, the constructors' and files' errors."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

import sphwave
from sphwave.cases.presets import named_case
from sphwave.cli import build_parser, main
from sphwave.cli.run import parameters_help
from sphwave.io import checkpoint as ck
from sphwave.options import parameter_docs, parameter_names

TINY = ["--set", "flat_length=1.0", "--set", "dp=0.03", "--set", "duration=0.1"]


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.startswith(f"sphwave {sphwave.__version__} (core ")


@pytest.mark.parametrize("cls", [sphwave.Case, sphwave.DamBreak, sphwave.SolitaryWave])
def test_help_lists_every_parameter_with_unit_and_default_from_the_docstrings(cls):
    text = parameters_help()
    docs = parameter_docs(cls)
    flat = " ".join(text.split())
    doc = " ".join((cls.__doc__ or "").split()) + " ".join(
        (sphwave.SolverOptions.__doc__ or "").split()
    )
    for name in parameter_names(cls):
        entry = docs.get(name)
        assert entry, f"{cls.__name__}.{name} has no entry in the docstring"
        assert "default" in entry, f"{name}: no default in {entry!r}"
        assert re.search(
            r"\((m|s|degrees|dimensionless|steps|m/s|s of)|default None|one of ", entry
        ), f"{name}: no unit in {entry!r}"
        assert " ".join(entry.split()) in doc  # the docstring's own words
        assert re.search(rf"\b{name}\b", text), f"{name} missing from sphwave run --help"
        assert " ".join(entry.split()) in flat


def test_run_help_shows_the_parameters(capsys):
    with pytest.raises(SystemExit):
        main(["run", "--help"])
    out = capsys.readouterr().out
    assert "Still-water depth d (m, default 0.3, > 0)." in out
    assert "--dry-run" in out and "coef_sound" in out


def test_presets_take_any_ratio():
    assert named_case("paper:0.35") == sphwave.Case.paper(0.35)
    assert named_case("solitary:0.25") == sphwave.SolitaryWave(H_over_d=0.25)
    with pytest.raises(ValueError, match=r"paper:X needs a number"):
        named_case("paper:big")
    with pytest.raises(ValueError, match=r"neither a preset nor a TOML file; did you mean"):
        named_case("papr:0.3")


@pytest.mark.parametrize(
    ("argv", "verbosity"),
    [
        (["run"], 0),
        (["-v", "run"], 1),
        (["run", "-v"], 1),
        (["run", "--dry-run", "-q"], -1),
        (["-q", "sweep", "-o", "x"], -1),
        (["plot", "run.nc", "--verbose"], 1),
        (["cases", "-q"], -1),
    ],
)
def test_verbosity_anywhere_on_the_line(argv, verbosity):
    assert build_parser().parse_args(argv).verbosity == verbosity


def test_output_directory_gets_a_clear_message(fake_core, tmp_path, capsys):
    assert main(["run", *TINY, "-o", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert f"output: {tmp_path} is a directory; give the name of a file" in err
    assert str(tmp_path / "run.nc") in err


def test_several_bad_parameters_are_reported_together(capsys):
    argv = ["run", "--set", "dp=-1", "--set", "duration=0", "--set", "alphaa=1", "--dry-run"]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert "3 bad parameters" in err
    for what in ("dp must be", "duration must be", "unknown key 'alphaa'"):
        assert what in err
    with pytest.raises(ValueError, match=r"2 bad parameters:\n  dp: .*\n  cfl: "):
        sphwave.simulate(dp=0, cfl=5)


def test_warnings_are_one_log_line(core):
    """A BreakingWaveWarning reaches the terminal as one log line, without the source line
    that Python's default warning format adds."""
    proc = subprocess.run(
        [sys.executable, "-m", "sphwave", "run", "paper_breaking:2.0", "--set", "dp=0.03"]
        + ["--dry-run"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("WARNING sphwave.cli: BreakingWaveWarning: H/d = 2")
    assert "warnings.warn" not in proc.stderr


def test_dry_run_prints_only_the_estimate(fake_core, tmp_path, capsys):
    out = tmp_path / "run.nc"
    assert main(["run", *TINY, "-o", str(out), "--dry-run"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 1 and not out.exists()
    assert re.match(
        r"[\d,]+ particles \([\d,]+ fluid, [\d,]+ boundary\), about [\d,]+ steps", lines[0]
    )
    assert "estimated wall time" in lines[0] and "measured:" in lines[0]


def test_estimate_is_close_to_the_run(core):
    """The calibration's steps and wall time against the run's own (a tiny tank, 0.3 s)."""
    case = sphwave.Case(flat_length=1.0, dp=0.03, duration=0.3, gauges=[0.5])
    cost = sphwave.estimate(case)
    ds = sphwave.simulate(case, progress=False)
    assert cost.n_fluid == ds.attrs["n_fluid"] and cost.n_boundary == ds.attrs["n_boundary"]
    assert abs(cost.steps / ds.attrs["steps"] - 1.0) < 0.15, (cost.steps, ds.attrs["steps"])
    assert cost.wall_time > 0 and cost.rate > 0


def test_constructor_refuses_unknown_keys_as_simulate_does():
    with pytest.raises(ValueError, match=r"unknown key 'dpp' in Case\(\.\.\.\); did you mean 'dp'"):
        sphwave.Case(dpp=0.02)
    with pytest.raises(ValueError, match=r"unknown key 'dpp' in overrides; did you mean 'dp'"):
        sphwave.simulate(dpp=0.02)
    with pytest.raises(ValueError, match=r"did you mean 'width'"):
        sphwave.DamBreak(widht=1.0)


def test_simulate_takes_the_case_by_keyword(fake_core):
    ds = sphwave.simulate(case=sphwave.Case(flat_length=1.0, dp=0.03, duration=0.1))
    assert ds.attrs["status"] == "complete"
    with pytest.raises(TypeError, match=r"the class itself: call it, Case\(\.\.\.\)"):
        sphwave.simulate(sphwave.Case)


def test_toml_type_error_names_the_file(tmp_path):
    f = tmp_path / "case.toml"
    f.write_text('depth = "deep"\n')
    with pytest.raises(ValueError, match=rf"^{re.escape(str(f))}: depth must be a number"):
        sphwave.load_case(f)


def test_restart_error_lists_every_parameter_that_may_change(tmp_path):
    import numpy as np

    case = sphwave.Case(flat_length=1.0, dp=0.03, duration=0.1)
    path = tmp_path / "run.ckpt"
    state = {"time": 0.1, "steps": 3, "x": np.zeros(3)}
    ck.write_checkpoint(path, case, state, np.array([0.0]), {}, "v")
    with pytest.raises(sphwave.CheckpointError) as info:
        ck.check_compatible(ck.read_checkpoint(path), case.replace(dp=0.025), "v", str(path))
    for name in ck.UNHASHED:
        assert name in str(info.value)
