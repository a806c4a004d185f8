"""What is the shelf behind the crest? (issue 13, section 1). One small run and its numbers.

The paper's tank at d/dp = 10, H/d = 0.3, Goring's paddle, cut to a 6 m flat, gauges every
0.5 m from 1 to 5.5 m, 4.4 s, particle snapshots every 0.2 s (about 45 s of one core):

    python benches/validation/shelf_probe.py [--runs DIR]

It prints, per gauge, the crest fit (A, k = w/c, the crest's volume 2 A / k), the datum and the
shelf (docs/formulation.md, "Measurements"); then, per snapshot, the level read from the
particle count alone (each fluid particle holds dp^2 of still water; spread along x by a
Gaussian of 0.15 m; no surface is read) less that of t = 0: the volume in the crest's band
(within 3/k of its maximum), behind it (from 0.8 m), and in all the water past 0.8 m, and the
mean level from 1 m to 4/k behind the crest.

Measured (at the commit of this file), t = 2.8 to 3.8 s, the crest from 3.04 to 4.92 m
(before the beach at 6 m): the crest's band loses 0.0079 m2 (0.1114 to 0.1035) while the
water behind it gains 0.0077 m2 (0.0006 to 0.0083); their sum holds to 0.0002 m2 and all the
water past 0.8 m stays 0.1115-0.1120 m2 (the paddle displaced S d = 0.1138 m2). The shelf is
the volume shed by the decaying crest, and it stays where it is shed: a loss of 0.0079 m2
over 1.88 m of travel, left in place, is a level of 0.0042 m = 0.047 H; the count reads
0.035-0.045 H behind the crest, the gauges' shelf 0.049-0.052 H (1 to 3.5 m; 0.082 at 3 m).
It is not an artefact of reading the surface: on still water the gauge code reads the
lattice within 2e-6 dp and a set disordered by +-0.2 dp within 0.006 dp = 0.002 H here
(tests/measure/test_gauges.py); the gauges read about 0.01 H (0.03 dp) more than the count.
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

import numpy as np

from _sphwave import Case, crest, open_dataset, read_snapshots, simulate

GAUGES = tuple(float(x) for x in np.arange(1.0, 5.51, 0.5))
SIGMA = 0.15
"""Width (m, 5 dp) of the Gaussian that spreads each particle's dp^2 along x: the columns of a
lattice, dp apart, give a smooth level (a sharp bin's edge crossed by a column of 10
particles would move the level of a 0.1 m bin by 0.1 H)."""

STEP = 0.02
"""Spacing (m) of the points where the count's level is computed."""


def run(runs: Path) -> Path:
    """The run's file, made if it is not there."""
    path = runs / "shelf_Hd0.300_dpd10.nc"
    if not path.exists():
        case = Case(
            H_over_d=0.3,
            flat_length=6.0,
            dp=0.03,
            duration=4.4,
            gauges=GAUGES,
            output_interval=0.02,
            snapshot_interval=0.2,
            threads=1,
        )
        simulate(case, progress=False, output=path)
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=Path, default=Path("runs/shelf"))
    args = parser.parse_args()
    args.runs.mkdir(parents=True, exist_ok=True)
    warnings.simplefilter("ignore")
    path = run(args.runs)
    ds, snap = open_dataset(path), read_snapshots(path)
    a = ds.attrs
    h, d, dp = float(a["wave_height"]), float(a["depth"]), float(a["dp"])
    xs, fits, _ = crest.gauge_fits(ds)
    ok = [f for f in fits if f]
    c = crest.celerity_fit(xs[[f is not None for f in fits]], np.array([f.t0 for f in ok]))
    print(f"c = {c:.4f} m/s; stroke S d = {float(a['stroke']) * d:.4f} m2")
    print("   x    A/H  k (1/m)  2A/k (m2)  datum/H  shelf/H")
    vols = []
    for x, f in zip(xs, fits, strict=True):
        if f is None:
            continue
        k = f.w / c
        vols.append((x, 2 * f.amplitude / k))
        print(
            f"{x:4.1f} {f.amplitude / h:6.3f} {k:8.3f} {vols[-1][1]:10.5f} "
            f"{f.datum / h:+8.4f} {f.shelf / h:+8.4f}"
        )
    vx, vv = np.array(vols).T
    print(f"dV/dx of the crests' volume: {np.polyfit(vx, vv, 1)[0]:.5f} m2/m")
    fluid = snap["kind"].values == 0
    grid = np.arange(0.0, float(a["flat_length"]) + 0.3, STEP)
    base = count_level(snap["x"].values[0][fluid], grid, dp)
    k = float(np.nanmean([f.w / c for f in ok]))
    for i, t in enumerate(snap["time"].values):
        kept = ~snap["lost"].values[i][fluid].astype(bool)
        level = count_level(snap["x"].values[i][fluid][kept], grid, dp) - base
        xc = grid[np.argmax(level)]
        band = (grid > xc - 3 / k) & (grid < xc + 3 / k)
        behind = (grid > 0.8) & (grid <= xc - 3 / k)
        shelf = level[(grid > 1.0) & (grid < xc - 4 / k)]
        print(
            f"t = {t:.1f} s, crest at {xc:.2f} m: crest band {level[band].sum() * STEP:.4f}, "
            f"behind {level[behind].sum() * STEP:.4f} m2 (level from 1 m to 4/k behind the "
            f"crest {shelf.mean() / h if shelf.size else float('nan'):.3f} H), past 0.8 m "
            f"{level[grid > 0.8].sum() * STEP:.4f} m2"
        )


def count_level(x: np.ndarray, grid: np.ndarray, dp: float) -> np.ndarray:
    """Level (m) of the water whose particles stand at ``x`` (m), from their count alone: each
    holds dp^2 of still water, spread along x by a Gaussian of SIGMA (m), on ``grid`` (m)."""
    out = np.empty(grid.size)
    for j in range(0, grid.size, 64):  # in blocks, to bound the memory
        g = grid[j : j + 64, None]
        out[j : j + 64] = np.exp(-0.5 * ((g - x[None, :]) / SIGMA) ** 2).sum(1)
    return dp**2 * out / (SIGMA * np.sqrt(2.0 * np.pi))


if __name__ == "__main__":
    main()
