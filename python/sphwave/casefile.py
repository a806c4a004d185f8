"""Case files (TOML) and the ``key=value`` overrides of the command line."""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

from .options import SolverOptions, check_keys, parameter_names

CASE_TYPES = ("tank", "dambreak")
"""Values of the optional top-level ``type`` key of a case file (default "tank")."""


def case_class(kind: str) -> type[SolverOptions]:
    """The case class for a ``type`` value of a case file."""
    from .case import Case
    from .dambreak import DamBreak

    classes: dict[str, type[SolverOptions]] = {"tank": Case, "dambreak": DamBreak}
    if kind not in classes:
        check_keys([kind], classes, "case types")
    return classes[kind]


def load_case(path: str | os.PathLike[str]) -> SolverOptions:
    """Read a case from TOML: top-level keys are the case's parameters, plus an optional
    ``type = "tank" | "dambreak"``. Unknown keys raise ValueError naming the key."""
    with open(path, "rb") as f:
        try:
            data = tomllib.load(f)
        except tomllib.TOMLDecodeError as err:
            raise ValueError(f"{path}: not valid TOML: {err}") from None
        except UnicodeDecodeError as err:
            raise ValueError(f"{path}: not valid TOML (not UTF-8 text): {err}") from None
    return case_from_mapping(data, where=str(path))


def case_from_mapping(data: Mapping[str, Any], where: str = "case") -> SolverOptions:
    """Build a case from a mapping of parameters (plus an optional ``type``)."""
    data = dict(data)
    kind = data.pop("type", "tank")
    if not isinstance(kind, str):
        raise ValueError(f"type in {where} must be one of {CASE_TYPES}, got {kind!r}")
    cls = case_class(kind)
    check_keys(data, parameter_names(cls), where)
    return cls(**data)


def parse_assignment(text: str) -> tuple[str, Any]:
    """``"key=value"`` -> (key, value); the value is read as TOML (numbers, strings, arrays,
    booleans), falling back to a bare string (so ``slope=1:10`` works)."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ValueError(f"expected key=value, got {text!r}")
    raw = raw.strip()
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    return key, value
