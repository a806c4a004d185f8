"""``sphwave run [CASE] [--set KEY=VALUE ...] [-o run.nc]``: run one case, print its summary."""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from typing import Any

from ..cases.casefile import parse_assignment
from ..cases.dambreak import dambreak_summary
from ..cases.presets import named_case, resolve_case
from ..cases.solitary.case import SolitaryWave
from ..cases.solitary.probe import solitary_summary
from ..cases.tank.case import Case
from ..cases.tank.probe import tank_summary
from ..options import SolverOptions
from ..run.simulate import simulate
from .args import add_progress_flags


def add_parser(sub: Any) -> None:
    """Add the ``run`` command to the ``sphwave`` sub-parsers ``sub``."""
    run = sub.add_parser("run", help="run a case and print a summary")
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
    add_progress_flags(run, "always show the progress bar")


def run(args: argparse.Namespace) -> int:
    """Run ``sphwave run``; exit status 0, 1 on bad input or a failed run, 130 on Ctrl-C."""
    try:
        overrides = dict(parse_assignment(s) for s in args.overrides)
        with warnings.catch_warnings():
            warnings.simplefilter("always")
            case = resolve_case(named_case(args.case), overrides)
    except (ValueError, TypeError, OSError) as err:
        print(f"sphwave: error: {err}", file=sys.stderr)
        return 1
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
