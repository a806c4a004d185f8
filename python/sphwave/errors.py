"""sphwave's exceptions and warnings, in one place (every layer may raise them).

- :class:`SimulationError` (the core's, a RuntimeError): the run became unphysical
  (docs/formulation.md, "Health checks");
- :class:`InternalError` (RuntimeError): a bug in the compiled core (a Rust panic);
- :class:`CheckpointError` (ValueError): a checkpoint that cannot be used;
- :class:`MissingExtraError` (ImportError): a feature whose optional dependencies (an extra of
  the package, e.g. ``sphwave[plot]``) are not installed;
- :class:`BreakingWaveWarning` (UserWarning): H/d above McCowan's limit.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from ._core import SimulationError

__all__ = [
    "BreakingWaveWarning",
    "CheckpointError",
    "InternalError",
    "MissingExtraError",
    "SimulationError",
]


REPORT = (
    "please report it to the sphwave developers (an issue in the repository you got sphwave "
    "from; sphwave has no public home yet) with this message, sphwave.__version__ and the case "
    "(the output file keeps it as TOML in its 'case' attribute)"
)
"""Where and how to report a bug, said by :class:`InternalError`'s messages."""


class InternalError(RuntimeError):
    """A bug inside sphwave's compiled core (a Rust panic); the message says how to report it
    (:data:`REPORT`)."""


class CheckpointError(ValueError):
    """A checkpoint file that cannot be used: not a checkpoint, truncated, corrupted, or written
    by another version or for another case."""


class BreakingWaveWarning(UserWarning):
    """H/d is above McCowan's limit: no solitary wave of that height exists; it will break."""


class MissingExtraError(ImportError):
    """A feature needs an optional dependency that is not installed; the message names the
    package extra that brings it, e.g. ``pip install 'sphwave[plot]'``."""


def require(module: str, feature: str, extra: str) -> ModuleType:
    """Import ``module`` for ``feature`` (e.g. "sphwave.plot"), or raise
    :class:`MissingExtraError` naming the package extra ``extra`` that installs it."""
    try:
        return importlib.import_module(module)
    except ImportError as err:
        package = module.split(".")[0]
        raise MissingExtraError(
            f"{feature} needs {package}, which is not installed: pip install 'sphwave[{extra}]' "
            f"(or, from a source checkout, pip install '.[{extra}]')",
            name=package,
        ) from err
