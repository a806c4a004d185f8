"""What :func:`sphwave.simulate` needs from a case: particles, engine settings, measurements; and
the pieces every case's scenario shares."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from ..io.netcdf import Static, Variable
from ..options import case_attributes
from ..physics.constants import GAMMA, GRAVITY, RHO0
from .particles import FLUID, Particles
from .probes import ProbePoints, WithProbes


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


def engine_kwargs(
    case: Any, c0: float, domain: tuple[float, float, float, float]
) -> dict[str, Any]:
    """Keyword arguments of ``_core.Engine`` from a case's solver options, its sound speed c0
    (m/s) and its domain (m); the physical constants are :mod:`sphwave.physics.constants`."""
    return dict(
        dp=case.dp,
        h=case.h,
        c0=c0,
        rho0=RHO0,
        gamma=GAMMA,
        gravity=GRAVITY,
        alpha=case.alpha,
        alpha_boundary_factor=case.alpha_boundary_factor,
        delta=case.delta,
        viscosity=case.viscosity,
        nu=case.nu,
        laminar_alpha=case.laminar_alpha,
        shifting=case.shifting,
        shifting_surface_threshold=case.shifting_surface_threshold,
        cfl=case.cfl,
        shepard_every=case.shepard_every,
        kernel=case.kernel,
        boundary=case.boundary,
        integrator=case.integrator,
        domain=domain,
        threads=case.threads,
        rho_min=case.rho_min,
        rho_max=case.rho_max,
        density_out=case.density_out,
    )


def make_scenario(
    case: Any,
    particles: Particles,
    c0: float,
    motions: list[dict[str, Any]],
    probe: Probe,
    title: str,
    **derived: Any,
) -> Scenario:
    """The scenario of a case from its particles, sound speed c0 (m/s), paddle motions (specs
    of the core) and probe. Its attributes record every parameter of the case, then c0, h (m),
    the physical constants and the case's ``derived`` quantities, in that order. The case's
    ``probes`` (points, :mod:`sphwave.cases.probes`), if any, add their variables to the probe's."""
    kwargs = engine_kwargs(case, c0, particles.domain)
    points = getattr(case, "probes", None)
    if points is not None:
        probe = WithProbes(probe, ProbePoints(points))
    kwargs["motions"] = motions
    attrs = case_attributes(case)
    attrs.update(c0=c0, h=case.h, rho0=RHO0, gamma=GAMMA, gravity=GRAVITY, **derived)
    return Scenario(
        particles=particles,
        engine_kwargs=kwargs,
        probe=probe,
        duration=case.duration,
        output_interval=case.output_interval,
        attrs=attrs,
        title=title,
    )


def gauge_statics(xs: np.ndarray, x_long_name: str) -> list[Static]:
    """The gauges' names, counted from 1 as the case lists them ("gauge_1", ...), and their x
    positions (m), ``x_long_name`` describing the origin of x."""
    names = np.array([f"gauge_{i + 1}" for i in range(xs.size)], object)
    return [
        Static(
            "gauge_name",
            ("gauge",),
            names,
            {"long_name": "gauge name", "cf_role": "timeseries_id"},
        ),
        Static("gauge_x", ("gauge",), xs, {"long_name": x_long_name, "units": "m"}),
    ]


def eta_variable(comment: str) -> Variable:
    """The free-surface elevation at the gauges (m), ``comment`` saying how it is measured."""
    attrs = {
        "standard_name": "sea_surface_height_above_mean_sea_level",
        "long_name": "free-surface elevation above still water",
        "units": "m",
        "comment": comment,
    }
    return Variable("eta", ("time", "gauge"), attrs)


def fluid_volume_variable() -> Variable:
    """The fluid's volume, sum of m / rho over the fluid particles in the domain (m2 per metre of
    tank width): mass is exact, so this drifts only with the mean density error."""
    attrs = {
        "long_name": "volume of the fluid in the domain per metre of tank width, "
        "sum of m / rho over fluid particles",
        "units": "m2",
        "comment": "mass is conserved exactly by particles of fixed mass (rho0 dp^2 on the "
        "lattice; less lost ones); this volume drifts with the mean density error",
    }
    return Variable("fluid_volume", ("time",), attrs)


def fluid_volume(engine: Any, fluid: np.ndarray) -> float:
    """sum m / rho (m2) over the particles ``fluid`` marks, m the engine's masses (kg m-1)."""
    masses, densities = np.asarray(engine.masses())[fluid], np.asarray(engine.densities())[fluid]
    return float(np.sum(masses / densities))


def n_lost_variable() -> Variable:
    """The count of lost particles, a variable of every probe."""
    attrs = {
        "long_name": "number of particles lost: left the domain or removed for their density",
        "units": "1",
        "comment": "a fluid particle whose density leaves [rho_min, rho_max] rho0 is removed "
        'when density_out = "remove" (the default; docs/formulation.md, "Health checks")',
    }
    return Variable("n_lost", ("time",), attrs, dtype="i4")


class FluidInDomain:
    """The mask of the fluid particles still in the domain, at each sample of an engine (the
    kinds are read once: they do not change)."""

    def __init__(self) -> None:
        self._fluid: np.ndarray | None = None

    def __call__(self, engine: Any) -> np.ndarray:
        if self._fluid is None:
            self._fluid = np.asarray(engine.kinds()) == FLUID
        return self._fluid & ~np.asarray(engine.lost(), dtype=bool)
