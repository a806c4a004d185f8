"""A settling phase before t = 0 (docs/formulation.md, "Initial state"): still water started on
the lattice at hydrostatic density is not at rest under the scheme (the square lattice
rearranges; measured in a closed box at d/dp = 10: max |u| 0.029 sqrt(g d) within 3 s), so the
particles are first let rearrange, then damped, and the run starts from where they came to
rest."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..cases.particles import FLUID

FREE_FRACTION = 0.8
"""Share of the settling time run under the scheme itself, boundaries held still (-): the
lattice's rearrangement takes about 3-4 s at d/dp = 10 in a 0.3 m deep box."""

DAMPING_ALPHA = 1.0
"""Artificial viscosity alpha (-) of the rest of the settling time, artificial viscosity in
place of the scheme's: it takes the rearrangement's motion out in about 1 s."""


def settled_state(
    core: Any, arrays: dict[str, Any], kwargs: dict[str, Any], duration: float
) -> tuple[dict[str, Any], float]:
    """The state of the particles ``arrays`` (``Particles.engine_arrays()``) after ``duration``
    seconds of settling under the engine settings ``kwargs``, with every moving boundary held
    still: FREE_FRACTION of it under the scheme, the rest with artificial viscosity alpha =
    DAMPING_ALPHA; then every velocity is set to zero and the clock to t = 0 (the leapfrog's
    kept rates are dropped, so its first step evaluates them, as at a start). Returns the
    state, for ``Engine.set_state`` of the run's engine, and the residual: the largest fluid
    speed at the end of the damped part (m/s)."""
    still = dict(kwargs, motions=[{"law": "still"} for _ in kwargs.get("motions") or []])
    if "awas" in kwargs:  # a still paddle does not absorb; the run's engine starts its own
        still["awas"] = "off"
    free = core.Engine(**arrays, **still)
    free.advance(FREE_FRACTION * duration)
    damped = core.Engine(**arrays, **dict(still, alpha=DAMPING_ALPHA, viscosity="artificial"))
    damped.set_state(free.state())
    damped.advance(duration)
    state = damped.state()
    fluid = np.asarray(state["kind"]) == FLUID
    residual = float(np.hypot(state["vx"], state["vz"])[fluid].max())
    start = core.Engine(**arrays, **kwargs).state()
    keys = ("time", "steps", "dt_last", "dt_min", "dt_max", "ax", "az", "drho", "dt_next", "awas")
    for key in keys:
        if key in start:
            state[key] = start[key]
    state["vx"] = np.zeros_like(state["vx"])
    state["vz"] = np.zeros_like(state["vz"])
    return state, residual
