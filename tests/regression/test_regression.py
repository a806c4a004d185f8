"""The regression suite: every case of tests/reference/cases.py rerun and compared
with its stored output, every variable bit for bit and every attribute exactly (but the creation
time and the wall time). A change that alters results on purpose regenerates the files with
``python tests/reference/generate.py`` in a commit that says so and why."""

from __future__ import annotations

import sys
from pathlib import Path

import netCDF4
import numpy as np
import pytest

import sphwave

REFERENCE = Path(__file__).resolve().parents[1] / "reference"
sys.path.insert(0, str(REFERENCE))

from cases import CASES, VOLATILE_ATTRS  # noqa: E402


def _contents(path: Path) -> dict:
    """Dimensions, global attributes (but the volatile ones) and every variable's dimensions,
    dtype, attributes and raw values (no masking or scaling) of a NetCDF file."""
    with netCDF4.Dataset(path) as nc:
        nc.set_auto_maskandscale(False)
        attrs = {k: nc.getncattr(k) for k in nc.ncattrs() if k not in VOLATILE_ATTRS}
        variables = {
            name: (
                var.dimensions,
                str(var.dtype),
                {k: var.getncattr(k) for k in var.ncattrs()},
                np.array(var[...]),
            )
            for name, var in nc.variables.items()
        }
        dims = {name: len(d) for name, d in nc.dimensions.items()}
    return {"dims": dims, "attrs": attrs, "variables": variables}


def _same(a: object, b: object) -> bool:
    """Exact equality of attribute values, arrays included, NaN equal to NaN."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True))
    if isinstance(a, float) and isinstance(b, float) and np.isnan(a) and np.isnan(b):
        return True
    return type(a) is type(b) and a == b


@pytest.mark.parametrize("name", list(CASES))
def test_output_is_bit_for_bit_the_reference(name, tmp_path):
    ref = REFERENCE / f"{name}.nc"
    assert ref.exists(), f"no reference output {ref}: run python tests/reference/generate.py"
    out = tmp_path / f"{name}.nc"
    sphwave.simulate(CASES[name](), output=out, progress=False)
    want, got = _contents(ref), _contents(out)
    # the numbers first: a change that only adds a setting (a new global attribute, a new case
    # hash) then fails on the attributes alone, after showing every variable is unchanged
    assert sorted(got["variables"]) == sorted(want["variables"])
    for var, (dims, dtype, attrs, values) in want["variables"].items():
        g_dims, g_dtype, g_attrs, g_values = got["variables"][var]
        assert (g_dims, g_dtype) == (dims, dtype), var
        assert sorted(g_attrs) == sorted(attrs), var
        assert all(_same(attrs[k], g_attrs[k]) for k in attrs), (var, attrs, g_attrs)
        if values.dtype.kind == "f":  # bit for bit: the same bytes, NaN payloads included
            assert values.tobytes() == g_values.tobytes(), (
                f"{var} differs: max |diff| {np.nanmax(np.abs(values - g_values)):.3e}"
            )
        else:
            assert np.array_equal(values, g_values), var
    assert got["dims"] == want["dims"]
    assert sorted(got["attrs"]) == sorted(want["attrs"])
    changed = [k for k in want["attrs"] if not _same(want["attrs"][k], got["attrs"][k])]
    assert not changed, {k: (want["attrs"][k], got["attrs"][k]) for k in changed}
