"""The cost of a run before it starts: particles, steps and wall time, from a measured rate.

The rate is measured, not assumed: a calibration engine of the run's very particles and
settings takes steps for :data:`CALIBRATION_SECONDS` of wall time (at least
:data:`MIN_STEPS` steps, at most :data:`MAX_STEPS`) and is then dropped, so the run itself is
untouched. The steps of the run are its duration over the mean time step of those steps (the
CFL step at rest; a wave's velocities shorten it a little, so the estimate is a lower bound of
the steps: 34,294 for the default tank, which takes 35,459, 3 % more), and the wall time is
those steps at the measured wall time per step (the output samples' measurements are not
counted, and the machine's load at the calibration is taken as it will stay).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from ..cases.scenario import Scenario

CALIBRATION_SECONDS = 0.3
"""Wall time (s) the calibration steps for, after its first steps (which warm the threads)."""

MIN_STEPS = 5
"""Fewest calibration steps (after the warm-up)."""

MAX_STEPS = 2000
"""Most calibration steps."""

WARMUP_STEPS = 2
"""Steps taken before the clock starts (thread pool and caches)."""


@dataclass(frozen=True)
class Estimate:
    """What a run will cost: ``n_fluid`` and ``n_boundary`` particles, about ``steps`` steps
    over ``duration`` (s), ``wall_time`` (s) at ``rate`` particle-steps per second, measured over
    ``calibration_steps`` steps."""

    n_fluid: int
    n_boundary: int
    duration: float
    steps: int
    wall_time: float
    rate: float
    calibration_steps: int

    def text(self) -> str:
        """The estimate as one line."""
        n = self.n_fluid + self.n_boundary
        return (
            f"{n:,} particles ({self.n_fluid:,} fluid, {self.n_boundary:,} boundary), about "
            f"{self.steps:,} steps for {self.duration:g} s, estimated wall time "
            f"{format_seconds(self.wall_time)} (measured: {self.rate:.3g} particle-steps/s "
            f"over {self.calibration_steps} calibration steps)"
        )


def format_seconds(seconds: float) -> str:
    """``"42 s"``, ``"3.5 min"`` or ``"2.1 h"``."""
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.1f} h"


def estimate_run(scenario: Scenario, core: Any, engine_kwargs: dict[str, Any]) -> Estimate:
    """The :class:`Estimate` of ``scenario`` run by ``core``'s Engine with ``engine_kwargs``
    (all its keyword arguments), measured on a calibration engine."""
    p = scenario.particles
    engine = core.Engine(**p.engine_arrays(), **engine_kwargs)
    engine.step(WARMUP_STEPS)
    t0, sim0 = engine.time, time.perf_counter()
    n = 0
    while n < MAX_STEPS and (n < MIN_STEPS or time.perf_counter() - sim0 < CALIBRATION_SECONDS):
        engine.step(MIN_STEPS)
        n += MIN_STEPS
    wall_per_step = (time.perf_counter() - sim0) / n
    dt = (engine.time - t0) / n
    steps = int(round(scenario.duration / dt)) if dt > 0 else 0
    n_all = p.n_fluid + p.n_boundary
    return Estimate(
        n_fluid=p.n_fluid,
        n_boundary=p.n_boundary,
        duration=scenario.duration,
        steps=steps,
        wall_time=steps * wall_per_step,
        rate=n_all / wall_per_step,
        calibration_steps=n,
    )
