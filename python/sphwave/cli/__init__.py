"""The ``sphwave`` command line: ``run``, ``cases``, ``table1``, ``sweep`` and ``plot``.

Each of ``run``, ``sweep`` and ``plot`` is one module here, with ``add_parser(sub)`` and
``run(args) -> exit status``; ``cases`` and ``table1`` only print.
"""

from __future__ import annotations

import argparse
import logging
import warnings
from collections.abc import Sequence
from typing import Any

from .._version import __version__
from ..analysis.table1 import format_table1, table1
from ..cases.presets import FAMILIES, PRESETS
from ..run.simulate import CORE
from . import plot, run, sweep
from .args import verbosity_parent

COMMANDS = {"run": run, "sweep": sweep, "plot": plot}
"""The commands that are modules of this package: name -> module."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``sphwave`` command."""
    common = verbosity_parent()
    parser = argparse.ArgumentParser(
        prog="sphwave", description="2D SPH numerical wave tank", parents=[verbosity_parent(True)]
    )
    parser.add_argument(
        "--version",
        action="version",
        version=f"sphwave {__version__} (core {CORE.__version__}, build {CORE.__build__})",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    run.add_parser(sub, common)
    sub.add_parser("cases", help="list the preset cases", parents=[common])
    sub.add_parser("table1", help="print the paper's Table 1, computed", parents=[common])
    sweep.add_parser(sub, common)
    plot.add_parser(sub, common)
    return parser


def _one_line_warning(
    message: Any, category: type[Warning], filename: str, lineno: int, line: Any = None
) -> str:
    """A warning as the command line logs it: its category and message, no source line."""
    return f"{category.__name__}: {message}"


def _setup_logging(verbosity: int) -> None:
    """Logging at INFO (-v), WARNING (default) or ERROR (-q)."""
    level = {1: logging.INFO, 0: logging.WARNING, -1: logging.ERROR}[max(-1, min(1, verbosity))]
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 success, 1 bad input or failed run, 130 Ctrl-C)."""
    args = build_parser().parse_args(argv)
    _setup_logging(args.verbosity)
    formatwarning = warnings.formatwarning
    warnings.formatwarning = _one_line_warning  # type: ignore[assignment]
    logging.captureWarnings(True)
    try:
        return _command(args)
    finally:
        logging.captureWarnings(False)
        warnings.formatwarning = formatwarning


def _command(args: argparse.Namespace) -> int:
    """Run the parsed command; its exit status."""
    if args.verbosity < 0 and getattr(args, "progress", False) is None:
        args.progress = False
    if args.command == "cases":
        for name, (text, _) in PRESETS.items():
            print(f"{name:<22} {text}")
        for name, (text, _) in FAMILIES.items():
            print(f"{name + ':X':<22} {text}")
        return 0
    if args.command == "table1":
        print(format_table1(table1()))
        return 0
    return int(COMMANDS[args.command].run(args))
