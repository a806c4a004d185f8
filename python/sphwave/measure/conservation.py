"""Conservation over a run, from its records: fluid mass, volume and lost particles."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def conservation(ds: Any) -> dict[str, float]:
    """``mass`` (fluid mass in the domain at the end over the start: particles of fixed mass, so
    1 - lost/n_fluid), ``volume_drift`` (largest |V(t) - V(0)| / V(0) of sum m/rho) and
    ``lost`` (particles lost at the end), from a run's Dataset."""
    lost = float(ds["n_lost"].values[-1]) if "n_lost" in ds else float(ds.attrs["n_lost"])
    n = float(ds.attrs["n_fluid"])
    drift = math.nan
    if "fluid_volume" in ds:
        v = ds["fluid_volume"].values
        drift = float(np.nanmax(np.abs(v - v[0])) / v[0])
    return {"mass": (n - lost) / n, "volume_drift": drift, "lost": lost}
