"""Checkpoint files: a run's complete state, written atomically and verified before it is loaded.

Layout of a ``.ckpt`` file (format 1)::

    MAGIC                      b"SPHWAVE-CHECKPOINT\\n"
    header length              8 bytes, little-endian unsigned
    header                     UTF-8 JSON: format, versions, case hash and parameters, time, steps
    payload                    a NumPy ``.npz`` archive (no pickles): ``state/<name>`` for every
                               entry of ``Engine.state()``, ``times`` and ``record/<name>``
                               for the samples recorded so far
    digest                     32 bytes: SHA-256 of everything before it

A truncated or corrupted file fails the digest; a checkpoint of another sphwave or core version,
or of another case, is refused by its header. Either way :class:`CheckpointError` (a
ValueError) says why, and nothing is loaded.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .._version import __version__
from ..errors import CheckpointError
from ..options import SolverOptions, case_attributes, case_hash, check_output_multiple

MAGIC = b"SPHWAVE-CHECKPOINT\n"
"""First bytes of every checkpoint file."""

FORMAT = 1
"""Version of the file layout above."""

SUFFIX = ".ckpt"
"""Suffix of the checkpoint beside an output file: ``run.nc`` -> ``run.ckpt``."""

UNHASHED = ("duration", "checkpoint_interval", "snapshot_interval", "threads")
"""Case parameters outside the checkpoint's case hash (:func:`sphwave.options.case_hash`): they
do not change the state at a given time (the results do not depend on the thread count), so a
run may be restarted with a longer duration, other checkpoint or snapshot intervals or another
number of threads."""

_TOL = 1e-9

_DIGEST = hashlib.sha256().digest_size
_LEN = 8


@dataclass
class Checkpoint:
    """A loaded checkpoint: its ``header``, the engine ``state`` (as ``Engine.state``
    returns it), the sample ``times`` (s) and the recorded variables (``records``, one row per
    time)."""

    header: dict[str, Any]
    state: dict[str, Any]
    times: np.ndarray
    records: dict[str, np.ndarray]

    @property
    def time(self) -> float:
        """Simulated time of the state (s)."""
        return float(self.state["time"])


def check_checkpoint_interval(value: float | None, output_interval: float) -> float | None:
    """``checkpoint_interval`` (s of simulated time) checked: None (off), or a whole multiple
    of ``output_interval`` (checkpoints are written at output times, so that a restarted run
    steps to the same times as an uninterrupted one); ValueError otherwise."""
    why = "checkpoints are written at output times"
    return check_output_multiple("checkpoint_interval", value, output_interval, why, _TOL)


def checkpoint_path(output: str | os.PathLike[str]) -> Path:
    """The checkpoint file beside an output file (``run.nc`` -> ``run.ckpt``)."""
    return Path(output).with_suffix(SUFFIX)


def case_parameters(case: SolverOptions) -> dict[str, Any]:
    """The parameters that identify a case for restarting (all but :data:`UNHASHED`), as the
    header records them for messages."""
    params = {k: v for k, v in case_attributes(case).items() if k not in UNHASHED}
    return {"type": type(case).__name__, **params}


def write_checkpoint(
    path: str | os.PathLike[str],
    case: SolverOptions,
    state: Mapping[str, Any],
    times: np.ndarray,
    records: Mapping[str, np.ndarray],
    core_version: str,
) -> None:
    """Write a checkpoint atomically: to a temporary file in the same directory, fsync, then
    rename over ``path``, so ``path`` always holds the last complete checkpoint."""
    header = {
        "format": FORMAT,
        "sphwave_version": __version__,
        "core_version": core_version,
        "case_hash": case_hash(case, UNHASHED),
        "case": case_parameters(case),
        "time": float(state["time"]),
        "steps": int(state["steps"]),
    }
    arrays: dict[str, np.ndarray] = {f"state/{k}": np.asarray(v) for k, v in state.items()}
    arrays["times"] = np.asarray(times, dtype=float)
    arrays.update({f"record/{k}": np.asarray(v, dtype=float) for k, v in records.items()})
    buf = io.BytesIO()
    np.savez(buf, **arrays)  # type: ignore[arg-type]
    atomic_write(Path(path), pack(header, buf.getvalue()))


def pack(header: Mapping[str, Any], payload: bytes) -> bytes:
    """The bytes of a checkpoint file from its header and payload (digest appended)."""
    head = json.dumps(header, sort_keys=True, default=repr).encode()
    body = MAGIC + len(head).to_bytes(_LEN, "little") + head + payload
    return body + hashlib.sha256(body).digest()


def atomic_write(path: Path, data: bytes) -> None:
    """Replace ``path`` by ``data`` atomically (temporary file, fsync, rename, fsync dir)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())  # as open() would: mkstemp's 0600 ignores the umask
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    _fsync_dir(path.parent)


def _umask() -> int:
    """The process's umask (read by setting it and setting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _fsync_dir(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory fds
        return
    try:
        os.fsync(fd)
    except OSError:  # pragma: no cover
        pass
    finally:
        os.close(fd)


def read_checkpoint(path: str | os.PathLike[str]) -> Checkpoint:
    """Load and verify a checkpoint (magic, digest, format); CheckpointError if unusable."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise CheckpointError(f"restart: cannot read checkpoint {path}: {err}") from None
    header, payload = unpack(data, str(path))
    try:
        with np.load(io.BytesIO(payload), allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except Exception as err:  # a digest-valid file that is still not an npz archive
        raise CheckpointError(f"restart: {path} has an unreadable payload: {err}") from None
    state: dict[str, Any] = {}
    records: dict[str, np.ndarray] = {}
    for key, value in arrays.items():
        if key.startswith("state/"):
            state[key[6:]] = value.item() if value.ndim == 0 else value
        elif key.startswith("record/"):
            records[key[7:]] = value
    if "time" not in state or "times" not in arrays:
        raise CheckpointError(f"restart: {path} holds no engine state")
    return Checkpoint(header, state, arrays["times"], records)


def unpack(data: bytes, where: str) -> tuple[dict[str, Any], bytes]:
    """(header, payload) of a checkpoint file's bytes, after checking magic and digest."""
    if not data.startswith(MAGIC):
        raise CheckpointError(f"restart: {where} is not a sphwave checkpoint (bad magic bytes)")
    start = len(MAGIC) + _LEN
    if len(data) < start + _DIGEST:
        raise CheckpointError(f"restart: {where} is truncated ({len(data)} bytes)")
    body, digest = data[:-_DIGEST], data[-_DIGEST:]
    if hashlib.sha256(body).digest() != digest:
        raise CheckpointError(
            f"restart: {where} is truncated or corrupted (SHA-256 checksum mismatch); "
            "use an intact checkpoint"
        )
    n = int.from_bytes(data[len(MAGIC) : start], "little")
    try:
        header = json.loads(body[start : start + n].decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise CheckpointError(f"restart: {where} has an unreadable header: {err}") from None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        fmt = header.get("format") if isinstance(header, dict) else None
        raise CheckpointError(
            f"restart: {where} has checkpoint format {fmt!r}; this sphwave reads format {FORMAT}"
        )
    return header, body[start + n :]


def check_compatible(ckpt: Checkpoint, case: SolverOptions, core_version: str, where: str) -> None:
    """CheckpointError unless ``ckpt`` was written by this sphwave and core for ``case``."""
    h = ckpt.header
    for key, mine in (("sphwave_version", __version__), ("core_version", core_version)):
        if h.get(key) != mine:
            raise CheckpointError(
                f"restart: {where} was written by {key.replace('_', ' ')} {h.get(key)!r}, this "
                f"is {mine!r}; a checkpoint restarts only in the build that wrote it (the core "
                "version carries a fingerprint of its sources: another commit's core is another "
                "build)"
            )
    if h.get("case_hash") != case_hash(case, UNHASHED):
        theirs, ours = h.get("case", {}), case_parameters(case)
        diff = sorted(
            k for k in set(theirs) | set(ours) if theirs.get(k, None) != ours.get(k, None)
        )
        detail = ", ".join(f"{k}: {theirs.get(k)!r} != {ours.get(k)!r}" for k in diff[:5])
        raise CheckpointError(
            f"restart: {where} is a checkpoint of another case ({detail or 'hash differs'}); "
            f"restart with the case that wrote it (only {', '.join(UNHASHED)} may change)"
        )
