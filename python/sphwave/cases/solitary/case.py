"""The propagation-only case: a solitary wave placed in a flat tank at t = 0, no paddle, no
beach (docs/formulation.md, "Initial state"): it separates the scheme's own damping from the
paddle's generation and the beach's reflection."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ...options import (
    SolverOptions,
    check_positive,
    check_range,
    optional_field,
    replace_checked,
)
from ...physics import solitary_exact
from ...physics.constants import GRAVITY, RHO0
from ...physics.solitary import (
    celerity_grimshaw,
    k_grimshaw,
    long_wave_speed,
    pressure_grimshaw,
    surface_grimshaw,
    velocity_grimshaw,
)
from ...physics.solitary_exact import MIN_H_OVER_D
from ..casefile import CaseFile, case_type
from ..limits import check_intervals, check_samples, check_size
from ..particles import FIXED, FLUID, Particles, combine, drop_fluid_near_boundary, tait_density
from ..particles import box_interface as box_walls
from ..particles import half_lattice as lattice
from ..probes import check_probes

MIN_PARTICLES_PER_DEPTH = 10
"""Fewest particles across the still-water depth (d/dp)."""

MAX_H_OVER_D = 0.6
"""Largest H/d accepted for ``theory="grimshaw"``: the third-order series' surface pressure,
O(eps^4), is 0.18 rho0 g H at H/d = 0.5 and grows fast beyond (Fenton 1972 carries the series
to ninth order for that)."""

MAX_H_OVER_D_EXACT = 0.78
"""Largest H/d accepted for ``theory="exact"`` (:mod:`sphwave.physics.solitary_exact`, which
computes up to 0.8): below the wave of greatest energy, about H/d = 0.78, beyond which the
solitary wave is unstable (Tanaka 1986, Phys. Fluids 29, 650-655) and short of the highest,
0.8332 (Williams 1981), whose crest is a 120 degree corner. The steady wave does not break;
the tank (2 d + H high) holds it."""

PLACEMENTS = ("lattice", "columns")
"""How :class:`SolitaryWave` places the fluid under the wave (its ``placement``)."""

THEORIES: dict[str, tuple[Callable[..., Any], ...]] = {
    "exact": (
        solitary_exact.surface_exact,
        solitary_exact.velocity_exact,
        solitary_exact.pressure_exact,
        solitary_exact.celerity_exact,
    ),
    "grimshaw": (surface_grimshaw, velocity_grimshaw, pressure_grimshaw, celerity_grimshaw),
}
"""The theories of the initial state, name -> (surface, velocity, pressure, celerity) of
:mod:`sphwave.physics.solitary_exact` (the fully nonlinear wave) and
:mod:`sphwave.physics.solitary` (Grimshaw's third order), with their signatures."""


def theory_celerity(
    theory: str, wave_height: float, depth: float, gravity: float = GRAVITY
) -> float:
    """Speed (m/s) of the solitary wave of height H (m) on depth d (m) of the ``theory``
    (a key of :data:`THEORIES`): what the measurements compare a run with."""
    if theory not in THEORIES:
        raise ValueError(f"theory must be one of {tuple(THEORIES)}, got {theory!r}")
    return float(THEORIES[theory][3](wave_height, depth, gravity))


WING = 3.0
"""Half-width of the wave in units of 1/alpha: sech^2(3) = 1 % of H (dimensionless)."""


@case_type("solitary")
@dataclass(frozen=True, kw_only=True)
class SolitaryWave(SolverOptions, CaseFile):
    """A solitary wave, fully nonlinear (``theory="exact"``, :mod:`sphwave.physics.solitary_exact`)
    or of Grimshaw's (1971) third order (``"grimshaw"``; Fenton 1972, J. Fluid Mech. 53,
    257-271; :mod:`sphwave.physics.solitary`), crest at ``x0`` at t = 0, running towards +x in
    a flat tank closed by fixed walls at x = 0 and x = :attr:`tank_length`, no paddle.

    Coordinates: x (m) from the left wall, z (m) up from the bed, still water at z = ``depth``.
    The tank is long enough that the crest travels ``travel`` depths from ``x0`` and its record
    at the last gauge (to WING / alpha behind the crest) is over before the reflection from the
    right wall arrives; what the start radiates backwards (at most sqrt(g d), slower than the
    wave) comes back from the left wall behind the crest, since x0 >= WING / alpha.

    All parameters are keyword-only; the solver's are documented in :class:`SolverOptions`.

    Parameters
    ----------
    H_over_d:
        Wave height over depth H/d (dimensionless, default 0.3, in [0.001, 0.78] for
        ``theory="exact"``, [0.001, 0.6] for ``"grimshaw"``).
    theory:
        Theory of the initial state (one of :data:`THEORIES`, default ``"exact"``):
        ``"exact"`` the steady solitary wave of the Euler equations to the solver's tolerance
        (Clamond & Dutykh 2013), ``"grimshaw"`` Grimshaw's third-order series, whose surface
        pressure is O((H/d)^4) (0.18 rho0 g H at H/d = 0.5): the placed wave sheds a tail.
        Surface, velocity, pressure and celerity (the default duration's) are the theory's;
        the tank's layout (x0, length) uses Grimshaw's width 1 / alpha for both.
    depth:
        Still-water depth d (m, default 0.3, > 0).
    dp:
        Initial particle spacing (m, default d/10 = 0.03, at least 10 particles per depth).
    x0:
        Crest position at t = 0 (m from the left wall, default None: 4 / alpha, where eta at
        the wall is 0.13 % of H; at least WING / alpha = 3 / alpha).
    travel:
        Travel of the crest the tank is built for, in depths (dimensionless, default 30, in
        [2, 1000]).
    duration:
        Simulated time (s, default None: the time the crest takes to travel ``travel``
        depths and WING / alpha more, its record's tail, at the theory's celerity, rounded up
        to 0.01 s); in (0, 1.5 times that].
    gauges:
        x of the gauges (m, default every 2 d from x0 + 2 d to x0 + travel d), each inside
        (0, tank_length).
    output_interval:
        Interval between samples (s, default 0.02, > 0, at most ``duration``).
    snapshot_interval, checkpoint_interval:
        As in :class:`~sphwave.Case` (s, default None: none).
    probes:
        Points (x, z) (m, default None: none) where velocity u, w (m/s) and pressure p (Pa)
        are recorded (see :class:`~sphwave.Case`), each inside the tank:
        0 < x < tank_length, 0 < z <= 2 depth + H.
    placement:
        How the fluid is placed under the wave (one of :data:`PLACEMENTS`, default
        ``"lattice"``): ``"lattice"`` the dp lattice's points below d + eta(x), whose columns
        hold whole dp (the surface a staircase: at H/dp = 3 the wave placed is 8 % high, 4 %
        wide and lacks the 4 % of its volume where eta < dp/2); ``"columns"`` each column of
        width dp holds n = round((d + eta) / dp) particles spaced (d + eta) / n, of mass
        rho0 dp (d + eta) / n, so that every column holds the wave's volume above it.
    """

    H_over_d: float = 0.3
    theory: str = "exact"
    depth: float = 0.3
    dp: float | None = None
    x0: float | None = None
    travel: float = 30.0
    duration: float | None = None
    gauges: Sequence[float] | None = None
    output_interval: float = 0.02
    snapshot_interval: float | None = field(default=None)
    checkpoint_interval: float | None = field(default=None)
    probes: Sequence[tuple[float, float]] | None = optional_field()
    placement: str = "lattice"

    def __post_init__(self) -> None:
        set_ = self._set
        if self.theory not in THEORIES:
            raise ValueError(f"theory must be one of {tuple(THEORIES)}, got {self.theory!r}")
        if self.placement not in PLACEMENTS:
            raise ValueError(
                f"placement must be one of {PLACEMENTS} (how the fluid is placed under the "
                f"wave), got {self.placement!r}"
            )
        top = MAX_H_OVER_D_EXACT if self.theory == "exact" else MAX_H_OVER_D
        ratio = check_range("H_over_d", self.H_over_d, MIN_H_OVER_D, top, lo_open=False)
        set_("H_over_d", ratio)
        set_("depth", check_positive("depth", self.depth))
        set_("travel", check_range("travel", self.travel, 2.0, 1000.0, lo_open=False))
        set_("dp", self.depth / MIN_PARTICLES_PER_DEPTH if self.dp is None else self.dp)
        set_("dp", check_positive("dp", self.dp))
        if self.depth / self.dp < MIN_PARTICLES_PER_DEPTH - 1e-9:
            raise ValueError(
                f"dp={self.dp!r} m is too coarse: allowed dp <= depth/{MIN_PARTICLES_PER_DEPTH} "
                f"= {self.depth / MIN_PARTICLES_PER_DEPTH:g} m"
            )
        alpha = float(k_grimshaw(self.wave_height, self.depth))
        if self.x0 is None:
            set_("x0", 4.0 / alpha)
        set_("x0", check_range("x0", self.x0, WING / alpha, math.inf, lo_open=False))
        natural = (self.travel * self.depth + WING / alpha) / self.celerity
        if self.duration is None:
            set_("duration", math.ceil(natural / 0.01) * 0.01)
        set_("duration", check_range("duration", self.duration, 0.0, 1.5 * natural, lo_open=True))
        set_("output_interval", check_positive("output_interval", self.output_interval))
        if self.output_interval > self.duration:
            raise ValueError(
                f"output_interval must be in (0, duration={self.duration:g}] s, got "
                f"{self.output_interval!r}"
            )
        set_("gauges", self._checked_gauges())
        length, top = self.tank_length, 2.0 * self.depth + self.wave_height
        set_(
            "probes",
            check_probes(
                self.probes,
                lambda x, z: 0.0 < x < length and 0.0 < z <= top,
                f"the tank: 0 < x < tank_length = {length:g} m and 0 < z <= 2 depth + H = "
                f"{top:g} m",
            ),
        )
        check_intervals(self)
        self._check_solver()
        check_samples(self.duration, self.output_interval)
        sizes = f"depth={self.depth!r}, tank_length={self.tank_length:g}, dp={self.dp!r} (m)"
        check_size(self._estimate_counts, sizes)

    def _checked_gauges(self) -> tuple[float, ...]:
        d = self.depth
        if self.gauges is None:
            n = int(math.floor(self.travel / 2.0 + 1e-9))
            return tuple(self.x0 + 2.0 * d * (i + 1) for i in range(n))
        if isinstance(self.gauges, (str, bytes)) or not isinstance(self.gauges, Sequence):
            raise ValueError(f"gauges must be a sequence of x positions in m, got {self.gauges!r}")
        out = []
        for i, g in enumerate(self.gauges):
            out.append(
                check_range(f"gauges[{i}]", g, 0.0, self.tank_length, lo_open=True, hi_open=True)
            )
        if not out:
            raise ValueError("gauges must hold at least one x position (m), got none")
        return tuple(out)

    def _estimate_counts(self) -> tuple[int, int]:
        n = self.tank_length * (self.depth * 1.2 + 3 * self.boundary_layers() * self.dp)
        xmin, xmax, zmin, zmax = self.domain
        return int(n / self.dp**2), int((xmax - xmin) * (zmax - zmin) / (2 * self.h) ** 2)

    def replace(self, **changes: Any) -> SolitaryWave:
        """A copy with some parameters changed (unknown names raise ValueError); a derived
        default (dp, x0, duration, gauges) is recomputed unless given."""
        base = {k: None for k in ("x0", "duration", "gauges") if k not in changes}
        return replace_checked(self, {**base, **changes})

    @property
    def wave_height(self) -> float:
        """H = H_over_d * depth (m)."""
        return self.H_over_d * self.depth

    @property
    def celerity(self) -> float:
        """The wave's celerity (m/s) of the case's ``theory`` (:func:`theory_celerity`)."""
        return theory_celerity(self.theory, self.wave_height, self.depth)

    @property
    def tank_length(self) -> float:
        """Inner length L (m): x0 + travel d + 2 WING / alpha, rounded up to a multiple of dp:
        the right wall's mirror image of the crest stays WING / alpha beyond the last gauge
        until the crest is WING / alpha past it."""
        alpha = float(k_grimshaw(self.wave_height, self.depth))
        assert self.x0 is not None and self.dp is not None
        length = self.x0 + self.travel * self.depth + 2.0 * WING / alpha
        return math.ceil(length / self.dp - 1e-9) * self.dp

    @property
    def c0(self) -> float:
        """Numerical sound speed c0 = coef_sound sqrt(g d) (m/s)."""
        return self.coef_sound * long_wave_speed(self.depth)

    @property
    def h(self) -> float:
        """Smoothing length h = coef_h dp (m)."""
        assert self.dp is not None
        return self.coef_h * self.dp

    @property
    def domain(self) -> tuple[float, float, float, float]:
        """Box (xmin, xmax, zmin, zmax) in m: the tank with margins M = max(10 h, d/2)."""
        assert self.dp is not None
        wall = self.boundary_layers() * self.dp
        margin = max(10 * self.h, 0.5 * self.depth)
        top = 2.0 * self.depth + self.wave_height
        return (-wall - margin, self.tank_length + wall + margin, -wall - margin, top + margin)


def solitary_particles(case: SolitaryWave, wave: bool = True) -> Particles:
    """Bed and end walls (fixed), and the fluid on the dp lattice below eta(x): cell centres
    with z < d + eta(x), velocities, pressure and Tait density of the case's ``theory``; the
    boundary particles take the same pressure formula at their positions (clipped at 0; zero
    above the surface). ``wave=False``: the same tank with still water at rest (eta = 0,
    hydrostatic), the reference for the energy diagnostic's test."""
    assert case.dp is not None and case.x0 is not None
    dp, layers, length = case.dp, case.boundary_layers(), case.tank_length
    d, height, top = case.depth, case.wave_height if wave else 0.0, 2.0 * case.depth
    surface, velocity, pressure_of, _ = THEORIES[case.theory if wave else "grimshaw"]
    xs = lattice(-layers * dp, length + layers * dp, dp)
    zs = lattice(0.0, top, dp)
    bx, bz = [], []
    for k in range(1, layers + 1):
        off = (k - 0.5) * dp
        bx += [xs, np.full(zs.size, -off), np.full(zs.size, length + off)]
        bz += [np.full(xs.size, -off), zs, zs]
    columns = lattice(0.0, length, dp)
    wall_x, wall_z = np.concatenate(bx), np.concatenate(bz)
    level = d + surface(columns, height, d, case.x0)
    spacing: Any = None
    if case.placement == "columns" and wave:
        fx, fz, spacing = column_fluid(columns, level, dp)
    else:
        fx, fz = np.meshgrid(columns, lattice(0.0, d + height, dp), indexing="ij")
        wet = fz < level[:, None]
        fx, fz = drop_fluid_near_boundary(fx[wet], fz[wet], wall_x, wall_z, dp)
    p = combine([(fx, fz, FLUID, -1), (wall_x, wall_z, FIXED, -1)], dp, case.domain)
    if spacing is not None:  # else every particle rho0 dp^2 (Particles.mass)
        p.masses = np.concatenate([RHO0 * dp * spacing, np.full(wall_x.size, RHO0 * dp**2)])
    below = p.z <= d + surface(p.x, height, d, case.x0)
    pressure = np.zeros(p.x.size)
    pressure[below] = pressure_of(p.x[below], p.z[below], height, d, RHO0, case.x0)
    p.rho = tait_density(np.maximum(pressure, 0.0), case.c0)
    fluid = p.kind == FLUID
    u, w = velocity(p.x[fluid], p.z[fluid], height, d, case.x0)
    p.vx, p.vz = np.zeros(p.x.size), np.zeros(p.x.size)
    p.vx[fluid], p.vz[fluid] = u, w
    p.set_walls(p.kind == FIXED, box_walls(length, top))
    return p


def column_fluid(columns: Any, level: Any, dp: float) -> tuple[Any, Any, Any]:
    """Fluid points of the ``"columns"`` placement: in the column at x = ``columns[i]`` (m),
    n = round(level / dp) points at z = (k + 1/2) level / n, k = 0 .. n-1, for the water
    level ``level[i]`` = d + eta (m) above the bed; returns x, z and each point's vertical
    spacing level / n (m), so that the column's particles of mass rho0 dp (level / n) hold
    its volume level dp exactly."""
    columns, level = np.asarray(columns, dtype=float), np.asarray(level, dtype=float)
    count = np.maximum(np.rint(level / dp), 1.0).astype(np.int64)
    column = np.repeat(np.arange(columns.size), count)
    k = np.arange(column.size) - np.repeat(np.cumsum(count) - count, count)
    spacing = level[column] / count[column]
    return columns[column], (k + 0.5) * spacing, spacing
