"""The solver settings' table and the checks of a value against it.

Every default and range of a solver setting is the core's: :data:`PARAMETERS` is
``sphwave._core.PARAMETERS`` (the table of ``rust/sphwave-core/src/params/``), and
:func:`check_parameter` checks a value against its entry; the generic checks of case fields
(positive, in a range, a multiple of the output interval, known keys) live here too.
"""

from __future__ import annotations

import difflib
import math
import sys
from collections.abc import Iterable, Mapping
from typing import Any

from .._core import PARAMETERS as _PARAMETERS
from .._core import SCHEMES as _SCHEMES

PARAMETERS: Mapping[str, Mapping[str, Any]] = _PARAMETERS
"""The core's table of settings: name -> {default, min, max, min_inclusive, max_inclusive,
integer, choices, unit, doc} (see ``sphwave._core.PARAMETERS``)."""

SCHEMES: Mapping[str, Mapping[str, Any]] = _SCHEMES
"""The core's named schemes: name -> {setting: value} of the settings each one fixes (kernel,
coef_h, viscosity, delta, shepard_every; see ``sphwave._core.SCHEMES``). A case's setting left
None takes the value of its ``scheme``."""


def _spec(name: str) -> Mapping[str, Any]:
    return PARAMETERS[name]


def default(name: str) -> Any:
    """The core's default of the setting ``name``."""
    return _spec(name)["default"]


def setting_range(name: str) -> tuple[float, float]:
    """(min, max) of the numeric setting ``name`` (infinite where unbounded)."""
    lo, hi, _, _ = _bounds(_spec(name))
    return lo, hi


def interval_text(name: str) -> str:
    """The allowed range of the setting ``name`` as messages and docstrings write it:
    "[0, 1]", "(0, inf)"; "one of cubic, wendland" for a name."""
    spec = _spec(name)
    if spec["choices"] is not None:
        return "one of " + ", ".join(spec["choices"])
    lo, hi, lo_open, hi_open = _bounds(spec)
    return _interval(lo, hi, lo_open, hi_open)


def _bounds(spec: Mapping[str, Any]) -> tuple[float, float, bool, bool]:
    """(lo, hi, lo_open, hi_open) of a numeric setting (infinite where unbounded)."""
    lo = -math.inf if spec["min"] is None else spec["min"]
    hi = math.inf if spec["max"] is None else spec["max"]
    return lo, hi, not spec["min_inclusive"], not spec["max_inclusive"]


def _interval(lo: float, hi: float, lo_open: bool, hi_open: bool) -> str:
    return f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"


def check_parameter(name: str, value: Any, note: str | None = None) -> Any:
    """``value`` of the core setting ``name``, checked against its entry of :data:`PARAMETERS`
    (as float, int or name); ValueError naming the parameter and the range (and ``note``, e.g.
    "0 = off") otherwise."""
    spec = _spec(name)
    if spec["choices"] is not None:
        if value not in spec["choices"]:
            raise ValueError(f"{name} must be one of {tuple(spec['choices'])}, got {value!r}")
        return value
    lo, hi, lo_open, hi_open = _bounds(spec)
    if spec["integer"]:
        if not (_is_int(value) and _inside(value, lo, hi, lo_open, hi_open)):
            extra = f" ({note})" if note else ""
            raise ValueError(
                f"{name} must be an integer in {interval_text(name)}{extra}, got {value!r}"
            )
        return value
    return check_range(name, value, lo, hi, lo_open=lo_open, hi_open=hi_open)


def _inside(v: float, lo: float, hi: float, lo_open: bool, hi_open: bool) -> bool:
    return (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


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
    if not (_inside(v, lo, hi, lo_open, hi_open) and math.isfinite(v)):
        raise ValueError(f"{name} must be in {_interval(lo, hi, lo_open, hi_open)}, got {value!r}")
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
    ratio = check_positive(name, value) / output_interval  # 10**400: ValueError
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
            f"{name} must be a finite number (at most {sys.float_info.max:.4g}), got an integer "
            f"of {int(value).bit_length()} bits"
        ) from None


def check_keys(names: Iterable[str], valid: Iterable[str], where: str) -> None:
    """ValueError naming every name not in ``valid``, each with the nearest valid one."""
    valid = sorted(valid)
    unknown = []
    for name in names:
        if name not in valid:
            near = difflib.get_close_matches(name, valid, n=1, cutoff=0.5)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            unknown.append(f"unknown key {name!r} in {where}{hint}")
    if unknown:
        raise ValueError(f"{'; '.join(unknown)} (valid keys: {', '.join(valid)})")
