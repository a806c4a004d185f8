"""Still water in a closed box under each boundary scheme (docs/formulation.md, "Boundary
particles"): the dam-break case with the column filling the tank (d = 0.3 m, 0.9 m long,
coef_sound 10), run for T seconds; prints the largest fluid speed over sqrt(g d), the mean
height of the lowest fluid layer above the bed's interface (in dp; 0.5 at the start), the
spread of the surface (highest particle of each column, in dp), the fluid volume change and
the cost per step.

Usage (from a checkout, with sphwave installed)::

    nice -n 5 python benches/validation/still_box.py --duration 10 --dp 0.03
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from sphwave import _core
from sphwave.cases.dambreak import DamBreak, dambreak_scenario

DEPTH, LENGTH = 0.3, 0.9


def engine(boundary: str, dp: float, threads: int = 1) -> _core.Engine:
    """The still box (the column fills the tank)."""
    case = DamBreak(
        width=LENGTH - 1e-9,
        height=DEPTH,
        tank_length=LENGTH,
        tank_height=1.5 * DEPTH,
        dp=dp,
        coef_sound=10.0,
        boundary=boundary,
        threads=threads,
    )
    sc = dambreak_scenario(case)
    return _core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs)


def measure(e: _core.Engine, dp: float) -> dict[str, float]:
    """Speed, lowest layer, surface spread and volume of the fluid (away from the end walls)."""
    fluid = np.asarray(e.kinds()) == 0
    pos, vel = np.asarray(e.positions())[fluid], np.asarray(e.velocities())[fluid]
    x, z = pos[:, 0], pos[:, 1]
    inner = (x > 0.2) & (x < LENGTH - 0.2)
    lowest = np.sort(z[inner])[: int((LENGTH - 0.4) / dp)]
    cols = np.round(x[inner] / dp)
    tops = np.array([z[inner][cols == c].max() for c in np.unique(cols)])
    vol = np.sum(np.asarray(e.masses())[fluid] / np.asarray(e.densities())[fluid])
    return {
        "u_max": float(np.hypot(vel[:, 0], vel[:, 1]).max() / np.sqrt(9.81 * DEPTH)),
        "lowest": float(lowest.mean() / dp),
        "spread": float((tops.max() - tops.min()) / dp),
        "volume": float(vol),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--dp", type=float, default=0.03)
    parser.add_argument("--boundary", nargs="+", default=["dbc", "mdbc", "mdbc_slip"])
    args = parser.parse_args()
    print("boundary   u_max/sqrt(gd)  lowest (dp)  surface spread (dp)  dV/V  steps  ms/step")
    for b in args.boundary:
        e = engine(b, args.dp)
        v0 = measure(e, args.dp)["volume"]
        start = time.perf_counter()
        e.advance(args.duration)
        wall = time.perf_counter() - start
        m = measure(e, args.dp)
        print(
            f"{b:9s}  {m['u_max']:14.4f}  {m['lowest']:11.3f}  {m['spread']:19.3f}"
            f"  {m['volume'] / v0 - 1:.1e}  {e.steps:5d}  {1e3 * wall / e.steps:7.3f}  "
            f"lost {e.n_lost}",
            flush=True,
        )


if __name__ == "__main__":
    main()
