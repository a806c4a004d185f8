"""The cases of a sweep: the Cartesian product of the axes applied to a base case."""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..options import SolverOptions, check_keys, parameter_names, replace_checked
from .task import SweepCase, file_name


def check_axes(base: SolverOptions, axes: Mapping[str, Any]) -> dict[str, list[Any]]:
    """The axes as lists of plain scalars, in the order given.

    Each axis is a non-empty sequence of distinct scalars (numbers or strings) for one
    parameter of ``base``'s class; unknown names raise ValueError naming the nearest one.
    """
    check_keys(axes, parameter_names(type(base)), "sweep axes")
    out: dict[str, list[Any]] = {}
    for name, values in axes.items():
        if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
            raise ValueError(
                f"sweep axis {name} must be a sequence of values, e.g. {name}=[a, b], "
                f"got {values!r}"
            )
        items = [v.item() if isinstance(v, np.generic) else v for v in values]
        if not items:
            raise ValueError(f"sweep axis {name} is empty: give at least one value")
        for v in items:
            if isinstance(v, bool) or not isinstance(v, (int, float, str)):
                raise ValueError(
                    f"values of sweep axis {name} must be numbers or strings, got {v!r}"
                )
        if len(set(items)) != len(items):
            raise ValueError(f"sweep axis {name} repeats a value: {items!r}")
        out[name] = items
    return out


def make_grid(base: SolverOptions, axes: Mapping[str, list[Any]]) -> list[SweepCase]:
    """One :class:`SweepCase` per point of the product, last axis fastest (C order).

    A point whose parameters the case rejects (ValueError/TypeError) is kept with
    ``case=None`` and the error text, so that the sweep reports it and runs the others.
    """
    grid = []
    for values in itertools.product(*axes.values()):
        params = dict(zip(axes, values, strict=True))
        name = file_name(params)
        try:
            case = apply(base, params)
        except (ValueError, TypeError) as err:
            grid.append(SweepCase(params, name, None, f"{type(err).__name__}: {err}"))
        else:
            grid.append(SweepCase(params, name, case))
    names = [c.name for c in grid]
    if len(set(names)) != len(names):
        dup = next(n for n in names if names.count(n) > 1)
        raise ValueError(
            f"two sweep cases would share the file name {dup!r}: make the axis values differ "
            "in their letters and digits"
        )
    return grid


def apply(base: SolverOptions, params: Mapping[str, Any]) -> SolverOptions:
    """``base`` with ``params`` changed, through its ``replace`` if it has one (a Case keeps
    H/d or H consistent and its default gauges follow the geometry)."""
    if not params:
        return base
    replace = getattr(base, "replace", None)
    if replace is not None:
        return replace(**params)  # type: ignore[no-any-return]
    return replace_checked(base, params, "sweep axes")


def label(params: Mapping[str, Any]) -> str:
    """``"H_over_d=0.3, dp=0.02"``: the axis values of a case, for messages."""
    parts = [f"{k}={v!r}" if isinstance(v, str) else f"{k}={v:g}" for k, v in params.items()]
    return ", ".join(parts) or "case"
