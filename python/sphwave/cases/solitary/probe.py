"""The propagation-only case made runnable: gauges along the path, the wave's energy."""

from __future__ import annotations

from typing import Any

import numpy as np

from ...io.netcdf import Variable
from ...measure.gauges import free_surface_elevation
from ...physics.constants import GRAVITY, RHO0
from .. import scenario as sc
from .case import SolitaryWave, solitary_particles

ENERGY_COMMENT = (
    "per metre of tank width, from the fluid particles in the domain (mass m = rho0 dp^2): "
    '{what} (docs/formulation.md, "Measurements")'
)


def energies(
    positions: Any, velocities: Any, fluid: Any, dp: float, length: float
) -> tuple[float, float]:
    """(kinetic, potential) energy (J m-1) of the fluid particles: E_k = sum m |v|^2 / 2 and
    E_p = sum m g z - g M^2 / (2 rho0 L), the second term the potential energy of the same mass
    M = sum m at rest as a uniform layer of depth M / (rho0 L) over the tank's length L (m)."""
    m = RHO0 * dp**2
    v = np.asarray(velocities)[fluid]
    z = np.asarray(positions)[fluid, 1]
    mass = m * z.size
    kinetic = 0.5 * m * float(np.sum(v * v))
    potential = m * GRAVITY * float(np.sum(z)) - GRAVITY * mass**2 / (2.0 * RHO0 * length)
    return kinetic, potential


class SolitaryProbe:
    """eta at the gauges, kinetic and potential energy of the fluid, its volume."""

    def __init__(self, case: SolitaryWave) -> None:
        assert case.gauges is not None
        self.case = case
        self.xs = np.asarray(case.gauges, dtype=float)
        self.z_bed = np.zeros(self.xs.size)
        self.z_top = 2.0 * case.depth + case.wave_height
        self.fluid = sc.FluidInDomain()
        self.statics = sc.gauge_statics(self.xs, "x position of the gauge from the left wall")
        energy = "the potential energy above the still state, sum m g z - g M^2 / (2 rho0 L)"
        self.variables = [
            sc.eta_variable(
                f"datum z = depth = {case.depth:g} m; highest z on the gauge's vertical line "
                "where the kernel fluid fraction is >= 0.5, minus depth"
            ),
            Variable(
                "energy_kinetic",
                ("time",),
                {
                    "long_name": "kinetic energy of the fluid",
                    "units": "J m-1",
                    "comment": ENERGY_COMMENT.format(what="sum m |v|^2 / 2"),
                },
            ),
            Variable(
                "energy_potential",
                ("time",),
                {
                    "long_name": "potential energy of the fluid above the still state",
                    "units": "J m-1",
                    "comment": ENERGY_COMMENT.format(what=energy),
                },
            ),
            sc.fluid_volume_variable(),
            sc.n_lost_variable(),
        ]

    def sample(self, engine: Any, t: float) -> dict[str, Any]:
        case = self.case
        assert case.dp is not None
        fluid = self.fluid(engine)
        eta = free_surface_elevation(engine, self.xs, self.z_bed, self.z_top, case.depth)
        kinetic, potential = energies(
            engine.positions(), engine.velocities(), fluid, case.dp, case.tank_length
        )
        return {
            "eta": eta,
            "energy_kinetic": kinetic,
            "energy_potential": potential,
            "fluid_volume": sc.fluid_volume(engine, fluid, case.dp),
            "n_lost": float(engine.n_lost),
        }


def solitary_summary(ds: Any) -> list[str]:
    """Crest height per gauge and the energy at the start and the end, as text lines."""
    lines = ["max eta per gauge (m):"]
    for x, e in zip(ds["gauge_x"].values, ds["eta"].max("time", skipna=True).values, strict=True):
        lines.append(f"  x = {x:7.3f} m: {e:.4f}")
    if ds.sizes["time"]:
        e = ds["energy_kinetic"].values + ds["energy_potential"].values
        lines.append(f"energy (J/m): {e[0]:.4f} at the start, {e[-1]:.4f} at the end")
    return lines


def solitary_scenario(case: SolitaryWave) -> sc.Scenario:
    """Particles, engine settings (fixed walls only: no motion) and probe of a
    :class:`SolitaryWave`."""
    title = (
        f"sphwave propagating solitary wave: H/d = {case.H_over_d:.3g}, d = {case.depth:g} m, "
        f"{case.travel:g} d of travel"
    )
    return sc.make_scenario(
        case,
        solitary_particles(case),
        case.c0,
        [],
        SolitaryProbe(case),
        title,
        wave_height=case.wave_height,
        celerity_grimshaw=case.celerity,
        tank_length=case.tank_length,
        boundary_layers=case.boundary_layers(),
    )
