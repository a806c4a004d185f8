"""What :func:`sphwave.simulate` needs from a case: particles, engine settings, measurements."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from .io.netcdf import Static, Variable
from .particles import Particles


class Probe(Protocol):
    """Measurements of one kind of case, taken at every output time."""

    variables: list[Variable]
    statics: list[Static]

    def sample(self, engine: Any, t: float) -> dict[str, Any]:
        """Values of every variable at simulated time ``t`` (s)."""
        ...


@dataclass
class Scenario:
    """A case made ready to run: particles, keyword arguments of ``_core.Engine`` (besides the
    particle arrays), the probe, the case's duration and output interval (s), and the
    attributes describing it (parameters and derived quantities)."""

    particles: Particles
    engine_kwargs: dict[str, Any]
    probe: Probe
    duration: float
    output_interval: float
    attrs: dict[str, Any]
    title: str
