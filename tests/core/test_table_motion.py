"""The tabulated piston through the binding: the motion spec ``{"law": "table", ...}`` and
``table_motion`` agree, follow a smooth motion, and bad tables are refused by name."""

from __future__ import annotations

import numpy as np
import pytest
from test_binding import make, small_tank

from sphwave import _core

H, D = 0.15, 0.3


def goring_table(step: float) -> tuple[list[float], list[float], list[float]]:
    """The Goring law sampled every ``step`` s over [0, 3 s]."""
    time = list(np.arange(0.0, 3.0 + 0.5 * step, step))
    xu = [_core.goring_motion(t, H, D) for t in time]
    return time, [x for x, _ in xu], [u for _, u in xu]


def test_the_engine_moves_as_table_motion():
    args, kwargs = small_tank()
    args["kind"] = args["kind"].copy()
    args["kind"][-1] = 2
    time, x, u = goring_table(0.05)
    spec = {"law": "table", "time": time, "displacement": x, "velocity": u}
    e = make(args, dict(kwargs, motions=[spec]))
    for t in (-1.0, 0.0, 0.3, 0.725, 1.0, 2.99, 3.0, 7.0):
        dx, dz, ux, w = e.motion_at(0, t)
        assert (dx, ux) == _core.table_motion(t, time, x, u)
        assert dz == 0.0 and w == 0.0
    assert e.motion_at(0, time[7])[0] == x[7] and e.motion_at(0, time[7])[2] == u[7]


def test_table_motion_follows_the_goring_law_to_fourth_order():
    errors = []
    for step in (0.04, 0.02):
        time, x, u = goring_table(step)
        mid = np.asarray(time[:-1]) + 0.5 * step
        errors.append(
            max(
                abs(_core.table_motion(t, time, x, u)[0] - _core.goring_motion(t, H, D)[0])
                for t in mid
            )
        )
        # exact at the nodes
        assert all(
            _core.table_motion(t, time, x, u) == (xi, ui)
            for t, xi, ui in zip(time, x, u, strict=True)
        )
    assert 3.7 < np.log2(errors[0] / errors[1]) < 4.4, errors
    assert errors[1] < 1e-6 * _core.goring_stroke(H, D)


BAD = [
    ({"time": [0.0]}, "`time`: the table needs at least 2 samples, got 1"),
    ({"displacement": [0.0, 0.1]}, "time, displacement and velocity must be lists of the same"),
    ({"velocity": [0.0, 0.1, 0.2, 0.3]}, "got 3, 3 and 4"),
    ({"time": [0.0, 1.0, 1.0]}, "times must be strictly increasing, got time\\[2\\] = 1 after"),
    ({"time": [0.0, 2.0, 1.0]}, "`time`: times must be strictly increasing"),
    ({"time": [0.0, float("nan"), 1.0]}, "`time`: time\\[1\\] must be a finite number \\(s\\)"),
    ({"displacement": [0.0, float("inf"), 0.2]}, "`displacement`: displacement\\[1\\] must be"),
    ({"velocity": [0.0, 0.1, float("nan")]}, "`velocity`: velocity\\[2\\] must be a finite"),
]


@pytest.mark.parametrize(("change", "message"), BAD)
def test_bad_tables_are_refused_by_name(change, message):
    table = {"time": [0.0, 1.0, 2.0], "displacement": [0.0, 0.1, 0.2], "velocity": [0.0] * 3}
    table.update(change)
    with pytest.raises(ValueError, match=message):
        _core.table_motion(0.5, table["time"], table["displacement"], table["velocity"])
    args, kwargs = small_tank()
    args["kind"] = args["kind"].copy()
    args["kind"][-1] = 2
    with pytest.raises(ValueError, match=message):
        make(args, dict(kwargs, motions=[{"law": "table", **table}]))


def test_a_table_spec_needs_its_three_lists():
    args, kwargs = small_tank()
    args["kind"] = args["kind"].copy()
    args["kind"][-1] = 2
    spec = {"law": "table", "time": [0.0, 1.0], "displacement": [0.0, 0.1]}
    with pytest.raises(ValueError, match="motion 0 \\(table\\) needs `velocity`"):
        make(args, dict(kwargs, motions=[spec]))
    spec["velocity"] = "fast"
    with pytest.raises(ValueError, match="`velocity` must be a list of numbers"):
        make(args, dict(kwargs, motions=[spec]))
