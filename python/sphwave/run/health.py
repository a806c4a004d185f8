"""Blow-up detection between output intervals, and Rust panics turned into Python errors
(docs/formulation.md, "Health checks").

The limits are the core's (``max_lost_fraction`` and ``dt_floor_fraction`` of
:data:`sphwave.options.PARAMETERS`), and the density band the engine's own (``rho_min``,
``rho_max``, set with the engine's other settings from the case's); this module states none."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Mapping
from typing import Any

from ..errors import REPORT, InternalError
from ..options import default


def dt_floor(engine_kwargs: Mapping[str, Any]) -> float:
    """Time step (s) below which the core stops the run: ``dt_floor_fraction`` (the core's
    default, 1e-3: the flow would then be a thousand times faster than sound) times the nominal
    step cfl h / c0."""
    k = engine_kwargs
    return default("dt_floor_fraction") * float(k["cfl"]) * float(k["h"]) / float(k["c0"])


def check_health(engine: Any) -> None:
    """Raise SimulationError (from the core) if the state is non-finite, a fluid density is
    outside the engine's band [rho_min, rho_max] rho0 (under ``density_out="stop"``; under the
    default "remove" the core has removed such particles at the end of their step), or more
    than ``max_lost_fraction`` of the fluid is lost (the core's limits: 0.8, 1.3 and 0.05 by
    default)."""
    engine.check_health()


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
                f"internal error in sphwave's core (a Rust panic): {err}; {REPORT}"
            ) from err
        raise
