"""The wave tank made runnable: engine settings and the probe of gauges, run-up and paddle."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...io.netcdf import Variable
from ...measure.breaking import PADDLE_CLEARANCE, BreakDetector, overhang_x
from ...measure.gauges import free_surface_elevation
from ...measure.runup import runup
from ..scenario import (
    FluidInDomain,
    Scenario,
    eta_variable,
    fluid_volume,
    fluid_volume_variable,
    gauge_statics,
    make_scenario,
    n_lost_variable,
)
from ..waves import train_attributes
from .case import Case
from .geometry import PADDLE_GROUP, bed_z, tank_particles

PARAMETER_UNITS = (
    "depth: m; wave_height: m; H_over_d: 1; flat_length: m; slope: degree; dp: m; duration: s; "
    "gauges: m; output_interval: s; paddle: name; scheme: name; alpha: 1; "
    "alpha_boundary_factor: 1; delta: 1; "
    "viscosity: name; nu: m2 s-1; shifting: 1; shifting_surface_threshold: 1; "
    "coef_h: 1; coef_sound: 1; cfl: 1; "
    "shepard_every: steps; kernel: name; boundary: name; integrator: name; "
    "threads: count (none = all cores); "
    "c0: m s-1; h: m; "
    "rho0: kg m-3; gravity: m s-2; crest_z: m; stroke: m; dt_min: s; dt_max: s; wall_time: s; "
    "snapshot_interval: s; checkpoint_interval: s; restart_time: s; settle: s; "
    "settle_residual: m s-1"
)
"""Units of the global attributes that record the case, in the output file (a wave-train run's
file replaces the solitary wave's by its train's: :func:`sphwave.cases.waves.train_attributes`)."""


ETA_COMMENT = (
    "datum: the still-water level z = depth = {depth:g} m (the tank's mean sea level); highest z "
    "on the gauge's vertical line where the kernel fluid fraction is >= 0.5 (docs/formulation.md), "
    "minus depth; NaN where the gauge is dry"
)
RUNUP_COMMENT = (
    "highest fluid particle within 2 dp of the beach surface that belongs to the main body of "
    "water (particles linked within 1.5 dp; spray excluded), plus dp/2, minus depth; negative "
    "during run-down; NaN when no water is on the beach"
)

PADDLE_COMMENTS = {
    "goring": "Goring (1978) first-order piston law (Case.paddle = 'goring')",
    "rayleigh": (
        "Rayleigh-type piston law of Guizien & Barthelemy (2002) (Case.paddle = 'rayleigh')"
    ),
    "exact": (
        "Goring's (1978) piston law with the fully nonlinear solitary wave (Clamond & Dutykh "
        "2013) (Case.paddle = 'exact')"
    ),
}


class TankProbe:
    """eta at the gauges, run-up on the beach, paddle displacement and velocity."""

    def __init__(self, case: Case) -> None:
        self.case = case
        self.xs = np.asarray(case.gauges, dtype=float)
        self.z_bed = np.asarray(bed_z(case, self.xs), dtype=float)
        self.z_top = case.crest_z + case.depth
        self.fluid = FluidInDomain()
        self.breaking = BreakDetector()
        self.statics = gauge_statics(
            self.xs, "x position of the gauge from the paddle's rest position"
        )
        self.variables = [
            eta_variable(ETA_COMMENT.format(depth=case.depth)),
            Variable(
                "runup",
                ("time",),
                {
                    "long_name": "run-up: elevation of the water tongue's tip on the beach above "
                    "still water",
                    "units": "m",
                    "comment": RUNUP_COMMENT,
                },
            ),
            Variable(
                "paddle_x",
                ("time",),
                {
                    "long_name": "paddle displacement from its rest position",
                    "comment": PADDLE_COMMENTS[case.paddle]
                    if case.wave is None
                    else WAVE_COMMENT + (AWAS_COMMENT if case.absorption is not None else ""),
                    "units": "m",
                },
            ),
            Variable("paddle_u", ("time",), {"long_name": "paddle velocity", "units": "m s-1"}),
            Variable(
                "overhang_x",
                ("time",),
                {
                    "long_name": "x where the free surface is multivalued (an overturning jet)",
                    "units": "m",
                    "comment": "sphwave.breaking; NaN where the surface is single-valued",
                },
            ),
            fluid_volume_variable(),
            n_lost_variable(),
        ]

    def sample(self, engine: Any, t: float) -> dict[str, Any]:
        case = self.case
        fluid = self.fluid(engine)
        eta = free_surface_elevation(engine, self.xs, self.z_bed, self.z_top, case.depth)
        positions = np.asarray(engine.positions())
        r = runup(
            positions,
            fluid,
            toe_x=case.flat_length,
            slope_deg=float(case.slope),
            depth=case.depth,
            dp=case.dp,
            coef_h=case.coef_h,
        )
        dx, _, u, _ = engine.motion_at(PADDLE_GROUP, t)
        x_jet = overhang_x(
            positions,
            np.asarray(engine.velocities()),
            fluid,
            case.dp,
            lambda x: bed_z(case, x),
            dx + PADDLE_CLEARANCE * case.h,
            case.depth,
            coef_h=case.coef_h,
        )
        self.breaking.update(t, x_jet)
        return {
            "eta": eta,
            "runup": r,
            "paddle_x": dx,
            "paddle_u": u,
            "overhang_x": x_jet,
            "fluid_volume": fluid_volume(engine, fluid),
            "n_lost": float(engine.n_lost),
        }

    def run_attrs(self) -> dict[str, float | int]:
        """``broke``, ``break_x`` (m) and ``break_t`` (s): the first overhang
        (:mod:`sphwave.measure.breaking`)."""
        return self.breaking.attrs()


WAVE_COMMENT = (
    "ramped sum of sinusoids from linear piston theory (Biesel's transfer function; Madsen 1971 "
    "at second order), Case.wave"
)
AWAS_COMMENT = (
    ", plus the active absorption's correction (Case.absorption; paddle_u: its velocity over the "
    "last step)"
)


def tank_summary(ds: Any) -> list[str]:
    """Max eta per gauge and max run-up of a tank run's Dataset, as text lines."""
    lines = ["max eta per gauge (m):"]
    for x, e in zip(ds["gauge_x"].values, ds["eta"].max("time", skipna=True).values, strict=True):
        lines.append(f"  x = {x:7.3f} m: {e:.4f}")
    r = ds["runup"].max(skipna=True).item() if ds.sizes["time"] else math.nan
    lines.append(f"max run-up (m): {r:.4f}")
    return lines


def _optional_units(case: Case) -> str:
    """The units of the case's optional settings that are set (recorded only then, see
    :func:`sphwave.options.optional_field`): the band's and ``density_out``'s."""
    units = {"rho_min": "1", "rho_max": "1", "density_out": "name"}
    return "".join(f"; {k}: {u}" for k, u in units.items() if getattr(case, k) is not None)


def tank_scenario(case: Case) -> Scenario:
    """Particles, engine settings and probe for a :class:`Case`."""
    title = (
        f"sphwave solitary wave tank: H/d = {case.H_over_d:.3g}, d = {case.depth:g} m, "
        f"beach {float(case.slope):.3g} degrees"
    )
    if case.wave is not None:
        title = (
            f"sphwave wave tank: {type(case.wave).__name__.lower()} waves, d = {case.depth:g} m, "
            f"beach {float(case.slope):.3g} degrees"
        )
    if case.absorber is not None:
        title += f", damping zone {case.absorber.length:g} m"
    if case.absorption is not None:
        title += ", active absorption"
    scenario = make_scenario(
        case,
        tank_particles(case),
        case.c0,
        [case.motion_spec()],
        TankProbe(case),
        title,
        crest_z=case.crest_z,
        stroke=case.stroke,
        shoreline_x=case.shoreline_x,
        boundary_layers=case.boundary_layers(),
        parameter_units=PARAMETER_UNITS + _optional_units(case),
    )
    if case.absorber is not None:
        scenario.engine_kwargs.update(case.absorber.engine_kwargs(case.flat_length))
    if case.absorption is not None:
        scenario.engine_kwargs.update(case.absorption.engine_kwargs(case.depth))
    if case.wave is not None:  # the file describes the train, not the unused solitary wave
        scenario.attrs = train_attributes(scenario.attrs, case.wave)
    return scenario
