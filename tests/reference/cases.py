"""The regression suite's cases: small runs whose NetCDF outputs are stored beside this file
(tests/reference/).

Each case is small enough for CI (seconds on 2 cores) and together they reach every option of
the core: the three paddle laws, the Shepard filter and delta-SPH, both kernels, the viscous-stress
factor of the walls, the breaking detector, the dam break's probe and the propagation-only
solitary wave. A change that alters results on purpose regenerates the files with
``python tests/reference/generate.py`` in a commit that says so and why; any other change
leaves them bit for bit (tests/regression/test_regression.py).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import sphwave

VOLATILE_ATTRS = ("history", "wall_time")
"""Global attributes that differ between two runs of the same case (creation time, wall time);
every other attribute, global or of a variable, is compared exactly."""

PLATFORM_FILE = Path(__file__).resolve().parent / "platform.json"
"""Where :func:`platform_fingerprint` of the machine that made the references is stored."""

FOREIGN_RTOL = 1e-5
"""On a machine whose :func:`platform_fingerprint` differs from the references' (and only
there), a float that is not bit for bit the reference may differ from it by this much of the
variable's largest magnitude: the last-bit differences of the CPU's vector math growing through
a run. Measured between an Intel AVX-512 and an AMD AVX2 machine (numpy 2.4, before the
initial states took their powers and hyperbolic functions from the C library): at most 3.4e-7
of the scale (the breaking case's eta, 8.6e-8 m), 6.8e-12 m elsewhere."""


def platform_fingerprint() -> dict[str, object]:
    """What the last bits of a run depend on beyond the code: the architecture, the C library,
    numpy's version and the SIMD targets of numpy's dispatch that this CPU runs, and the core's
    force-pass instruction set (which gives the same bits at every level: tested in the core)."""
    import platform

    import numpy as np

    try:
        from numpy._core import _multiarray_umath as umath
    except ImportError:  # numpy < 2
        from numpy.core import _multiarray_umath as umath  # type: ignore[no-redef]

    features = umath.__cpu_features__
    return {
        "machine": platform.machine(),
        "libc": "-".join(platform.libc_ver()),
        "numpy": np.__version__,
        "numpy_simd": sorted(t for t in umath.__cpu_dispatch__ if features.get(t)),
    }


def _tank(**options: Any) -> Any:
    """The tank at d/dp = 10, H/d = 0.3: the wave passes three gauges on a 2 m flat (the
    default scheme, low_damping, and its paddle law, the exact one, unless ``options``)."""
    return sphwave.Case(
        H_over_d=0.3,
        flat_length=2.0,
        dp=0.03,
        duration=1.6,
        output_interval=0.05,
        gauges=[0.5, 1.0, 1.5],
        **options,
    )


def _goring(**scheme: Any) -> Any:
    """The tank with Goring's piston (the default scheme, or ``scheme``)."""
    return _tank(paddle="goring", **scheme)


def _goring_paper() -> Any:
    """The same tank with the seed paper's scheme (cubic spline, h = 1.3 dp, artificial
    viscosity, Shepard filter every 30 steps)."""
    return _goring(scheme="paper")


def _rayleigh_delta() -> Any:
    """The Rayleigh-type piston with delta-SPH in place of the Shepard filter, in the paper's
    scheme otherwise (cubic spline, artificial viscosity)."""
    return sphwave.Case(
        scheme="paper",
        H_over_d=0.5,
        flat_length=2.0,
        dp=0.03,
        duration=1.4,
        output_interval=0.05,
        gauges=[0.5, 1.0, 1.5],
        paddle="rayleigh",
        delta=0.1,
        shepard_every=0,
    )


def _wendland_slip() -> Any:
    """Wendland C2 at h = 2 dp with walls that exert no viscous stress, on a 1:5 beach, in the
    paper's scheme otherwise (artificial viscosity, Shepard filter)."""
    return sphwave.Case(
        scheme="paper",
        H_over_d=0.3,
        flat_length=1.5,
        slope="1:5",
        dp=0.03,
        duration=1.6,
        output_interval=0.05,
        gauges=[0.5, 1.0],
        kernel="wendland",
        coef_h=2.0,
        alpha_boundary_factor=0.0,
    )


def _breaking() -> Any:
    """The paper's breaking preset (H/d = 0.794, 1:10 beach) at d/dp = 12, until it breaks
    (x = 4.85 m, t = 2.65 s), in the paper's scheme: at d/dp = 10 its jet overhangs for 0.02 s
    only, too short to count (tests/measure/test_breaking.py), and the default scheme shows no
    overhang at d/dp = 10 within 3 s."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the breaking warning is the point of this case
        return sphwave.Case.paper_breaking(
            0.794, dp=0.025, duration=2.8, output_interval=0.05, scheme="paper"
        )


def _solitary() -> Any:
    """The propagation-only case (no paddle, no beach) at d/dp = 10, 1.2 s of travel, with
    Grimshaw's closed-form initial state (the exact theory's Newton-GMRES solve is tested on
    its own; a closed form keeps the reference independent of the linear algebra's rounding)."""
    return sphwave.SolitaryWave(
        H_over_d=0.4,
        theory="grimshaw",
        dp=0.03,
        travel=8.0,
        duration=1.2,
        output_interval=0.05,
    )


def _dambreak() -> Any:
    """Martin & Moyce's column (1 m x 2 m) at a/dp = 20, 0.5 s of collapse."""
    return sphwave.DamBreak(dp=0.05, duration=0.5, output_interval=0.01)


CASES: dict[str, Callable[[], Any]] = {
    "tank_exact": _tank,
    "tank_goring": _goring,
    "tank_goring_paper": _goring_paper,
    "tank_rayleigh_delta": _rayleigh_delta,
    "tank_wendland_slip": _wendland_slip,
    "breaking_0794": _breaking,
    "dambreak": _dambreak,
    "solitary_grimshaw": _solitary,
}
"""Name (the file stem in tests/reference/) -> a function building the case."""
