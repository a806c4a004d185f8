"""Arguments several commands share."""

from __future__ import annotations

import argparse


def add_progress_flags(parser: argparse.ArgumentParser, always: str) -> None:
    """``--progress`` (help ``always``) and ``--no-progress``: ``args.progress`` is True, False,
    or None (the default: a bar only in a terminal or notebook)."""
    bar = parser.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None, help=always)
    bar.add_argument(
        "--no-progress", dest="progress", action="store_false", help="never show the progress bar"
    )
