"""Solver parameters shared by every case (the tank and the dam break), and their checks."""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import json
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any, TypeVar

KERNELS = ("cubic", "wendland")
"""Smoothing kernels of the core: cubic spline (Monaghan & Lattanzio 1985) and Wendland C2."""

BYTES_PER_PARTICLE = 1024
"""Memory budget per particle (bytes): the core's state, its sort buffers and the Python side's
copies for measurements, rounded up. Used to refuse resolutions the machine cannot hold."""

BYTES_PER_CELL = 16
"""Memory per cell of the core's cell-linked list (bytes)."""

FORMULATION = (
    "2D WCSPH (docs/formulation.md): cubic spline or Wendland C2 kernel, Tait EOS (gamma=7), "
    "continuity density, Monaghan (1992) artificial viscosity, Shepard density filter, optional "
    "density diffusion (Molteni & Colagrossi 2009, Fourtakas et al. 2019), dynamic boundary "
    "particles (Crespo et al. 2007), symplectic position Verlet with variable CFL step, "
    "Goring (1978) piston"
)
"""One-line description of the numerical scheme, recorded in every output file."""


def check_positive(name: str, value: float) -> float:
    """``value`` as float if finite and > 0, else ValueError naming ``name``."""
    v = _as_float(name, value)
    if not v > 0.0 or not math.isfinite(v):
        raise ValueError(
            f"{name} must be a finite number > 0 (allowed range (0, inf)), got {value!r}"
        )
    return v


def check_range(
    name: str, value: float, lo: float, hi: float, *, lo_open: bool = True, hi_open: bool = False
) -> float:
    """``value`` as float if inside the interval lo..hi, else ValueError naming the range."""
    v = _as_float(name, value)
    ok_lo = v > lo if lo_open else v >= lo
    ok_hi = v < hi if hi_open else v <= hi
    if not (ok_lo and ok_hi and math.isfinite(v)):
        interval = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
        raise ValueError(f"{name} must be in {interval}, got {value!r}")
    return v


def check_output_multiple(
    name: str, value: float | None, output_interval: float, why: str, tol: float
) -> float | None:
    """``value`` (s) as float if None (off) or a whole multiple of ``output_interval`` (s), to
    relative tolerance ``tol``; else ValueError naming ``name`` and saying ``why`` (e.g.
    "snapshots are taken at output times")."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
        raise ValueError(f"{name} must be None (off) or a number of seconds > 0, got {value!r}")
    ratio = float(value) / output_interval
    if not math.isfinite(ratio) or round(ratio) < 1 or abs(ratio - round(ratio)) > tol * ratio:
        raise ValueError(
            f"{name} must be a whole multiple of output_interval={output_interval:g} s ({why}), "
            f"got {value!r}"
        )
    return float(value)


def _as_float(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{name} must be a number, got {value!r} ({type(value).__name__})")
    try:
        return float(value)
    except OverflowError:  # an int beyond the float range
        raise ValueError(
            f"{name} must be a finite number, got an integer of {int(value).bit_length()} bits"
        ) from None


MAX_SAMPLES = 10**7
"""Most output samples a run may take (duration / output_interval)."""

MAX_THREADS = 1024
"""Most worker threads the core accepts."""

MAX_SHEPARD_EVERY = 10**9
"""Largest Shepard interval in steps (larger would never filter in any run; use 0 for off)."""


def check_samples(duration: float, output_interval: float) -> None:
    """ValueError naming output_interval if the run would take more than MAX_SAMPLES samples."""
    n = duration / output_interval
    if not n <= MAX_SAMPLES:
        raise ValueError(
            f"output_interval={output_interval!r} s gives {n:.3g} samples over duration="
            f"{duration!r} s; at most {MAX_SAMPLES:.0e} are allowed: increase output_interval"
        )


def check_memory(n_particles: int, n_cells: int, what: str = "dp") -> None:
    """Refuse (ValueError naming ``what``) a run whose estimated memory exceeds what is free."""
    need = n_particles * BYTES_PER_PARTICLE + n_cells * BYTES_PER_CELL
    have = available_memory()
    if need > 0.8 * have:
        raise ValueError(
            f"{what} is too fine for this machine's memory: about {n_particles:,} particles and "
            f"{n_cells:,} cells would need about {need / 2**30:.1f} GiB, but only "
            f"{have / 2**30:.1f} GiB is available (allowed: at most 80 % of it); increase {what}"
        )


def available_memory() -> int:
    """Memory available to a new process (bytes): MemAvailable on Linux, else physical memory."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 2**34


def check_keys(names: Iterable[str], valid: Iterable[str], where: str) -> None:
    """ValueError for the first name not in ``valid``, suggesting the nearest valid one."""
    valid = sorted(valid)
    for name in names:
        if name not in valid:
            near = difflib.get_close_matches(name, valid, n=1, cutoff=0.5)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise ValueError(
                f"unknown key {name!r} in {where}{hint} (valid keys: {', '.join(valid)})"
            )


@dataclass(frozen=True, kw_only=True)
class SolverOptions:
    """Numerical parameters of the SPH solver (docs/formulation.md, "Options"), common to all cases.

    Parameters
    ----------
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
        the bed's boundary layer damps a solitary wave (see docs/validation.md).
    delta:
        Density diffusion coefficient of delta-SPH (Molteni & Colagrossi 2009, with the
        hydrostatic correction of Fourtakas et al. 2019; fluid pairs only) (dimensionless,
        default 0 = off, range [0, 1]; 0.1 is the usual value). The modern alternative to the
        Shepard filter: with it, ``shepard_every = 0`` is the usual choice.
    coef_h:
        Smoothing length over particle spacing, h = coef_h * dp (dimensionless, default 1.3,
        range [0.5, 3]).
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
        Courant number of the variable time step (dimensionless, default 0.2, range
        [0.01, 1]; below 0.01 a run would take 20 times the default's steps and more).
    shepard_every:
        Steps between Shepard density filters (default 30, at most 1e9; 0 turns the filter
        off).
    kernel:
        Smoothing kernel, ``"cubic"`` (cubic spline, default) or ``"wendland"`` (Wendland C2).
        Measured on the paper's tank (docs/validation.md): with the default cubic spline at
        h = 1.3 dp a solitary wave of H/d = 0.3 loses about 10 % of its crest from x = 2 to
        8 m at every d/dp from 15 to 40 (the loss does not fall with dp at fixed h/dp) and
        runs about 3 % slow. ``kernel="wendland", coef_h=2.0`` (about 1.5 times the work per
        simulated second: 2.4 times the neighbours, 0.65 times the steps) brings the celerity
        within 3 % at every H/d from 0.1 to 0.7 and the loss to 1-5 % for H/d <= 0.3 at
        d/dp = 15, but not for H/d >= 0.4 (11-17 %). Wendland C2 at h = 1.3 dp is much
        worse (too few neighbours).
    threads:
        Worker threads of the core (default None: all cores; else an integer in [1, 1024]).
    """

    alpha: float = 0.01
    alpha_boundary_factor: float = 1.0
    delta: float = 0.0
    coef_h: float = 1.3
    coef_sound: float = 10.0
    cfl: float = 0.2
    shepard_every: int = 30
    kernel: str = "cubic"
    threads: int | None = None

    def _check_solver(self) -> None:
        set_ = self._set
        set_("alpha", check_range("alpha", self.alpha, 0.0, 1.0, lo_open=False))
        set_(
            "alpha_boundary_factor",
            check_range(
                "alpha_boundary_factor", self.alpha_boundary_factor, 0.0, 10.0, lo_open=False
            ),
        )
        set_("delta", check_range("delta", self.delta, 0.0, 1.0, lo_open=False))
        set_("coef_h", check_range("coef_h", self.coef_h, 0.5, 3.0, lo_open=False))
        set_("coef_sound", check_range("coef_sound", self.coef_sound, 2.0, 100.0, lo_open=False))
        set_("cfl", check_range("cfl", self.cfl, 0.01, 1.0, lo_open=False))
        if (
            isinstance(self.shepard_every, bool)
            or not isinstance(self.shepard_every, int)
            or not (0 <= self.shepard_every <= MAX_SHEPARD_EVERY)
        ):
            raise ValueError(
                f"shepard_every must be an integer in [0, {MAX_SHEPARD_EVERY:.0e}] (0 = off), got "
                f"{self.shepard_every!r}"
            )
        if self.kernel not in KERNELS:
            raise ValueError(f"kernel must be one of {KERNELS}, got {self.kernel!r}")
        if self.threads is not None and (
            isinstance(self.threads, bool)
            or not isinstance(self.threads, int)
            or not (1 <= self.threads <= MAX_THREADS)
        ):
            raise ValueError(
                f"threads must be None (all cores) or an integer in [1, {MAX_THREADS}], got "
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
    return dataclasses.replace(obj, **changes)


def parameter_names(cls: type) -> list[str]:
    """Names of the init parameters of a case dataclass."""
    return [f.name for f in dataclasses.fields(cls) if f.init]


def case_hash(case: SolverOptions, exclude: Iterable[str] = ()) -> str:
    """SHA-256 (hex) of the case's type and every parameter but those in ``exclude``, after
    validation (so ``slope="1:10"`` and ``slope=5.71...`` degrees hash the same); floats by
    their exact ``repr``. Callers exclude what may differ between runs they treat as one: a
    sweep the thread count, a restart also the duration and the intervals."""
    skip = set(exclude)
    fields = {
        f.name: _canonical(getattr(case, f.name))
        for f in dataclasses.fields(case)
        if f.name not in skip
    }
    text = json.dumps({"type": type(case).__name__, **fields}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _canonical(value: Any) -> Any:
    if isinstance(value, float):
        return repr(value)  # exact, and NaN/inf safe
    if isinstance(value, (tuple, list)):
        return [_canonical(v) for v in value]
    return value


def case_attributes(obj: SolverOptions) -> dict[str, Any]:
    """Every parameter of a case as NetCDF-safe attribute values (None -> "none")."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if value is None:
            out[f.name] = "none"
        elif isinstance(value, bool):
            out[f.name] = int(value)
        elif isinstance(value, tuple):
            out[f.name] = [float(v) for v in value]
        else:
            out[f.name] = value
    return out
