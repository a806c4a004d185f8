"""Absorption in the tank: the absorbing end (``Case(absorber=...)``), a damping zone in front of
the end of the flat, as an alternative to a beach (docs/formulation.md, "Wave makers"); and the
active absorption at the paddle (``Case(absorption="awas")``, :class:`Awas`; docs/formulation.md,
"Active absorption").

:class:`DampingZone` is the velocity relaxation of Altomare et al. (2017), Coastal Eng. 127,
37-54 (DualSPHysics' damping zone), computed by the core (rust ``solver/damping_zone.rs``): at
the end of every step each fluid particle's velocity is multiplied by
max(0, 1 - dt beta f(x)), f = ((x - x0) / (x1 - x0))^2 rising from 0 at the zone's start
x0 = flat_length - length to 1 at its end x1 = flat_length, and 1 beyond (over the beach, if
any). With ``slope=90`` the tank is flat and ends in a vertical wall at x = flat_length: a flat
tank with an absorbing end.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

from ...options import (
    check_parameter,
    check_positive,
    check_range,
    default,
    interval_text,
    setting_range,
)


@dataclass(frozen=True, kw_only=True)
class DampingZone:
    """A damping zone over the last ``length`` metres of the flat bed, ending at x = flat_length.

    length:
        Length of the zone (m, > 0 and at most the tank's ``flat_length``), over which the
        ramp f = ((x - x0) / length)^2 rises from 0 to 1; one to two wavelengths of the waves
        to absorb. Measured with regular waves at kd = 1 (``benches/damping_zone.py``, d/dp
        = 20, strength 10): reflection coefficient 2.2 % at one wavelength, 0.6 % at 1.5 and
        0.7 % at 2.
    strength:
        Strength beta of the relaxation v <- v max(0, 1 - dt beta f) (s-1, default 10, the
        core's ``damping_strength``, in [0, 1000]); 0 turns the zone off (a bare end). Too
        weak, the wall behind returns about exp(-strength length / (3 c_g)) of the height;
        too strong, the zone reflects by itself: at one wavelength (kd = 1) 3, 10 and 30 s-1
        reflect 30 %, 2.2 % and 4.7 %.
    """

    length: float
    strength: float = default("damping_strength")

    def __post_init__(self) -> None:
        object.__setattr__(self, "length", check_positive("length", self.length))
        lo, hi = setting_range("damping_strength")
        try:
            value = check_range("strength", self.strength, lo, hi, lo_open=False)
        except ValueError as err:
            raise ValueError(f"{err} (s-1; 0 turns the zone off)") from None
        object.__setattr__(self, "strength", value)

    def check_tank(self, flat_length: float) -> None:
        """Refuse a zone longer than the flat bed (m) it lies on."""
        if self.length > flat_length:
            raise ValueError(
                f"absorber length must be in (0, flat_length = {flat_length:g}] m (the zone "
                f"lies on the flat bed, ending at x = flat_length), got {self.length!r} m"
            )

    def bounds(self, flat_length: float) -> tuple[float, float]:
        """(x0, x1) (m): the zone's start and end, x1 = ``flat_length`` (m)."""
        return flat_length - self.length, flat_length

    def engine_kwargs(self, flat_length: float) -> dict[str, float]:
        """The core's settings of the zone in a tank whose flat ends at ``flat_length`` (m)."""
        x0, x1 = self.bounds(flat_length)
        return {"damping_x0": x0, "damping_x1": x1, "damping_strength": self.strength}

    def to_mapping(self) -> dict[str, Any]:
        """The description as a TOML-able mapping, read back by :func:`absorber_from_mapping`."""
        return {"type": "damping_zone", **asdict(self)}


def absorber_from_mapping(value: Any) -> DampingZone:
    """A damping zone from itself or from its mapping (``{"type": "damping_zone", ...}``, as a
    case file's ``absorber`` table)."""
    return _from_table(
        value,
        DampingZone,
        "absorber",
        "damping_zone",
        f"absorber must be sphwave.DampingZone(length=...) or a table with type = "
        f"'damping_zone', got {value!r}",
    )


def _from_table(value: Any, cls: Any, parameter: str, kind: str, usage: str) -> Any:
    """``value`` if it is a ``cls`` already, else ``cls`` built from a case file's table
    ``{"type": kind, ...}``; ValueError ``usage`` for anything else, and naming
    ``parameter`` for a table with unknown keys."""
    if isinstance(value, cls):
        return value
    if not isinstance(value, Mapping) or value.get("type") != kind:
        raise ValueError(usage)
    data = {k: v for k, v in value.items() if k != "type"}
    try:
        return cls(**data)
    except TypeError as err:
        raise ValueError(f"{parameter} ({kind}): {err}") from None


@dataclass(frozen=True, kw_only=True)
class Awas:
    """Active absorption at the paddle (AWAS), computed by the core (rust ``solver/awas.rs``;
    docs/formulation.md, "Active absorption"): the paddle's velocity corrected by
    -G (eta_measured - eta_target) (Schaffer & Klopman 2000; as DualSPHysics' AWAS, Altomare
    et al. 2017), eta_measured read by a gauge that moves with the
    paddle, eta_target the elevation the wave train's linear piston theory makes there, so
    that waves coming back from the beach or the end wall leave the tank through the paddle
    instead of re-reflecting. Needs a wave train (``Case(wave=...)``): the solitary-wave laws
    state no target elevation. ``Case(absorption="awas")`` takes the defaults.

    gain:
        The gain G (the core's ``awas_gain``, default ``"matched"``): ``"matched"`` is
        omega / m1(kd), m1 the piston's height-to-stroke ratio
        (:func:`sphwave.physics.wavemaker.piston_transfer`), at the wave train's frequency
        (its component of largest elevation: a regular train's, the component nearest an
        irregular sea's peak), which absorbs a linear regular wave exactly; ``"shallow"`` is
        the long-wave limit sqrt(g/d) of DualSPHysics' AWAS (13 % above it at kd = 1.04:
        a gain a times the matched one re-reflects (1 - a) / (1 + a) of the wave coming back).
    delay:
        Delay compensation (the core's ``awas_delay``, default ``"off"``): ``"on"`` delays
        the reading by the phase k D the wave coming back gains by passing the gauge (D in
        front of the paddle) before it reaches the paddle, through a first-order all-pass
        tuned at the train's main component (exact there; 0.52 rad at kd = 1 and d/dp = 10,
        D = 2 h): with the matched gain a regular wave is then absorbed exactly in linear
        theory. The all-pass adds one number to the checkpoint's controller state.
    gauge_distance:
        Distance of the gauge in front of the paddle's face, in units of the smoothing length
        h (dimensionless, default 2, the core's ``awas_gauge_distance``, in [0.5, 1000]): 2 h
        is the kernel's support, so that the paddle is out of the gauge's reading. The
        reflected wave reaches the paddle that much later than the gauge (a phase error
        k x of the correction): keep it short against the wavelength.
    drift_time:
        Time constant tau of the drift control (s, default 10, the core's
        ``awas_drift_time``, in [0.01, 1e6]): a running mean of eta_measured - eta_target is
        taken off and the correction's displacement leaks back to zero over tau, so that the
        paddle does not wander; several wave periods, so that the waves are corrected
        unchanged (a high-pass of cut-off 1 / (2 pi tau)).
    max_drift:
        Stroke limit of the correction (m, default 0.1, the core's ``awas_max_drift``, in
        [0, 10]; 0 is no limit): the paddle leaves its law by at most this much, its
        correction's velocity away from home falling smoothly to 0 from half of it on (the
        filters alone let a slow reading walk the paddle back by several cm). The tank's back
        wall stands that much further back (rounded up to whole dp).
    target:
        What eta_target includes (the core's ``awas_target``, default ``"progressive"``):
        ``"progressive"`` the train's progressive wave of linear theory; ``"full"`` adds the
        piston's near field, its evanescent modes (Havelock 1929), in phase with the law's
        stroke and decaying as exp(-k_n D) from the face (rust ``motion/near_field.rs``).
    """

    gain: str = default("awas_gain")
    delay: str = default("awas_delay")
    gauge_distance: float = default("awas_gauge_distance")
    drift_time: float = default("awas_drift_time")
    max_drift: float = default("awas_max_drift")
    target: str = default("awas_target")

    def __post_init__(self) -> None:
        for name in ("gain", "delay", "target"):
            try:
                check_parameter(f"awas_{name}", getattr(self, name))
            except ValueError:
                raise ValueError(
                    f"absorption (awas): {name} must be {interval_text(f'awas_{name}')}, got "
                    f"{getattr(self, name)!r}"
                ) from None
        for name, unit in (("gauge_distance", "h"), ("drift_time", "s"), ("max_drift", "m")):
            lo, hi = setting_range(f"awas_{name}")
            try:
                value = check_range(name, getattr(self, name), lo, hi, lo_open=False)
            except ValueError as err:
                raise ValueError(f"absorption (awas): {err} ({unit})") from None
            object.__setattr__(self, name, value)

    def check_tank(self, h: float, flat_length: float) -> None:
        """Refuse a gauge (at gauge_distance h in front of the paddle, h in m) beyond the flat
        bed (m)."""
        x = self.gauge_distance * h
        if x >= flat_length:
            raise ValueError(
                f"absorption (awas): gauge_distance must put the gauge on the flat bed: "
                f"{self.gauge_distance!r} h = {x:g} m must be below flat_length = "
                f"{flat_length:g} m"
            )

    def engine_kwargs(self, depth: float) -> dict[str, Any]:
        """The core's settings of the absorption in a tank of still-water depth ``depth`` (m),
        bed at z = 0."""
        return {
            "awas": "on",
            "awas_gain": self.gain,
            "awas_delay": self.delay,
            "awas_depth": depth,
            "awas_still_level": depth,
            "awas_gauge_distance": self.gauge_distance,
            "awas_drift_time": self.drift_time,
            "awas_max_drift": self.max_drift,
            "awas_target": self.target,
        }

    def to_mapping(self) -> dict[str, Any]:
        """The description as a TOML-able mapping, read back by :func:`absorption_from_mapping`."""
        return {"type": "awas", **asdict(self)}


def absorption_from_mapping(value: Any, wave_train: bool = True) -> Awas:
    """Active absorption from ``"awas"`` (the defaults), from itself or from its mapping
    (``{"type": "awas", ...}``, as a case file's ``absorption`` table); refused unless the
    case makes a ``wave_train``."""
    if not wave_train:
        raise ValueError(
            "absorption='awas' needs a wave train (wave=sphwave.waves.Regular(...) or "
            "Irregular(...)): its target elevation at the paddle comes from the train's linear "
            "piston theory, which the solitary-wave paddle laws do not state"
        )
    if isinstance(value, str) and value.lower() == "awas":
        return Awas()
    return _from_table(
        value,
        Awas,
        "absorption",
        "awas",
        f"absorption must be 'awas', sphwave.Awas(...) or a table with type = 'awas' "
        f"(active absorption at the paddle), got {value!r}",
    )
