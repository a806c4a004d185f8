"""Everything the validation study takes from the sphwave package, in one place.

The study (``benches/validation``) is not part of the installed package: it imports the package
like any user, and only here. When a module of the package moves, repoint the import below;
the rest of the study names these objects through this module.

Public API (stable): :class:`~sphwave.Case`, :func:`~sphwave.simulate`,
:func:`~sphwave.open_dataset`, :func:`~sphwave.read_snapshots`, :func:`~sphwave.table1`.
Internal modules (move with the package's layout): ``sphwave.physics.solitary`` (the solitary
wave's shape and speed), ``sphwave.physics.beach`` (run-up and breaking laws, McCowan's limit),
``sphwave.physics.paddle`` (the piston's start offset), ``sphwave.cases.solitary.case``
(``theory_celerity``: the speed of the propagation case's initial-state theory),
``sphwave.measure.crest`` (crest fits, celerity), ``sphwave.measure.runup``,
``sphwave.measure.conservation``,
``sphwave.measure.propagation`` (H(x), c(x) of the propagation-only case),
``sphwave.measure.body`` (the run-up tongue's band, the main body of water),
``sphwave.physics.paddle_exact`` (the exact paddle law's offset and celerity),
``sphwave.io.snapshots`` (``read_index``: the snapshots' times),
``sphwave.measure.breaking`` (the break detector), ``sphwave.cases.tank.geometry`` (particle
counts), ``sphwave.analysis.table1`` (the paper's H/d values), ``sphwave._core.SCHEMES`` (the
named schemes' settings).
"""

from __future__ import annotations

import math

from sphwave import Case, SolitaryWave, open_dataset, read_snapshots, simulate, table1
from sphwave._core import SCHEMES
from sphwave.analysis.table1 import PAPER_RATIOS
from sphwave.cases.solitary.case import THEORIES, theory_celerity
from sphwave.cases.tank.geometry import estimate_counts
from sphwave.io.snapshots import read_index
from sphwave.measure import crest
from sphwave.measure.body import main_body, tongue_band
from sphwave.measure.breaking import BreakDetector
from sphwave.measure.conservation import conservation
from sphwave.measure.propagation import height_line, propagation
from sphwave.measure.runup import max_runup
from sphwave.physics import beach, solitary
from sphwave.physics.beach import BREAKING_LIMIT
from sphwave.physics.constants import GRAVITY
from sphwave.physics.paddle import DECAY
from sphwave.physics.paddle_exact import exact_paddle


def tan_deg(slope_deg: float) -> float:
    """tan(beta) of a beach slope given in degrees, as the case's ``slope`` attribute is."""
    return math.tan(math.radians(slope_deg))


__all__ = [
    "BREAKING_LIMIT",
    "DECAY",
    "GRAVITY",
    "PAPER_RATIOS",
    "THEORIES",
    "BreakDetector",
    "Case",
    "SolitaryWave",
    "beach",
    "conservation",
    "crest",
    "estimate_counts",
    "exact_paddle",
    "height_line",
    "main_body",
    "max_runup",
    "open_dataset",
    "propagation",
    "read_index",
    "read_snapshots",
    "simulate",
    "solitary",
    "table1",
    "tan_deg",
    "theory_celerity",
    "tongue_band",
]


DEFAULT_COEF_H = float(SCHEMES["low_damping"]["coef_h"])
"""h / dp of the default scheme (``low_damping``), from the core's table."""
