"""``sphwave run [CASE] [--set KEY=VALUE ...] [-o run.nc]``: run one case, print its summary."""

from __future__ import annotations

import argparse
import sys
import textwrap
import time
from typing import Any

from ..cases.casefile import parse_assignment
from ..cases.dambreak import DamBreak, dambreak_summary
from ..cases.presets import named_case, resolve_case
from ..cases.solitary.case import SolitaryWave
from ..cases.solitary.probe import solitary_summary
from ..cases.tank.case import Case
from ..cases.tank.probe import tank_summary
from ..options import SolverOptions, parameter_docs, parameter_names
from ..run.restart import run_files
from ..run.simulate import estimate, simulate
from .args import add_command, add_progress_flags, logged_warnings


def parameters_help() -> str:
    """Every parameter of every case, with its unit, default and range: the first sentence of
    its entry in the case's docstring (:func:`sphwave.options.parameter_docs`), the source of
    the API's documentation too."""
    lines = []
    solver = parameter_names(SolverOptions)
    for title, cls in CASE_HELP:
        docs = parameter_docs(cls)
        mine = parameter_docs(cls, inherited=False)  # with a solver default of its own
        own = [n for n in parameter_names(cls) if n not in solver or n in mine]
        lines.append(title)
        lines += [_entry(name, docs.get(name, "")) for name in own]
        lines.append("")
    docs = parameter_docs(SolverOptions)
    lines.append("solver parameters of every case (SolverOptions):")
    lines += [_entry(name, docs.get(name, "")) for name in solver]
    return "\n".join(lines)


def _entry(name: str, text: str) -> str:
    body = textwrap.wrap(text, width=HELP_WIDTH - 26) or [""]
    out = [f"  {name:<22}{body[0]}"] if len(name) < 22 else [f"  {name}", f"{'':24}{body[0]}"]
    return "\n".join(out + [f"{'':24}{line}" for line in body[1:]])


HELP_WIDTH = 100
"""Width of the parameter list of ``sphwave run --help``."""

CASE_HELP = (
    (
        "parameters of the wave tank (sphwave.Case; the default case, presets paper:H/d, "
        "paper_breaking:H/d):",
        Case,
    ),
    (
        'parameters of the dam break (sphwave.DamBreak; type = "dambreak", preset dambreak):',
        DamBreak,
    ),
    (
        "parameters of the solitary wave in a flat tank (sphwave.SolitaryWave; type = "
        '"solitary", presets solitary:H/d):',
        SolitaryWave,
    ),
)
"""The cases whose parameters ``sphwave run --help`` lists, each under its title."""


def add_parser(sub: Any, common: argparse.ArgumentParser) -> None:
    """Add the ``run`` command to the ``sphwave`` sub-parsers ``sub``."""
    what = (
        "Run one case, writing its NetCDF file as it goes, and print a summary. Before the run "
        "it prints the particles, the steps and the estimated wall time, measured by a short "
        "calibration of the engine on this machine."
    )
    run = add_command(sub, common, "run", "run a case and print a summary", what, parameters_help())
    run.add_argument(
        "case",
        nargs="?",
        default=None,
        help="a TOML case file or a preset name (see 'sphwave cases'); "
        "default: the paper's tank at H/d = 0.3",
    )
    run.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="change one parameter (repeatable); values are "
        "TOML, e.g. --set dp=0.015 --set gauges=[1,2]",
    )
    run.add_argument("-o", "--output", default=None, help="NetCDF file to write as the run goes")
    run.add_argument(
        "--restart",
        default=None,
        metavar="CKPT",
        help="continue from a checkpoint (run.ckpt, written when the case sets "
        "checkpoint_interval); give the case that wrote it",
    )
    run.add_argument(
        "--overwrite", action="store_true", help="replace existing output and checkpoint files"
    )
    run.add_argument(
        "--dry-run",
        action="store_true",
        help="print the particles, steps and estimated wall time of the run, and stop",
    )
    add_progress_flags(run, "always show the progress bar")


def run(args: argparse.Namespace) -> int:
    """Run ``sphwave run``; exit status 0, 1 on bad input or a failed run, 130 on Ctrl-C."""
    try:
        overrides = dict(parse_assignment(s) for s in args.overrides)
        with logged_warnings():
            case = resolve_case(named_case(args.case), overrides)
        if not args.dry_run:
            run_files(case, args.output, args.restart, args.overwrite)  # refuse before calibrating
        cost = estimate(case)
    except (ValueError, TypeError, OSError) as err:
        print(f"sphwave: error: {err}", file=sys.stderr)
        return 1
    except RuntimeError as err:  # sphwave._core.SimulationError, sphwave.InternalError
        print(f"sphwave: simulation failed: {err}", file=sys.stderr)
        return 1
    print(cost.text(), flush=True)
    if args.dry_run:
        return 0
    start = time.perf_counter()
    try:
        ds = simulate(
            case,
            output=args.output,
            progress=args.progress,
            restart=args.restart,
            overwrite=args.overwrite,
        )
    except KeyboardInterrupt:
        print(
            "sphwave: interrupted"
            + (f"; {args.output} holds the run so far" if args.output else ""),
            file=sys.stderr,
        )
        return 130
    except (ValueError, TypeError, OSError) as err:  # refused files, checkpoints, parameters
        print(f"sphwave: error: {err}", file=sys.stderr)
        return 1
    except RuntimeError as err:  # sphwave._core.SimulationError
        print(f"sphwave: simulation failed: {err}", file=sys.stderr)
        return 1
    _print_summary(ds, case, time.perf_counter() - start, args.output)
    return 0


def _print_summary(ds: Any, case: SolverOptions, wall: float, output: str | None) -> None:
    print(ds.attrs.get("title", "sphwave run"))
    print(
        f"particles: {ds.attrs['n_fluid']} fluid, {ds.attrs['n_boundary']} boundary, "
        f"{ds.attrs['n_lost']} lost; {ds.attrs['steps']} steps, "
        f"dt {ds.attrs['dt_min']:.3g}..{ds.attrs['dt_max']:.3g} s"
    )
    if isinstance(case, Case):
        lines = tank_summary(ds)
    elif isinstance(case, SolitaryWave):
        lines = solitary_summary(ds)
    else:
        lines = dambreak_summary(ds)
    for line in lines:
        print(line)
    print(f"wall time: {wall:.1f} s")
    if output:
        print(f"wrote {output}")
