"""What a case records of itself: its parameters' names and documented units, the attributes
of its output files and its hash, and the fields recorded only when set."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import textwrap
from collections.abc import Iterable
from dataclasses import field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .solver import SolverOptions

OPTIONAL = "optional"
"""Metadata key of a case field that is left out of the attributes and the case hash while it is
None (``probes``): adding such a field leaves every earlier file and hash unchanged."""


def optional_field(**kwargs: Any) -> Any:
    """A dataclass field, default None, recorded only when set (see :data:`OPTIONAL`)."""
    return field(default=None, metadata={OPTIONAL: True}, **kwargs)


def _unset_optional(obj: Any, f: dataclasses.Field[Any]) -> bool:
    return bool(f.metadata.get(OPTIONAL)) and getattr(obj, f.name) is None


def parameter_docs(cls: type, inherited: bool = True) -> dict[str, str]:
    """The first sentence of each parameter's entry in the "Parameters" sections of the
    docstrings of ``cls`` and its bases (the case's own first), which states its unit, default
    and range, e.g. ``"Still-water depth d (m, default 0.3, > 0)."``: the text of
    ``sphwave run --help``, from the same source as the API's documentation. An entry
    ``"a, b:"`` documents both names. ``inherited`` False reads ``cls``'s own docstring only."""
    docs: dict[str, str] = {}
    for klass in cls.__mro__ if inherited else (cls,):
        for names, text in _docstring_entries(klass.__doc__ or ""):
            for name in names:
                docs.setdefault(name, text)
    return docs


def _docstring_entries(doc: str) -> list[tuple[list[str], str]]:
    """(names, first sentence) of every ``name:`` entry of a numpydoc-style docstring."""
    lines = textwrap.dedent("\n".join(doc.splitlines()[1:])).splitlines()
    entries: list[tuple[list[str], list[str]]] = []
    for line in lines:
        head = line.rstrip()
        if head.endswith(":") and head[:1].isalpha() and " " not in head.replace(", ", ","):
            entries.append(([n.strip() for n in head[:-1].split(",")], []))
        elif entries and line.startswith((" ", "\t")) and line.strip():
            entries[-1][1].append(line.strip())
        elif entries and not line.strip() and entries[-1][1]:
            entries.append(([], []))  # the end of an entry's first paragraph
    out = []
    for names, body in entries:
        if names and body:
            out.append((names, _first_sentence(" ".join(body))))
    return out


def _first_sentence(text: str) -> str:
    """``text`` up to the first full stop outside parentheses that ends a sentence."""
    depth = 0
    for i, ch in enumerate(text):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        end = i + 1 == len(text) or text[i + 1] == " "
        if ch == "." and depth == 0 and end and text[max(0, i - 3) : i] not in ("e.g", "i.e"):
            return text[: i + 1]
    return text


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
        if f.init and f.name not in skip and not _unset_optional(case, f)
    }
    text = json.dumps({"type": type(case).__name__, **fields}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _canonical(value: Any) -> Any:
    if isinstance(value, float):
        return repr(value)  # exact, and NaN/inf safe
    if isinstance(value, (tuple, list)):
        return [_canonical(v) for v in value]
    if hasattr(value, "to_mapping"):  # a wave description (sphwave.waves)
        return {k: _canonical(v) for k, v in value.to_mapping().items()}
    return value


def case_attributes(obj: SolverOptions) -> dict[str, Any]:
    """Every parameter of a case as NetCDF-safe attribute values (None -> "none"; an optional
    field such as ``probes`` only when set, its points flattened as x0, z0, x1, z1, ...)."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if not f.init or _unset_optional(obj, f):
            continue
        if f.metadata.get(OPTIONAL) and isinstance(value, tuple):  # probes: x0, z0, x1, ...
            out[f.name] = [float(c) for v in value for c in v]
        elif value is None:
            out[f.name] = "none"
        elif isinstance(value, bool):
            out[f.name] = int(value)
        elif isinstance(value, tuple):
            out[f.name] = [float(v) for v in value]
        elif hasattr(value, "to_mapping"):  # a wave description: "type=regular, height=0.04, ..."
            out[f.name] = ", ".join(f"{k}={v}" for k, v in value.to_mapping().items())
        else:
            out[f.name] = value
    return out
