"""The tank case's checks of its own parameters that need the rest of the case: the paddle law
against the wave's height, the machine's memory, the gauges and the probes (each raises
ValueError naming the parameter and its allowed range)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from ...options import check_range
from ...physics import paddle
from ...physics.solitary_exact import MAX_H_OVER_D, MIN_H_OVER_D
from ..limits import check_size
from ..probes import check_probes
from .geometry import bed_z, estimate_counts


def paddle_law(case: Any, law: str, scheme_default: str | None) -> str:
    """``law`` if the case's paddle can make its wave with it: one of ``paddle.LAWS``, the exact
    law only for H/d in its range. ``scheme_default`` is the scheme whose default the law is
    (None: the caller gave it), for a message that says how to go past the exact range."""
    if law not in paddle.LAWS:
        raise ValueError(f"paddle must be one of {paddle.LAWS}, got {law!r}")
    if case.wave is None and law == "exact":
        ratio = case.height / case.depth
        if scheme_default is not None and not MIN_H_OVER_D <= ratio <= MAX_H_OVER_D:
            raise ValueError(
                f"H_over_d = wave_height / depth = {ratio:.6g} is outside [{MIN_H_OVER_D}, "
                f"{MAX_H_OVER_D}], the range of the exact solitary wave that the paddle "
                f"makes by default (paddle 'exact', scheme {scheme_default!r}); give "
                "paddle='goring' or paddle='rayleigh' for a first-order wave of this height"
            )
        paddle.check(law, case.height, case.depth)
    return law


def size(case: Any) -> None:
    """Refuse a tank the machine cannot hold (before building anything, e.g. the default
    gauges every 1 m along the flat)."""
    sizes = (
        f"depth={case.depth!r} m, H_over_d={case.H_over_d!r}, wave_height="
        f"{case.wave_height!r} m, flat_length={case.flat_length!r} m, slope={case.slope!r} "
        f"degrees, dp={case.dp!r} m"
    )
    check_size(lambda: estimate_counts(case), sizes)


def gauges(case: Any) -> tuple[float, ...]:
    """The gauges' x (m), each in the wet tank, 0 < x < shoreline; the default ones if None."""
    shore = case.shoreline_x
    if case.gauges is None:
        return default_gauges(case.flat_length)
    if isinstance(case.gauges, (str, bytes)) or not isinstance(case.gauges, Sequence):
        raise ValueError(f"gauges must be a sequence of x positions in m, got {case.gauges!r}")
    out = []
    for i, x in enumerate(case.gauges):
        try:
            v = check_range(f"gauges[{i}]", x, 0.0, shore, hi_open=True)
        except ValueError as err:
            raise ValueError(
                f"{err} (the wet tank: 0 < x < shoreline = flat_length + depth / tan(slope) "
                f"= {case.flat_length!r} + {case.depth!r} / tan({case.slope!r} degrees) m)"
            ) from None
        out.append(v)
    if not out:
        raise ValueError("gauges must hold at least one x position (m)")
    return tuple(out)


def probes(case: Any) -> tuple[tuple[float, float], ...] | None:
    """The probes' (x, z) (m), each inside the tank, above the bed and at most crest_z."""
    top, x_end = case.crest_z, case.flat_length + case.crest_z / case.tan_beta

    def inside(x: float, z: float) -> bool:
        return 0.0 < x < x_end and float(bed_z(case, x)) < z <= top

    region = (
        f"the tank: 0 < x < {x_end:g} m (the beach's crest) and bed < z <= crest_z = "
        f"{top:g} m (the bed is z = 0 up to flat_length = {case.flat_length:g} m, then the "
        f"beach at {float(case.slope):.4g} degrees)"
    )
    return check_probes(case.probes, inside, region)


def default_gauges(flat_length: float) -> tuple[float, ...]:
    """Every 1 m along the flat (x = 1, 2, ... <= flat_length), or mid-flat if shorter."""
    n = math.floor(flat_length + 1e-9)
    xs = [float(i) for i in range(1, n + 1)]
    return tuple(xs) if xs else (0.5 * flat_length,)
