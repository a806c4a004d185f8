"""The named cases of the command line (``sphwave run NAME``, ``sphwave cases``), and a case made
from what a caller gives: a case, a preset name, a TOML path or nothing, with overrides."""

from __future__ import annotations

import os
from collections.abc import Callable
from functools import partial
from typing import Any

from ..options import SolverOptions, check_keys, parameter_names, replace_checked
from .casefile import load_case
from .dambreak import DamBreak
from .solitary.case import SolitaryWave
from .tank.case import Case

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


def named_case(arg: str | None) -> SolverOptions | str | None:
    """The preset ``arg`` names, built; else ``arg`` itself (a TOML path, or None)."""
    if arg is not None and arg in PRESETS:
        return PRESETS[arg][1]()
    return arg


def resolve_case(
    case: SolverOptions | str | os.PathLike[str] | None, overrides: dict[str, Any]
) -> SolverOptions:
    """A case object from a case, a TOML path or None (the default tank), with overrides."""
    if case is None:
        check_keys(overrides, parameter_names(Case), "overrides")
        return Case(**overrides)
    if isinstance(case, (str, os.PathLike)):
        case = load_case(case)
    if not isinstance(case, SolverOptions):
        raise TypeError(
            f"case must be a Case, a DamBreak, a SolitaryWave, a TOML path or None, got {case!r}"
        )
    if not overrides:
        return case
    replace = getattr(case, "replace", None)
    return replace(**overrides) if replace is not None else replace_checked(case, overrides)
