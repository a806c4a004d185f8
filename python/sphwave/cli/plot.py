"""``sphwave plot run.nc -o figures/``: the figures of a run, written as files."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..io.netcdf import open_dataset
from ..io.snapshots import index_path, read_snapshots

COLORS = ("speed", "pressure", "kind")
"""The ``--color`` choices (those of :func:`sphwave.plot.snapshot`)."""


def add_parser(sub: Any, common: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``plot`` command to the ``sphwave`` sub-parsers."""
    p = sub.add_parser(
        "plot",
        parents=[common],
        help="write the figures of a run: gauges; snapshot and animation if it has snapshots",
        description="Write RUN_gauges.png (eta at each gauge against the solitary-wave theory) "
        "and, if the run wrote snapshots (snapshot_interval), RUN_snapshot.png and an animation "
        "RUN.gif (or .mp4).",
    )
    p.add_argument("run", help="the run's NetCDF file (from 'sphwave run -o')")
    p.add_argument("-o", "--output", default=".", help="folder for the figures (default: .)")
    p.add_argument("--color", choices=COLORS, default="speed", help="colour of the fluid particles")
    p.add_argument(
        "--time",
        type=float,
        default=None,
        help="time of the snapshot figure (s; default: that of the maximum run-up, else the last)",
    )
    p.add_argument("--xlim", type=float, nargs=2, metavar=("X0", "X1"), help="x range (m)")
    p.add_argument("--zlim", type=float, nargs=2, metavar=("Z0", "Z1"), help="z range (m)")
    p.add_argument(
        "--animation",
        choices=("gif", "mp4", "none"),
        default="gif",
        help="animation format (mp4 needs ffmpeg; default gif)",
    )
    p.add_argument("--fps", type=int, default=10, help="animation frames per second")
    p.add_argument("--every", type=int, default=1, help="animate every n-th snapshot")
    p.add_argument("--dpi", type=float, default=120.0, help="pixels per inch of the figures")
    return p


def default_time(ds: Any) -> float | None:
    """Time of the maximum run-up (s) of a tank run, else None (the last snapshot)."""
    if "runup" not in ds or not ds.sizes.get("time", 0):
        return None
    r = np.asarray(ds["runup"].values, dtype=float)
    if not np.isfinite(r).any():
        return None
    return float(ds["time"].values[int(np.nanargmax(r))])


def run(args: argparse.Namespace) -> int:
    """Write the figures; 0 on success, 1 with a message on bad input."""
    try:  # matplotlib (the plot extra), imported only for this command
        from .. import plot
        from ..plot.animation import animate
    except ImportError as err:  # sphwave.MissingExtraError: names the extra to install
        print(f"sphwave: error: {err}", file=sys.stderr)
        return 1

    src = Path(args.run)
    out = Path(args.output)
    try:
        ds = open_dataset(src)
    except (OSError, ValueError) as err:
        print(f"sphwave: error: cannot read {src}: {err}", file=sys.stderr)
        return 1
    out.mkdir(parents=True, exist_ok=True)
    stem = src.stem
    written = []
    if "eta" in ds:
        fig = plot.gauges(ds)
        written.append(out / f"{stem}_gauges.png")
        fig.savefig(written[-1], dpi=args.dpi)
    else:
        print(f"{src}: no gauges (eta); no gauge figure", file=sys.stderr)
    rel = ds.attrs.get("snapshot_index")
    index = src.parent / rel if isinstance(rel, str) else index_path(src)
    if index.exists():
        snaps = read_snapshots(index)
        t = args.time if args.time is not None else default_time(ds)
        fig = plot.snapshot(snaps, args.color, time=t, xlim=args.xlim, zlim=args.zlim)
        written.append(out / f"{stem}_snapshot.png")
        fig.savefig(written[-1], dpi=args.dpi)
        if args.animation != "none":
            written.append(
                animate(
                    snaps,
                    out / f"{stem}.{args.animation}",
                    args.color,
                    fps=args.fps,
                    every=args.every,
                    xlim=args.xlim,
                    zlim=args.zlim,
                )
            )
    else:
        print(f"{src}: no snapshots ({index} not found)", file=sys.stderr)
    for path in written:
        print(f"wrote {path}")
    return 0
