"""The ``sphwave`` command line: ``run``, ``cases``, ``table1``, ``sweep`` and ``plot``."""

from __future__ import annotations

import argparse
import logging
import sys
import time
import warnings
from collections.abc import Sequence
from typing import Any

from .cases.presets import PRESETS, named_case
from .cases.tank.case import Case
from .options import SolverOptions


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``sphwave`` command."""
    parser = argparse.ArgumentParser(prog="sphwave", description="2D SPH numerical wave tank")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress messages")
    sub = parser.add_subparsers(dest="command", required=True)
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
    bar = run.add_mutually_exclusive_group()
    bar.add_argument(
        "--progress",
        dest="progress",
        action="store_true",
        default=None,
        help="always show the progress bar",
    )
    bar.add_argument(
        "--no-progress", dest="progress", action="store_false", help="never show the progress bar"
    )
    sub.add_parser("cases", help="list the preset cases")
    sub.add_parser("table1", help="print the paper's Table 1, computed")
    from .sweepcli import add_parser as add_sweep_parser

    add_sweep_parser(sub)
    from .plotcli import add_parser as add_plot_parser

    add_plot_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 success, 1 bad input or failed run, 130 Ctrl-C)."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    if args.command == "cases":
        for name, (text, _) in PRESETS.items():
            print(f"{name:<22} {text}")
        return 0
    if args.command == "table1":
        from .table1 import format_table1, table1

        print(format_table1(table1()))
        return 0
    if args.command == "sweep":
        from .sweepcli import run as run_sweep

        return run_sweep(args)
    if args.command == "plot":
        from .plotcli import run as run_plot

        return run_plot(args)
    return _run(args)


def _run(args: argparse.Namespace) -> int:
    from .cases.casefile import parse_assignment
    from .cases.presets import resolve_case
    from .run.simulate import simulate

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
    from .cases.dambreak import dambreak_summary
    from .cases.tank.probe import tank_summary

    print(ds.attrs.get("title", "sphwave run"))
    print(
        f"particles: {ds.attrs['n_fluid']} fluid, {ds.attrs['n_boundary']} boundary, "
        f"{ds.attrs['n_lost']} lost; {ds.attrs['steps']} steps, "
        f"dt {ds.attrs['dt_min']:.3g}..{ds.attrs['dt_max']:.3g} s"
    )
    for line in tank_summary(ds) if isinstance(case, Case) else dambreak_summary(ds):
        print(line)
    print(f"wall time: {wall:.1f} s")
    if output:
        print(f"wrote {output}")
