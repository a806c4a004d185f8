"""Checks of the files a run will write, made before the run starts (not after an hour)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def check_output_file(
    path: str | os.PathLike[str], what: str, *, overwrite: bool, own: bool = False
) -> Path:
    """``path`` as a Path if a run may write it: its directory exists and accepts a new file,
    and the file does not exist, unless ``overwrite`` (or ``own``: it is the file of the run
    being restarted).

    Raises FileExistsError, IsADirectoryError, FileNotFoundError, NotADirectoryError or
    PermissionError (all OSError), naming ``what`` (the parameter, e.g. "output") and the path.
    """
    p = Path(path)
    if p.is_dir():
        raise IsADirectoryError(
            f"{what}: {p} is a directory; give the name of a file to write, such as {p / 'run.nc'}"
        )
    if p.exists() and not (overwrite or own):
        raise FileExistsError(
            f"{what}: {p} exists; pass overwrite=True (sphwave run --overwrite) to replace it"
        )
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.exists():
        raise FileNotFoundError(f"{what}: directory {parent} of {p} does not exist")
    if not parent.is_dir():
        raise NotADirectoryError(f"{what}: {parent} (the directory of {p}) is not a directory")
    try:
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as err:
        raise PermissionError(
            f"{what}: cannot write files in directory {parent}: {err.strerror or err}"
        ) from None
    if p.exists() and not os.access(p, os.W_OK):
        raise PermissionError(f"{what}: {p} exists and is not writable")
    return p
