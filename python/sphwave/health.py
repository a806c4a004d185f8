"""Blow-up detection between output intervals, and Rust panics turned into Python errors."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Mapping
from typing import Any

from .errors import InternalError

RHO_MIN = 0.8
"""Lowest fluid density allowed, as a fraction of rho0 (dimensionless)."""

RHO_MAX = 1.3
"""Highest fluid density allowed, as a fraction of rho0 (dimensionless)."""

MAX_LOST_FRACTION = 0.05
"""Largest fraction of the fluid particles that may leave the domain (dimensionless)."""

DT_FLOOR_FRACTION = 1e-3
"""The run stops when the CFL step falls below this fraction of the nominal step
cfl * h / c0 (dimensionless): the flow would then be a thousand times faster than sound."""


def dt_floor(engine_kwargs: Mapping[str, Any]) -> float:
    """Time step (s) below which the core stops the run: DT_FLOOR_FRACTION cfl h / c0."""
    k = engine_kwargs
    return DT_FLOOR_FRACTION * float(k["cfl"]) * float(k["h"]) / float(k["c0"])


def check_health(engine: Any) -> None:
    """Raise SimulationError (from the core) if the state is non-finite, a fluid density is
    outside [RHO_MIN, RHO_MAX] rho0, or more than MAX_LOST_FRACTION of the fluid is lost."""
    engine.check_health(rho_min=RHO_MIN, rho_max=RHO_MAX, max_lost_fraction=MAX_LOST_FRACTION)


def is_panic(err: BaseException) -> bool:
    """Whether ``err`` is pyo3's PanicException (a Rust panic; it derives from BaseException,
    so ``except Exception`` would not catch it)."""
    return type(err).__name__ == "PanicException"


@contextlib.contextmanager
def no_panics() -> Iterator[None]:
    """Re-raise a Rust panic inside the block as :class:`InternalError`."""
    try:
        yield
    except BaseException as err:
        if is_panic(err):
            raise InternalError(
                f"internal error in sphwave's core (a Rust panic; please report it): {err}"
            ) from err
        raise
