"""Arguments several commands share."""

from __future__ import annotations

import argparse
import contextlib
import logging
import warnings
from collections.abc import Iterator
from typing import Any


def add_progress_flags(parser: argparse.ArgumentParser, always: str) -> None:
    """``--progress`` (help ``always``) and ``--no-progress``: ``args.progress`` is True, False,
    or None (the default: a bar only in a terminal or notebook)."""
    bar = parser.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None, help=always)
    bar.add_argument(
        "--no-progress", dest="progress", action="store_false", help="never show the progress bar"
    )


def verbosity_parent(top: bool = False) -> argparse.ArgumentParser:
    """A parent parser of ``-v``/``--verbose`` (log progress messages) and ``-q``/``--quiet``
    (errors only, no progress bar), accepted before and after the command: ``args.verbosity``
    is the count of -v less that of -q (0 by default). The sub-commands' copy (``top`` False)
    leaves the value of the top level when not given."""
    parent = argparse.ArgumentParser(add_help=False)
    default = 0 if top else argparse.SUPPRESS
    parent.add_argument(
        "-v",
        "--verbose",
        dest="verbosity",
        action="count",
        default=default,
        help="log progress messages",
    )
    parent.add_argument(
        "-q",
        "--quiet",
        dest="verbosity",
        action=_Decrement,
        default=default,
        help="log errors only; no progress bar unless --progress",
    )
    return parent


class _Decrement(argparse.Action):
    """``-q``: one less verbosity."""

    def __init__(self, option_strings: list[str], dest: str, **kwargs: object) -> None:
        kwargs.pop("nargs", None)
        super().__init__(option_strings, dest, nargs=0, **kwargs)  # type: ignore[arg-type]

    def __call__(self, parser: object, namespace: argparse.Namespace, *_: object) -> None:
        setattr(namespace, self.dest, getattr(namespace, self.dest, 0) - 1)


@contextlib.contextmanager
def logged_warnings() -> Iterator[None]:
    """Warnings raised in the block (e.g. building a case, which a preset and its overrides may
    do twice) logged once each when it ends, as one line "Category: message" of the logger
    ``sphwave.cli``."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            yield
        finally:
            texts = dict.fromkeys(f"{w.category.__name__}: {w.message}" for w in caught)
    for text in texts:
        logging.getLogger("sphwave.cli").warning("%s", text)


def add_command(
    sub: Any, common: argparse.ArgumentParser, name: str, help: str, description: str, epilog: str
) -> argparse.ArgumentParser:
    """The sub-parser of command ``name``, with the shared ``-v``/``-q`` (``common``), its
    one-line ``help``, its ``description`` and an ``epilog`` printed as written."""
    return sub.add_parser(  # type: ignore[no-any-return]
        name,
        parents=[common],
        help=help,
        description=description,
        epilog=epilog,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
