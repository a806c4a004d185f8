"""The pyo3 binding never panics across the boundary: hypothesis fuzzes ``_core.Engine``'s
arguments and calls; every failure is ValueError, TypeError, OverflowError or SimulationError.
A Rust panic would surface as pyo3's PanicException, a BaseException the test would not catch.
``simulate`` turns one into :class:`sphwave.InternalError` (checked with a fake panic)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_binding import make, small_tank

import sphwave
from sphwave import _core  # a missing core fails the run, never skips
from sphwave.run.health import no_panics

ALLOWED = (ValueError, TypeError, OverflowError, _core.SimulationError)
FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, -1.0, 5e-324]),
)
POSITIVE = st.one_of(st.floats(min_value=1e-3, max_value=1e3), FLOATS)
INTS = st.one_of(st.integers(min_value=-(2**70), max_value=2**70), st.integers(-3, 300))
ODD = st.one_of(st.none(), st.text(max_size=4), st.booleans(), st.lists(st.integers(), max_size=2))
MOTION = st.fixed_dictionaries(
    {"law": st.one_of(st.sampled_from(["goring", "rayleigh", "still"]), st.text(max_size=5))},
    optional={"wave_height": POSITIVE, "depth": POSITIVE, "extra": FLOATS},
)
# domains that contain the test tank (x in [-0.04, 0.2], z in [-0.04, 0.1]) or are invalid
LOW = st.sampled_from([-0.2, -0.5, -1e6, -1e300, math.nan, -math.inf, 0.3])
HIGH = st.sampled_from([0.5, 0.3, 1e6, 1e300, math.nan, math.inf, -0.5])
KWARGS = st.fixed_dictionaries(
    {},
    optional={
        "dp": POSITIVE,
        "h": POSITIVE,
        "c0": POSITIVE,
        "rho0": POSITIVE,
        "gamma": POSITIVE,
        "gravity": FLOATS,
        "alpha": FLOATS,
        "cfl": FLOATS,
        "shepard_every": st.one_of(INTS, ODD),
        "kernel": st.one_of(st.sampled_from(["cubic", "wendland"]), st.text(max_size=4), ODD),
        "threads": st.one_of(st.none(), INTS, ODD),
        "dt_floor": FLOATS,
        "rho_min": FLOATS,  # the band, which check_health applies under density_out "stop"
        "rho_max": FLOATS,
        "density_out": st.one_of(st.sampled_from(["remove", "stop"]), ODD),
        "domain": st.one_of(st.tuples(LOW, HIGH, LOW, HIGH), ODD),
        "motions": st.one_of(st.lists(MOTION, max_size=2), ODD),
    },
)
ARRAYS = st.fixed_dictionaries(
    {},
    optional={
        "x": FLOATS,  # also outside the domain
        "rho": FLOATS,
        "mass": FLOATS,
        "vx": st.one_of(st.floats(-50, 50), FLOATS),
        "kind": st.integers(0, 255),
        "group": st.integers(-(2**31), 2**32 - 1),
        "truncate": st.integers(0, 3),
    },
)


def _hostile_arrays(args, changes):
    args = {k: v.copy() for k, v in args.items()}
    for key, value in changes.items():
        if key == "truncate":
            args["z"] = args["z"][: len(args["z"]) - value]
        elif key == "group":
            args["group"] = np.full(args["x"].size, value % 2**32, dtype=np.uint32)
            args["group"][::2] = 0
        elif key == "kind":
            args["kind"][3] = value
        else:
            args[key][5] = value
    return args


@settings(max_examples=150, deadline=None)
@given(KWARGS, ARRAYS, st.lists(FLOATS, min_size=2, max_size=4))
def test_fuzzed_engine_input_never_panics(kwargs, arrays, points):
    exercise_engine(kwargs, arrays, points)


def exercise_engine(kwargs, arrays, points) -> bool:
    """Build an engine from hostile arguments and call each of its methods; every failure must
    be one of ALLOWED. Whether the engine was accepted (also for benches/fuzz.py)."""
    args, base = small_tank()
    args = _hostile_arrays(args, arrays)
    if "group" in args:
        base["group"] = args.pop("group")
    try:
        e = make(args, {**base, **kwargs})
    except ALLOWED:
        return False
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
        except ALLOWED:
            pass
    return True


def test_a_panic_in_the_core_becomes_internal_error(fake_core, tmp_path, monkeypatch):
    class PanicException(BaseException):  # the shape of pyo3's, which is not importable
        pass

    def panic(self, t_end):
        raise PanicException("index out of bounds: the len is 3 but the index is 7")

    monkeypatch.setattr(fake_core.Engine, "advance", panic)
    out = tmp_path / "run.nc"
    with pytest.raises(sphwave.InternalError, match="Rust panic.*index out of bounds"):
        sphwave.simulate(output=out, flat_length=1.0, dp=0.03, duration=0.1, gauges=[0.5])
    assert sphwave.open_dataset(out).attrs["status"] == "failed"  # the file is closed, valid
    with pytest.raises(KeyboardInterrupt), no_panics():  # anything else passes through
        raise KeyboardInterrupt


HANGS = {
    "particle outside the domain": 'args["x"][0] = -0.3; make(args, kwargs).step(1)',
    "free_surface from x, z = -2e16, -1.6e112 m": (
        "make(args, kwargs).free_surface(np.array([-2.18e16]), np.array([-1.6e112]), 0.2)"
    ),
}


@pytest.mark.parametrize("what", list(HANGS))
def test_core_calls_that_used_to_hang_return(what):
    """Found by the fuzz above; fixed in the core (c099097, 019ac2e). In a subprocess, so that
    a regression fails the test instead of hanging the suite. The watchdog allows 60 s: the
    call itself takes milliseconds, but the subprocess's start (Python, NumPy, the core) took
    over 10 s on a 2-core machine at load 10 (two such false hangs on 17 Dec)."""
    code = (
        f"import sys\nimport numpy as np\nsys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "from test_binding import small_tank, make\nargs, kwargs = small_tank()\n"
        f"try:\n    {HANGS[what]}\nexcept ValueError:\n    pass\n"
    )
    root = Path(__file__).parents[1]
    try:
        proc = subprocess.run(
            [sys.executable, "-c", code], timeout=60, capture_output=True, text=True, cwd=root
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"the engine hung for 60 s: {what}")
    assert proc.returncode == 0, proc.stderr
