"""``sphwave.summarize``: the paper's measures of a tank run or a sweep, against theory.

Per case: the measured wave height at each gauge and its ratio to the target H; the celerity
from the crest times at the gauges and its ratio to the solitary-wave celerity sqrt(g (d + H));
the maximum run-up and Synolakis' (1987) prediction R/d = 2.831 sqrt(cot beta) (H/d)^(5/4);
whether the wave broke, and where and when.

Breaking comes from the run's own detection (:mod:`sphwave.measure.breaking`), read from these
variables or global attributes of the run's Dataset, if present:

- ``broke``: 1 if the wave broke, 0 if not;
- ``break_x``: x of the break (m), NaN if none;
- ``break_t``: time of the break (s), NaN if none.

Without ``broke``, a finite ``break_t`` (or ``break_x``) means it broke and NaN that it did not;
without any of them (files from before the detection existed), ``broke`` is NaN: unknown.
"""

from __future__ import annotations

import datetime as _dt
import math
import os
from typing import Any

import numpy as np
import xarray as xr

from .._version import __version__
from ..cases.tank.case import parse_slope
from ..cases.waves import require_solitary
from ..io.netcdf import index_positions, open_dataset
from ..measure.crest import CREST_THRESHOLD, celerity_fit, incident_crest
from ..physics import solitary
from ..physics.beach import synolakis_runup, synolakis_runup_linear
from ..physics.constants import GRAVITY


def summarize(ds: xr.Dataset | str | os.PathLike[str]) -> xr.Dataset:
    """Summary of a tank run's Dataset, a sweep's Dataset (from :func:`sphwave.sweep`, with
    the sweep's axes as dimensions) or the path of either's NetCDF file.

    Returns a Dataset (the sweep's axes as dimensions, plus ``gauge`` where noted):

    - ``wave_height_measured`` (gauge; m): height of the incident crest, the highest sample of
      the first stretch of record above ``CREST_THRESHOLD`` (0.25) H refined by a parabola
      through it and its two neighbours (:func:`~sphwave.measure.crest.incident_crest`); NaN if
      the wave has not reached the gauge or its crest has not passed it by the end of the
      record;
    - ``wave_height_ratio`` (gauge; 1): the above over the target H;
    - ``crest_time`` (gauge; s): time of that crest (the parabola's vertex);
    - ``celerity`` (m/s): least-squares slope of gauge x against crest time over the gauges
      with a crest (for two gauges: distance / time between crests); NaN with fewer than two;
    - ``celerity_theory`` (m/s): sqrt(g (d + H)) with the target H;
    - ``celerity_ratio`` (1): ``celerity / celerity_theory``;
    - ``runup_max`` (m): highest run-up above still water over the record;
    - ``runup_synolakis`` (m): d 2.831 sqrt(cot beta) (H/d)^(5/4), Synolakis' law for
      non-breaking waves; ``runup_ratio`` (1): ``runup_max / runup_synolakis``;
    - ``runup_linear`` (m): Synolakis' linear solution that law approximates
      (:func:`~sphwave.physics.beach.synolakis_runup_linear`), the reference on steep beaches
      (1.17 times the law at H/d = 0.3 on a 45 degree beach); ``runup_linear_ratio`` (1):
      ``runup_max / runup_linear``;
    - ``broke`` (1, 0 or NaN for unknown), ``break_x`` (m), ``break_t`` (s): see the module.

    A case whose ``status`` is not "complete" (a failed case of a sweep) is all NaN. A wave
    train's run (``Case(wave=...)``, attribute ``wave_type``) is refused with ValueError: these
    are a solitary wave's measures (a train's: :mod:`sphwave.analysis.waves`).
    """
    if isinstance(ds, (str, os.PathLike)):
        ds = open_dataset(ds)
    require_solitary(ds, "summarize")
    for name in ("eta", "runup", "gauge_x"):
        if name not in ds.variables:
            raise ValueError(f"summarize needs a tank run's {name!r}; this Dataset has none")
    depth = _param(ds, "depth")
    height = _target_height(ds, depth)
    tan_beta = np.tan(np.radians(_slope(ds)))
    gravity = (
        _param(ds, "gravity") if "gravity" in ds.variables or "gravity" in ds.attrs else GRAVITY
    )

    measured, crest_t = xr.apply_ufunc(
        incident_crest,
        ds["time"],
        ds["eta"],
        CREST_THRESHOLD * height,
        input_core_dims=[["time"], ["time"], []],
        output_core_dims=[[], []],
        vectorize=True,
    )
    celerity = xr.apply_ufunc(
        celerity_fit,
        ds["gauge_x"],
        crest_t,
        input_core_dims=[["gauge"], ["gauge"]],
        vectorize=True,
    )
    c_theory = solitary.celerity(height, depth, gravity)
    runup_max = ds["runup"].max("time", skipna=True) if ds.sizes["time"] else np.nan
    runup_syn = synolakis_runup(height / depth, tan_beta, depth)
    runup_lin = xr.apply_ufunc(
        np.vectorize(synolakis_runup_linear, otypes=[float]), height / depth, tan_beta, depth
    )
    broke, break_x, break_t = _breaking(ds)

    out = xr.Dataset(
        {
            "wave_height_measured": _with(measured, "measured wave height at the gauge", "m"),
            "wave_height_ratio": _with(measured / height, "measured over target H", "1"),
            "crest_time": _with(crest_t, "time of the incident crest at the gauge", "s"),
            "celerity": _with(celerity, "celerity from the crest times at the gauges", "m s-1"),
            "celerity_theory": _with(c_theory, "solitary-wave celerity sqrt(g (d + H))", "m s-1"),
            "celerity_ratio": _with(celerity / c_theory, "celerity over sqrt(g (d + H))", "1"),
            "runup_max": _with(runup_max, "maximum run-up above still water", "m"),
            "runup_synolakis": _with(
                runup_syn, "Synolakis (1987): d 2.831 sqrt(cot beta) (H/d)^(5/4)", "m"
            ),
            "runup_ratio": _with(runup_max / runup_syn, "maximum run-up over Synolakis'", "1"),
            "runup_linear": _with(
                runup_lin, "Synolakis (1987): linear solution for a plane beach and flat bed", "m"
            ),
            "runup_linear_ratio": _with(
                runup_max / runup_lin, "maximum run-up over Synolakis' linear solution", "1"
            ),
            "broke": _with(broke, "1 if the wave broke, 0 if not, NaN if unknown", "1"),
            "break_x": _with(break_x, "x of the break", "m"),
            "break_t": _with(break_t, "time of the break", "s"),
        },
        coords={"gauge_x": ds["gauge_x"]},
    )
    if "status" in ds.variables:
        ok = ds["status"] == "complete"
        out = out.where(ok)
        out = out.assign_coords(gauge_x=ds["gauge_x"])
        out["status"] = ds["status"]
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    out.attrs = {
        "Conventions": "CF-1.8",
        "title": "sphwave summary: wave height, celerity, run-up, breaking",
        "history": f"{now} summarized by sphwave {__version__}",
        "institution": "sphwave",
        "source": f"sphwave {__version__} summary of 2D SPH simulations",
        "target_wave_height_source": "wave_height (or H_over_d x depth) of each case",
        "crest_threshold": CREST_THRESHOLD,
    }
    if "sweep_axes" in ds.attrs:
        out.attrs["sweep_axes"] = ds.attrs["sweep_axes"]
        out = out.transpose(*ds.attrs["sweep_axes"].split(), ...)
    return index_positions(out)


def _with(value: Any, long_name: str, units: str) -> xr.DataArray:
    da = value if isinstance(value, xr.DataArray) else xr.DataArray(value)
    da = da.astype(float)
    da.attrs = {"long_name": long_name, "units": units}
    return da


def _param(ds: xr.Dataset, name: str) -> Any:
    """A case parameter: a per-case variable of a sweep, else a global attribute (float)."""
    if name in ds.variables:
        return ds[name]
    if name in ds.attrs:
        return float(ds.attrs[name])
    raise ValueError(f"summarize needs the case parameter {name!r} (a variable or attribute)")


def _target_height(ds: xr.Dataset, depth: Any) -> Any:
    if "wave_height" in ds.variables or "wave_height" in ds.attrs:
        return _param(ds, "wave_height")
    return _param(ds, "H_over_d") * depth


def _slope(ds: xr.Dataset) -> Any:
    """Beach angle (degrees); a sweep axis of ratio strings ("1:10") is parsed."""
    slope = _param(ds, "slope")
    if isinstance(slope, xr.DataArray) and slope.dtype.kind in "OUS":
        return xr.apply_ufunc(np.vectorize(parse_slope, otypes=[float]), slope)
    return slope


def _breaking(ds: xr.Dataset) -> tuple[Any, Any, Any]:
    def get(name: str) -> Any:
        if name in ds.variables:
            return ds[name].astype(float)
        if name in ds.attrs:
            return float(ds.attrs[name])
        return None

    broke, break_x, break_t = get("broke"), get("break_x"), get("break_t")
    if broke is None:
        seen = break_t if break_t is not None else break_x
        if seen is None:
            broke = math.nan
        else:
            broke = (
                xr.where(np.isfinite(seen), 1.0, 0.0)
                if isinstance(seen, xr.DataArray)
                else (float(math.isfinite(seen)))
            )
    nan = math.nan
    return broke, nan if break_x is None else break_x, nan if break_t is None else break_t
