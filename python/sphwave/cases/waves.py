"""Wave trains for the piston (``Case(wave=...)``, ``sphwave.waves``): regular waves, first or
second order, and irregular seas from a spectrum (docs/formulation.md, "Wave makers").

A description is checked when built (each parameter with its range) and against the tank's
depth when the case is (:meth:`Regular.check_depth`); :meth:`motion_spec` gives the core's
``harmonic`` piston: X_p(t) = r(t) sum_i a_i sin(omega_i t + phi_i), r a half-cosine ramp over
``ramp_periods`` periods (rust ``motion/harmonic_piston.rs``), with the stroke amplitudes a_i
from the piston transfer function H/S (:func:`sphwave.physics.wavemaker.piston_transfer`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ..options import case_attributes, check_positive, check_range
from ..physics import spectra
from ..physics.constants import GRAVITY
from ..physics.dispersion import wave_number
from ..physics.wavemaker import (
    madsen_second_order_stroke,
    piston_transfer,
    stokes_second_harmonic,
)

MICHE = 1.0 / 7.0
"""Miche's (1944) limiting steepness H/L = (1/7) tanh(kd) (dimensionless): a regular wave
steeper than this breaks."""

SPECTRA = ("jonswap", "pierson-moskowitz")
"""Names of the target spectra of :class:`Irregular` (:mod:`sphwave.physics.spectra`)."""

WAVE_TYPE_ATTR = "wave_type"
"""Global attribute of a wave-train run's file: "regular" or "irregular" (see
:func:`wave_type`); a solitary-wave run's file has none, as before wave trains existed."""

SOLITARY_ATTRS = ("wave_height", "H_over_d", "paddle")
"""The tank's parameters that describe its solitary wave only: a wave-train run's file leaves
them out (its wave is described by ``wave_type`` and ``train_*``, :meth:`Regular.attributes`)."""

REGULAR_UNITS = "train_height: m; train_period: s; train_second_order: 1; train_ramp_periods: 1"
"""Units of a regular train's attributes (``parameter_units`` of its file)."""

IRREGULAR_UNITS = (
    "train_hm0: m; train_tp: s; train_gamma: 1; train_spectrum: name; train_seed: 1; "
    "train_components: count; train_f_min: 1; train_f_max: 1; train_ramp_periods: 1"
)
"""Units of an irregular sea's attributes (``parameter_units`` of its file); f_min and f_max
are in units of the peak frequency 1/tp, ramp_periods in (peak) periods."""


def _spec(components: tuple[Any, ...], target: tuple[Any, Any], ramp: float) -> dict[str, Any]:
    """The core's ``harmonic`` motion of the paddle components (a_i, omega_i, phi_i), with the
    target wave (e_i (m), k_i (rad/m)) that active absorption compares the surface with (the
    core ignores it while absorption is off)."""
    amplitudes, omegas, phases = components
    return {
        "law": "harmonic",
        "amplitudes": [float(a) for a in amplitudes],
        "frequencies": [float(w) for w in omegas],
        "phases": [float(p) for p in phases],
        "ramp": float(ramp),
        "elevations": [float(e) for e in target[0]],
        "wave_numbers": [float(k) for k in target[1]],
    }


@dataclass(frozen=True, kw_only=True)
class Regular:
    """A regular wave train from the piston.

    height:
        Target wave height H (m, > 0, below Miche's limit H/L < (1/7) tanh(kd) at the tank's
        depth).
    period:
        Wave period T (s, > 0).
    second_order:
        Add Madsen's (1971) second-order stroke, which suppresses the free second harmonic
        (default False: first order).
    ramp_periods:
        Duration of the half-cosine ramp-up of the stroke, in periods (default 2, in (0, 100]).
    """

    height: float
    period: float
    second_order: bool = False
    ramp_periods: float = 2.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "height", check_positive("height", self.height))
        object.__setattr__(self, "period", check_positive("period", self.period))
        if not isinstance(self.second_order, bool):
            raise ValueError(f"second_order must be True or False, got {self.second_order!r}")
        ramp = check_range("ramp_periods", self.ramp_periods, 0.0, 100.0, lo_open=True)
        object.__setattr__(self, "ramp_periods", ramp)

    @property
    def omega(self) -> float:
        """Angular frequency 2 pi / T (rad/s)."""
        return 2.0 * math.pi / self.period

    @property
    def design_height(self) -> float:
        """Height the tank's walls are built for (m): H."""
        return self.height

    def check_depth(self, depth: float, gravity: float = GRAVITY) -> None:
        """Refuse a wave steeper than Miche's limit at this depth (m)."""
        k = wave_number(self.omega, depth, gravity)
        limit = MICHE * math.tanh(k * depth) * 2.0 * math.pi / k
        if self.height >= limit:
            raise ValueError(
                f"height must be below Miche's breaking limit H < (L/7) tanh(kd) = {limit:.4g} m "
                f"for period={self.period!r} s at depth={depth!r} m (L = {2 * math.pi / k:.4g} m), "
                f"got {self.height!r} m"
            )

    def paddle_components(self, depth: float, gravity: float = GRAVITY) -> tuple[list[float], ...]:
        """(stroke amplitudes a_i (m), angular frequencies omega_i (rad/s), phases phi_i
        (rad)) of the paddle: a_1 = H / (2 m1), m1 = H/S the transfer function at kd; with
        ``second_order``, Madsen's X2 at 2 omega, phase 0."""
        k = wave_number(self.omega, depth, gravity)
        amps = [self.height / (2.0 * piston_transfer(k * depth))]
        omegas, phases = [self.omega], [0.0]
        if self.second_order:
            amps.append(float(madsen_second_order_stroke(self.height, k, depth)))
            omegas.append(2.0 * self.omega)
            phases.append(0.0)
        return amps, omegas, phases

    def target_components(self, depth: float, gravity: float = GRAVITY) -> tuple[list[float], ...]:
        """(elevation amplitudes e_i (m), wave numbers k_i (rad/m)) of the wave the paddle
        components make by linear theory, eta = sum e_i cos(omega_i t + phi_i - k_i x) in
        front of the paddle (active absorption's target): H/2 at k; with ``second_order``,
        Stokes' bound harmonic a2 at 2k (Madsen's stroke leaves no free one)."""
        k = wave_number(self.omega, depth, gravity)
        elevations, wave_numbers = [0.5 * self.height], [float(k)]
        if self.second_order:
            elevations.append(float(stokes_second_harmonic(self.height, k, depth)))
            wave_numbers.append(2.0 * float(k))
        return elevations, wave_numbers

    def motion_spec(self, depth: float, gravity: float = GRAVITY) -> dict[str, Any]:
        """The core's motion spec of this wave's paddle in depth d (m)."""
        return _spec(
            self.paddle_components(depth, gravity),
            self.target_components(depth, gravity),
            self.ramp_periods * self.period,
        )

    def to_mapping(self) -> dict[str, Any]:
        """The description as a TOML-able mapping, read back by :func:`wave_from_mapping`."""
        return {"type": "regular", **asdict(self)}

    def attributes(self) -> dict[str, Any]:
        """The run file's global attributes of this train: ``wave_type`` = "regular" and
        ``train_height`` (m), ``train_period`` (s), ``train_second_order`` (1 or 0),
        ``train_ramp_periods`` (periods); units in :data:`REGULAR_UNITS`."""
        return _attributes(self.to_mapping())


@dataclass(frozen=True, kw_only=True)
class Irregular:
    """An irregular sea from a target spectrum, first order, reproducible from its seed.

    hm0:
        Spectral significant wave height Hm0 = 4 sqrt(m0) (m, > 0).
    tp:
        Peak period Tp (s, > 0).
    gamma:
        JONSWAP peak enhancement factor (dimensionless, default 3.3, in [1, 20]; ignored by
        ``"pierson-moskowitz"``).
    spectrum:
        ``"jonswap"`` (default) or ``"pierson-moskowitz"`` (:data:`SPECTRA`).
    seed:
        Seed of the random phases (an integer >= 0, default 0; numpy's default Generator, so
        the same seed gives the same sea on every machine).
    components:
        Number of frequencies (default 200, in [1, 5000]), equally spaced between ``f_min`` and
        ``f_max`` (the centres of equal bands; the sea repeats after 2 / df).
    f_min, f_max:
        Band of frequencies generated, in units of fp = 1/tp (dimensionless, defaults 0.5 and
        3.0, 0 < f_min < 1 < f_max <= 10).
    ramp_periods:
        Duration of the ramp-up, in peak periods (default 2, in (0, 100]).
    """

    hm0: float
    tp: float
    gamma: float = 3.3
    spectrum: str = "jonswap"
    seed: int = 0
    components: int = 200
    f_min: float = 0.5
    f_max: float = 3.0
    ramp_periods: float = 2.0

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "hm0", check_positive("hm0", self.hm0))
        set_(self, "tp", check_positive("tp", self.tp))
        lo, hi = spectra.GAMMA_RANGE
        set_(self, "gamma", check_range("gamma", self.gamma, lo, hi, lo_open=False))
        if self.spectrum not in SPECTRA:
            raise ValueError(f"spectrum must be one of {SPECTRA}, got {self.spectrum!r}")
        for name, lo_, hi_ in (("seed", 0, 2**63 - 1), ("components", 1, 5000)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise ValueError(f"{name} must be an integer in [{lo_}, {hi_}], got {value!r}")
            if not lo_ <= value <= hi_:
                raise ValueError(f"{name} must be an integer in [{lo_}, {hi_}], got {value!r}")
            set_(self, name, int(value))
        set_(self, "f_min", check_range("f_min", self.f_min, 0.0, 1.0, lo_open=True, hi_open=True))
        set_(self, "f_max", check_range("f_max", self.f_max, 1.0, 10.0, lo_open=True))
        set_(
            self,
            "ramp_periods",
            check_range("ramp_periods", self.ramp_periods, 0.0, 100.0, lo_open=True),
        )

    @property
    def design_height(self) -> float:
        """Height the tank's walls are built for (m): 2 Hm0 (above Goda's Hmax = 1.86 H1/3 of
        1,000 waves)."""
        return 2.0 * self.hm0

    def check_depth(self, depth: float, gravity: float = GRAVITY) -> None:
        """Nothing to refuse at any depth (a sea's steepest waves break, as in a flume)."""

    def frequencies(self) -> np.ndarray:
        """The component frequencies f_i (Hz): centres of ``components`` equal bands of
        [f_min, f_max] fp."""
        fp = 1.0 / self.tp
        df = (self.f_max - self.f_min) * fp / self.components
        return self.f_min * fp + (np.arange(self.components) + 0.5) * df

    def paddle_components(self, depth: float, gravity: float = GRAVITY) -> tuple[np.ndarray, ...]:
        """(stroke amplitudes a_i (m), omega_i (rad/s), phases phi_i (rad)): elevation
        amplitudes sqrt(2 S(f_i) df) (the deterministic-amplitude, random-phase sea), each
        divided by the transfer function m1(k_i d); phases uniform in [0, 2 pi) from
        numpy.random.default_rng(seed)."""
        f = self.frequencies()
        omega = 2.0 * np.pi * f
        k = wave_number(omega, depth, gravity)
        amps = self._elevations() / piston_transfer(k * depth)
        phases = np.random.default_rng(self.seed).uniform(0.0, 2.0 * np.pi, f.size)
        return amps, omega, phases

    def _elevations(self) -> np.ndarray:
        """Elevation amplitudes sqrt(2 S(f_i) df) (m) of the components."""
        f = self.frequencies()
        df = f[1] - f[0] if f.size > 1 else (self.f_max - self.f_min) / self.tp
        if self.spectrum == "jonswap":
            s = spectra.jonswap(f, self.hm0, self.tp, self.gamma)
        else:
            s = spectra.pierson_moskowitz(f, self.hm0, self.tp)
        return np.sqrt(2.0 * s * df)

    def target_components(self, depth: float, gravity: float = GRAVITY) -> tuple[np.ndarray, ...]:
        """(elevation amplitudes e_i (m), wave numbers k_i (rad/m)) of the sea by linear theory
        (active absorption's target)."""
        k = wave_number(2.0 * np.pi * self.frequencies(), depth, gravity)
        return self._elevations(), np.asarray(k, dtype=float)

    def motion_spec(self, depth: float, gravity: float = GRAVITY) -> dict[str, Any]:
        """The core's motion spec of this sea's paddle in depth d (m)."""
        return _spec(
            self.paddle_components(depth, gravity),
            self.target_components(depth, gravity),
            self.ramp_periods * self.tp,
        )

    def to_mapping(self) -> dict[str, Any]:
        """The description as a TOML-able mapping, read back by :func:`wave_from_mapping`."""
        return {"type": "irregular", **asdict(self)}

    def attributes(self) -> dict[str, Any]:
        """The run file's global attributes of this sea: ``wave_type`` = "irregular" and
        ``train_hm0`` (m), ``train_tp`` (s), ``train_gamma`` (1), ``train_spectrum``,
        ``train_seed``, ``train_components``, ``train_f_min`` and ``train_f_max`` (in units of
        1/tp), ``train_ramp_periods`` (peak periods); units in :data:`IRREGULAR_UNITS`."""
        return _attributes(self.to_mapping())


WAVES = {"regular": Regular, "irregular": Irregular}
"""The wave descriptions by the ``type`` of their mapping."""

UNITS = {"regular": REGULAR_UNITS, "irregular": IRREGULAR_UNITS}
"""Units of each train's attributes, by its ``wave_type``."""


def _attributes(mapping: dict[str, Any]) -> dict[str, Any]:
    kind = mapping.pop("type")
    out: dict[str, Any] = {WAVE_TYPE_ATTR: kind}
    for key, value in mapping.items():
        out[f"train_{key}"] = int(value) if isinstance(value, bool) else value
    return out


def train_attributes(attrs: dict[str, Any], wave: Regular | Irregular) -> dict[str, Any]:
    """A wave-train run's global attributes from its case's (``attrs``, in order): without
    :data:`SOLITARY_ATTRS`, with the train's :meth:`~Regular.attributes` after ``wave`` and
    their units appended to ``parameter_units`` (whose solitary entries are left out too)."""
    out: dict[str, Any] = {}
    for key, value in attrs.items():
        if key in SOLITARY_ATTRS:
            continue
        if key == "parameter_units" and isinstance(value, str):
            pairs = value.split("; ")
            kept = [p for p in pairs if p.split(":", 1)[0].strip() not in SOLITARY_ATTRS]
            value = "; ".join([*kept, UNITS[wave.attributes()[WAVE_TYPE_ATTR]]])
        out[key] = value
        if key == "wave":
            out.update(wave.attributes())
    return out


def wave_type(ds: Any) -> str:
    """The wave of a run's or a sweep's Dataset (or its attributes, a mapping): "regular" or
    "irregular" for a wave train (its ``wave_type`` attribute), else "solitary" (a
    solitary-wave run, whose file has no ``wave_type``); "mixed" for a sweep whose cases
    differ."""
    kind = getattr(ds, "attrs", ds).get(WAVE_TYPE_ATTR)
    if kind is None and WAVE_TYPE_ATTR in getattr(ds, "variables", {}):  # a sweep's cases differ
        kinds = {str(k) or "solitary" for k in np.asarray(ds[WAVE_TYPE_ATTR].values).ravel()}
        kind = kinds.pop() if len(kinds) == 1 else "mixed"
    return "solitary" if kind is None else str(kind)


def file_attributes(case: Any) -> dict[str, Any]:
    """The global attributes that record a case's parameters in its run's file
    (:func:`sphwave.options.case_attributes`; for a tank with a wave train,
    :func:`train_attributes` of them)."""
    attrs = case_attributes(case)
    wave = getattr(case, "wave", None)
    return attrs if wave is None else train_attributes(attrs, wave)


def require_solitary(ds: Any, what: str) -> None:
    """Refuse a wave-train run's Dataset (ValueError) in ``what``, a measure of a solitary
    wave against its theory."""
    kind = wave_type(ds)
    if kind != "solitary":
        raise ValueError(
            f"{what} measures a solitary wave against its theory; this run made a {kind} wave "
            "train (its attribute wave_type): read it with sphwave.analysis.waves (zero "
            "crossings, spectrum, reflection)"
        )


def wave_from_mapping(value: Any) -> Regular | Irregular:
    """A wave description from itself or from its mapping (``{"type": "regular", ...}``, as a
    case file's ``wave`` table)."""
    if isinstance(value, (Regular, Irregular)):
        return value
    if not isinstance(value, Mapping) or value.get("type") not in WAVES:
        raise ValueError(
            f"wave must be sphwave.waves.Regular(...), sphwave.waves.Irregular(...) or a table "
            f"with type = 'regular' or 'irregular', got {value!r}"
        )
    data = {k: v for k, v in value.items() if k != "type"}
    cls = WAVES[value["type"]]
    try:
        return cls(**data)
    except TypeError as err:
        raise ValueError(f"wave ({value['type']}): {err}") from None
