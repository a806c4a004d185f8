"""The solver parameters shared by every case (the tank, the dam break, the solitary wave)."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, TypeVar

from .checks import SCHEMES, _is_int, _spec, check_keys, check_parameter, default
from .records import _unset_optional, optional_field, parameter_names


@dataclass(frozen=True, kw_only=True)
class SolverOptions:
    """Numerical parameters of the SPH solver (docs/formulation.md, "Options"), common to all cases.

    Defaults and ranges are the core's (:data:`PARAMETERS`, from ``sphwave._core``); a value out
    of range is refused with a ValueError naming the parameter and the range.

    Parameters
    ----------
    scheme:
        Named scheme that gives the defaults of ``kernel``, ``coef_h``, ``viscosity``,
        ``delta``, ``shepard_every``, ``integrator`` and ``cfl`` (default low_damping, one of
        low_damping, paper; docs/formulation.md, "Options"); a value given for any of them
        wins over the scheme's. ``"low_damping"``: Wendland C2 at h = 2.5 dp, laminar
        viscosity, delta-SPH 0.1, no Shepard filter, the leapfrog at CFL 0.3. ``"paper"``: the
        seed paper's cubic spline at h = 1.3 dp, artificial viscosity ``alpha``, no density
        diffusion, the Shepard filter every 30 steps, as published, with the symplectic
        integrator at CFL 0.2. Measured on a solitary wave placed in a flat tank
        (:class:`sphwave.SolitaryWave`, 20 depths of travel;
        ``benches/validation/propagation.py``): at H/d = 0.3 the crest loses 1.3 % (d/dp = 15)
        and 0.4 % (d/dp = 30) with low_damping (14 % at d/dp = 15 with paper) and travels
        within 0.2 % of the exact speed of its amplitude (2 % slow with paper); at d/dp = 30
        it loses under 0.4 % at every H/d from 0.1 to 0.6. Its h = 2.5 dp costs about 1.05
        times h = 2 dp's wall time per simulated second; h = 2 dp lost 2.3-3.9 % at d/dp = 30.
    alpha:
        Artificial-viscosity coefficient of Monaghan (1992) (dimensionless, default 0.01, range
        [0, 1]). 0.01 is the low end of the literature's 0.01-0.1 and the value DualSPHysics
        uses for wave propagation (Altomare et al. 2015): the viscosity damps the wave on its
        way along the flat. Measured on the default tank (H = 0.09 m, dp = 0.02 m,
        coef_sound 10), the crest at x = 9 m is 0.082 m with alpha 0.01 and 0.075 m with 0.02.
    alpha_boundary_factor:
        Factor on ``alpha`` for fluid-boundary particle pairs (dimensionless, default 1, range
        [0, 10]; DualSPHysics' ViscoBoundFactor). 1 is the paper's scheme, where walls, bed
        and paddle exert the same viscous stress as fluid; 0 lets the water slip along them.
        The artificial viscosity nu = alpha h c0 / 8 is hundreds of times water's, so at 1
        the bed's boundary layer damps a solitary wave (see docs/validation-paper-2026-12-13.md).
    delta:
        Density diffusion coefficient of delta-SPH (Molteni & Colagrossi 2009, with the
        hydrostatic correction of Fourtakas et al. 2019; fluid pairs only) (dimensionless,
        default the scheme's: 0.1 (low_damping), 0 (paper, off); range [0, 1]). 0.1 is the
        usual value; the modern alternative to the Shepard filter: with it,
        ``shepard_every = 0`` is the usual choice.
    viscosity:
        Viscous term of the momentum equation (default the scheme's: laminar (low_damping),
        artificial (paper); one of artificial, laminar). ``"artificial"`` is Monaghan's
        (1992) artificial viscosity of coefficient ``alpha``; ``"laminar"`` the laminar
        viscosity of Lo & Shao (2002), as in DualSPHysics, of kinematic viscosity ``nu``
        (``alpha`` is then unused); both take ``alpha_boundary_factor`` on fluid-boundary
        pairs (docs/formulation.md, "Artificial viscosity").
    nu:
        Kinematic viscosity of the laminar viscosity (m2 s-1, default 1e-06, range [0, 1];
        water at 20 C is 1e-6; used with ``viscosity="laminar"`` only).
    laminar_alpha:
        Coefficient of Monaghan's (1992) artificial viscosity added to the laminar term
        (dimensionless, default 0 (off), range [0, 1]; used with ``viscosity="laminar"``
        only; fluid-boundary pairs take ``laminar_alpha * alpha_boundary_factor``). Laminar
        water viscosity leaves the particle noise of a still tank undamped at these scales
        (docs/formulation.md, "Artificial viscosity"; ``benches/validation/still_box.py``).
    shifting:
        Particle shifting coefficient A of delta r = -A h abs(v) dt grad C (Lind et al. 2012 in
        the form of Skillen et al. 2013, as in DualSPHysics; docs/formulation.md, "Particle
        shifting") (dimensionless, default 0 (off), range [0, 10]; 2 is the usual value). At
        and near the free surface the shift is tangential only.
    shifting_surface_threshold:
        Divergence of position below which a fluid particle counts as free surface for the
        shifting (dimensionless, default 1.5, range [0, 2]; 2 inside the fluid in 2D, 1.5 is
        DualSPHysics' value; 0 turns the surface treatment off).
    coef_h:
        Smoothing length over particle spacing, h = coef_h * dp (dimensionless, default the
        scheme's: 2.5 (low_damping), 1.3 (paper); range [0.5, 3]).
    coef_sound:
        Numerical sound speed over the shallow-water speed, c0 = coef_sound * sqrt(g d)
        (dimensionless, default 10, range [2, 100]; d is the still-water depth, or the column
        height of a dam break). c0 sets the time step, so the cost grows in proportion to it,
        and Monaghan's viscosity grows with it too. Measured on the default tank (H = 0.09 m,
        dp = 0.02 m, alpha 0.01, 6 s): crest height at x = 9 m 0.084, 0.082, 0.077, 0.074 m
        for coef_sound 7, 10, 15, 20, at 15.6k, 21.3k, 31.1k, 40.9k steps. 10 is the lowest
        value of the usual 10-40 range: c0 = 17 m/s at d = 0.3 m stays more than 10 times the
        flow speed over the flat (u = c H / (d + H) < 1 m/s for H/d <= 0.7), so density errors
        (u/c0)^2 stay below 0.5 %; raise it for breaking waves and fast run-up tongues. Below 2
        the hydrostatic density at the bed, (1 + gamma / coef_sound^2)^(1/gamma) rho0, leaves the
        health check's band (1.3 rho0 at coef_sound 1.15) before the first step.
    cfl:
        Courant number of the variable time step (dimensionless, default the scheme's: 0.3
        (low_damping, with the leapfrog), 0.2 (paper, with the symplectic integrator); range
        [0.01, 1]; below 0.01 a run would take 20 times the default's steps and more).
    shepard_every:
        Steps between Shepard density filters (steps, default the scheme's: 0 (low_damping,
        off), 30 (paper); range [0, 1e+09]; 0 turns the filter off).
    kernel:
        Smoothing kernel (default the scheme's: wendland (low_damping), cubic (paper); one of
        cubic, wendland): ``"cubic"`` is the cubic spline, ``"wendland"`` Wendland C2.
        Measured on the paper's tank (docs/validation-paper-2026-12-13.md): with the cubic
        spline at h = 1.3 dp a solitary wave of H/d = 0.3 loses about 10 % of its crest from
        x = 2 to 8 m at every d/dp from 15 to 40 (the loss does not fall with dp at fixed h/dp) and
        runs about 3 % slow. ``kernel="wendland", coef_h=2.0`` (about 1.5 times the work per
        simulated second: 2.4 times the neighbours, 0.65 times the steps) brings the celerity
        within 3 % at every H/d from 0.1 to 0.7 and the loss to 1-5 % for H/d <= 0.3 at
        d/dp = 15, but not for H/d >= 0.4 (11-17 %); at h = 2.5 dp, the default scheme's, the
        solitary wave keeps its crest within 0.4 % over 20 depths at d/dp = 30 (``scheme``).
        Wendland C2 at h = 1.3 dp is much worse (too few neighbours).
    boundary:
        Boundary particles (default dbc, one of dbc, mdbc, mdbc_slip; docs/formulation.md,
        "Boundary particles"). ``"dbc"`` is the dynamic boundary of Crespo et al. (2007):
        boundary densities follow the continuity equation, and the fluid stands off the wall
        by about a particle spacing. ``"mdbc"`` is the modified DBC of English et al. (2022):
        each boundary particle takes the density of the fluid at its ghost node, mirrored
        through the wall, extrapolated linearly back to it (never below rho0), and the
        no-slip velocity 2 v_wall - v_ghost in the fluid's viscous terms (continuity reads
        the wall's own); ``"mdbc_slip"`` the same density with the wall's own velocity in
        every term (English et al.'s choice; with ``alpha_boundary_factor = 0`` the walls are
        free-slip). Both hold the water on a beach (docs/formulation.md, "Which walls hold the
        water").
    integrator:
        Time integrator (default the scheme's: leapfrog (low_damping), symplectic (paper); one
        of symplectic, leapfrog; docs/formulation.md, "Time integration"). ``"symplectic"``
        is the symplectic position-Verlet predictor-corrector of DualSPHysics, two force
        evaluations per step; ``"leapfrog"``
        the kick-drift-kick (velocity Verlet) step with one force evaluation per step, the
        acceleration of a step's end kept for the next step's first kick (the viscosity and
        the continuity equation read the velocity predicted with the previous acceleration).
        Both are second order in the time step. Measured on the dam break (a = 1 m,
        dp = a/25, to T = 4.4; benches/integrators.py): front speed against Martin & Moyce
        +0.3 % (both) at cfl 0.2, 9.2k steps; leapfrog -0.1 % at 0.3 (6.2k steps), -2.6 % at
        0.4 (4.9k), blow-up at 0.5; symplectic -0.6, -0.5, -0.1 % at 0.3, 0.4, 0.5 (3.8k
        steps, 7.6k force evaluations). On the paper's tank with the default scheme (H/d = 0.3,
        d/dp = 12; benches/RESULTS.md) the leapfrog at cfl 0.3 gives the crests of the
        symplectic integrator at 0.2 within 0.06 % with a third of the force evaluations,
        hence the default.
    threads:
        Worker threads of the core (default None: all cores; else an integer in [1, 1024]).
    rho_min, rho_max:
        The fluid's density band, as fractions of rho0 (dimensionless, default None: the
        core's, 0.8 and 1.3; rho_min in (0, 1), rho_max above 1, so the band holds rho0;
        docs/formulation.md, "Health checks"). The one band of the run: that of the removal
        under ``density_out="remove"`` and of the health check's stop under ``"stop"``.
        Recorded in the output only when set.
    density_out:
        What becomes of a fluid particle whose density leaves the band
        [rho_min, rho_max] rho0, [800, 1300] kg/m^3 by default (default None: the core's,
        remove; one of remove, stop; docs/formulation.md, "Health checks"). ``"remove"`` takes
        it out of the run at the end of the step, as a particle that leaves the domain: it counts in
        ``n_lost`` (and so against ``max_lost_fraction``) and is logged with its time,
        position and density, as DualSPHysics does (RhopOut). ``"stop"`` leaves it in, and
        the health check stops the run at the next output time. The default scheme's
        breaking run at d/dp = 15 (H/d = 0.794, the exact paddle law) stops under "stop" at
        t = 9.42 s on one swash particle on the beach; under "remove" that particle is the
        run's only removal and the run completes its 10 s with the same break (x = 4.66 m,
        t = 2.86 s). Recorded in the output only when set.
    """

    scheme: str = default("scheme")
    alpha: float = default("alpha")
    alpha_boundary_factor: float = default("alpha_boundary_factor")
    # None: the scheme's (SCHEMES), set by _check_solver; never None after it
    delta: float = None  # type: ignore[assignment]
    viscosity: str = None  # type: ignore[assignment]
    nu: float = default("nu")
    laminar_alpha: float = default("laminar_alpha")
    shifting: float = default("shifting")
    shifting_surface_threshold: float = default("shifting_surface_threshold")
    coef_h: float = None  # type: ignore[assignment]
    coef_sound: float = default("coef_sound")
    cfl: float = None  # type: ignore[assignment]
    shepard_every: int = field(default=None, metadata={"note": "0 = off"})  # type: ignore[assignment]
    kernel: str = None  # type: ignore[assignment]
    boundary: str = default("boundary")
    integrator: str = None  # type: ignore[assignment]
    threads: int | None = None  # None: the core's 0, all cores
    # None: the core's defaults (the table's band; remove)
    rho_min: float | None = optional_field()
    rho_max: float | None = optional_field()
    density_out: str | None = optional_field()
    _from_scheme: tuple[str, ...] = field(default=(), init=False, repr=False, compare=False)
    """The settings that were left None and took the scheme's value (a replace() that changes
    the scheme gives them the new scheme's)."""

    def __post_init__(self) -> None:
        self._check_solver()  # the cases check their own parameters first, then call it

    def _check_solver(self) -> None:
        """Settings left None take their scheme's value; then every setting is checked."""
        scheme = check_parameter("scheme", self.scheme)
        taken = tuple(n for n in SCHEMES[scheme] if getattr(self, n) is None)
        for name in taken:
            self._set(name, SCHEMES[scheme][name])
        if taken:
            self._set("_from_scheme", taken)
        for f in dataclasses.fields(SolverOptions):
            # None stands for the core's default: threads' 0 (checked below), the band's,
            # density_out's
            if f.init and f.name != "threads" and not _unset_optional(self, f):
                value = check_parameter(f.name, getattr(self, f.name), f.metadata.get("note"))
                self._set(f.name, value)
        most = _spec("threads")["max"]
        if self.threads is not None and not (_is_int(self.threads) and 1 <= self.threads <= most):
            raise ValueError(
                f"threads must be None (all cores) or an integer in [1, {most:g}], got "
                f"{self.threads!r}"
            )

    def _set(self, name: str, value: Any) -> None:
        object.__setattr__(self, name, value)

    def boundary_layers(self) -> int:
        """Layers of boundary particles: enough to fill the kernel support 2h (at least 2)."""
        return max(2, math.ceil(2.0 * self.coef_h - 1e-9))


T = TypeVar("T", bound="SolverOptions")


def replace_checked(obj: T, changes: Mapping[str, Any], where: str = "overrides") -> T:
    """``dataclasses.replace`` that names unknown keys (with a suggestion) instead of TypeError."""
    check_keys(changes, parameter_names(type(obj)), where)
    unset = {n: None for n in getattr(obj, "_from_scheme", ()) if n not in changes}
    return dataclasses.replace(obj, **unset, **changes)
