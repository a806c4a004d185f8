"""The named cases of the command line (``sphwave run NAME``, ``sphwave cases``), and a case made
from what a caller gives: a case, a preset name, a TOML path or nothing, with overrides."""

from __future__ import annotations

import difflib
import os
import warnings
from collections.abc import Callable
from functools import partial
from typing import Any, TypeVar

from ..options import SolverOptions, check_keys, parameter_names, replace_checked
from .casefile import load_case
from .dambreak import DamBreak
from .solitary.case import SolitaryWave
from .tank.absorber import DampingZone
from .tank.case import Case
from .waves import Regular


def damping_flume() -> Case:
    """Regular waves, H = 0.04 m, T = 1.2 s (kd = 1.06, L = 1.77 m, H/L = 0.023), in a flat
    tank 0.3 m deep and 8 m long ending in a vertical wall behind a damping zone of 3.5 m
    (two wavelengths, the default strength), for 30 s; gauges every 1 m and three for the
    reflection analysis of Mansard & Funke (1980) at x = 3, 3.18 and 3.44 m (spacings L/10
    and L/4)."""
    return Case(
        depth=0.3,
        flat_length=8.0,
        slope=90.0,
        duration=30.0,
        wave=Regular(height=0.04, period=1.2),
        absorber=DampingZone(length=3.5),
        gauges=[1.0, 2.0, 3.0, 3.18, 3.44, 4.0],
    )


PRESETS: dict[str, tuple[str, Callable[[], SolverOptions]]] = {
    "default": ("the paper's tank at H/d = 0.3 (Case())", Case),
    **{
        f"paper:{r}": (f"paper tank, 45 degree beach, H/d = {r}", partial(Case.paper, r))
        for r in (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7)
    },
    "paper_breaking:0.794": (
        "1:10 beach, flat 2 m, H/d = 0.794 (breaks near x = 4 m)",
        partial(Case.paper_breaking, 0.794),
    ),
    "paper_breaking:2.0": (
        "1:10 beach, flat 1 m, H/d = 2 (above the solitary limit)",
        partial(Case.paper_breaking, 2.0),
    ),
    "damping_flume": (
        "regular waves (H = 0.04 m, T = 1.2 s) in a flat 8 m tank, damping zone of 3.5 m",
        damping_flume,
    ),
    "dambreak": ("dam break, 1 m x 2 m column in a 4 m tank (Martin & Moyce 1952)", DamBreak),
    **{
        f"solitary:{r}": (
            f"solitary wave of H/d = {r} placed in a flat tank, 30 d of travel, no paddle",
            partial(SolitaryWave, H_over_d=r),
        )
        for r in (0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
    },
}
"""Named cases for ``sphwave run NAME``: name -> (description, factory)."""

T = TypeVar("T")

FAMILIES: dict[str, tuple[str, Callable[[float], SolverOptions]]] = {
    "paper": ("the paper's tank at any H/d X, as Case.paper(X)", Case.paper),
    "paper_breaking": (
        "the paper's breaking cases, X = 0.794 or 2.0, as Case.paper_breaking(X)",
        Case.paper_breaking,
    ),
    "solitary": (
        "a solitary wave of any H/d X in a flat tank, as SolitaryWave(H_over_d=X) "
        "(X in [0.001, 0.6] of Grimshaw's theory, up to 0.78 of the exact one)",
        lambda ratio: SolitaryWave(H_over_d=ratio),
    ),
}
"""Presets with a number, ``NAME:X`` (``sphwave run paper:0.35``): name -> (description,
factory of X)."""


def named_case(arg: str | None) -> SolverOptions | str | None:
    """The preset ``arg`` names (``"paper:0.3"``, or ``"paper:0.35"`` of a family of
    :data:`FAMILIES`), built; else ``arg`` itself (a TOML path, or None). A name that is
    neither a preset nor an existing file raises ValueError listing the presets."""
    if arg is None:
        return None
    if arg in PRESETS:
        return PRESETS[arg][1]()
    family, sep, number = arg.partition(":")
    if sep and family in FAMILIES:
        try:
            value = float(number)
        except ValueError:
            raise ValueError(
                f"preset {arg!r}: {family}:X needs a number X (H/d), such as {family}:0.3"
            ) from None
        return FAMILIES[family][1](value)
    if not os.path.exists(arg):
        near = difflib.get_close_matches(arg, [*PRESETS, *(f"{f}:X" for f in FAMILIES)], n=1)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        raise ValueError(
            f"case {arg!r} is neither a preset nor a TOML file{hint} (presets: 'sphwave cases'; "
            f"{', '.join(f'{f}:X' for f in FAMILIES)} take any H/d X)"
        )
    return arg


def resolve_case(
    case: SolverOptions | str | os.PathLike[str] | None, overrides: dict[str, Any]
) -> SolverOptions:
    """A case object from a case, a TOML path or None (the default tank), with overrides."""
    if isinstance(case, (str, os.PathLike)):
        case = load_case(case)
    if case is not None and not isinstance(case, SolverOptions):
        hint = ""
        if isinstance(case, type) and issubclass(case, SolverOptions):
            hint = f" (the class itself: call it, {case.__name__}(...))"
        raise TypeError(
            f"case must be a Case, a DamBreak, a SolitaryWave, a TOML path or None, got "
            f"{case!r}{hint}"
        )
    if not overrides:
        return case if case is not None else Case()
    return all_errors(lambda changes: _changed(case, changes), overrides)


def _changed(case: SolverOptions | None, overrides: dict[str, Any]) -> SolverOptions:
    """``case`` (None: the default tank) with ``overrides``."""
    if case is None:
        check_keys(overrides, parameter_names(Case), "overrides")
        return Case(**overrides)
    replace = getattr(case, "replace", None)
    return replace(**overrides) if replace is not None else replace_checked(case, overrides)


def all_errors(build: Callable[[dict[str, Any]], T], overrides: dict[str, Any]) -> T:
    """``build(overrides)``; if that raises ValueError, one ValueError listing the error of
    each override that fails on its own (so that several bad parameters are reported together),
    or the original error if fewer than two fail alone (the fault is in their combination)."""
    try:
        return build(overrides)
    except ValueError as err:
        errors = []
        for key, value in overrides.items():
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    build({key: value})
            except ValueError as one:
                errors.append(f"  {key}: {one}")
        if len(errors) < 2:
            raise
        raise ValueError(f"{len(errors)} bad parameters:\n" + "\n".join(errors)) from err
