"""The wave-tank case: a validated, immutable description of one numerical experiment."""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ...errors import BreakingWaveWarning
from ...io.checkpoint import check_checkpoint_interval
from ...io.snapshots import check_snapshot_interval
from ...options import (
    SolverOptions,
    check_keys,
    check_positive,
    optional_field,
    parameter_names,
    replace_checked,
)
from ...physics import beach, paddle
from ...physics.beach import BREAKING_LIMIT
from ...physics.constants import GRAVITY
from ...physics.solitary import long_wave_speed
from ..casefile import CaseFile, case_type, load_case
from ..limits import check_samples, check_settle
from ..waves import Irregular, Regular, wave_from_mapping
from . import checks
from .absorber import Awas, DampingZone, absorber_from_mapping, absorption_from_mapping
from .geometry import parse_slope

MIN_PARTICLES_PER_DEPTH = 10
"""Fewest particles across the still-water depth the tank accepts (d/dp)."""

PADDLE_LAWS = paddle.LAWS
"""Piston wave-maker laws (:mod:`sphwave.physics.paddle`): Goring (1978), the Rayleigh type of
Guizien & Barthelemy (2002) and Goring's method with the fully nonlinear wave."""

PADDLE_DEFAULTS = {"low_damping": "exact", "paper": "goring"}
"""The piston law a case takes when ``paddle`` is not given, by ``scheme``: the exact law with
the default scheme (its wave is the steady one that the scheme keeps: docs/validation.md), and
the paper's own, Goring's, with the paper's scheme, so that ``scheme="paper"`` reproduces the
paper as published."""


@case_type("tank")
@dataclass(frozen=True, kw_only=True)
class Case(SolverOptions, CaseFile):
    """A solitary wave made by a piston (the exact, Goring or Rayleigh law) in a 2D tank with a
    flat bed and a plane beach (or a vertical end wall), optionally a damping zone in front of
    it.

    Coordinates: x (m) along the tank, x = 0 at the paddle's rest position; z (m) up, z = 0 on
    the flat bed, still water at z = ``depth``. The bed is flat from the back wall (behind the
    paddle) to x = ``flat_length``, then the beach rises at ``slope``, crosses still water at the
    shoreline and goes on to a crest above the largest expected run-up (:attr:`crest_z`).

    All parameters are keyword-only; the solver's are documented in :class:`SolverOptions`.

    Parameters
    ----------
    depth:
        Still-water depth d (m, default 0.3, > 0).
    wave_height:
        Target solitary-wave height H (m, default None: H_over_d * depth, > 0). Give this or
        ``H_over_d``; with neither, H/d is 0.3. Above H/d = 0.78 a
        :class:`BreakingWaveWarning` is issued and the case still runs (above 0.8 with a
        first-order ``paddle`` law only).
    H_over_d:
        Relative wave height H/d (dimensionless, default None: 0.3 unless ``wave_height`` is
        given, > 0), an alternative to ``wave_height``.
    flat_length:
        Length of the flat bed from the paddle's rest position to the toe of the beach (m,
        default 9.7, > 0).
    slope:
        Beach angle beta (degrees, default 45, > 0 and at most 90); a ratio string
        "rise:run" such as "1:10" is accepted and stored as degrees. 90 is a vertical end
        wall at x = ``flat_length`` (a flat tank; ``runup`` is then NaN).
    dp:
        Initial particle spacing (m, default 0.02, > 0, at least 10 particles across ``depth``
        and few enough particles for the machine's memory). The default, d/dp = 15 at the
        default depth, runs the default case (scheme low_damping, leapfrog at CFL 0.3, the
        exact paddle law) with 10,378 particles in 13.6k steps (90 s of CPU time on 2
        threads, 143 s of wall at load 10, 2026-12-17) and measures a crest (largest sample)
        of 0.091 m at x = 1 m, 0.089 m at x = 8 m for H = 0.09 m, and a run-up of 0.196 m
        (Synolakis' law: 0.188 m). The paper's scheme (and law): 9,165 particles, 35k steps,
        265 s of CPU time, crest 0.094 m at 1 m and 0.082 m at 9 m, run-up 0.189 m.
    duration:
        Simulated time (s, default 10, > 0).
    gauges:
        x positions of the wave gauges (m, default every 1 m along the flat); each must lie in
        the wet tank, 0 < x < shoreline.
    output_interval:
        Interval between samples of the gauges, run-up and paddle (s, default 0.05, > 0 and at
        most ``duration``).
    snapshot_interval:
        Interval between particle snapshots (s, default None: none), a whole multiple of
        ``output_interval``; they are written beside the output file (see
        :mod:`sphwave.io.snapshots`).
    checkpoint_interval:
        Interval between checkpoints of the run's full state (s of simulated time, default
        None: none), a whole multiple of ``output_interval``; written beside the output file
        (``run.nc`` -> ``run.ckpt``) and at the end of the run, for ``simulate(restart=...)``
        (see :mod:`sphwave.run.restart`).
    paddle:
        Piston law (default None: the scheme's, :data:`PADDLE_DEFAULTS`: ``"exact"`` with
        the default scheme, ``"goring"`` with ``scheme="paper"``; one of :data:`PADDLE_LAWS`):
        ``"exact"`` (Goring's method with the fully nonlinear solitary wave of Clamond &
        Dutykh 2013: the paddle displaces the exact wave's volume flux; H/d in [0.001, 0.8]),
        ``"goring"`` (Goring 1978, first order, the paper's) or ``"rayleigh"`` (Guizien &
        Barthelemy 2002: Rayleigh's shape parameter k = sqrt(3H / (4 d^2 (d + H))), which
        keeps more amplitude at large H/d). Above H/d = 0.8 give a first-order law.
    probes:
        Points (x, z) (m) where velocity u, w (m/s) and pressure p (Pa) are recorded at every
        output time (variables ``probe_u``, ``probe_w``, ``probe_p`` along a ``probe``
        dimension; :mod:`sphwave.cases.probes`), e.g. ``[(4.0, 0.15)]``; default None: none.
        Each must lie in the tank, 0 < x < the beach's crest, above the bed and at most
        :attr:`crest_z`; NaN where the point is dry (fluid fraction below 0.5).
    settle:
        Settling time before t = 0 (s, default None: none; else in (0, 100]): the still
        water runs this long with every boundary held still, 0.8 of it under the scheme
        (the lattice rearranges), the rest with artificial viscosity alpha = 1, and the run
        starts at rest from where it settled (:mod:`sphwave.run.settle`); the output's
        attribute ``settle_residual`` is the largest fluid speed at its end (m/s).
    wave:
        A wave train instead of the solitary wave (default None: the solitary wave of
        ``wave_height`` by the ``paddle`` law): ``sphwave.waves.Regular(height=..., period=...)``
        or ``sphwave.waves.Irregular(hm0=..., tp=...)`` (:mod:`sphwave.cases.waves`), or its
        table (``{type = "regular", height = 0.04, period = 1.2}`` in a case file). The paddle
        then moves as the wave's ramped sum of sinusoids; ``wave_height``, ``H_over_d`` and
        ``paddle`` describe the solitary wave only and are not used (the tank's walls are
        built for the wave's own height); the run's file records the train instead
        (``wave_type`` and ``train_*`` attributes, :func:`sphwave.cases.waves.train_attributes`).
    absorber:
        A damping zone over the end of the flat (default None: none):
        ``sphwave.DampingZone(length=..., strength=10)`` (:mod:`sphwave.cases.tank.absorber`),
        or its table (``{type = "damping_zone", length = 2.0}``); fluid velocities are relaxed
        towards zero from x = flat_length - length (not at all) to x = flat_length (at the
        full ``strength``) and beyond (Altomare et al. 2017; docs/formulation.md, "Wave
        makers"). With ``slope=90``: a flat tank with an absorbing end.
    absorption:
        Active absorption at the paddle (default None: none): ``"awas"``, or
        ``sphwave.Awas(gain="matched", gauge_distance=2, drift_time=10)`` for other settings
        (:class:`sphwave.cases.tank.absorber.Awas`), or its table (``{type = "awas"}``); the
        paddle's velocity is corrected from the surface measured in front of it so that waves
        coming back from the beach or the end wall leave the tank (Schaffer & Klopman 2000;
        docs/formulation.md, "Active absorption"). Needs a wave train (``wave``); the output's
        ``paddle_x`` and ``paddle_u`` include the correction.
    """

    depth: float = 0.3
    wave_height: float | None = None
    H_over_d: float | None = None
    flat_length: float = 9.7
    slope: float | str = 45.0
    dp: float = 0.02
    duration: float = 10.0
    gauges: Sequence[float] | None = None
    output_interval: float = 0.05
    snapshot_interval: float | None = None
    checkpoint_interval: float | None = None
    paddle: str = None  # type: ignore[assignment]  # None: the scheme's (PADDLE_DEFAULTS)
    probes: Sequence[tuple[float, float]] | None = optional_field()
    settle: float | None = optional_field()
    wave: Regular | Irregular | None = optional_field()
    absorber: DampingZone | None = optional_field()
    absorption: Awas | None = optional_field()

    def __post_init__(self) -> None:
        set_ = self._set
        d = check_positive("depth", self.depth)
        set_("depth", d)
        if self.wave is not None:
            set_("wave", wave_from_mapping(self.wave))
            self.wave.check_depth(d)  # type: ignore[union-attr]
        if self.wave_height is None and self.H_over_d is None:
            set_("H_over_d", 0.3)
        if self.wave_height is None:
            ratio = check_positive("H_over_d", self.H_over_d)  # type: ignore[arg-type]
            set_("wave_height", ratio * d)
        else:
            height = check_positive("wave_height", self.wave_height)
            if self.H_over_d is not None:
                ratio = check_positive("H_over_d", self.H_over_d)
                if not math.isclose(ratio * d, height, rel_tol=1e-9):
                    raise ValueError(
                        f"wave_height={height!r} m and H_over_d={ratio!r} disagree at "
                        f"depth={d!r} m; give only one of them"
                    )
            set_("wave_height", height)
        set_("H_over_d", self.height / d)
        set_("flat_length", check_positive("flat_length", self.flat_length))
        set_("slope", parse_slope(self.slope))
        if self.absorber is not None:
            set_("absorber", absorber_from_mapping(self.absorber))
            self.absorber.check_tank(self.flat_length)  # type: ignore[union-attr]
        dp = check_positive("dp", self.dp)
        set_("dp", dp)
        if self.absorption is not None:
            set_("absorption", absorption_from_mapping(self.absorption, self.wave is not None))
        if d / dp < MIN_PARTICLES_PER_DEPTH - 1e-9:
            raise ValueError(
                f"dp={dp!r} m is too coarse for depth={d!r} m: it gives {d / dp:.1f} particles "
                f"across the depth; allowed dp <= depth/{MIN_PARTICLES_PER_DEPTH} = "
                f"{d / MIN_PARTICLES_PER_DEPTH:g} m"
            )
        set_("duration", check_positive("duration", self.duration))
        interval = check_positive("output_interval", self.output_interval)
        if interval > self.duration:
            raise ValueError(
                f"output_interval must be in (0, duration={self.duration:g}] s, got {interval!r}"
            )
        set_("output_interval", interval)
        set_(
            "snapshot_interval",
            check_snapshot_interval(self.snapshot_interval, interval, self.duration),
        )
        set_("checkpoint_interval", check_checkpoint_interval(self.checkpoint_interval, interval))
        self._check_solver()
        set_("paddle", self._checked_paddle())
        if self.absorption is not None:
            self.absorption.check_tank(self.h, self.flat_length)  # type: ignore[union-attr]
        check_samples(self.duration, interval)
        checks.size(self)
        set_("gauges", checks.gauges(self))
        set_("probes", checks.probes(self))
        set_("settle", check_settle(self.settle))
        if self.wave is None and self.height / d > BREAKING_LIMIT:
            warnings.warn(
                f"H/d = {self.height / d:.3g} is above McCowan's limit {BREAKING_LIMIT}: a "
                "solitary wave of that height cannot exist and will break; running it anyway",
                BreakingWaveWarning,
                stacklevel=4,  # the caller of Case(...), through case_type's check
            )

    def _checked_paddle(self) -> str:
        """The piston law: the one given, or the scheme's (:data:`PADDLE_DEFAULTS`), which a
        replace() that changes the scheme then takes anew."""
        if self.paddle is not None:
            return checks.paddle_law(self, self.paddle, None)
        self._set("_from_scheme", (*self._from_scheme, "paddle"))
        return checks.paddle_law(self, PADDLE_DEFAULTS.get(self.scheme, "exact"), self.scheme)

    # -- derived quantities -------------------------------------------------------------------
    @property
    def height(self) -> float:
        """Target wave height H (m)."""
        return float(self.wave_height)  # type: ignore[arg-type]

    @property
    def tan_beta(self) -> float:
        """Tangent of the beach angle (dimensionless)."""
        return math.tan(math.radians(float(self.slope)))

    @property
    def shoreline_x(self) -> float:
        """x of the still-water shoreline on the beach (m)."""
        return self.flat_length + self.depth / self.tan_beta

    @property
    def breaks(self) -> bool:
        """Whether the wave is expected to break: H/d > 0.78, or Grilli's S0 < 0.37
        (:func:`sphwave.physics.beach.breaks`)."""
        return beach.breaks(float(self.H_over_d), self.tan_beta)  # type: ignore[arg-type]

    @property
    def runup_estimate(self) -> float:
        """Expected maximum run-up R above still water (m), from Synolakis (1987)
        (:func:`sphwave.physics.beach.runup_estimate`)."""
        ratio = float(self.H_over_d)  # type: ignore[arg-type]
        return beach.runup_estimate(ratio, self.tan_beta, self.depth)

    @property
    def crest_z(self) -> float:
        """Height of the beach crest, back wall and paddle tops (m): d + max(2H, 1.5 R), H the
        wave's design height with a wave train (:attr:`wave`), R Synolakis' run-up of a
        solitary wave of that height."""
        if self.wave is None:
            rise = max(2.0 * self.height, 1.5 * self.runup_estimate)
        else:
            h = self.wave.design_height
            rise = max(
                2.0 * h, 1.5 * beach.runup_estimate(h / self.depth, self.tan_beta, self.depth)
            )
        return self.depth + math.ceil(rise / self.dp) * self.dp

    @property
    def c0(self) -> float:
        """Numerical sound speed c0 = coef_sound sqrt(g d) (m/s)."""
        return self.coef_sound * long_wave_speed(self.depth)

    @property
    def h(self) -> float:
        """Smoothing length h = coef_h dp (m)."""
        return self.coef_h * self.dp

    @property
    def stroke(self) -> float:
        """Paddle stroke (m): sqrt(16 H d / 3) for Goring, sqrt(16 H (d + H) / 3) for Rayleigh
        (:func:`sphwave.physics.paddle.stroke`); with a wave train, the bound 2 sum abs(a_i) of its
        stroke amplitudes."""
        if self.wave is None:
            return paddle.stroke(self.paddle, self.height, self.depth)
        return 2.0 * self.paddle_backstroke

    @property
    def paddle_backstroke(self) -> float:
        """How far the paddle can move behind its rest position (m): 0 for the solitary wave,
        sum abs(a_i) for a wave train (the back wall stands that much further back)."""
        if self.wave is None:
            return 0.0
        amplitudes = self.wave.paddle_components(self.depth)[0]
        return float(sum(abs(a) for a in amplitudes))

    @property
    def paddle_drift_room(self) -> float:
        """How much further back the active absorption can take the paddle (m): its stroke
        limit ``max_drift``, 0 without absorption."""
        absorption = self.absorption
        return 0.0 if absorption is None else absorption.max_drift  # type: ignore[union-attr]

    def motion_spec(self) -> dict[str, Any]:
        """The core's motion spec of the paddle: the solitary wave's law, or the wave train's
        ramped sum of sinusoids."""
        if self.wave is None:
            return paddle.motion_spec(self.paddle, self.height, self.depth, GRAVITY)
        return self.wave.motion_spec(self.depth, GRAVITY)

    # -- construction -------------------------------------------------------------------------
    def replace(self, **changes: Any) -> Case:
        """A copy with some parameters changed (unknown names raise ValueError).

        Changing ``depth`` alone keeps ``wave_height`` (m) and recomputes H/d; give ``H_over_d``
        to keep the ratio instead.
        """
        changes = dict(changes)
        check_keys(changes, parameter_names(Case), "overrides")
        if "H_over_d" in changes and "wave_height" not in changes:
            changes["wave_height"] = None
        elif "H_over_d" not in changes:
            changes["H_over_d"] = None
        if "gauges" not in changes and self.gauges == checks.default_gauges(self.flat_length):
            changes["gauges"] = None  # default gauges follow the new geometry
        return replace_checked(self, changes)

    @classmethod
    def paper(cls, H_over_d: float = 0.3, **overrides: Any) -> Case:
        """The paper's non-breaking tank: d = 0.3 m, 9.7 m flat, 45 degree beach, 10 s.

        ``H_over_d`` is the relative wave height (0.1 ... 0.7 in the paper); ``overrides`` change
        any other parameter.
        """
        base: dict[str, Any] = dict(depth=0.3, flat_length=9.7, slope=45.0, duration=10.0)
        base.update(overrides)
        check_keys(base, parameter_names(cls), "overrides")
        return cls(H_over_d=H_over_d, **base)

    @classmethod
    def paper_breaking(cls, H_over_d: float = 0.794, **overrides: Any) -> Case:
        """The paper's breaking cases on a 1:10 beach, d = 0.3 m.

        ``H_over_d`` 0.794 (flat 2 m, breaking near x = 4 m) or 2.0 (flat 1 m, above the solitary
        limit: it breaks at once, with a warning; no solitary wave exists there, so the paddle
        takes Goring's first-order law unless ``paddle`` is given). Gauges default to every
        1 m up to the shoreline (x = 1 ... 4 m and 1 ... 3 m). ``overrides`` change any other
        parameter.
        """
        flats = {0.794: 2.0, 2.0: 1.0}
        flat = next((f for r, f in flats.items() if math.isclose(H_over_d, r)), None)
        if flat is None:
            raise ValueError(
                f"H_over_d for paper_breaking must be 0.794 or 2.0 (the paper's two cases), got "
                f"{H_over_d!r}; use Case(...) with slope='1:10' for others"
            )
        base: dict[str, Any] = dict(depth=0.3, flat_length=flat, slope="1:10", duration=10.0)
        if flat == 1.0:
            base["paddle"] = "goring"
        base.update(overrides)
        if "gauges" not in base:  # every 1 m up to the shoreline, over the beach too
            shore = base["flat_length"] + base["depth"] / math.tan(
                math.radians(parse_slope(base["slope"]))
            )
            base["gauges"] = [float(x) for x in range(1, math.ceil(shore)) if x < shore]
        check_keys(base, parameter_names(cls), "overrides")
        return cls(H_over_d=H_over_d, **base)

    @classmethod
    def from_toml(cls, path: str | Path) -> Case:
        """Read a case from a TOML file whose top-level keys are the parameters of Case."""
        case = load_case(path)
        if not isinstance(case, cls):
            raise ValueError(f"{path} describes a {type(case).__name__}, not a {cls.__name__}")
        return case
