"""``sphwave.animate``: a movie of the tank from a run's snapshots (matplotlib animation)."""

from __future__ import annotations

import logging
import math
import os
import warnings
from pathlib import Path
from typing import Any

import matplotlib as mpl
import numpy as np
import xarray as xr
from matplotlib import animation
from matplotlib.backends.backend_agg import FigureCanvasAgg

from ..io.snapshots import read_snapshots
from .figures import field_values, snapshot, view_box

log = logging.getLogger(__name__)

FORMATS = (".gif", ".mp4")
"""Animation files :func:`animate` writes: GIF (pillow) and MP4 (ffmpeg)."""


def ffmpeg_available() -> bool:
    """Whether matplotlib can write MP4: an ``ffmpeg`` on the PATH (or in
    ``rcParams["animation.ffmpeg_path"]``), or the one the ``imageio-ffmpeg`` package ships,
    which is then made matplotlib's."""
    if animation.writers.is_available("ffmpeg"):
        return True
    try:
        import imageio_ffmpeg  # type: ignore[import-untyped,import-not-found,unused-ignore]

        exe = imageio_ffmpeg.get_ffmpeg_exe()
    except Exception:  # not installed, or its binary is missing
        return False
    mpl.rcParams["animation.ffmpeg_path"] = exe
    return bool(animation.writers.is_available("ffmpeg"))


def color_range(snaps: xr.Dataset, color: str) -> tuple[float | None, float | None]:
    """One colour range for every frame: speed from 0 to its 99.5th percentile over the
    series (m/s); pressure between its 0.5th and 99.5th percentiles (Pa); None for kind."""
    if color == "kind":
        return None, None
    fluid = (snaps["kind"].values == 0)[None, :] & ~snaps["lost"].values.astype(bool)
    values = np.concatenate(
        [field_values(snaps.isel(time=i), color)[fluid[i]] for i in range(snaps.sizes["time"])]
    )
    if values.size == 0:
        return None, None
    hi = float(np.nanpercentile(values, 99.5))
    lo = 0.0 if color == "speed" else float(np.nanpercentile(values, 0.5))
    return lo, hi


def animate(
    snapshots: xr.Dataset | str | os.PathLike[str],
    path: str | os.PathLike[str],
    color: str = "speed",
    *,
    fps: int = 10,
    every: int = 1,
    xlim: tuple[float, float] | None = None,
    zlim: tuple[float, float] | None = None,
    width: float = 10.0,
    dpi: float = 100.0,
) -> Path:
    """Write an animation of the tank, one frame per snapshot, and return its path.

    ``snapshots``: a series from :func:`sphwave.read_snapshots`, or a path it reads.
    ``path``: ``.mp4`` (written with ffmpeg when present; otherwise a GIF with the same name
    and ``.gif`` is written instead, with a warning) or ``.gif`` (pillow). ``color``, ``xlim``,
    ``zlim`` (m) and ``width`` (in) are those of :func:`sphwave.plot.snapshot`, with one colour
    range for the whole series; ``fps`` frames per second; ``every`` keeps every n-th
    snapshot; ``dpi`` pixels per inch.
    """
    if not isinstance(snapshots, xr.Dataset):
        snapshots = read_snapshots(snapshots)
    if isinstance(every, bool) or not isinstance(every, int) or every < 1:
        raise ValueError(f"every must be an integer >= 1, got {every!r}")
    if isinstance(fps, bool) or not isinstance(fps, int) or fps < 1:
        raise ValueError(f"fps must be an integer >= 1, got {fps!r}")
    out = Path(path)
    if out.suffix.lower() not in FORMATS:
        raise ValueError(f"animation file must end in one of {FORMATS}, got {out.name!r}")
    if out.suffix.lower() == ".mp4" and not ffmpeg_available():
        gif = out.with_suffix(".gif")
        warnings.warn(
            f"ffmpeg not found: writing {gif.name} instead of {out.name} (for MP4: pip install "
            "'sphwave[video]', or put an ffmpeg on the PATH)",
            stacklevel=2,
        )
        out = gif
    snaps = snapshots.isel(time=slice(None, None, every))
    vmin, vmax = color_range(snaps, color)
    box = _series_box(snaps, xlim, zlim)
    fig = snapshot(
        snaps.isel(time=0), color, xlim=box[:2], zlim=box[2:], vmin=vmin, vmax=vmax, width=width
    )
    FigureCanvasAgg(fig)
    artists = fig.sphwave_artists  # type: ignore[attr-defined]
    ax = fig.axes[0]
    kind = np.asarray(snaps["kind"].values)

    def update(i: int) -> list[Any]:
        one = snaps.isel(time=i)
        lost = np.asarray(one["lost"].values, dtype=bool)
        xz = np.column_stack([one["x"].values, one["z"].values])
        values = field_values(one, color) if color != "kind" else None
        for k, name in ((0, "fluid"), (1, "fixed"), (2, "paddle")):
            sel = (kind == k) & ~lost
            artists[name].set_offsets(xz[sel])
            if k == 0 and values is not None:
                artists[name].set_array(values[sel])
        ax.set_title(f"t = {float(one['time']):.2f} s", fontsize=10)
        return list(artists.values())

    if out.suffix.lower() == ".mp4":
        writer: Any = animation.FFMpegWriter(
            fps=fps, codec="h264", extra_args=["-pix_fmt", "yuv420p"]
        )
    else:
        writer = animation.PillowWriter(fps=fps)
    out.parent.mkdir(parents=True, exist_ok=True)
    with writer.saving(fig, os.fspath(out), dpi):  # each frame drawn once
        for i in range(snaps.sizes["time"]):
            update(i)
            writer.grab_frame()
    log.info("wrote %s (%d frames)", out, snaps.sizes["time"])
    return out


def _series_box(
    snaps: xr.Dataset, xlim: tuple[float, float] | None, zlim: tuple[float, float] | None
) -> tuple[float, float, float, float]:
    """View box (m) holding every frame's particles, or the given limits."""
    x0, x1, z0, z1 = view_box(snaps)
    if xlim is not None:
        x0, x1 = (float(v) for v in xlim)
    if zlim is not None:
        z0, z1 = (float(v) for v in zlim)
    if not (math.isfinite(x0) and math.isfinite(z0)):
        raise ValueError("no particles to draw")
    return x0, x1, z0, z1
