"""Physical constants of the tank, in SI units (docs/formulation.md, "Units and coordinates")."""

from __future__ import annotations

GRAVITY = 9.81
"""Gravitational acceleration g (m s-2), acting along -z."""

RHO0 = 1000.0
"""Reference density of water rho0 (kg m-3): the Tait law's rest density, particle mass
rho0 dp^2 (docs/formulation.md, "Equation of state")."""

GAMMA = 7.0
"""Exponent of the Tait equation of state (dimensionless; docs/formulation.md, "Equation of
state")."""
