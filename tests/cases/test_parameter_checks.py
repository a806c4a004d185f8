"""Every public parameter of Case and DamBreak against every special value, by validation alone
(no run): the value is accepted, or ValueError/TypeError names the parameter. Exhaustive and
parametrized, so a value the hypothesis fuzz (tests/cases/test_hostile_input.py, which also runs
what it accepts) reaches in a fraction of a per cent of its draws is checked every time: the fuzz
missed ``checkpoint_interval=10**400``, which raised OverflowError (issue 17)."""

from __future__ import annotations

import math
import warnings

import pytest

import sphwave
from sphwave.options import parameter_names

CASE_BASE = dict(flat_length=1.0, dp=0.03, duration=0.02, output_interval=0.01, gauges=[0.5])
DAM_BASE = dict(width=0.3, height=0.3, tank_length=0.6, tank_height=0.4, dp=0.03, duration=0.01)

SPECIAL = {
    "10**400": 10**400,
    "-10**400": -(10**400),
    "2**64": 2**64,
    "-2**63": -(2**63),
    "0": 0,
    "-1": -1,
    "0.0": 0.0,
    "-0.0": -0.0,
    "5e-324": 5e-324,
    "-1e-300": -1e-300,
    "1e300": 1e300,
    "-1e300": -1e300,
    "inf": math.inf,
    "-inf": -math.inf,
    "nan": math.nan,
    "True": True,
    "False": False,
    "None": None,
    "str": "a string",
    "empty str": "",
    "numeric str": "0.02",
    "ratio str": "1:0",
    "bytes": b"0.02",
    "complex": 1 + 2j,
    "empty list": [],
    "list": [0.5],
    "nested list": [[0.5]],
    "list of nan": [math.nan],
    "list of str": ["x"],
    "dict": {"a": 1},
    "object": object(),
}


def cases():
    for cls, base in ((sphwave.Case, CASE_BASE), (sphwave.DamBreak, DAM_BASE)):
        for name in parameter_names(cls):
            for label, value in SPECIAL.items():
                yield pytest.param(cls, base, name, value, id=f"{cls.__name__}-{name}-{label}")


@pytest.mark.parametrize("cls, base, name, value", list(cases()))
def test_special_value_is_accepted_or_refused_naming_the_parameter(cls, base, name, value):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            cls(**{**base, name: value})
    except (ValueError, TypeError) as err:
        assert name in str(err), f"{type(err).__name__} does not name {name!r}: {err}"


@pytest.mark.parametrize("cls", [sphwave.Case, sphwave.DamBreak])
@pytest.mark.parametrize("name", ["checkpoint_interval", "snapshot_interval"])
@pytest.mark.parametrize("value", [10**400, -(10**400)], ids=["10**400", "-10**400"])
def test_huge_interval_is_a_value_error_with_the_range(cls, name, value):
    """The OverflowError the fuzz missed: ``float(10**400)`` in the interval checks. Now a
    ValueError naming the parameter and its range."""
    base = CASE_BASE if cls is sphwave.Case else DAM_BASE
    allowed = r"(a finite number \(at most 1.798e\+308\)|None \(off\) or a number of seconds > 0)"
    with pytest.raises(ValueError, match=rf"{name} must be {allowed}"):
        cls(**{**base, name: value})
