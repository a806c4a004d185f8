"""Figures of a run (matplotlib): ``sphwave.plot.gauges`` (gauge records against theory),
``sphwave.plot.snapshot`` (the tank at one time), ``sphwave.plot.runup`` (run-up against
Synolakis' law), and the animation of the tank, :func:`sphwave.animate`.

Each figure function returns a :class:`matplotlib.figure.Figure` made without pyplot, so it works
without a display (Agg) and leaves no global state: save it with ``fig.savefig("f.png")``; a
notebook shows it as the last expression of a cell.

>>> import sphwave
>>> fig = sphwave.plot.gauges(sphwave.open_dataset("run.nc"))  # doctest: +SKIP
"""

from ..errors import require

require("matplotlib", "sphwave.plot (figures and animations)", "plot")

from .figures import (  # noqa: E402 - after the check that matplotlib is there
    COLORS,
    FIELDS,
    KIND_NAMES,
    crest_time,
    draw_particles,
    field_values,
    gauges,
    marker_size,
    runup,
    runup_table,
    select_time,
    snapshot,
    solitary_profile,
    tank_figure,
    view_box,
)

__all__ = [
    "COLORS",
    "FIELDS",
    "KIND_NAMES",
    "crest_time",
    "draw_particles",
    "field_values",
    "gauges",
    "marker_size",
    "runup",
    "runup_table",
    "select_time",
    "snapshot",
    "solitary_profile",
    "tank_figure",
    "view_box",
]
