"""One source of defaults and ranges: the core's PARAMETERS, and everything that states them
agrees with it: the stub ``_core.pyi``, docs/formulation.md's "Options" table, SolverOptions'
fields and docstring, and the health limits of simulate's docstring."""

from __future__ import annotations

import ast
import math
import re
from pathlib import Path

import pytest

import sphwave
from sphwave import SolverOptions, _core
from sphwave.options import PARAMETERS, SCHEMES, check_parameter, interval_text

ROOT = Path(__file__).resolve().parents[1]
CASE_SUPPLIED = ("dp", "h", "c0")
"""Settings every case computes (not in the Options table)."""


def options_table() -> dict[str, dict[str, str]]:
    """The rows of docs/formulation.md's "Options" table: name -> default, range, unit."""
    text = (ROOT / "docs" / "formulation.md").read_text()
    section = text.split("\n## Options\n", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[0].startswith("`"):
            rows[cells[0].strip("`")] = dict(default=cells[1], range=cells[2], unit=cells[3])
    return rows


def parse_range(text: str) -> tuple[float | None, float | None, bool, bool]:
    """(min, max, min_inclusive, max_inclusive) of a table's range: "[0.5, 3]", "> 0", ">= 0",
    "finite" (unbounded)."""
    if text == "finite":
        return None, None, False, False
    if text.startswith(">="):
        return float(text[2:]), None, True, False
    if text.startswith(">"):
        return float(text[1:]), None, False, False
    m = re.fullmatch(r"([\[(])\s*([^,]+),\s*([^\])]+)([\])])", text)
    assert m, f"unreadable range {text!r}"
    return float(m[2]), float(m[3]), m[1] == "[", m[4] == "]"


def test_the_options_table_is_the_cores_table():
    table = options_table()
    assert sorted(table) == sorted(set(PARAMETERS) - set(CASE_SUPPLIED))
    for name, row in table.items():
        spec = PARAMETERS[name]
        assert row["unit"] == spec["unit"], name
        default, _, paper = row["default"].partition(" (paper: ")  # "2 (paper: 1.3)"
        row["default"] = default
        if name in SCHEMES["paper"]:
            value = SCHEMES["paper"][name]
            assert paper == (value if isinstance(value, str) else f"{value:g}") + ")", name
        else:
            assert not paper, name
        if spec["choices"] is not None:
            assert row["default"] == spec["default"], name
            assert tuple(c.strip() for c in row["range"].split(",")) == spec["choices"], name
            continue
        assert float(row["default"]) == spec["default"], name
        lo, hi, lo_in, hi_in = parse_range(row["range"])
        assert (lo, hi) == (spec["min"], spec["max"]), name
        assert lo_in == spec["min_inclusive"], name
        assert hi is None or hi_in == spec["max_inclusive"], name


def test_the_stub_lists_the_table_and_states_no_default():
    tree = ast.parse((ROOT / "python" / "sphwave" / "_core.pyi").read_text())
    body = tree.body
    i = next(
        i
        for i, n in enumerate(body)
        if isinstance(n, ast.AnnAssign) and getattr(n.target, "id", "") == "PARAMETERS"
    )
    doc = body[i + 1].value.value  # the docstring under PARAMETERS
    listed = [n for n in re.findall(r"``(\w+)``", doc) if n in PARAMETERS]
    assert listed == list(PARAMETERS)  # every setting, in the table's order
    defaults = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            args = node.args.kwonlyargs + node.args.args
            values = node.args.kw_defaults + [None] * (
                len(node.args.args) - len(node.args.defaults)
            )
            values += node.args.defaults
            for arg, value in zip(args, values, strict=False):
                if arg.arg in PARAMETERS and value is not None:
                    defaults[(node.name, arg.arg)] = ast.literal_eval(value)
    assert defaults, "the stub's functions take none of the settings"
    stated = {k: v for k, v in defaults.items() if v is not None}
    assert not stated, f"the stub states defaults of its own: {stated}"


def _entry(name: str) -> str:
    """SolverOptions' docstring entry of ``name``, whitespace folded."""
    doc = SolverOptions.__doc__
    return " ".join(doc.split(f"\n    {name}:\n", 1)[1].split(":\n")[0].split())


def _text(value: object) -> str:
    return value if isinstance(value, str) else f"{value:g}"


def test_solver_options_take_the_cores_defaults_and_ranges():
    opts = SolverOptions()
    for name in ("alpha", "alpha_boundary_factor", "coef_sound"):
        spec = PARAMETERS[name]
        assert getattr(opts, name) == spec["default"], name
        assert f"default {spec['default']:g}" in _entry(name), name
        assert f"range {interval_text(name)}" in _entry(name), name
    assert f"default {opts.scheme}, {interval_text('scheme')}" in _entry("scheme")
    assert opts.scheme == PARAMETERS["scheme"]["default"]
    for name, value in SCHEMES[opts.scheme].items():  # the default scheme's are the table's
        assert getattr(opts, name) == value == PARAMETERS[name]["default"], name
    for name in SCHEMES["paper"]:  # each scheme's value is stated, and the range
        entry = _entry(name)
        assert "default the scheme's: " in entry, name
        for scheme, values in SCHEMES.items():
            said = rf"{re.escape(_text(values[name]))} \({scheme}[,)]"
            assert re.search(said, entry), (name, scheme, entry)
        assert interval_text(name) in entry, name
    threads = " ".join(SolverOptions.__doc__.split("\n    threads:\n", 1)[1].split())
    assert f"an integer in [1, {PARAMETERS['threads']['max']:g}]" in threads
    assert opts.threads is None  # the core's 0: all cores


def test_the_health_limits_in_simulates_docstring_are_the_cores():
    doc = " ".join(sphwave.simulate.__doc__.split())
    p = {k: PARAMETERS[k]["default"] for k in PARAMETERS}
    assert f"fluid density outside [{p['rho_min']:g}, {p['rho_max']:g}] rho0" in doc
    assert f"more than {100 * p['max_lost_fraction']:g} % of the fluid lost" in doc
    assert f"a time step below {p['dt_floor_fraction']:g} of cfl h / c0" in doc


@pytest.mark.parametrize(
    ("name", "bad", "message"),
    [
        ("alpha", 1.5, r"alpha must be in \[0, 1\], got 1.5"),
        ("gravity", -1.0, r"gravity must be in \[0, inf\), got -1.0"),
        ("rho0", 0.0, r"rho0 must be in \(0, inf\), got 0.0"),
        ("shepard_every", 2.5, r"shepard_every must be an integer in \[0, 1e\+09\], got 2.5"),
        ("kernel", "gauss", r"kernel must be one of \('cubic', 'wendland'\), got 'gauss'"),
    ],
)
def test_one_check_from_the_table_names_the_parameter_and_the_range(name, bad, message):
    with pytest.raises(ValueError, match=message):
        check_parameter(name, bad)
    good = PARAMETERS[name]["default"]
    assert check_parameter(name, good) == good


def test_every_bound_of_the_table_is_enforced_by_the_check():
    for name, spec in PARAMETERS.items():
        if spec["choices"] is not None:
            continue
        for bound, inclusive, step in (
            (spec["min"], spec["min_inclusive"], -1),
            (spec["max"], spec["max_inclusive"], +1),
        ):
            if bound is None:
                continue
            value = int(bound) if spec["integer"] else float(bound)
            if inclusive:
                check_parameter(name, value)
            else:
                with pytest.raises(ValueError, match=name):
                    check_parameter(name, value)
            outside = value + step if spec["integer"] else math.nextafter(value, step * math.inf)
            with pytest.raises(ValueError, match=name):
                check_parameter(name, outside)


def test_the_core_exports_the_table():
    assert PARAMETERS is _core.PARAMETERS


def test_the_band_is_the_cores_and_recorded_only_when_set():
    """rho_min, rho_max: None stands for the core's band (stated in the docstring); a value is
    checked against the table's range, which holds rho0 (rho_min < 1 < rho_max); unset, they
    leave the attributes and the case hash of earlier runs unchanged."""
    from sphwave.options import case_attributes, case_hash

    lo, hi = PARAMETERS["rho_min"]["default"], PARAMETERS["rho_max"]["default"]
    assert f"default None: the core's, {lo:g} and {hi:g}" in _entry("rho_min, rho_max")
    assert (SolverOptions().rho_min, SolverOptions().rho_max) == (None, None)
    opts = SolverOptions(rho_min=0.9, rho_max=1.1)
    assert (opts.rho_min, opts.rho_max) == (0.9, 1.1)
    with pytest.raises(ValueError, match=r"rho_min must be in \(0, 1\), got -0.5"):
        SolverOptions(rho_min=-0.5)
    # a band without rho0 would remove still water's surface particles at the first step
    with pytest.raises(ValueError, match=r"rho_min must be in \(0, 1\), got 1.25"):
        SolverOptions(rho_min=1.25)
    with pytest.raises(ValueError, match=r"rho_max must be in \(1, inf\), got 0.5"):
        SolverOptions(rho_max=0.5)
    assert not {"rho_min", "rho_max"} & set(case_attributes(SolverOptions()))
    assert case_attributes(opts)["rho_max"] == 1.1
    assert case_hash(SolverOptions()) != case_hash(SolverOptions(rho_max=1.2))


def test_density_out_is_the_cores_choice_and_recorded_only_when_set():
    """None stands for the core's default ("remove"); a value is checked against the table's
    choices; unset, it leaves the attributes and the case hash of earlier runs unchanged."""
    from sphwave.options import case_attributes, case_hash

    assert PARAMETERS["density_out"]["default"] == "remove"
    assert PARAMETERS["density_out"]["choices"] == ("remove", "stop")
    assert SolverOptions().density_out is None
    assert SolverOptions(density_out="stop").density_out == "stop"
    message = r"density_out must be one of \('remove', 'stop'\), got 'exclude'"
    with pytest.raises(ValueError, match=message):
        SolverOptions(density_out="exclude")
    assert "density_out" not in case_attributes(SolverOptions())
    assert case_attributes(SolverOptions(density_out="remove"))["density_out"] == "remove"
    assert case_hash(SolverOptions()) != case_hash(SolverOptions(density_out="stop"))
