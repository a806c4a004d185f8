"""Limits of a run's size, checked before anything is built: output samples and memory."""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from ..io.checkpoint import check_checkpoint_interval
from ..io.snapshots import check_snapshot_interval
from ..options import check_range

BYTES_PER_PARTICLE = 1024
"""Memory budget per particle (bytes): the core's state, its sort buffers and the Python side's
copies for measurements, rounded up. Used to refuse resolutions the machine cannot hold."""

BYTES_PER_CELL = 16
"""Memory per cell of the core's cell-linked list (bytes)."""

MAX_SAMPLES = 10**7
"""Most output samples a run may take (duration / output_interval)."""

MAX_SETTLE = 100.0
"""Longest settling phase before t = 0 (s, :mod:`sphwave.run.settle`)."""


def check_settle(value: Any) -> float | None:
    """``settle`` (s) as a float in (0, MAX_SETTLE], or None; else ValueError naming it."""
    return None if value is None else check_range("settle", value, 0.0, MAX_SETTLE)


def check_samples(duration: float, output_interval: float) -> None:
    """ValueError naming output_interval if the run would take more than MAX_SAMPLES samples."""
    n = duration / output_interval
    if not n <= MAX_SAMPLES:
        raise ValueError(
            f"output_interval={output_interval!r} s gives {n:.3g} samples over duration="
            f"{duration!r} s; at most {MAX_SAMPLES:.0e} are allowed: increase output_interval"
        )


def check_intervals(case: Any) -> None:
    """Check (and store, as floats) a case's ``snapshot_interval`` and ``checkpoint_interval``
    against its ``output_interval`` and ``duration`` (:mod:`sphwave.io.snapshots`,
    :mod:`sphwave.io.checkpoint`)."""
    snapshot = check_snapshot_interval(case.snapshot_interval, case.output_interval, case.duration)
    checkpoint = check_checkpoint_interval(case.checkpoint_interval, case.output_interval)
    object.__setattr__(case, "snapshot_interval", snapshot)
    object.__setattr__(case, "checkpoint_interval", checkpoint)


def check_size(count: Callable[[], tuple[int, int]], sizes: str) -> None:
    """Refuse a tank whose particle and cell counts, ``count()`` -> (n_particles, n_cells), overflow
    or would not fit in memory (:func:`check_memory`): ValueError naming dp and listing the
    case's ``sizes`` (e.g. "depth=0.3 m, ..."), before anything is built."""
    try:
        n_particles, n_cells = count()
    except (OverflowError, ZeroDivisionError):
        raise ValueError(
            f"the tank's size is out of range for its particle spacing: {sizes} overflow the "
            "particle count"
        ) from None
    check_memory(n_particles, n_cells, "dp", sizes)


def check_memory(n_particles: int, n_cells: int, what: str = "dp", sizes: str = "") -> None:
    """Refuse (ValueError naming ``what`` and the case's ``sizes``, e.g. "depth=0.3 m, ...") a
    run whose estimated memory exceeds what is free."""
    need = n_particles * BYTES_PER_PARTICLE + n_cells * BYTES_PER_CELL
    have = available_memory()
    if need > 0.8 * have:
        tank = f" for this tank ({sizes})" if sizes else ""
        raise ValueError(
            f"{what} is too fine for this machine's memory{tank}: about {n_particles:,} particles "
            f"and {n_cells:,} cells would need about {need / 2**30:.1f} GiB, but only "
            f"{have / 2**30:.1f} GiB is available (allowed: at most 80 % of it); increase {what}"
            + (" or make the tank smaller" if sizes else "")
        )


def available_memory() -> int:
    """Memory available to a new process (bytes): MemAvailable on Linux, else physical memory."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 2**34
