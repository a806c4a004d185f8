"""Still water in a closed box under each boundary scheme (docs/formulation.md, "Boundary
particles", "Initial state"): the dam break's column filling the tank (d = 0.3 m, 0.9 m long,
coef_sound 10; both end walls at hydrostatic density), run for T seconds, optionally after a
settling phase (:func:`sphwave.run.settle.settled_state`); prints the largest fluid speed over
sqrt(g d) over the run (sampled every 0.25 s), when and where (x, z in m) it was reached, and
the speed at the end, the mean height of the lowest fluid layer above the bed's interface (in
dp; 0.5 at the start), the spread of the highest particle of each dp-wide bin 0.2 m or more
from the walls (in dp: a lattice shifted sideways by settling leaves bins without a top-row
particle, so read it with care), the flatness of the surface read by the kernel fluid
fraction against that reading on the start's lattice (largest minus smallest over the
columns 0.2 m or more from the walls, "inner", and over all columns, in dp: beside a wall the
reading itself is 0.63 dp low on the flat lattice), the fluid volume change and the cost per
step.

Usage (from a checkout, with sphwave installed)::

    nice -n 5 python benches/validation/still_box.py --duration 10 --dp 0.03 \
        --set integrator=leapfrog cfl=0.3 threads=1
    nice -n 5 python benches/validation/still_box.py --boundary mdbc_slip --settle 5 \
        --set integrator=leapfrog cfl=0.3 threads=1

Measured 2026-12-17 (commit 3e6e341; the default scheme, low_damping, with the leapfrog at
CFL 0.3: ``--boundary B [--dp 0.015] [--settle 5] --set integrator=leapfrog cfl=0.3
threads=1 [options]``; 1 thread, 2 shared cores)::

    d/dp boundary  settle options                  max |u| (t s, x, z)         10 s   inner all
    10   dbc       none                            0.0224 (3.75, 0.874, 0.276) 0.0094 0.013 0.105
    10   dbc       5 s                             0.0294 (10.0, 0.068, 0.067) 0.0294 0.014 0.100
    10   mdbc      none                            6.64 (8.25 s; 54 lost through the bed) (c)
    10   mdbc_slip none                            0.0376 (0.25, 0.854, 0.253) 0.0070 0.040 0.198
    10   mdbc_slip 5 s                             0.0076 (0.50, 0.036, 0.258) 0.0043 0.013 0.230
    20   dbc       none                            0.0247 (10.0, 0.893, 0.249) 0.0247 0.013 0.102
    20   mdbc_slip none                            0.0503 (0.25, 0.893, 0.275) 0.0048 0.030 0.242
    20   dbc       5 s                             0.0269 (9.00, 0.881, 0.266) 0.0252 0.024 0.139
    20   mdbc_slip 5 s                             0.0052 (0.75, 0.865, 0.268) 0.0036 0.012 0.229
    10   dbc       none   laminar_alpha=0.002 (a)  0.0118 (0.25, 0.881, 0.280) 0.0080 0.009 0.090
    20   dbc       none   laminar_alpha=0.002 (a)  0.0086 (6.75, 0.018, 0.190) 0.0056 0.010 0.089
    10   dbc       none   scheme=paper (b)         0.0219 (2.25, 0.256, 0.207) 0.0047
    10   dbc       5 s    scheme=paper (b)         0.0229 (1.00, 0.602, 0.222) 0.0023

((a) with alpha_boundary_factor=10; (b) without the leapfrog setting: the paper's scheme
keeps its symplectic step at CFL 0.2; the flatness columns are in dp; (c) before the no-slip
variant's mirrored velocity was kept out of continuity, 18 Dec.)

The table above is at h = 2 dp, the default kernel support until 1997509 (17 Dec). Re-measured
2026-12-18 at today's default h = 2.5 dp (cores a9b3db9 and, for mdbc, ec6959a; same
command; 1 thread beside another run on the 2-core guest)::

    d/dp boundary  settle options                  max |u| (t s, x, z)         10 s   inner all
    10   dbc       none                            0.0606 (8.50, 0.887, 0.124) 0.0534 0.013 0.144
    10   mdbc      none                            0.0808 (0.50, 0.022, 0.261) 0.0291 0.194 0.380
    10   mdbc_slip none                            0.0808 (0.50, 0.878, 0.261) 0.0292 0.193 0.382
    10   dbc       5 s                             0.0964 (9.00, 0.890, 0.172) 0.0514 0.028 0.192
    10   mdbc      5 s                             0.0177 (0.75, 0.069, 0.279) 0.0046 0.019 0.312
    10   mdbc_slip 5 s                             0.0178 (0.75, 0.069, 0.279) 0.0046 0.018 0.309
    10   mdbc_slip 5 s    coef_h=2                 0.0076 (0.50, 0.864, 0.258) 0.0043 0.013 0.230
    20   mdbc      5 s                             0.0085 (3.75, 0.066, 0.067) 0.0058 0.010 0.308
    20   mdbc_slip 5 s                             0.0105 (9.75, 0.470, 0.042) 0.0084 0.010 0.301
    10   mdbc      10 s                            0.0127 (1.00, 0.071, 0.277) 0.0063 0.008 0.295
    10   mdbc_slip 10 s                            0.0111 (1.00, 0.829, 0.277) 0.0064 0.007 0.294
    15   mdbc      5 s                             0.0089 (1.50, 0.037, 0.277) 0.0045 0.009 0.300
    15   mdbc_slip 5 s                             0.0089 (1.50, 0.863, 0.278) 0.0046 0.009 0.303
    15   dbc       5 s                             0.0696 (9.00, 0.891, 0.145) 0.0555 0.049 0.177

(the last five rows: b885fe5's core, 18 Dec, ``--dp 0.02`` for d/dp 15; mDBC's hydrostatic
Shepard fallback, 7569068, gives the d/dp 10 rows with a 5 s settling and the unsettled mdbc row
to the digits shown: the box's walls are vertical and its bed flat, where the fallback changes
nothing that matters)

(the last row gives the h = 2 dp table's numbers back: the change is the kernel's). At h = 2.5 dp
the settled mDBC box misses the target below at d/dp 10 (0.0177-0.0178 sqrt(g d), the fastest
particle 0.07 m from the left wall, under the surface, at 0.75 s, 0.0046 by 10 s); at d/dp 20
the no-slip variant meets it (0.0085, beside the left wall near the bed) and ``mdbc_slip``
just misses it (0.0105, in the middle near the bed at 9.75 s, 0.0084 at the end: the speed
still grows at the end), and the DBC box's
wall current is about three times h = 2 dp's (2.7 unsettled, 3.3 settled). At d/dp 15 both mDBC
variants meet it with a 5 s settling (0.0089; DBC 0.0696); at d/dp 10 a 10 s settling brings
them to 0.0111-0.0127, not under 0.01: the fastest particle is always at the contact line beside
an end wall, at the surface, 1-1.5 s after the start, the rearrangement there that the coarser
lattice does not finish settling.

Issue 13's target (max |u| < 0.01 sqrt(g d) for 10 s, surface flat within 0.1 dp) is met by
``boundary="mdbc_slip"`` with a 5 s settling at h = 2 dp, at d/dp 10 and 20 (the surface 0.2 m
from the walls within 0.012-0.013 dp; the columns next to the walls read 0.13-0.2 dp below the
rest, a meniscus at the slip wall), and by no DBC setting that keeps the waves: under DBC the
fastest particles are always in the columns next to the end walls, near the surface, and the kinetic
energy grows about fivefold from 0.5 to 10 s (with either integrator, at d/dp 10, 15 and 20,
with shifting 2, delta 0.05 or 0.2, nu up to 1e-4, settled or not), while under mdbc_slip it
decays tenfold. ``laminar_alpha`` (an artificial viscosity beside the laminar term) stills the
DBC box only with ten times more at the walls, and then a solitary wave of H/d = 0.3 at
d/dp = 10 loses 9.41 % of its crest over 20 d (1.76 % without; 3.21 % at laminar_alpha 0.002
alone; 1.60 % with mdbc_slip; at H/d = 0.5, 9.74 % with DBC and 9.59 % with mdbc_slip:
``propagation.py --ratios R --resolutions 10 --set integrator=leapfrog cfl=0.3 threads=1
[options]``). Before 2026-12-17 the far wall of this box
started dry (rho0), pushing the fluid beside it at up to 1.6 g: the table then read 0.0275
(DBC, the default scheme) and 0.0293 (the paper's), both unsettled.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from propagation import parse_option
from sphwave import _core
from sphwave.cases.dambreak import DamBreak, dambreak_scenario
from sphwave.run.settle import settled_state

DEPTH, LENGTH = 0.3, 0.9


def engine(
    boundary: str, dp: float, threads: int = 1, settle: float = 0.0, **options: object
) -> tuple[_core.Engine, float]:
    """The still box (the column fills the tank), settled for ``settle`` s first if > 0, and
    the settling's residual max |u| / sqrt(g d) (NaN without)."""
    case = DamBreak(
        width=LENGTH - 1e-9,
        height=DEPTH,
        tank_length=LENGTH,
        tank_height=1.5 * DEPTH,
        dp=dp,
        coef_sound=10.0,
        boundary=boundary,
        threads=threads,
        **options,
    )
    sc = dambreak_scenario(case)
    e = _core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)
    residual = float("nan")
    if settle > 0:
        state, residual = settled_state(
            _core, sc.particles.engine_arrays(), sc.engine_kwargs, settle
        )
        e.set_state(state)
        residual /= np.sqrt(9.81 * DEPTH)
    return e, residual


def surface(e: _core.Engine, dp: float) -> np.ndarray:
    """The surface eta read by the kernel fluid fraction on every dp column (m)."""
    xs = (np.arange(int(round(LENGTH / dp))) + 0.5) * dp
    return np.asarray(e.free_surface(xs, np.zeros(xs.size), 2 * DEPTH))


def measure(e: _core.Engine, dp: float, eta0: np.ndarray | None = None) -> dict[str, float]:
    """Speed (and where the fastest particle is), lowest layer, surface spread and volume of
    the fluid; the flatness of the surface against its reading ``eta0`` at t = 0 (the fluid
    fraction beside a wall reads 0.63 dp low on the flat lattice itself)."""
    fluid = np.asarray(e.kinds()) == 0
    pos, vel = np.asarray(e.positions())[fluid], np.asarray(e.velocities())[fluid]
    x, z = pos[:, 0], pos[:, 1]
    inner = (x > 0.2) & (x < LENGTH - 0.2)
    lowest = np.sort(z[inner])[: int((LENGTH - 0.4) / dp)]
    cols = np.floor(x[inner] / dp)
    tops = np.array([z[inner][cols == c].max() for c in np.unique(cols)])
    vol = np.sum(np.asarray(e.masses())[fluid] / np.asarray(e.densities())[fluid])
    xs = (np.arange(int(round(LENGTH / dp))) + 0.5) * dp
    eta = surface(e, dp) - (eta0 if eta0 is not None else 0.0)
    away = (xs > 0.2) & (xs < LENGTH - 0.2)
    speed = np.hypot(vel[:, 0], vel[:, 1])
    return {
        "u_max": float(speed.max() / np.sqrt(9.81 * DEPTH)),
        "x_fast": float(x[np.argmax(speed)]),
        "z_fast": float(z[np.argmax(speed)]),
        "lowest": float(lowest.mean() / dp),
        "spread": float((tops.max() - tops.min()) / dp),
        "flat_inner": float(np.ptp(eta[away]) / dp),
        "flat_all": float(np.ptp(eta) / dp),
        "volume": float(vol),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--dp", type=float, default=0.03)
    parser.add_argument("--boundary", nargs="+", default=["dbc", "mdbc", "mdbc_slip"])
    parser.add_argument("--settle", type=float, default=0.0, help="settling time (s), 0 off")
    parser.add_argument("--set", nargs="+", default=[], metavar="NAME=VALUE")
    args = parser.parse_args()
    options = dict(parse_option(text) for text in args.set)
    print(f"options: {options}, settle {args.settle:g} s")
    print(
        "boundary   settle residual  max|u|/sqrt(gd) over run (t, x, z)  at end  lowest (dp)"
        "  top spread (dp)  flat inner / all (dp)  dV/V  steps  ms/step"
    )
    for b in args.boundary:
        e, residual = engine(b, args.dp, settle=args.settle, **options)
        # the surface against the start's lattice (settled or not)
        v0, eta0 = measure(e, args.dp)["volume"], surface(engine(b, args.dp, **options)[0], args.dp)
        start = time.perf_counter()
        worst, t = {"u_max": 0.0}, 0.0
        while t < args.duration - 1e-9:
            t = min(t + 0.25, args.duration)
            e.advance(t)
            now = measure(e, args.dp, eta0)
            if now["u_max"] > worst["u_max"]:
                worst = dict(now, t=t)
        wall = time.perf_counter() - start
        m = measure(e, args.dp, eta0)
        w = {k: worst.get(k, 0.0) for k in ("t", "x_fast", "z_fast")}
        where = f"({w['t']:.2f} s, {w['x_fast']:.3f}, {w['z_fast']:.3f})"
        print(
            f"{b:9s}  {residual:15.4f}  {worst['u_max']:8.4f} {where:>26s}  {m['u_max']:6.4f}"
            f"  {m['lowest']:11.3f}"
            f"  {m['spread']:15.3f}  {m['flat_inner']:9.3f} / {m['flat_all']:.3f}"
            f"  {m['volume'] / v0 - 1:.1e}  {e.steps:5d}  {1e3 * wall / e.steps:7.3f}  "
            f"lost {e.n_lost}",
            flush=True,
        )


if __name__ == "__main__":
    main()
