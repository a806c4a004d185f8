"""The pyo3 binding: array round trips, bad input, interpolation and the Goring functions."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave import _core

DP = 0.02


def small_tank(n_fluid_x: int = 6, n_fluid_z: int = 5, **overrides):
    """A few fluid particles on a lattice above two rows of fixed boundary particles."""
    xs, zs, kinds = [], [], []
    for i in range(n_fluid_x):
        for j in range(n_fluid_z):
            xs.append((i + 0.5) * DP)
            zs.append((j + 0.5) * DP)
            kinds.append(0)
    for layer in range(2):
        for i in range(-2, n_fluid_x + 2):
            xs.append((i + 0.5) * DP)
            zs.append(-(layer + 0.5) * DP)
            kinds.append(1)
    n = len(xs)
    args = dict(
        x=np.array(xs),
        z=np.array(zs),
        vx=np.zeros(n),
        vz=np.zeros(n),
        mass=np.full(n, 1000.0 * DP * DP),
        rho=np.full(n, 1000.0),
        kind=np.array(kinds, dtype=np.uint8),
    )
    kwargs = dict(dp=DP, h=1.3 * DP, c0=20.0, domain=(-0.2, 0.5, -0.2, 0.5), threads=1)
    kwargs.update(overrides)
    return args, kwargs


def make(args, kwargs):
    return _core.Engine(
        args["x"],
        args["z"],
        args["vx"],
        args["vz"],
        args["mass"],
        args["rho"],
        args["kind"],
        **kwargs,
    )


def test_round_trip_keeps_every_array():
    args, kwargs = small_tank()
    rng = np.random.default_rng(1)
    args["vx"] = rng.normal(size=args["x"].size) * 1e-3
    args["rho"] = 1000.0 + rng.random(args["x"].size) - 0.5  # half of them below rho0
    e = make(args, kwargs)
    pos = e.positions()
    assert pos.shape == (args["x"].size, 2)
    np.testing.assert_array_equal(pos[:, 0], args["x"])
    np.testing.assert_array_equal(pos[:, 1], args["z"])
    np.testing.assert_array_equal(e.velocities()[:, 0], args["vx"])
    np.testing.assert_array_equal(e.masses(), args["mass"])
    np.testing.assert_array_equal(e.kinds(), args["kind"])
    fluid = args["kind"] == 0
    np.testing.assert_array_equal(e.densities()[fluid], args["rho"][fluid])
    # boundary densities are clamped at rho0 from below, never changed above
    below = ~fluid & (args["rho"] < 1000.0)
    above = ~fluid & (args["rho"] >= 1000.0)
    assert below.sum() >= 3 and above.sum() >= 3
    assert np.all(e.densities()[below] == 1000.0)
    np.testing.assert_array_equal(e.densities()[above], args["rho"][above])
    assert not e.lost().any()
    assert e.n_particles == args["x"].size and e.n_lost == 0 and e.time == 0.0


def test_advance_moves_time_and_keeps_order():
    args, kwargs = small_tank()
    e = make(args, kwargs)
    steps = e.advance(0.01)
    assert steps > 0 and e.steps == steps
    assert math.isclose(e.time, 0.01, abs_tol=1e-12)
    lo, hi = e.dt_range
    assert 0 < lo <= hi
    # boundary particles never move, and come back in the caller's order
    bound = args["kind"] == 1
    np.testing.assert_array_equal(e.positions()[bound, 0], args["x"][bound])
    np.testing.assert_array_equal(e.positions()[bound, 1], args["z"][bound])


def tait_pressure(rho, c0, rho0=1000.0, gamma=7.0):
    """Tait's equation of state, p = B ((rho / rho0)^gamma - 1), B = c0^2 rho0 / gamma (Pa),
    written out here independently of the core."""
    return c0**2 * rho0 / gamma * ((np.asarray(rho) / rho0) ** gamma - 1.0)


def test_pressure_is_tait_and_still_water_gets_it_from_its_weight():
    """Started at the hydrostatic density (Tait's inverse at p = rho0 g (d - z)), every fluid
    particle's pressure is its weight's, rho0 g (d - z), to round-off; after stepping, the
    pressure is still Tait's of the density. Catches an engine built with gamma = 6 (both
    checks fail by percents)."""
    args, kwargs = small_tank(n_fluid_x=20, n_fluid_z=10)
    d, g, c0 = 10 * DP, 9.81, kwargs["c0"]
    b = c0**2 * 1000.0 / 7.0
    depth = np.maximum(d - args["z"], 0.0)
    args["rho"] = 1000.0 * (1.0 + 1000.0 * g * depth / b) ** (1.0 / 7.0)
    e = make(args, kwargs)
    fluid = args["kind"] == 0
    np.testing.assert_allclose(e.pressures()[fluid], 1000.0 * g * depth[fluid], rtol=1e-9)
    e.advance(0.01)
    p = e.pressures()
    np.testing.assert_allclose(p, tait_pressure(e.densities(), c0), rtol=1e-9, atol=1e-9 * b)
    assert p[fluid].max() > 500.0  # ~rho0 g d = 981 Pa at the bed: not all zero


def test_lists_and_integer_arrays_are_accepted():
    args, kwargs = small_tank()
    args = {k: v.tolist() for k, v in args.items()}
    e = make(args, kwargs)
    assert e.n_particles == len(args["x"])


@pytest.mark.parametrize(
    "field, value, name",
    [
        ("x", np.nan, "x"),
        ("z", np.inf, "x/z"),
        ("vx", np.nan, "vx"),
        ("mass", 0.0, "mass"),
        ("mass", -1.0, "mass"),
        ("rho", 0.0, "rho"),
        ("rho", np.nan, "rho"),
        ("kind", 7, "kind"),
    ],
)
def test_bad_particle_values_name_the_argument(field, value, name):
    args, kwargs = small_tank()
    arr = np.array(args[field], dtype=float if field != "kind" else np.int64)
    arr[3] = value
    args[field] = arr
    with pytest.raises(ValueError, match=name.split("/")[0]):
        make(args, kwargs)


@pytest.mark.parametrize("field", ["z", "vx", "vz", "mass", "rho", "kind"])
def test_mismatched_lengths_name_the_argument(field):
    args, kwargs = small_tank()
    args[field] = args[field][:-1]
    with pytest.raises(ValueError, match=rf"`{field}`.*length"):
        make(args, kwargs)


@pytest.mark.parametrize(
    "key, value",
    [
        ("dp", 0.0),
        ("dp", -0.01),
        ("h", 0.0),
        ("h", float("nan")),
        ("c0", -3.0),
        ("rho0", 0.0),
        ("cfl", 1.5),
        ("alpha", -0.1),
        ("alpha_boundary_factor", -1.0),
        ("alpha_boundary_factor", 11.0),
        ("delta", 1.5),
        ("delta", float("nan")),
        ("kernel", "gaussian"),
        ("shepard_every", -1),
        ("threads", -1),
        ("threads", 1025),
        ("cfl", 0.005),
        ("alpha", 1.5),
        ("h", 3.5 * DP),
        ("shepard_every", 10**9 + 1),
        ("domain", (1.0, 0.0, 0.0, 1.0)),
    ],
)
def test_bad_parameters_name_the_parameter(key, value):
    args, kwargs = small_tank()
    kwargs[key] = value
    with pytest.raises(ValueError, match=key):
        make(args, kwargs)


def test_empty_particle_set_is_refused():
    args, kwargs = small_tank()
    args = {k: v[:0] for k, v in args.items()}
    with pytest.raises(ValueError, match="empty"):
        make(args, kwargs)


def test_bad_motion_specs_are_refused():
    args, kwargs = small_tank()
    args["kind"] = args["kind"].copy()
    args["kind"][-1] = 2
    with pytest.raises(ValueError, match="group"):
        make(args, kwargs)  # moving particle but no motion
    for spec in ({"law": "wobble"}, {"law": "goring", "depth": 0.3}, "goring"):
        with pytest.raises(ValueError, match="motion"):
            make(args, dict(kwargs, motions=[spec]))
    e = make(args, dict(kwargs, motions=[{"law": "goring", "wave_height": 0.03, "depth": 0.1}]))
    dx, dz, u, w = e.motion_at(0, 0.5)
    assert (dx, u) == _core.goring_motion(0.5, 0.03, 0.1)
    assert dz == 0.0 and w == 0.0


def test_interpolation_reads_inside_and_outside_the_water():
    args, kwargs = small_tank(n_fluid_x=20, n_fluid_z=10)
    e = make(args, kwargs)
    out = e.interpolate(np.array([[0.2, 0.1], [0.2, 0.45]]))
    assert set(out) == {"fraction", "vx", "vz", "pressure"}
    # lattice sums of the cubic spline at h = 1.3 dp are 1 to within a few per mille
    assert abs(out["fraction"][0] - 1.0) < 0.01
    assert out["fraction"][1] == 0.0 and np.isnan(out["vx"][1])
    z = e.free_surface(np.array([0.2]), np.array([0.0]), 0.45)
    # the top row of particles sits at 9.5 dp; the 0.5 contour lies about half a spacing above
    assert abs(z[0] - 10 * DP) < 0.5 * DP
    dry = e.free_surface(np.array([0.45]), np.array([0.0]), 0.45)
    assert np.isnan(dry[0])
    with pytest.raises(ValueError, match="points"):
        e.interpolate(np.zeros((3, 3)))


def test_goring_functions():
    h, d = 0.09, 0.3
    assert math.isclose(_core.goring_stroke(h, d), math.sqrt(16 * h * d / 3), rel_tol=1e-14)
    x, u = _core.goring_motion(0.0, h, d)
    assert x == 0.0 and u > 0.0
    with pytest.raises(ValueError, match="wave_height"):
        _core.goring_motion(1.0, -0.1, d)


def test_simulation_error_is_a_runtime_error():
    assert issubclass(_core.SimulationError, RuntimeError)


def test_ctrl_c_interrupts_advance_promptly(sigint_raises):
    """SIGINT during a long ``advance`` raises KeyboardInterrupt within a fraction of a second."""
    import os
    import signal
    import threading
    import time

    args, kwargs = small_tank(n_fluid_x=20, n_fluid_z=10)
    e = make(args, kwargs)
    sent = {}

    def interrupt():
        sent["t"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        e.advance(1.0e6)  # would take hours
    latency = time.perf_counter() - sent["t"]
    timer.join()
    assert latency < 0.5, f"took {latency:.3f} s to react to Ctrl-C"
    # the engine is still usable and consistent after the interrupt
    t = e.time
    assert 0 < t < 1.0e6
    e.advance(t + 1e-3)
    assert e.time >= t + 1e-3 - 1e-12


def test_state_round_trip_continues_bit_identically():
    args, kwargs = small_tank(n_fluid_x=12, n_fluid_z=8, threads=2)
    straight = make(args, kwargs)
    straight.step(60)
    first = make(args, kwargs)
    first.step(30)
    state = first.state()
    second = make(args, kwargs)
    second.set_state(state)
    second.step(30)
    assert second.time == straight.time and second.steps == straight.steps
    np.testing.assert_array_equal(second.positions(), straight.positions())
    np.testing.assert_array_equal(second.velocities(), straight.velocities())
    np.testing.assert_array_equal(second.densities(), straight.densities())
    # a state with the wrong length or a missing key is refused with a message
    bad = dict(state, rho=state["rho"][:-1])
    with pytest.raises(ValueError, match="rho"):
        second.set_state(bad)
    missing = {k: v for k, v in state.items() if k != "id"}
    with pytest.raises(ValueError, match="id"):
        second.set_state(missing)


def test_rayleigh_law_has_the_longer_stroke():
    h, d = 0.15, 0.3
    x_end, _ = _core.rayleigh_motion(100.0, h, d)
    # X_p -> S (1 + tanh(3.8)) / 2 ... at late times; compare against Goring's end point
    g_end, _ = _core.goring_motion(100.0, h, d)
    assert math.isclose(x_end / g_end, math.sqrt(1 + h / d), rel_tol=1e-9)


def test_health_check_raises_simulation_error_with_time_and_place():
    args, kwargs = small_tank()
    e = make(args, dict(kwargs, density_out="stop"))  # "remove" would take the particle out
    e.check_health()
    state = e.state()
    fluid = np.flatnonzero(state["kind"] == 0)[0]
    state["rho"][fluid] = 2000.0
    e.set_state(state)
    with pytest.raises(_core.SimulationError, match=r"t = 0\.0+ s .*density.*\(x, z\)"):
        e.check_health()


def test_engine_accepts_the_rayleigh_law():
    args, kwargs = small_tank()
    args["kind"] = args["kind"].copy()
    args["kind"][-1] = 2
    spec = {"law": "rayleigh", "wave_height": 0.03, "depth": 0.1}
    e = make(args, dict(kwargs, motions=[spec]))
    dx, _, u, _ = e.motion_at(0, 0.5)
    assert (dx, u) == _core.rayleigh_motion(0.5, 0.03, 0.1)


def test_shepard_every_and_kernel_reach_the_core():
    """Through the tank's own path (Case -> tank_scenario -> Engine), a still tank: the
    densities after 29 steps are the same with the filter every 30 steps or off, and differ
    after the 30th (measured: up to 3.8 kg/m^3); the Wendland kernel changes them at the first
    step.
    Catches engine_kwargs (cases/scenario.py) dropping shepard_every or kernel (the core's
    defaults would run)."""
    from sphwave.cases.tank.probe import tank_scenario

    def densities(steps, **options):
        case = sphwave.Case(flat_length=1.0, dp=0.03, duration=0.3, gauges=[0.5], **options)
        sc = tank_scenario(case)
        sc.engine_kwargs["motions"] = [{"law": "still"}]
        e = _core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
        out = []
        for n in steps:
            e.step(n - e.steps)
            out.append(e.densities())
        return out

    on29, on30 = densities([29, 30], shepard_every=30, threads=1)
    off29, off30 = densities([29, 30], shepard_every=0, threads=1)
    np.testing.assert_array_equal(on29, off29)
    assert np.abs(on30 - off30).max() > 0.1  # kg/m^3: the filter ran at step 30
    (cubic1,) = densities([1], kernel="cubic", threads=1)
    (wendland1,) = densities([1], kernel="wendland", threads=1)
    assert np.abs(cubic1 - wendland1).max() > 1e-4  # measured 9e-3 kg/m^3; round-off 1e-13


def test_density_diffusion_and_wall_viscosity_reach_the_core():
    """delta changes only densities' evolution at first; the wall viscosity factor changes
    the fluid's velocities next to the walls; both off is the plain scheme, bit for bit."""
    args, kwargs = small_tank()
    kwargs = {**kwargs, "scheme": "paper"}  # the engine's defaults: no diffusion
    rng = np.random.default_rng(3)
    args["vx"] = np.where(np.asarray(args["kind"]) == 0, rng.normal(0, 0.05, len(args["x"])), 0.0)
    runs = {}
    for name, extra in {
        "plain": {},
        "explicit": {"delta": 0.0, "alpha_boundary_factor": 1.0},
        "delta": {"delta": 0.1},
        "slip": {"alpha_boundary_factor": 0.0},
    }.items():
        e = make(args, {**kwargs, **extra})
        e.step(20)
        runs[name] = (e.densities(), e.velocities())
    assert np.array_equal(runs["plain"][0], runs["explicit"][0])
    assert np.array_equal(runs["plain"][1], runs["explicit"][1])
    assert not np.array_equal(runs["plain"][0], runs["delta"][0])
    assert not np.array_equal(runs["plain"][1], runs["slip"][1])


PARAMETER_KEYS = {
    "default",
    "min",
    "max",
    "min_inclusive",
    "max_inclusive",
    "integer",
    "choices",
    "unit",
    "doc",
}
ENGINE_SETTINGS = [
    "rho0",
    "gamma",
    "gravity",
    "alpha",
    "alpha_boundary_factor",
    "delta",
    "viscosity",
    "nu",
    "shifting",
    "shifting_surface_threshold",
    "cfl",
    "shepard_every",
    "kernel",
    "threads",
    "dt_floor",
    "rho_min",
    "rho_max",
    "density_out",
]


def test_parameters_table_has_the_contracts_shape():
    table = _core.PARAMETERS
    assert list(table)[:3] == ["scheme", "coef_h", "coef_sound"]
    for name in [*ENGINE_SETTINGS, "dp", "h", "c0", "max_lost_fraction"]:
        assert name in table, name
    assert "dt_floor_fraction" in table
    for name, spec in table.items():
        assert set(spec) == PARAMETER_KEYS, name
        assert isinstance(spec["default"], (float, int, str)), name
        assert spec["integer"] == isinstance(spec["default"], int), name
        assert (spec["choices"] is None) != isinstance(spec["default"], str), name
        assert spec["unit"] and spec["doc"].endswith("."), name
        for bound in ("min", "max"):
            assert spec[bound] is None or isinstance(spec[bound], float), name
    # the agreed values (issue 12)
    assert table["alpha"]["max"] == 1.0 and table["alpha"]["max_inclusive"]
    assert table["coef_sound"]["default"] == 10.0
    assert table["c0"]["default"] == 10.0 * math.sqrt(9.81 * 0.3)
    assert table["cfl"]["min"] == 0.01
    assert table["kernel"]["choices"] == ("cubic", "wendland")
    assert table["shepard_every"]["default"] == 0 and table["shepard_every"]["max"] == 1e9
    assert _core.SCHEMES["paper"]["shepard_every"] == 30
    assert (table["rho_min"]["default"], table["rho_max"]["default"]) == (0.8, 1.3)


def test_omitted_settings_are_the_tables_defaults():
    """An engine built without the optional settings runs bit for bit as one given every
    default of PARAMETERS explicitly."""
    args, kwargs = small_tank()
    kwargs.pop("threads")
    explicit = {name: _core.PARAMETERS[name]["default"] for name in ENGINE_SETTINGS}
    runs = []
    for extra in ({}, explicit):
        e = make(args, {**kwargs, **extra})
        e.step(15)
        runs.append((e.positions(), e.densities(), e.dt))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]


@pytest.mark.parametrize("name", ENGINE_SETTINGS)
def test_the_engine_refuses_just_outside_the_tables_range(name):
    """Each bound of PARAMETERS is the one the core enforces, and the bounds themselves pass."""
    spec = _core.PARAMETERS[name]
    args, kwargs = small_tank()
    if spec["choices"] is not None:
        with pytest.raises(ValueError, match=name):
            make(args, {**kwargs, name: "none-such"})
        return
    for bound, side in (("min", -1), ("max", 1)):
        edge = spec[bound]
        if edge is None:
            continue
        step = 1 if spec["integer"] else 1e-9 * max(1.0, abs(edge))
        outside = edge + side * step
        if spec["integer"]:
            outside = int(outside)
        with pytest.raises(ValueError, match=name):
            make(args, {**kwargs, name: outside})
        if spec[f"{bound}_inclusive"] and name != "threads":  # hundreds of threads: slow
            make(args, {**kwargs, name: int(edge) if spec["integer"] else edge})


def test_health_limits_default_to_the_tables():
    """An engine built without a band has the table's, which check_health() applies: a
    density just inside it passes, one just outside it fails (under density_out "stop"); a
    bad limit is refused naming it."""
    args, kwargs = small_tank()
    e = make(args, dict(kwargs, density_out="stop"))
    state = e.state()
    fluid = np.flatnonzero(state["kind"] == 0)[0]
    hi = _core.PARAMETERS["rho_max"]["default"] * 1000.0
    for rho, ok in ((hi - 1e-6, True), (hi + 1e-6, False)):
        state["rho"][fluid] = rho
        e.set_state(state)
        if ok:
            e.check_health()
        else:
            with pytest.raises(_core.SimulationError, match="density"):
                e.check_health()
    with pytest.raises(ValueError, match="max_lost_fraction"):
        e.check_health(max_lost_fraction=2.0)


def test_density_out_refuses_an_unknown_choice_naming_it_and_the_choices():
    args, kwargs = small_tank()
    with pytest.raises(
        ValueError, match=r'density_out.*unknown density_out "exclude".*\["remove", "stop"\]'
    ):
        make(args, dict(kwargs, density_out="exclude"))


def test_a_density_outside_the_band_is_removed_at_the_end_of_the_step_by_default():
    """Under the default "remove" the particle is lost after one step and the health check
    passes; under "stop" it stays and the health check raises."""
    args, kwargs = small_tank()
    for out in (None, "remove", "stop"):
        e = make(args, kwargs if out is None else dict(kwargs, density_out=out))
        state = e.state()
        k = np.flatnonzero(state["kind"] == 0)[-1]
        state["rho"][k] = 600.0
        e.set_state(state)
        e.step()
        victim = int(state["id"][k])
        if out == "stop":
            assert e.n_lost == 0 and not e.lost()[victim]
            with pytest.raises(_core.SimulationError, match="density"):
                e.check_health()
        else:
            assert e.n_lost == 1 and e.lost()[victim], out
            e.check_health()


RAISING_LOG_FILTER = """
import io, logging, sys
import numpy as np
sys.path.insert(0, {tests!r})
from test_binding import make, small_tank

class Refused(Exception):
    pass

def refuse(record):
    raise Refused(record.getMessage())

handler = logging.StreamHandler(io.StringIO())
handler.addFilter(refuse)
logging.getLogger("sphwave_core").addHandler(handler)
logging.getLogger("sphwave_core").setLevel(logging.INFO)
args, kwargs = small_tank()
args["x"] = args["x"].copy()
args["x"][0] = 0.45  # fluid particle 0 flies out of the domain (x < 0.5) at once
args["vx"] = np.where(np.arange(args["x"].size) == 0, 50.0, 0.0)
e = make(args, kwargs)  # nothing lost yet: no log record
try:
    e.advance(0.01)
except Refused as err:
    print("raised:", err)
"""


def test_an_exception_raised_by_logging_during_a_call_is_raised_by_it():
    """The core's log record ("left the domain") runs Python's logging inside ``advance``: an
    exception raised there (here by a filter; in a run, the KeyboardInterrupt that a Ctrl-C
    arriving then becomes) is raised by ``advance``, not lost or left set behind its result.
    In a fresh interpreter: the logging binding caches the levels it has seen."""
    import subprocess
    import sys
    from pathlib import Path

    code = RAISING_LOG_FILTER.format(tests=str(Path(__file__).resolve().parent))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "raised: t = " in out.stdout and "left the domain" in out.stdout, out.stdout
