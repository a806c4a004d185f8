"""The ``probes`` of every case: velocity (u, w) and pressure time series at fixed points
(x, z), by kernel interpolation over the fluid (:mod:`sphwave.measure.probes`); NaN where dry.

Each case checks its points with :func:`check_probes` against its own region (inside the tank's
walls, above the bed) and :func:`~sphwave.cases.scenario.make_scenario` adds the variables to
the case's own measurements only when points are given, so a run without probes writes the
same file as before.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from ..io.netcdf import Static, Variable
from ..measure.probes import DRY_FRACTION, probe_samples

Points = tuple[tuple[float, float], ...]

DRY_COMMENT = (
    "kernel interpolation over the fluid particles, Shepard-normalised (docs/formulation.md, "
    f'"Measurements"); NaN where the fluid fraction is below {DRY_FRACTION:g} (dry: above the '
    "free surface, in spray or inside a moving body)"
)


def check_probes(value: Any, inside: Callable[[float, float], bool], region: str) -> Points | None:
    """``probes`` as a tuple of (x, z) pairs (m), each finite and ``inside`` the case's region
    (described by ``region`` for the message); None (no probes) stays None. ValueError naming
    the first bad point and what is allowed otherwise."""
    if value is None:
        return None
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Sequence):
        raise ValueError(
            f"probes must be a sequence of (x, z) points in m, such as [(4.0, 0.15)], got {value!r}"
        )
    out = []
    for i, point in enumerate(value):
        if (
            isinstance(point, (str, bytes))
            or not isinstance(point, Sequence)
            or len(point) != 2
            or not all(_is_number(c) for c in point)
        ):
            raise ValueError(f"probes[{i}] must be a pair of numbers (x, z) in m, got {point!r}")
        try:
            x, z = (float(c) for c in point)
        except OverflowError:
            x = z = math.inf
        if not (math.isfinite(x) and math.isfinite(z)):
            raise ValueError(f"probes[{i}] must be finite (x, z) in m, got {point!r}")
        if not inside(x, z):
            raise ValueError(f"probes[{i}] = ({x:g}, {z:g}) m is outside {region}")
        out.append((x, z))
    if not out:
        raise ValueError("probes must hold at least one (x, z) point (m), or be None (none)")
    return tuple(out)


def _is_number(c: Any) -> bool:
    return isinstance(c, (int, float, np.integer, np.floating)) and not isinstance(c, bool)


class ProbePoints:
    """The measurements of ``probes``: u, w (m/s) and p (Pa) at each point, at every sample."""

    def __init__(self, points: Points) -> None:
        self.points = np.asarray(points, dtype=float).reshape(-1, 2)
        n = self.points.shape[0]
        self.statics = [
            Static(
                "probe_name",
                ("probe",),
                np.array([f"probe_{i}" for i in range(n)], object),
                {"long_name": "probe name"},
            ),
            Static(
                "probe_x",
                ("probe",),
                self.points[:, 0].copy(),
                {"long_name": "x position of the probe", "units": "m"},
            ),
            Static(
                "probe_z",
                ("probe",),
                self.points[:, 1].copy(),
                {"long_name": "z position of the probe above the flat bed", "units": "m"},
            ),
        ]
        self.variables = [
            Variable(
                "probe_u",
                ("time", "probe"),
                {
                    "standard_name": "sea_water_x_velocity",
                    "long_name": "horizontal velocity at the probe",
                    "units": "m s-1",
                    "comment": DRY_COMMENT,
                },
            ),
            Variable(
                "probe_w",
                ("time", "probe"),
                {
                    "standard_name": "upward_sea_water_velocity",
                    "long_name": "vertical velocity at the probe",
                    "units": "m s-1",
                    "comment": DRY_COMMENT,
                },
            ),
            Variable(
                "probe_p",
                ("time", "probe"),
                {
                    "standard_name": "sea_water_pressure_due_to_sea_water",
                    "long_name": "pressure at the probe (Tait equation of state, 0 at the free "
                    "surface at rest)",
                    "units": "Pa",
                    "comment": DRY_COMMENT,
                },
            ),
        ]

    def sample(self, engine: Any) -> dict[str, Any]:
        u, w, p = probe_samples(engine, self.points)
        return {"probe_u": u, "probe_w": w, "probe_p": p}


class WithProbes:
    """A case's own measurements and those of its probes, as one probe."""

    def __init__(self, inner: Any, points: ProbePoints) -> None:
        self.inner = inner
        self.points = points
        self.variables = [*inner.variables, *points.variables]
        self.statics = [*inner.statics, *points.statics]

    def sample(self, engine: Any, t: float) -> dict[str, Any]:
        return {**self.inner.sample(engine, t), **self.points.sample(engine)}

    def run_attrs(self) -> dict[str, Any]:
        return getattr(self.inner, "run_attrs", dict)()
