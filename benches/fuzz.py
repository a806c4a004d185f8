"""A long fuzz run, outside CI: hostile cases, TOML files, overrides and engine arguments.

    python benches/fuzz.py --examples 10000          # split over the targets below
    python benches/fuzz.py --examples 500 --target engine

Each target is a hypothesis test (the strategies of tests/cases/test_hostile_input.py and
tests/core/test_engine_fuzz.py, which run a few hundred examples in CI, plus probes and the
propagation case here). An example passes when it is accepted (and, if small, runs for
0.01 s) or is refused with ValueError or TypeError naming a parameter (the engine may also
raise OverflowError or SimulationError); anything else is a crash, a Rust panic
(pyo3's PanicException, a BaseException) is a panic, and an example over ``--timeout``
seconds is a hang. Prints, per target, the examples run, the time and the outcome; exit status
1 if any target found something (hypothesis prints its shrunk example).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import tempfile
import time
import traceback
import warnings
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "tests"), str(ROOT / "tests" / "core"), str(ROOT / "tests" / "cases")]

import hypothesis  # noqa: E402
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from test_engine_fuzz import ARRAYS, FLOATS, KWARGS, exercise_engine  # noqa: E402
from test_hostile_input import (  # noqa: E402
    CASE_BASE,
    DAM_BASE,
    TOML_KEYS,
    TOML_VALUES,
    VALUES,
    assert_names_a_parameter,
    run_tiny,
    toml_value,
)

import sphwave  # noqa: E402
from sphwave.cases.casefile import load_case, parse_assignment  # noqa: E402
from sphwave.cases.presets import FAMILIES, PRESETS, named_case, resolve_case  # noqa: E402
from sphwave.options import parameter_names  # noqa: E402

REFUSED = (ValueError, TypeError)
SOLITARY_BASE = dict(H_over_d=0.3, depth=0.1, travel=2.0, duration=0.02, output_interval=0.01)
POINTS = st.one_of(
    st.none(),
    st.none(),
    st.lists(st.tuples(VALUES, VALUES), max_size=3),
    st.lists(st.tuples(st.floats(-0.5, 2.0), st.floats(-0.1, 0.6)), min_size=1, max_size=3),
    VALUES,
)


class Hang(Exception):
    """An example that took longer than the timeout."""


def _alarm(signum: int, frame: Any) -> None:
    raise Hang("example exceeded the timeout")


def _quiet(fn: Any, *args: Any, **kwargs: Any) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fn(*args, **kwargs)


OUTCOMES: dict[str, int] = {}
"""Counts of the examples' outcomes (refused, accepted, ran), printed per target."""


def _count(what: str) -> None:
    OUTCOMES[what] = OUTCOMES.get(what, 0) + 1


def build_and_run(
    cls: Any, base: dict[str, Any], changes: dict[str, Any], probes: Any = None
) -> None:
    if probes is not None:
        changes = {**changes, "probes": probes}
    try:
        case = _quiet(cls, **{**base, **changes})
    except REFUSED as err:
        assert_names_a_parameter(err, [*parameter_names(cls), "probes"], changes)
        _count("refused")
        return
    _count("accepted")
    run_tiny(case)  # runs it for 0.01 s if it is small


def _keys(cls: Any) -> Any:
    return st.sampled_from(parameter_names(cls))


@given(st.dictionaries(_keys(sphwave.Case), VALUES, max_size=3), POINTS)
def target_tank(changes: dict[str, Any], probes: Any) -> None:
    build_and_run(sphwave.Case, CASE_BASE, changes, probes)


@given(st.dictionaries(_keys(sphwave.DamBreak), VALUES, max_size=3), POINTS)
def target_dambreak(changes: dict[str, Any], probes: Any) -> None:
    build_and_run(sphwave.DamBreak, DAM_BASE, changes, probes)


@given(st.dictionaries(_keys(sphwave.SolitaryWave), VALUES, max_size=3), POINTS)
def target_solitary(changes: dict[str, Any], probes: Any) -> None:
    build_and_run(sphwave.SolitaryWave, SOLITARY_BASE, changes, probes)


PRESET_NAMES = st.one_of(
    st.sampled_from([None, *PRESETS]),
    st.builds(lambda f, x: f"{f}:{x}", st.sampled_from(list(FAMILIES)), st.text(max_size=6)),
    st.builds(lambda f, x: f"{f}:{x!r}", st.sampled_from(list(FAMILIES)), st.floats()),
    st.text(max_size=10),
)
ASSIGNMENTS = st.one_of(
    st.builds(lambda k, v: f"{k}={v}", _keys(sphwave.Case), st.text(max_size=12)),
    st.builds(lambda k, v: f"{k}={toml_value(v)}", _keys(sphwave.Case), TOML_VALUES),
    st.text(max_size=16),
)


@given(PRESET_NAMES, st.lists(ASSIGNMENTS, max_size=3))
def target_overrides(name: Any, texts: list[str]) -> None:
    """A preset (or a family with any text after the colon) and ``--set`` texts."""
    try:
        overrides = dict(parse_assignment(t) for t in texts)
        case = _quiet(lambda: resolve_case(named_case(name), overrides))
    except REFUSED:
        _count("refused")
        return
    _count("accepted")
    assert isinstance(case, sphwave.SolverOptions)


@given(st.dictionaries(TOML_KEYS, TOML_VALUES, max_size=4), st.booleans())
def target_toml(data: dict[str, Any], with_base: bool) -> None:
    base = {k: v for k, v in CASE_BASE.items() if "type" not in data} if with_base else {}
    lines = [
        f"{json.dumps(k, ensure_ascii=False)} = {toml_value(v)}"
        for k, v in {**base, **data}.items()
    ]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "case.toml"
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        try:
            _quiet(load_case, path)
            _count("accepted")
        except REFUSED as err:
            assert str(path) in str(err), f"the error does not name the file: {err}"
            _count("refused")


@given(KWARGS, ARRAYS, st.lists(FLOATS, min_size=2, max_size=4))
def target_engine(kwargs: dict[str, Any], arrays: dict[str, Any], points: list[float]) -> None:
    _count("accepted" if exercise_engine(kwargs, arrays, points) else "refused")


TARGETS = {
    "tank": target_tank,
    "dambreak": target_dambreak,
    "solitary": target_solitary,
    "overrides": target_overrides,
    "toml": target_toml,
    "engine": target_engine,
}


def run_target(name: str, examples: int, timeout: float, seed: int | None) -> tuple[int, str]:
    """Run one target for ``examples`` examples; (examples run, outcome)."""
    count = {"n": 0}
    test = TARGETS[name]
    inner = test.hypothesis.inner_test

    def counted(*args: Any, **kwargs: Any) -> None:
        count["n"] += 1
        signal.setitimer(signal.ITIMER_REAL, timeout)
        try:
            inner(*args, **kwargs)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)

    test.hypothesis.inner_test = counted
    configured = settings(
        max_examples=examples,
        deadline=None,
        suppress_health_check=list(HealthCheck),
        database=None,
        derandomize=seed is None,
    )(test)
    if seed is not None:
        configured = hypothesis.seed(seed)(configured)
    try:
        configured()
        return count["n"], "ok"
    except BaseException as err:  # noqa: BLE001 - a panic is a BaseException
        if isinstance(err, KeyboardInterrupt):
            raise
        traceback.print_exc()
        kind = "hang" if isinstance(err, Hang) else type(err).__name__
        return count["n"], f"FOUND {kind}: {str(err).splitlines()[0] if str(err) else ''}"
    finally:
        test.hypothesis.inner_test = inner


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=10000, help="examples over all targets")
    parser.add_argument("--target", choices=list(TARGETS), action="append", help="(repeatable)")
    parser.add_argument("--timeout", type=float, default=60.0, help="s per example (a hang)")
    parser.add_argument("--seed", type=int, default=None, help="random seed (default: fixed)")
    args = parser.parse_args(argv)
    signal.signal(signal.SIGALRM, _alarm)
    names = args.target or list(TARGETS)
    per = max(1, args.examples // len(names))
    found = 0
    total_start = time.perf_counter()
    for name in names:
        start = time.perf_counter()
        OUTCOMES.clear()
        n, outcome = run_target(name, per, args.timeout, args.seed)
        found += outcome != "ok"
        counts = ", ".join(f"{k} {v}" for k, v in OUTCOMES.items())
        print(
            f"{name:<10} {n:>7} examples {time.perf_counter() - start:8.1f} s  {outcome}  "
            f"({counts})"
        )
        sys.stdout.flush()
    print(f"total: {time.perf_counter() - total_start:.1f} s, {found} target(s) found something")
    return 1 if found else 0


if __name__ == "__main__":
    raise SystemExit(main())
