"""The propagation-only case made runnable: gauges along the path, the wave's energy."""

from __future__ import annotations

from typing import Any

import numpy as np

from ...io.netcdf import Variable
from ...measure.gauges import free_surface_elevation
from ...physics.constants import GRAVITY, RHO0
from ...physics.solitary import celerity_grimshaw
from .. import scenario as sc
from .case import SolitaryWave, solitary_particles

ENERGY_COMMENT = 'per metre of tank width: {what} (docs/formulation.md, "Measurements")'


def kinetic_energy(velocities: Any, fluid: Any, masses: Any) -> float:
    """E_k = sum m |v|^2 / 2 (J m-1) over the ``fluid`` particles of ``masses`` m (kg m-1)."""
    v = np.asarray(velocities)[fluid]
    return 0.5 * float(np.sum(np.asarray(masses)[fluid] * np.sum(v * v, axis=1)))


def potential_energy(eta: Any, dx: float, excess_volume: float) -> float:
    """The wave's potential energy (J m-1) from the surface elevation ``eta`` (m) read on
    columns ``dx`` (m) apart along the whole tank, as for the same wave on undisturbed water of
    unbounded extent, the solitary wave's rho0 g / 2 int eta^2 dx (Longuet-Higgins 1974, Proc.
    R. Soc. A 337, 1-13):

        E_p = rho0 g / 2 sum_i (eta_i - a)^2 dx,   a = mean(eta) - V / L,

    L = n dx the tank's length, V (m2) the fluid's volume in excess of the still water,
    M / rho0 - d L. ``a`` is the undisturbed level: the tank's mean level less the wave's own
    volume spread over the tank. A uniform offset of the surface reading (the particle layer's
    own settling under the scheme, docs/formulation.md, "Measurements") cancels in eta_i - a;
    a non-uniform one enters to second order only."""
    eta = np.asarray(eta, dtype=float)
    length = dx * eta.size
    level = float(np.nanmean(eta)) - excess_volume / length
    return 0.5 * RHO0 * GRAVITY * dx * float(np.nansum((eta - level) ** 2))


class SolitaryProbe:
    """eta at the gauges, kinetic and potential energy of the fluid, its volume."""

    def __init__(self, case: SolitaryWave) -> None:
        assert case.gauges is not None and case.dp is not None
        self.case = case
        self.xs = np.asarray(case.gauges, dtype=float)
        self.z_bed = np.zeros(self.xs.size)
        self.z_top = 2.0 * case.depth + case.wave_height
        self.fluid = sc.FluidInDomain()
        self.statics = sc.gauge_statics(self.xs, "x position of the gauge from the left wall")
        n = int(round(case.tank_length / case.dp))
        self.columns = np.asarray((np.arange(n) + 0.5) * case.dp, dtype=np.float64)
        """x (m) of the columns, dp apart, where the surface is read for the potential energy."""
        energy = (
            "the wave's potential energy from the surface elevation eta read every dp along "
            "the tank, rho0 g / 2 sum (eta - a)^2 dp, a = mean(eta) - V / L the undisturbed "
            "level (V = M / rho0 - d L the fluid's excess volume, L the tank's length)"
        )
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
                    "comment": ENERGY_COMMENT.format(
                        what="sum m |v|^2 / 2 over the fluid particles in the domain, m the "
                        "particle's mass (rho0 dp^2 on the lattice)"
                    ),
                },
            ),
            Variable(
                "energy_potential",
                ("time",),
                {
                    "long_name": "potential energy of the wave above the undisturbed level",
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
        columns = free_surface_elevation(
            engine, self.columns, np.zeros(self.columns.size), self.z_top, case.depth
        )
        masses = np.asarray(engine.masses())  # the "columns" placement's differ by column
        volume = float(np.sum(masses[fluid])) / RHO0 - case.depth * case.tank_length
        kinetic = kinetic_energy(engine.velocities(), fluid, masses)
        potential = potential_energy(columns, case.dp, volume)
        return {
            "eta": eta,
            "energy_kinetic": kinetic,
            "energy_potential": potential,
            "fluid_volume": sc.fluid_volume(engine, fluid),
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
        celerity=case.celerity,
        celerity_grimshaw=float(celerity_grimshaw(case.wave_height, case.depth)),
        tank_length=case.tank_length,
        boundary_layers=case.boundary_layers(),
    )
