"""Hostile input (hypothesis): every Case, DamBreak, override or TOML file either runs on a tiny
budget or raises ValueError/TypeError naming a parameter; never another exception, a panic or
a hang. Budgets are small (``max_examples``) so the suite stays fast."""

from __future__ import annotations

import json
import math
import warnings

import pytest
from hypothesis import HealthCheck, event, example, given, settings
from hypothesis import strategies as st

import sphwave
from sphwave.cases.casefile import load_case
from sphwave.cases.presets import resolve_case
from sphwave.options import parameter_names

CASE_BASE = dict(flat_length=1.0, dp=0.03, duration=0.02, output_interval=0.01, gauges=[0.5])
DAM_BASE = dict(width=0.3, height=0.3, tank_length=0.6, tank_height=0.4, dp=0.03, duration=0.01)
MAX_RUN_PARTICLES = 3000
"""Accepted cases up to this many particles are run (for 0.01 s at most); larger ones are only
validated (a huge but valid tank takes its time by design)."""

SPECIAL = [0, -1, 0.0, -0.0, 1e-300, -1e-300, 1e300, 5e-324, 2**64, 10**400, -(10**30)]
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(),
    st.sampled_from([*SPECIAL, math.nan, math.inf, -math.inf]),
)
WRONG_TYPES = st.one_of(
    st.none(),
    st.booleans(),
    st.text(max_size=6),
    st.sampled_from(["1:10", "nan:1", "1:0", "0.02", "cubic", "wendland", "rayleigh", "∞"]),
    st.lists(st.one_of(st.floats(), st.integers(), st.text(max_size=2)), max_size=3),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
    st.binary(max_size=4),
    st.complex_numbers(max_magnitude=10),
)
PLAUSIBLE = st.one_of(
    st.floats(min_value=0.005, max_value=1.5),
    st.integers(min_value=0, max_value=8),
    st.sampled_from(["1:10", "1:2", "cubic", "wendland", "goring", "rayleigh", None, [0.4, 0.6]]),
)
"""Values that are often valid, so that a good share of the cases is accepted and run."""
VALUES = st.one_of(NUMBERS, WRONG_TYPES, PLAUSIBLE)
HOSTILE = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def assert_names_a_parameter(err: Exception, names: list[str], keys) -> None:
    text = str(err)
    assert any(n in text for n in [*names, *map(str, keys)]), f"no parameter named in: {text}"


def build_or_refuse(cls, base, changes):
    """The case, or None after checking the refusal is a ValueError/TypeError naming one."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return cls(**{**base, **changes})
    except (ValueError, TypeError) as err:
        assert_names_a_parameter(err, parameter_names(cls), changes)
        event(f"refused: {type(err).__name__}")
        return None


def run_tiny(case) -> None:
    """Run an accepted case for at most 0.01 s of simulated time, if it is small."""
    from sphwave.cases.tank.geometry import estimate_counts

    if isinstance(case, sphwave.Case) and estimate_counts(case)[0] > MAX_RUN_PARTICLES:
        event("accepted, too large to run here")
        return
    if isinstance(case, sphwave.DamBreak) and case.width * case.height / case.dp**2 > 2000:
        event("accepted, too large to run here")
        return
    if isinstance(case, sphwave.SolitaryWave) and case._estimate_counts()[0] > MAX_RUN_PARTICLES:
        event("accepted, too large to run here")
        return
    duration = min(case.duration, 0.01)
    tiny = case.replace(
        duration=duration,
        output_interval=min(case.output_interval, duration),
        checkpoint_interval=None,
        snapshot_interval=None,
        # hundreds of threads are valid but cost seconds of scheduling on a 2-core runner
        threads=case.threads if case.threads is None or case.threads <= 8 else 2,
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            ds = sphwave.simulate(tiny, progress=False)
        except sphwave.SimulationError as err:
            if not narrowed_band_stop(case, err):
                raise
            event("accepted; the narrowed density band stopped it, saying when and where")
            return
        except ValueError as err:
            if not narrowed_band_refused(case, err):
                raise
            event("refused by the core: the band does not hold the initial state")
            return
    assert ds.attrs["status"] == "complete"
    event("accepted and ran")


def narrowed_band_stop(case, err: Exception) -> bool:
    """Whether ``err`` is the documented end of a run whose density band the case narrowed:
    a band that holds the initial state but not the weakly compressible fluid's own 1-2 % of
    rho0 (e.g. rho_min 0.99999 over the surface's rho0) removes particles by design
    (docs/formulation.md, "Health checks"), and the run must then stop with an error that says
    when (t) and where (the worst particle's x, z). Any other blow-up fails the test."""
    text = str(err)
    narrowed = case.rho_min is not None or case.rho_max is not None
    return (
        narrowed
        and "removed for their density" in text
        and "blew up at t = " in text
        and "(x, z) = (" in text
    )


def narrowed_band_refused(case, err: Exception) -> bool:
    """Whether ``err`` is the core's refusal, before the run, of a band the case narrowed so
    that it excludes some initial fluid density (rho_max 1.001 under the bed's hydrostatic
    1.01): it names the end of the band and the particle, and says the band must hold the
    initial state."""
    text = str(err)
    narrowed = case.rho_min is not None or case.rho_max is not None
    return (
        narrowed
        and ("invalid `rho_min`" in text or "invalid `rho_max`" in text)
        and "which the band [rho_min, rho_max] must hold" in text
        and "(x, z) = (" in text
    )


@pytest.fixture(scope="module")
def _built(core):
    """The compiled core (accepted cases are run on it)."""


@HOSTILE
@given(st.dictionaries(st.sampled_from(parameter_names(sphwave.Case)), VALUES, max_size=3))
def test_case_parameters(_built, changes):
    case = build_or_refuse(sphwave.Case, CASE_BASE, changes)
    if case is not None:
        run_tiny(case)


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(parameter_names(sphwave.Case)), PLAUSIBLE)
def test_case_one_plausible_change_runs_or_is_refused(_built, name, value):
    case = build_or_refuse(sphwave.Case, CASE_BASE, {name: value})
    if case is not None:
        run_tiny(case)


@settings(max_examples=80, deadline=None)
@given(st.dictionaries(st.sampled_from(parameter_names(sphwave.DamBreak)), VALUES, max_size=3))
def test_dambreak_parameters(_built, changes):
    case = build_or_refuse(sphwave.DamBreak, DAM_BASE, changes)
    if case is not None:
        run_tiny(case)


BANDS = [{"rho_min": 0.99999}, {"rho_max": 1.001}, {"rho_min": 1.25}, {"rho_max": 0.5}]
"""Bands the property tests drew: two inside the fluid's own density variation, two without
rho0."""


def every_band(test):
    """Run ``test`` on each of BANDS with each of the two cases, as explicit examples."""
    for changes in BANDS:
        for cls in ("DamBreak", "Case"):
            test = example(changes=changes, cls=cls)(test)
    return test


@every_band
@settings(max_examples=8, deadline=None)
@given(st.sampled_from(BANDS), st.sampled_from(["DamBreak", "Case"]))
def test_a_narrowed_band_is_refused_or_stops_saying_when_and_where(_built, changes, cls):
    """A band without rho0 is refused by its range (rho_min in (0, 1), rho_max > 1); one that
    excludes an initial fluid density (rho_max 1.001) by the core before the run, naming the
    particle (``narrowed_band_refused``); one that holds the initial state but not the
    fluid's own density variation (rho_min 0.99999) runs until the band has removed more than
    max_lost_fraction, then stops naming when and where (``narrowed_band_stop``)."""
    base = DAM_BASE if cls == "DamBreak" else CASE_BASE
    case = build_or_refuse(getattr(sphwave, cls), base, changes)
    if case is not None:
        run_tiny(case)


KEYS = st.one_of(st.sampled_from(parameter_names(sphwave.Case)), st.text(min_size=1, max_size=8))


@settings(max_examples=80, deadline=None)
@given(st.dictionaries(KEYS, VALUES, min_size=1, max_size=3))
def test_overrides_with_unicode_keys(changes):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            resolve_case(None, {**CASE_BASE, **changes})
    except (ValueError, TypeError) as err:
        assert_names_a_parameter(err, parameter_names(sphwave.Case), changes)


def toml_value(v) -> str:
    """A TOML literal for a value from the strategies below."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return (
            "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
        )
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return (
        "{"
        + ", ".join(f"{json.dumps(k, ensure_ascii=False)} = {toml_value(x)}" for k, x in v.items())
        + "}"
    )


TOML_SCALARS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**63), max_value=2**63 - 1),
    st.booleans(),
    st.text(max_size=6),
    st.sampled_from(["1:10", "tank", "dambreak", "goring"]),
)
TOML_VALUES = st.one_of(
    TOML_SCALARS,
    st.lists(TOML_SCALARS, max_size=3),
    st.dictionaries(st.text(max_size=3), TOML_SCALARS, max_size=2),
)
TOML_KEYS = st.one_of(
    st.sampled_from([*parameter_names(sphwave.Case), *parameter_names(sphwave.DamBreak), "type"]),
    st.text(min_size=1, max_size=8),
)


@settings(max_examples=120, deadline=None)
@given(st.dictionaries(TOML_KEYS, TOML_VALUES, max_size=4))
def test_toml_files_with_hostile_values_and_keys(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("toml") / "case.toml"
    base = {k: v for k, v in CASE_BASE.items() if "type" not in data}
    lines = [
        f"{json.dumps(k, ensure_ascii=False)} = {toml_value(v)}"
        for k, v in {**base, **data}.items()
    ]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            load_case(path)
    except (ValueError, TypeError) as err:
        names = [*parameter_names(sphwave.Case), *parameter_names(sphwave.DamBreak), "type"]
        assert_names_a_parameter(err, [*names, f"{path}: not valid TOML"], data)


@settings(max_examples=80, deadline=None)
@given(st.one_of(st.binary(max_size=64), st.text(max_size=64).map(str.encode)))
def test_files_that_are_not_toml(tmp_path_factory, content):
    path = tmp_path_factory.mktemp("junk") / "case.toml"
    path.write_bytes(content)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            load_case(path)
    except (ValueError, TypeError) as err:
        assert str(path) in str(err) or any(
            n in str(err) for n in [*parameter_names(sphwave.Case), "type", "key"]
        ), str(err)


@pytest.mark.parametrize(
    "content",
    [b"\x89HDF\r\n\x1a\n\x00\x00", b"\xff\xfe d\x00p\x00", b"dp = = 1", b"[[[", "dp = 0.02\n" * 2],
)
def test_known_non_toml_files_name_the_file(tmp_path, content):
    path = tmp_path / "bad.toml"
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    with pytest.raises(ValueError, match="bad.toml"):
        load_case(path)
