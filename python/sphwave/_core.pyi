"""Type stubs of ``sphwave._core``, the compiled Rust engine (checked by ``mypy.stubtest``)."""

from typing import Any, TypedDict, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "PARAMETERS",
    "SCHEMES",
    "Engine",
    "SimulationError",
    "goring_motion",
    "goring_stroke",
    "piston_near_field",
    "piston_transfer",
    "rayleigh_motion",
    "table_motion",
    "__build__",
    "__version__",
]
__version__: str
__build__: str
"""Fingerprint of the core's sources (16 hex digits): checkpoints restart only in its build."""

class _Parameter(TypedDict):
    default: float | int | str
    min: float | None
    max: float | None
    min_inclusive: bool
    max_inclusive: bool
    integer: bool
    choices: tuple[str, ...] | None
    unit: str
    doc: str

PARAMETERS: dict[str, _Parameter]
"""The core's table of settings, the one source of every default and range (Rust
``sphwave_core::params``): one entry per setting, keyed by name, in this order: ``scheme``
(the named scheme whose settings are the defaults of five others, :data:`SCHEMES`), ``coef_h``,
``coef_sound`` (the caller computes h = coef_h dp and c0 = coef_sound sqrt(g d)), ``dp``, ``h``,
``c0``, ``rho0``, ``gamma``, ``gravity``, ``alpha``, ``alpha_boundary_factor``, ``viscosity``,
``nu``, ``laminar_alpha``, ``delta``, ``cfl``, ``shepard_every``, ``shifting``,
``shifting_surface_threshold``, ``kernel``, ``boundary``, ``integrator``, ``damping_x0``,
``damping_x1``, ``damping_strength`` (the damping zone), ``awas``, ``awas_gain``,
``awas_delay``, ``awas_depth``, ``awas_still_level``, ``awas_gauge_distance``,
``awas_drift_time``, ``awas_max_drift``, ``awas_target`` (the active absorption at the
paddle), ``threads``, ``dt_floor``, then the density band ``rho_min``, ``rho_max`` (fractions of
rho0; the engine's, of both the removal and the health check), ``density_out`` (what becomes of
a fluid particle outside that band), and the health limits ``max_lost_fraction`` and
``dt_floor_fraction`` (of the nominal step cfl h / c0). Each entry holds ``default`` (float,
int or str), ``min`` and ``max`` (float, None when unbounded), ``min_inclusive`` and
``max_inclusive``, ``integer`` (whole numbers only), ``choices`` (the allowed names, or None for
a number), ``unit`` (UDUNITS; "1" dimensionless, "-" for a name) and ``doc`` (one sentence)."""

SCHEMES: dict[str, dict[str, float | int | str]]
"""The named schemes (Rust ``sphwave_core::params::Scheme``): name ("low_damping", the
default, and "paper") -> the settings it fixes (``coef_h``, ``viscosity``, ``delta``,
``shepard_every``, ``kernel``) and their values; the default scheme's are the defaults of
:data:`PARAMETERS`."""

class SimulationError(RuntimeError):
    """The simulation became unphysical (non-finite state or collapsing time step)."""

@final
class Engine:
    """The WCSPH engine over 2D particles (x horizontal, z up, SI units).

    Particle arrays are 1-D, all of length N, in the caller's order; every getter returns
    arrays in that same order. ``kind`` is 0 for fluid, 1 for a fixed boundary particle and
    2 for a moving boundary particle, whose ``group`` indexes ``motions``. Bad input raises
    ``ValueError`` naming the argument.

    Parameters: ``dp`` particle spacing (m); ``h`` smoothing length (m, kernel support 2h);
    ``c0`` speed of sound at ``rho0`` (m/s); ``rho0`` reference density (kg/m^3); ``gamma``
    Tait exponent (-); ``gravity`` (m/s^2, along -z); ``alpha`` artificial viscosity (-);
    ``cfl`` Courant number (-); ``shepard_every`` Shepard filter interval in steps (0 = off);
    ``kernel`` "cubic" or "wendland"; ``domain`` (x_min, x_max, z_min, z_max) in m, outside
    which particles are flagged lost; ``motions`` list of dicts such as
    ``{"law": "goring", "wave_height": 0.09, "depth": 0.3}`` (or law "rayleigh", the Guizien &
    Barthelemy 2002 stroke), ``{"law": "table", "time": [...], "displacement": [...],
    "velocity": [...]}`` (cubic Hermite through the samples, see :func:`table_motion`) or
    ``{"law": "still"}``; a ``"harmonic"`` law (``amplitudes``, ``frequencies``, ``phases``,
    ``ramp``) may state its target wave for active absorption (``elevations`` in m,
    ``wave_numbers`` in rad/m, one per component); ``threads`` worker threads (0 = all
    cores; results do not depend on it); ``dt_floor`` time step (s) below which the run stops
    as a blow-up; ``alpha_boundary_factor`` factor on ``alpha`` for fluid-boundary pairs (-;
    0 = no viscous stress from walls, bed and paddle); ``delta`` density diffusion coefficient
    (-, 0 = off; 0.1 usual: delta-SPH of Molteni & Colagrossi 2009 with the hydrostatic
    correction of Fourtakas et al. 2019, fluid pairs only); ``viscosity`` "artificial" or
    "laminar" (Lo & Shao 2002, kinematic viscosity ``nu`` in m^2/s, fluid-boundary pairs
    ``nu * alpha_boundary_factor``; ``laminar_alpha`` the coefficient of an artificial
    viscosity added to it, -, 0 = none); ``shifting`` particle shifting coefficient A (-, 0 = off;
    2 usual: Lind et al. 2012 in DualSPHysics' form) and ``shifting_surface_threshold`` the
    divergence of position below which a particle is free surface (-); ``boundary`` "dbc",
    "mdbc" (no-slip) or "mdbc_slip" (modified DBC of English et al. 2022), which needs
    ``normal_x``, ``normal_z`` (unit normal of each boundary particle's wall, into the fluid, -)
    and ``wall_distance`` (its distance to the wall's interface, m), ignored under "dbc";
    ``integrator`` "symplectic" (position Verlet, two force evaluations per step) or "leapfrog"
    (kick-drift-kick, one); ``damping_x0``, ``damping_x1`` (m) and ``damping_strength``
    (beta, s^-1) the damping zone of Altomare et al. 2017 (fluid velocities times
    max(0, 1 - dt beta f(x)) at the end of every step, f rising quadratically from 0 at x0
    to 1 at x1 and 1 beyond; off while x0 = x1, the default); ``awas`` "off" or "on" the
    active absorption at the paddle (motion group 0, whose law must state its target wave: its
    velocity corrected by -G (eta_measured - eta_target)), ``awas_gain`` "matched" (G = omega /
    m1(kd) at the law's main component) or "shallow" (sqrt(g/d)), ``awas_delay`` "off" or
    "on" (the reading delayed by the gauge's lead k D), ``awas_depth`` d (m),
    ``awas_still_level`` the still-water z (m), ``awas_gauge_distance`` the gauge's distance in
    front of the paddle's face (in h), ``awas_drift_time`` the drift filters' time constant
    (s), ``awas_max_drift`` the limit of the correction's displacement (m, 0: none);
    (s), ``awas_target`` "progressive" or "full" (eta_target with the piston's near field);
    ``rho_min``, ``rho_max`` the density band (fractions of rho0), the engine's only one;
    ``density_out`` "remove" (a fluid particle whose density leaves [rho_min, rho_max] x
    rho0 is lost at the end of the step, as one that leaves the domain, and logged) or "stop"
    (it stays, and :meth:`check_health` raises); ``scheme``
    "low_damping" or
    "paper", whose settings
    (:data:`SCHEMES`) are the defaults of ``kernel``, ``viscosity``, ``delta`` and
    ``shepard_every`` (``h`` is always given). A setting left at None takes the core's
    default (the scheme's); defaults, ranges and units are in :data:`PARAMETERS`.
    """

    def __new__(
        cls,
        x: npt.ArrayLike,
        z: npt.ArrayLike,
        vx: npt.ArrayLike,
        vz: npt.ArrayLike,
        mass: npt.ArrayLike,
        rho: npt.ArrayLike,
        kind: npt.ArrayLike,
        *,
        group: npt.ArrayLike | None = None,
        dp: float,
        h: float,
        c0: float,
        rho0: float | None = None,
        gamma: float | None = None,
        gravity: float | None = None,
        alpha: float | None = None,
        cfl: float | None = None,
        shepard_every: int | None = None,
        kernel: str | None = None,
        domain: tuple[float, float, float, float],
        motions: list[dict[str, Any]] | None = None,
        threads: int | None = None,
        dt_floor: float | None = None,
        alpha_boundary_factor: float | None = None,
        delta: float | None = None,
        boundary: str | None = None,
        normal_x: npt.ArrayLike | None = None,
        normal_z: npt.ArrayLike | None = None,
        wall_distance: npt.ArrayLike | None = None,
        integrator: str | None = None,
        viscosity: str | None = None,
        nu: float | None = None,
        shifting: float | None = None,
        shifting_surface_threshold: float | None = None,
        scheme: str | None = None,
        damping_x0: float | None = None,
        damping_x1: float | None = None,
        damping_strength: float | None = None,
        laminar_alpha: float | None = None,
        awas: str | None = None,
        awas_gain: str | None = None,
        awas_delay: str | None = None,
        awas_depth: float | None = None,
        awas_still_level: float | None = None,
        awas_gauge_distance: float | None = None,
        awas_drift_time: float | None = None,
        awas_max_drift: float | None = None,
        awas_target: str | None = None,
        density_out: str | None = None,
        rho_min: float | None = None,
        rho_max: float | None = None,
    ) -> Engine: ...
    def advance(self, t_end: float) -> int:
        """Step until simulated time reaches ``t_end`` (s); returns the steps taken."""
    def step(self, n: int = 1) -> None:
        """Take ``n`` steps of CFL length."""
    @property
    def time(self) -> float:
        """Simulated time (s)."""
    @property
    def steps(self) -> int:
        """Steps taken."""
    @property
    def dt(self) -> float:
        """Last time step (s)."""
    @property
    def dt_range(self) -> tuple[float, float]:
        """(smallest, largest) CFL step so far (s)."""
    @property
    def n_particles(self) -> int:
        """Number of particles, lost ones included."""
    @property
    def n_lost(self) -> int:
        """Number of lost particles: those that left the domain, and the fluid ones removed
        for a density outside the band (``density_out`` "remove")."""
    @property
    def threads(self) -> int:
        """Worker threads of the engine."""
    def positions(self) -> npt.NDArray[np.float64]:
        """Positions (N, 2) [x, z] (m)."""
    def velocities(self) -> npt.NDArray[np.float64]:
        """Velocities (N, 2) [u, w] (m/s)."""
    def densities(self) -> npt.NDArray[np.float64]:
        """Densities (N,) (kg/m^3)."""
    def pressures(self) -> npt.NDArray[np.float64]:
        """Pressures (N,) (Pa)."""
    def masses(self) -> npt.NDArray[np.float64]:
        """Masses (N,) (kg/m)."""
    def kinds(self) -> npt.NDArray[np.uint8]:
        """Kind codes (N,): 0 fluid, 1 fixed boundary, 2 moving boundary."""
    def lost(self) -> npt.NDArray[np.bool_]:
        """True for particles that have left the domain or been removed for their density."""
    def interpolate(self, points: npt.ArrayLike) -> dict[str, npt.NDArray[np.float64]]:
        """Fluid fraction, vx, vz (m/s) and pressure (Pa) at points (M, 2) (m)."""
    def free_surface(
        self, xs: npt.ArrayLike, z_min: npt.ArrayLike, z_max: float
    ) -> npt.NDArray[np.float64]:
        """Highest z (m) with fluid fraction >= 0.5 on each line x = xs; NaN where dry."""
    def check_health(self, max_lost_fraction: float | None = None) -> None:
        """Raise SimulationError on non-finite values, fluid density outside the engine's
        band [rho_min, rho_max] x rho0 (the settings it was built with; under ``density_out``
        "stop" only: under "remove" every step has removed such particles), or more than
        ``max_lost_fraction`` of the fluid lost; None takes the core's limit
        (``PARAMETERS``)."""
    def state(self) -> dict[str, Any]:
        """The complete dynamic state (scalars and 1-D arrays, internal order) for checkpoints;
        with the leapfrog integrator it includes the kept rates ``ax``, ``az`` (m/s^2),
        ``drho`` (kg/m^3/s) and ``dt_next`` (s), empty (and 0) otherwise; ``awas`` the active
        absorption's controller (correction displacement (m) and velocity (m/s), drift filter
        mean (m), calibrated flag, and the delay compensation's low-pass (m) with ``awas_delay``
        on), empty when it is off."""
    def set_state(self, state: dict[str, Any]) -> None:
        """Restore a ``state`` dict into an engine built for the same case."""
    def motion_at(self, group: int, t: float) -> tuple[float, float, float, float]:
        """(dx, dz, u, w) of motion ``group`` at time t (s): displacement (m), velocity (m/s);
        with active absorption on, the paddle's (group 0) include its correction now."""
    def awas_correction(self) -> tuple[float, float] | None:
        """The active absorption's correction of the paddle now: (displacement (m), velocity
        over the last step (m/s)); None when it is off."""

def goring_motion(
    t: float, wave_height: float, depth: float, gravity: float | None = None
) -> tuple[float, float]:
    """Goring (1978) piston position X_p (m) and velocity U_p (m/s) at time t (s)."""

def rayleigh_motion(
    t: float, wave_height: float, depth: float, gravity: float | None = None
) -> tuple[float, float]:
    """Rayleigh-type piston (Guizien & Barthelemy 2002): X_p (m) and U_p (m/s) at time t (s)."""

def table_motion(
    t: float, time: list[float], displacement: list[float], velocity: list[float]
) -> tuple[float, float]:
    """X (m) and U (m/s) at time t (s) of the piston following the table (``time`` (s),
    ``displacement`` (m), ``velocity`` (m/s)) by cubic Hermite interpolation, as the motion
    ``{"law": "table", ...}``; at rest at the first and last displacement outside the table."""

def goring_stroke(wave_height: float, depth: float) -> float:
    """Goring piston stroke sqrt(16 H d / 3) (m)."""

def piston_near_field(omega: float, depth: float, gravity: float, x: float) -> float:
    """The piston's near field sum_n m_n exp(-k_n x) (dimensionless), its evanescent modes'
    surface elevation at ``x`` (m) > 0 in front of the face per unit of its displacement, at
    ``omega`` (rad/s) in ``depth`` (m) under ``gravity`` (m s-2): the core's, which the active
    absorption's full target uses. The caller checks the arguments."""

def piston_transfer(kd: float) -> float:
    """The piston's height-to-stroke ratio H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd)
    (dimensionless) at the dimensionless depth ``kd`` > 0 (Biesel & Suquet 1951): the core's,
    on which the active absorption's matched gain is built. The caller checks ``kd``."""
