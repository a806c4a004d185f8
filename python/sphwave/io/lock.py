"""A lock on an output directory, so that two sweeps never write into one directory at once.

The lock is ``filelock.FileLock`` (an ``fcntl.flock`` on Unix, ``msvcrt.locking`` on Windows)
on the file :data:`LOCK_FILE` in the directory: the operating system releases it when its
process ends, however it ends (Ctrl-C, a crash, SIGKILL), so a killed sweep never leaves a
stale lock behind and is resumed by running it again. (A lock file made with O_EXCL would
outlive a killed sweep and refuse its resumption.)
"""

from __future__ import annotations

import contextlib
import errno
import os
from collections.abc import Iterator
from pathlib import Path

from filelock import FileLock, Timeout

LOCK_FILE = ".sphwave.lock"
"""Name of the lock file in a locked directory (left in place: its lock, not its presence,
is what counts)."""


@contextlib.contextmanager
def locked_directory(directory: str | os.PathLike[str], what: str) -> Iterator[Path]:
    """Hold the lock of ``directory`` (which must exist) for the ``with`` block. A directory
    another process holds raises BlockingIOError (an OSError) at once, naming ``what`` (e.g.
    "sweep") and the directory, instead of letting two runs overwrite each other's files."""
    path = Path(directory) / LOCK_FILE
    lock = FileLock(os.fspath(path))
    try:
        lock.acquire(blocking=False)
    except Timeout:
        raise BlockingIOError(
            errno.EAGAIN,
            f"{what}: directory {directory} is in use by another {what} (it holds the lock "
            f"{path}); wait for it to finish, or give another directory",
        ) from None
    try:
        yield path
    finally:
        lock.release()
