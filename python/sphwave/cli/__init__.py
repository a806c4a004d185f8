"""The ``sphwave`` command line: ``run``, ``cases``, ``table1``, ``sweep`` and ``plot``.

Each of ``run``, ``sweep`` and ``plot`` is one module here, with ``add_parser(sub)`` and
``run(args) -> exit status``; ``cases`` and ``table1`` only print.
"""

from __future__ import annotations

import argparse
import logging
from collections.abc import Sequence

from ..analysis.table1 import format_table1, table1
from ..cases.presets import PRESETS
from . import plot, run, sweep

COMMANDS = {"run": run, "sweep": sweep, "plot": plot}
"""The commands that are modules of this package: name -> module."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``sphwave`` command."""
    parser = argparse.ArgumentParser(prog="sphwave", description="2D SPH numerical wave tank")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress messages")
    sub = parser.add_subparsers(dest="command", required=True)
    run.add_parser(sub)
    sub.add_parser("cases", help="list the preset cases")
    sub.add_parser("table1", help="print the paper's Table 1, computed")
    sweep.add_parser(sub)
    plot.add_parser(sub)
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
        print(format_table1(table1()))
        return 0
    return int(COMMANDS[args.command].run(args))
