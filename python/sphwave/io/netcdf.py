"""CF-1.8 time series, recorded in memory and, optionally, written to a NetCDF-4 file as the run
goes, so that an interrupted or failed run leaves a valid file.

The file has no ``featureType``: the gauges' records are station time series (Appendix H.2),
but the tank-wide ones (run-up, paddle, lost count) belong to no station, and CF allows one
feature type a file. compliance-checker's CF-1.8 suite reports no error and no warning."""

from __future__ import annotations

import datetime as _dt
import logging
import math
import os
import time as _time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import netCDF4
import numpy as np
import xarray as xr

from .._version import __version__

log = logging.getLogger(__name__)

TIME_UNITS = "seconds since 1970-01-01 00:00:00"
"""Units of the time coordinate. CF requires a reference date for a time coordinate; the one
used is nominal: time is simulated time since the start of the run (t = 0, paddle at rest)."""

SYNC_SECONDS = 2.0
"""Longest wall time (s) between two flushes of the file to disk."""

INDEXED_POSITIONS = ("gauge_x",)
"""Station positions that the Datasets sphwave returns are indexed by, so that a station is
selected by where it is: ``ds.eta.sel(gauge_x=4.0)`` is the gauge at x = 4 m (and
``ds.eta.isel(gauge=0)`` still the first, gauge_1). A file cannot store such an index (NetCDF
indexes only a dimension's own coordinate variable, and gauges may be given in any order, which
a CF coordinate variable may not be): :func:`open_dataset` and :func:`index_positions` rebuild
it. (xarray 2026.9 selects on a coordinate without an index too; 2025.1, within the package's
requirement, does not.) Probes are not indexed: a probe is a point (x, z), and xarray selects
with one index per dimension only."""


@dataclass
class Variable:
    """A recorded variable: ``dims`` start with "time"; ``attrs`` hold long_name, units...;
    ``dtype`` is "f8" (NaN where unknown) or an integer type for counts (no fill value)."""

    name: str
    dims: tuple[str, ...]
    attrs: dict[str, Any]
    dtype: str = "f8"


@dataclass
class Static:
    """A variable fixed for the run (a station coordinate): ``values`` along ``dims``."""

    name: str
    dims: tuple[str, ...]
    values: np.ndarray
    attrs: dict[str, Any]


@dataclass
class Recorder:
    """Collects samples; writes them to ``path`` (NetCDF-4) at each sample if a path is given.

    Use :meth:`append` once per output time, :meth:`set_attrs` for run statistics, then
    :meth:`close` (also on failure: the file stays valid) and :meth:`dataset`.
    """

    path: Path | None
    variables: list[Variable]
    statics: list[Static]
    attrs: dict[str, Any]
    _times: list[float] = field(default_factory=list)
    _rows: dict[str, list[np.ndarray]] = field(default_factory=dict)
    _nc: netCDF4.Dataset | None = None
    _last_sync: float = 0.0

    def __post_init__(self) -> None:
        self.attrs = {"history": _history(), **self.attrs}
        self._rows = {v.name: [] for v in self.variables}
        if self.path is not None:
            self._open()

    # -- file ---------------------------------------------------------------------------------
    def _open(self) -> None:
        assert self.path is not None
        nc = netCDF4.Dataset(os.fspath(self.path), "w", format="NETCDF4")
        try:
            nc.createDimension("time", None)
            for s in self.statics:
                for dim, n in zip(s.dims, s.values.shape, strict=True):
                    if dim not in nc.dimensions:
                        nc.createDimension(dim, n)
            t = nc.createVariable("time", "f8", ("time",))
            t.setncatts(time_attrs())
            for s in self.statics:
                kind = str if s.values.dtype.kind in "OUS" else s.values.dtype
                var = nc.createVariable(s.name, kind, s.dims)
                var.setncatts(s.attrs)
                if s.values.dtype.kind in "OUS" and s.values.ndim == 0:
                    var[0] = str(s.values)
                elif s.values.dtype.kind in "OUS":
                    for i, v in enumerate(s.values.ravel()):
                        var[i] = str(v)
                else:
                    var[...] = s.values
            for v in self.variables:
                fill = np.nan if np.dtype(v.dtype).kind == "f" else None
                var = nc.createVariable(v.name, v.dtype, v.dims, fill_value=fill)
                var.setncatts(v.attrs)
                aux = [s.name for s in self.statics if not s.dims or set(s.dims) & set(v.dims)]
                if aux:
                    var.coordinates = " ".join(aux)
            nc.setncatts(_nc_attrs(self.attrs))
            nc.sync()
        except BaseException:
            nc.close()
            raise
        self._nc = nc
        self._last_sync = _time.monotonic()

    def append(self, t: float, values: Mapping[str, Any]) -> None:
        """Record the sample at simulated time ``t`` (s); ``values`` maps every variable name to
        a scalar or an array of its non-time shape."""
        i = len(self._times)
        self._times.append(float(t))
        for v in self.variables:
            self._rows[v.name].append(np.asarray(values[v.name], dtype=float))
        if self._nc is not None:
            try:
                self._write(i)
            except OSError as err:
                self._stop_writing(err, f"the sample at t = {t:g} s", self._times[:-1])

    def _write(self, i: int) -> None:
        """Write sample ``i`` (in memory already) to the file and sync it."""
        assert self._nc is not None
        self._nc["time"][i] = self._times[i]
        for v in self.variables:
            self._nc[v.name][i, ...] = self._rows[v.name][i]
        self._nc.sync()
        self._last_sync = _time.monotonic()

    def _stop_writing(self, err: OSError, what: str, written: list[float]) -> None:
        """After a failed write (a full disk, a lost mount): close the file, which keeps the
        samples at the times ``written`` (s), synced before, mark it failed if the disk still
        lets us, and raise an OSError (same errno) saying what was lost and what it holds."""
        nc, self._nc = self._nc, None
        assert nc is not None
        holds = f"samples up to t = {written[-1]:g} s" if written else "no sample"
        message = (
            f"writing {self.path} failed at {what} ({err.strerror or err}); the run is stopped "
            f"and the file holds its {holds}"
        )
        for action in (lambda: nc.setncatts({"status": f"failed: {message}"}), nc.close):
            try:
                action()
            except (OSError, RuntimeError):  # the disk is still full: the last sync stands
                pass
        raise OSError(err.errno, message) from err

    def set_attrs(self, attrs: Mapping[str, Any], *, sync: bool = False) -> None:
        """Update global attributes (run statistics) in memory and in the file."""
        self.attrs.update(attrs)
        if self._nc is not None:
            try:
                self._nc.setncatts(_nc_attrs(dict(attrs)))
                if sync or _time.monotonic() - self._last_sync > SYNC_SECONDS:
                    self._nc.sync()
                    self._last_sync = _time.monotonic()
            except OSError as err:
                self._stop_writing(err, "the run's statistics", self._times)

    def close(self) -> None:
        """Flush and close the file (idempotent)."""
        if self._nc is not None:
            try:
                self._nc.close()
            finally:
                self._nc = None

    # -- in memory ----------------------------------------------------------------------------
    @property
    def n_samples(self) -> int:
        """Number of samples recorded so far."""
        return len(self._times)

    def dataset(self) -> xr.Dataset:
        """Everything recorded so far as an :class:`xarray.Dataset` (time in seconds)."""
        data_vars: dict[str, xr.Variable] = {}
        shapes = {d: n for s in self.statics for d, n in zip(s.dims, s.values.shape, strict=True)}
        for v in self.variables:
            rows = self._rows[v.name]
            shape = (len(rows), *(shapes[d] for d in v.dims[1:]))
            values = np.array(rows, dtype=float).reshape(shape).astype(v.dtype)
            var = xr.Variable(v.dims, values, dict(v.attrs))
            var.encoding["_FillValue"] = np.nan if values.dtype.kind == "f" else None
            data_vars[v.name] = var
        coords: dict[str, xr.Variable] = {
            "time": xr.Variable(("time",), np.array(self._times, dtype=float), time_attrs()),
        }
        for s in self.statics:
            values = s.values.astype(object) if s.values.dtype.kind in "US" else s.values
            coords[s.name] = xr.Variable(s.dims, values, dict(s.attrs))
        return index_positions(xr.Dataset(data_vars, coords=coords, attrs=_nc_attrs(self.attrs)))


def time_attrs() -> dict[str, str]:
    """CF attributes of the time coordinate."""
    return {
        "standard_name": "time",
        "long_name": "simulated time since the start of the run",
        "units": TIME_UNITS,
        "calendar": "standard",
        "axis": "T",
        "comment": "the reference date is nominal: values are seconds of simulated time",
    }


def index_positions(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with an index on each of :data:`INDEXED_POSITIONS` that it has along one dimension,
    so that ``ds.eta.sel(gauge_x=4.0)`` selects the gauge at x = 4 m; a file opened with plain
    xarray gets the same by ``ds.set_xindex("gauge_x")``. A position that varies along more
    than one dimension (a sweep over the gauges) is left without an index."""
    for name in INDEXED_POSITIONS:
        if name in ds.coords and ds[name].ndim == 1 and name not in ds.xindexes:
            ds = ds.set_xindex(name)
    return ds


def open_dataset(path: str | os.PathLike[str]) -> xr.Dataset:
    """Open a sphwave NetCDF file with time kept in seconds (no datetime decoding), loaded, its
    stations indexed by position (:func:`index_positions`: ``ds.eta.sel(gauge_x=4.0)``).

    The file is synced after every sample, so it can be read while its run goes on (or after
    the run was killed); HDF5 locks a file open for writing, so another process reading it
    mid-run needs the environment variable HDF5_USE_FILE_LOCKING=FALSE.
    """
    with xr.open_dataset(path, decode_times=False) as ds:
        return index_positions(ds.load())


def _history() -> str:
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    return f"{now} created by sphwave {__version__}"


def _nc_attrs(attrs: dict[str, Any]) -> dict[str, Any]:
    """Attribute values NetCDF can store: None -> "none", bool -> int, sequences -> arrays."""
    out: dict[str, Any] = {}
    for k, v in attrs.items():
        if v is None:
            out[k] = "none"
        elif isinstance(v, bool):
            out[k] = int(v)
        elif isinstance(v, (list, tuple)):
            out[k] = np.asarray(v, dtype=float)
        elif isinstance(v, float) and math.isnan(v):
            out[k] = v
        else:
            out[k] = v
    return out
