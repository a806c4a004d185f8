"""The runs of the validation study: which cases, at which resolution, in which order.

Each :class:`Run` is one case of :class:`sphwave.Case` and the name of its file; :func:`plan`
lists them, cheapest and most needed first. ``validate.py`` runs them, the report
(``report.py``) reads their files and names the ones that have not finished.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

from _sphwave import DECAY, PAPER_RATIOS, Case, solitary

COMMAND = "python benches/validation/validate.py"
"""How the study is run (the report quotes it)."""

FULL_COMMAND = f"{COMMAND} --jobs 2"
"""The command of the full study (d/dp = 30, both cores busy)."""


STUDY_GAUGES = tuple(0.5 * i for i in range(2, 20))
"""Gauges of the H/d study (m): every 0.5 m from 1 to 9.5 m, including the paper's 2, 4, 6, 8."""

OUTPUT_INTERVAL = 0.02
"""Sampling interval of the study runs (s): about 25 samples across the narrowest crest."""


DAMPING_ALPHAS = (0.005, 0.05)
"""Artificial viscosity of the damping probe (H/d = 0.3, d/dp = 10; the default is 0.01)."""

SOUND_PROBE = (20.0,)
"""coef_sound of the sound-speed probe (H/d = 0.3, d/dp = 10; the default is 10)."""

SCHEME_PROBES = {
    "slip": {"alpha_boundary_factor": 0.0},
    "slip_noshepard": {"alpha_boundary_factor": 0.0, "shepard_every": 0},
    "slip_alpha0.005": {"alpha_boundary_factor": 0.0, "alpha": 0.005},
    "delta": {"delta": 0.1, "shepard_every": 0},
    "delta_slip_alpha0.005": {
        "delta": 0.1,
        "shepard_every": 0,
        "alpha_boundary_factor": 0.0,
        "alpha": 0.005,
    },
    "wendland": {"kernel": "wendland"},
    "wendland_h2": {"kernel": "wendland", "coef_h": 2.0},
}
"""Scheme options probed against the default at H/d = 0.3, d/dp = 15 (``scheme_<name>``):
no viscous stress from the walls (``alpha_boundary_factor`` 0), no Shepard filter, half the
artificial viscosity, delta-SPH in place of the Shepard filter, the Wendland C2 kernel at
h = 1.3 dp and at h = 2 dp (more neighbours: the SPH sums' particle-disorder error falls as
h/dp grows, which a finer dp at fixed h/dp does not do)."""

SCHEME_RESOLUTION = 15.0
"""d/dp of the scheme probes: the default resolution, whose baseline run is in the study."""

SCHEME_DURATION = 6.5
"""Simulated time of the scheme probes (s): the crest passes x = 8 m at about 5.4 s."""

KERNEL_STUDY = {"kernel": "wendland", "coef_h": 2.0}
"""Scheme of the second H/d study (``hdw_goring_...``): the Wendland C2 kernel at h = 2 dp, the
one scheme probe that met the decay and celerity targets at d/dp = 15."""

KERNEL_RESOLUTIONS = (15.0, 30.0)
"""d/dp of the second H/d study: every H/d at the first, H/d = 0.3 at the others."""

SNAPSHOT_INTERVAL = 0.1
"""Interval of the particle snapshots of the breaking runs (s), for the breaking figures."""


LAW_RATIOS = (0.5, 0.7)
"""H/d of the short-tank comparison of the paddle laws."""


def _short_duration(ratio: float) -> float:
    """Simulated time (s) for the crest and its front half to pass x = 2.5 m in the short
    tank: T/2 + 2.5/c + 2.5/(k c), with Rayleigh's (smaller) k, the longer of the two laws,
    and its motion time T (the beach's echo reaches 2.5 m later)."""
    h, d = ratio * 0.3, 0.3
    k, c = solitary.k_boussinesq(h, d) * (d / (d + h)) ** 0.5, solitary.celerity(h, d)
    return round((DECAY + ratio) / (k * c) + 2.5 / c + 2.5 / (k * c), 2)


@dataclass(frozen=True)
class Run:
    """One run of the study: ``group`` (hd, convergence, breaking), the case, its file name."""

    group: str
    name: str
    case: Case
    priority: int

    def path(self, runs: Path) -> Path:
        return runs / f"{self.name}.nc"


def plan(
    resolution: float,
    convergence: list[float],
    duration: float | None = None,
    ratios: tuple[float, ...] = PAPER_RATIOS,
) -> list[Run]:
    """The runs of the study at ``resolution`` = d/dp, cheapest and most needed first."""
    runs: list[Run] = []
    extra = {} if duration is None else {"duration": duration}
    common = dict(output_interval=OUTPUT_INTERVAL, threads=1, **extra)
    dp = 0.3 / resolution
    for ratio in (0.794, 2.0):
        name = f"breaking_Hd{ratio:.3f}_dpd{resolution:g}"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            case = Case.paper_breaking(
                ratio, dp=dp, gauges=[0.5, 1.0], snapshot_interval=SNAPSHOT_INTERVAL, **common
            )
        runs.append(Run("breaking", name, case, 0 if ratio < 1 else 4))
    for ratio in LAW_RATIOS:  # the two paddle laws, cheaply: a short tank, crest to 2.5 m
        for law in ("goring", "rayleigh"):
            case = Case(
                H_over_d=ratio,
                flat_length=3.5,
                dp=dp,
                duration=_short_duration(ratio),
                gauges=(1.0, 1.5, 2.0, 2.5),
                paddle=law,
                output_interval=OUTPUT_INTERVAL,
                threads=1,
            )
            runs.append(Run("laws", f"laws_{law}_Hd{ratio:.3f}_dpd{resolution:g}", case, 1))
    for law in ("goring", "rayleigh"):
        for ratio in ratios:
            case = Case.paper(ratio, dp=dp, gauges=STUDY_GAUGES, paddle=law, **common)
            name = f"hd_{law}_Hd{ratio:.3f}_dpd{resolution:g}"
            if law == "goring":
                prio = 1 if ratio == 0.3 else 2
            else:  # the laws differ most at large H/d: those first
                prio = 3 if ratio >= 0.5 else 5
            runs.append(Run("hd", name, case, prio))
    for res in convergence:
        if res == resolution:
            continue
        case = Case.paper(0.3, dp=0.3 / res, gauges=STUDY_GAUGES, **common)
        coarser = res < resolution
        runs.append(Run("hd", f"hd_goring_Hd0.300_dpd{res:g}", case, 1 if coarser else 6))
    alphas = DAMPING_ALPHAS if 10.0 in (resolution, *convergence) else (*DAMPING_ALPHAS, 0.01)
    for alpha in alphas:  # which parameter controls the crest decay: a cheap probe
        case = Case.paper(0.3, dp=0.03, gauges=STUDY_GAUGES, alpha=alpha, **common)
        runs.append(Run("damping", f"damping_alpha{alpha:g}_dpd10", case, 4))
    for label, options in SCHEME_PROBES.items():  # which parts of the scheme damp and slow
        case = Case.paper(
            0.3,
            dp=0.3 / SCHEME_RESOLUTION,
            gauges=STUDY_GAUGES,
            output_interval=OUTPUT_INTERVAL,
            threads=1,
            duration=SCHEME_DURATION,
            **options,
        )
        runs.append(Run("scheme", f"scheme_{label}_dpd{SCHEME_RESOLUTION:g}", case, 4))
    for k, res in enumerate(KERNEL_RESOLUTIONS):  # the H/d study with the better kernel
        for ratio in ratios if k == 0 else (0.3,):
            case = Case.paper(ratio, dp=0.3 / res, gauges=STUDY_GAUGES, **common, **KERNEL_STUDY)
            runs.append(Run("kernel", f"hdw_goring_Hd{ratio:.3f}_dpd{res:g}", case, 4 + k))
    for coef in SOUND_PROBE:  # does the numerical sound speed set the celerity deficit?
        case = Case.paper(0.3, dp=0.03, gauges=STUDY_GAUGES, coef_sound=coef, **common)
        runs.append(Run("damping", f"sound_c{coef:g}_dpd10", case, 4))
    return sorted(runs, key=lambda r: r.priority)
