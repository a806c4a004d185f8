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
import math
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
import numpy as np  # noqa: E402
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from test_binding import make, small_tank  # noqa: E402
from test_engine_fuzz import ARRAYS, FLOATS, KWARGS, _hostile_arrays  # noqa: E402
from test_hostile_input import (  # noqa: E402
    CASE_BASE,
    DAM_BASE,
    TOML_KEYS,
    TOML_VALUES,
    VALUES,
    assert_names_a_parameter,
    toml_value,
)

import sphwave  # noqa: E402
from sphwave import _core  # noqa: E402
from sphwave.cases.casefile import load_case, parse_assignment  # noqa: E402
from sphwave.cases.presets import FAMILIES, PRESETS, named_case, resolve_case  # noqa: E402
from sphwave.options import parameter_names  # noqa: E402

REFUSED = (ValueError, TypeError)
ENGINE_REFUSED = (ValueError, TypeError, OverflowError, _core.SimulationError)
MAX_RUN_PARTICLES = 3000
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


def _particles(case: Any) -> float:
    from sphwave.cases.tank.geometry import estimate_counts

    if isinstance(case, sphwave.Case):
        return estimate_counts(case)[0]
    return case._estimate_counts()[0] if hasattr(case, "_estimate_counts") else math.inf


def run_small(case: Any) -> None:
    """Run an accepted case for at most 0.01 s of simulated time, if it is small."""
    duration = min(case.duration, 0.01)
    tiny = case.replace(
        duration=duration,
        output_interval=min(case.output_interval, duration),
        checkpoint_interval=None,
        snapshot_interval=None,
        threads=case.threads if case.threads is None or case.threads <= 8 else 2,
    )
    ds = _quiet(sphwave.simulate, tiny, progress=False)
    assert ds.attrs["status"] == "complete"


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
    if _particles(case) <= MAX_RUN_PARTICLES:
        run_small(case)
        _count("ran")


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
    args, base = small_tank()
    args = _hostile_arrays(args, arrays)
    if "group" in args:
        base["group"] = args.pop("group")
    try:
        e = make(args, {**base, **kwargs})
    except ENGINE_REFUSED:
        _count("refused")
        return
    _count("accepted")
    pts = np.array(points[: 2 * (len(points) // 2)], dtype=float).reshape(-1, 2)
    for call in (
        lambda: e.step(2),
        lambda: e.advance(e.time + 1e-4),
        e.check_health,
        lambda: e.set_state(e.state()),
        lambda: e.interpolate(pts),
        lambda: e.free_surface(pts[:, 0], pts[:, 1], 0.2),
        lambda: e.motion_at(0, points[0]),
    ):
        try:
            call()
        except ENGINE_REFUSED:
            pass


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
