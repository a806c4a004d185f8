"""Case files (TOML) and the ``key=value`` overrides of the command line.

A case file's top-level keys are the parameters of a case, plus an optional ``type`` naming its
kind (:data:`CASE_TYPES`). Each case class declares its type where it is defined, with
:func:`case_type`, so that this module reads every kind of case without depending on them.

The case travels with its results: every output file keeps it as TOML text in its global
attribute ``case`` (:func:`case_toml`), which :meth:`CaseFile.from_dataset` and
:func:`load_case` (given a ``.nc`` file, so also ``sphwave run run.nc``) read back.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
import sys
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

import netCDF4

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

from ..options import SolverOptions, check_keys, parameter_names

CASE_TYPES = ("tank", "dambreak", "solitary")
"""Values of the optional top-level ``type`` key of a case file (default "tank")."""

_CLASSES: dict[str, type[SolverOptions]] = {}

CASE_ATTR = "case"
"""Global attribute of an output file holding its case as TOML text."""

NETCDF_MAGIC = (b"CDF", b"\x89HDF")
"""First bytes of a NetCDF-3 and a NetCDF-4 (HDF5) file."""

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
    ``type = "tank" | "dambreak" | "solitary"``. Unknown keys raise ValueError naming the key.
    A NetCDF file written by sphwave gives the case that wrote it (its ``case`` attribute)."""
    with open(path, "rb") as f:
        if f.read(4).startswith(NETCDF_MAGIC):
            return case_from_dataset(path)
        f.seek(0)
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


def case_toml(case: SolverOptions) -> str:
    """The case as TOML text, read back by :func:`case_from_toml` into an equal case: its
    ``type``, then every parameter (validated values; floats by their exact repr; a None, the
    default of every parameter that may be None, is left out)."""
    kinds = [k for k, cls in _CLASSES.items() if cls is type(case)]
    lines = [f"type = {_toml_value(kinds[0] if kinds else 'tank')}"]
    for f in dataclasses.fields(case):
        value = getattr(case, f.name)
        if f.init and value is not None:
            lines.append(f"{f.name} = {_toml_value(value)}")
    return "\n".join(lines) + "\n"


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        return repr(value) if math.isfinite(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if hasattr(value, "to_mapping"):  # a wave description (sphwave.waves): an inline table
        value = value.to_mapping()
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {value!r} ({type(value).__name__}) as TOML")


def case_from_toml(text: str, where: str = "case") -> SolverOptions:
    """The case of TOML text (as :func:`case_toml` writes it, or a case file's)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ValueError(f"{where}: not valid TOML: {err}") from None
    return case_from_mapping(data, where=where)


def case_from_dataset(ds: Any) -> SolverOptions:
    """The case that wrote a run's Dataset (or the path of its NetCDF file), from its ``case``
    attribute; one case of a sweep's Dataset once selected (``ds.isel(H_over_d=0)``)."""
    if isinstance(ds, (str, os.PathLike)):
        where = os.fspath(ds)
        try:
            with netCDF4.Dataset(where) as nc:
                attrs = {CASE_ATTR: nc.getncattr(CASE_ATTR)} if CASE_ATTR in nc.ncattrs() else {}
        except OSError as err:
            raise ValueError(f"{where}: not a readable NetCDF file: {err}") from None
        text = attrs.get(CASE_ATTR)
    else:
        where = "the Dataset"
        text = ds.attrs.get(CASE_ATTR)
        if text is None and CASE_ATTR in getattr(ds, "variables", {}):
            var = ds[CASE_ATTR]
            if var.ndim:
                raise ValueError(
                    f"this Dataset holds {var.size} cases (a sweep): select one first, e.g. "
                    f"ds.isel({var.dims[0]}=0)"
                )
            text = var.item()
    if not isinstance(text, str) or not text:
        raise ValueError(
            f"{where} has no '{CASE_ATTR}' attribute: it was not written by sphwave, or by a "
            "version before the case travelled with its results"
        )
    return case_from_toml(text, where=f"{where} ({CASE_ATTR} attribute)")


T = TypeVar("T")


class CaseFile:
    """What every case class inherits: reading a case back from the results it wrote."""

    @classmethod
    def from_dataset(cls: type[T], ds: Any) -> T:
        """The case that wrote ``ds`` (a run's Dataset, or the path of its NetCDF file), from
        the TOML text its ``case`` attribute holds: ``sphwave.simulate(Case.from_dataset(ds))``
        reruns it. ValueError if ``ds`` holds another kind of case or none."""
        case = case_from_dataset(ds)
        if not isinstance(case, cls):
            raise ValueError(f"the file describes a {type(case).__name__}, not a {cls.__name__}")
        return case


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
