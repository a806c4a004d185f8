"""sphwave's exceptions and warnings, in one place (every layer may raise them).

- :class:`SimulationError` (the core's, a RuntimeError): the run became unphysical
  (docs/formulation.md, "Health checks");
- :class:`InternalError` (RuntimeError): a bug in the compiled core (a Rust panic);
- :class:`CheckpointError` (ValueError): a checkpoint that cannot be used;
- :class:`BreakingWaveWarning` (UserWarning): H/d above McCowan's limit.
"""

from __future__ import annotations

from ._core import SimulationError

__all__ = ["BreakingWaveWarning", "CheckpointError", "InternalError", "SimulationError"]


class InternalError(RuntimeError):
    """A bug inside sphwave's compiled core (a Rust panic); please report it."""


class CheckpointError(ValueError):
    """A checkpoint file that cannot be used: not a checkpoint, truncated, corrupted, or written
    by another version or for another case."""


class BreakingWaveWarning(UserWarning):
    """H/d is above McCowan's limit: no solitary wave of that height exists; it will break."""
