"""Case files (TOML) and the ``key=value`` overrides of the command line.

A case file's top-level keys are the parameters of a case, plus an optional ``type`` naming its
kind (:data:`CASE_TYPES`). Each case class declares its type where it is defined, with
:func:`case_type`, so that this module reads every kind of case without depending on them.
"""

from __future__ import annotations

import functools
import os
import sys
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

from ..options import SolverOptions, check_keys, parameter_names

CASE_TYPES = ("tank", "dambreak", "solitary")
"""Values of the optional top-level ``type`` key of a case file (default "tank")."""

_CLASSES: dict[str, type[SolverOptions]] = {}

C = TypeVar("C", bound=type[SolverOptions])


def case_type(kind: str) -> Callable[[C], C]:
    """Class decorator: the case class read from files of ``type = kind``. Its constructor
    refuses an unknown keyword with the ValueError (naming the nearest valid parameter) that
    ``simulate(**overrides)`` and case files give, not Python's TypeError."""
    if kind not in CASE_TYPES:
        raise ValueError(f"case type {kind!r} is not one of {CASE_TYPES}")

    def register(cls: C) -> C:
        init = cls.__init__
        names = parameter_names(cls)

        @functools.wraps(init)
        def __init__(self: Any, *args: Any, **kwargs: Any) -> None:
            check_keys(kwargs, names, f"{cls.__name__}(...)")
            init(self, *args, **kwargs)

        cls.__init__ = __init__  # type: ignore[assignment]
        _CLASSES[kind] = cls
        return cls

    return register


def case_class(kind: str) -> type[SolverOptions]:
    """The case class for a ``type`` value of a case file."""
    if kind not in _CLASSES:
        check_keys([kind], CASE_TYPES, "case types")
    return _CLASSES[kind]


def load_case(path: str | os.PathLike[str]) -> SolverOptions:
    """Read a case from TOML: top-level keys are the case's parameters, plus an optional
    ``type = "tank" | "dambreak" | "solitary"``. Unknown keys raise ValueError naming the key."""
    with open(path, "rb") as f:
        try:
            data = tomllib.load(f)
        except tomllib.TOMLDecodeError as err:
            raise ValueError(f"{path}: not valid TOML: {err}") from None
        except UnicodeDecodeError as err:
            raise ValueError(f"{path}: not valid TOML (not UTF-8 text): {err}") from None
    try:
        return case_from_mapping(data, where=str(path))
    except (ValueError, TypeError) as err:  # a parameter of the wrong type or out of range
        if str(path) in str(err):
            raise
        raise ValueError(f"{path}: {err}") from None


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
