"""Physical constants of the tank, in SI units (docs/formulation.md, "Units and coordinates"):
the core's defaults (``sphwave._core.PARAMETERS``), the values every case runs with."""

from __future__ import annotations

from .._core import PARAMETERS

GRAVITY = float(PARAMETERS["gravity"]["default"])
"""Gravitational acceleration g (m s-2, 9.81), acting along -z."""

RHO0 = float(PARAMETERS["rho0"]["default"])
"""Reference density of water rho0 (kg m-3, 1000): the Tait law's rest density, particle mass
rho0 dp^2 (docs/formulation.md, "Equation of state")."""

GAMMA = float(PARAMETERS["gamma"]["default"])
"""Exponent of the Tait equation of state (dimensionless, 7; docs/formulation.md, "Equation of
state")."""
