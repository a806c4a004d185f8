"""Checkpointing during a run and restarting from a checkpoint (see :mod:`sphwave.io.checkpoint`).

Checkpoints are written at output times only, every ``checkpoint_interval`` s of simulated
time (at t = k * interval, k = 1, 2, ...) and once more at the end of the run, after the health
check and the sample of that time. A restarted run restores the engine's state, replays the
recorded samples into the new output file and steps on to the same output times as the
uninterrupted run, so the two are bit-identical.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import CheckpointError
from ..io.checkpoint import (
    SUFFIX,
    Checkpoint,
    check_compatible,
    checkpoint_path,
    read_checkpoint,
    write_checkpoint,
)
from ..io.netcdf import Recorder
from ..io.paths import check_output_file
from ..options import SolverOptions

_TOL = 1e-9


def core_version(core: Any) -> str:
    """The compiled core's version and build fingerprint, ``"0.1.0+<16 hex digits>"`` (a hash
    of the core's sources, so two commits' cores differ even at the same version number);
    ``"unknown"`` for a stand-in."""
    version = str(getattr(core, "__version__", "unknown"))
    build = getattr(core, "__build__", None)
    return f"{version}+{build}" if build else version


def load_restart(
    path: str | os.PathLike[str], case: SolverOptions, core: Any, times: list[float]
) -> Checkpoint:
    """Read and verify the checkpoint ``path`` for ``case``; its sample times must be the
    first output times of the run (``times``, s). CheckpointError (a ValueError) otherwise."""
    ckpt = read_checkpoint(path)
    check_compatible(ckpt, case, core_version(core), str(path))
    n = ckpt.times.size
    if n > len(times) or not np.array_equal(ckpt.times, np.asarray(times[:n], dtype=float)):
        last = float(ckpt.times[-1]) if n else math.nan
        interval = case.output_interval
        if n and last <= times[-1] and not _on_grid(last, interval):
            raise CheckpointError(
                f"restart: {path} was written at the end of a run of duration {last:g} s, "
                f"which is not a whole number of output intervals ({interval:g} s): a run of "
                f"duration {times[-1]:g} s does not sample at t = {last:g} s. Restart from a "
                "checkpoint written at an output time (every checkpoint_interval), or give "
                "durations that are multiples of output_interval"
            )
        raise CheckpointError(
            f"restart: {path} holds samples up to t = {last:g} s, beyond or off the output "
            f"times of this run (duration {times[-1]:g} s); give a duration of at least "
            f"{last:g} s"
        )
    return ckpt


def run_files(
    case: SolverOptions,
    output: str | os.PathLike[str] | None,
    restart: str | os.PathLike[str] | None,
    overwrite: bool,
) -> tuple[Path | None, Path | None]:
    """(output file, checkpoint file or None) of a run, checked before it starts (see
    :func:`~sphwave.io.paths.check_output_file`). Restarting from ``run.ckpt`` may rewrite its
    own ``run.nc`` and ``run.ckpt`` without ``overwrite``."""
    interval = getattr(case, "checkpoint_interval", None)
    if output is None:
        if interval is not None:
            raise ValueError(
                "checkpoint_interval is set but output is None: checkpoints are written beside "
                "the output file; give output='run.nc' (or checkpoint_interval=None)"
            )
        return None, None
    ckpt = checkpoint_path(output)
    own = restart is not None and ckpt.resolve() == Path(restart).resolve()
    out = check_output_file(output, "output", overwrite=overwrite, own=own)
    if interval is None:
        return out, None
    if ckpt.resolve() == out.resolve():
        raise ValueError(f"output must not end in {SUFFIX} (the checkpoint's suffix), got {out}")
    return out, check_output_file(ckpt, "checkpoint", overwrite=overwrite, own=own)


def _on_grid(t: float, interval: float) -> bool:
    """Whether the time ``t`` (s) is a whole number of output intervals."""
    k = round(t / interval)
    return abs(t - k * interval) <= _TOL * max(t, interval)


class Checkpointer:
    """Writes the run's checkpoints to ``path`` every ``interval`` s (None: never)."""

    def __init__(
        self, path: Path | None, interval: float | None, case: SolverOptions, core: Any
    ) -> None:
        self.path = path if interval is not None else None
        self.interval = interval
        self.case = case
        self.version = core_version(core)
        self.next_k = 1
        self.written = 0

    def restore(self, ckpt: Checkpoint, recorder: Recorder) -> int:
        """Replay the samples of ``ckpt`` (whose state the engine already holds) into
        ``recorder``; the number of samples restored."""
        names = [v.name for v in recorder.variables]
        missing = sorted(set(names) - set(ckpt.records))
        if missing:
            raise CheckpointError(f"restart: checkpoint lacks the recorded variables {missing}")
        for i, t in enumerate(ckpt.times):
            recorder.append(float(t), {name: ckpt.records[name][i] for name in names})
        if self.interval is not None:
            self.next_k = math.floor(ckpt.time / self.interval + _TOL) + 1
        return int(ckpt.times.size)

    def after_sample(self, engine: Any, recorder: Recorder, *, last: bool) -> None:
        """Write a checkpoint if one is due at the engine's time, or if this is the last
        sample of the run."""
        if self.path is None or self.interval is None:
            return
        due = engine.time >= self.next_k * self.interval * (1.0 - _TOL)
        if not (due or last):
            return
        ds = recorder.dataset()
        records = {v.name: ds[v.name].values for v in recorder.variables}
        write_checkpoint(
            self.path, self.case, engine.state(), ds["time"].values, records, self.version
        )
        self.written += 1
        self.next_k = math.floor(engine.time / self.interval + _TOL) + 1
