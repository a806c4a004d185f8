"""The runs of the validation study: which cases, at which resolution, in which order.

Each :class:`Run` is one case of :class:`sphwave.Case` and the name of its file; :func:`plan`
lists them, cheapest and most needed first. ``validate.py`` runs them, the report
(``report.py``) reads their files and names the ones that have not finished.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from _sphwave import DECAY, PAPER_RATIOS, Case, SolitaryWave, solitary

COMMAND = "python benches/validation/validate.py"
"""How the study is run (the report quotes it)."""

FULL_COMMAND = f"{COMMAND} --jobs 2"
"""The command of the full study (d/dp = 30, both cores busy)."""


STUDY_GAUGES = tuple(0.5 * i for i in range(2, 20))
"""Gauges of the H/d study (m): every 0.5 m from 1 to 9.5 m, including the paper's 2, 4, 6, 8."""

OUTPUT_INTERVAL = 0.02
"""Sampling interval of the study runs (s): about 25 samples across the narrowest crest."""


DAMPING_ALPHAS = (0.005, 0.05)
"""Artificial viscosity of the damping probe (H/d = 0.3, d/dp = 10, the paper's scheme), beside
its own alpha = 0.01 (``damping_alpha0.01_dpd10``, the probe's baseline)."""

SOUND_PROBE = (20.0,)
"""coef_sound of the sound-speed probe (H/d = 0.3, d/dp = 10; the default is 10)."""

SCHEME_PROBES = {
    "cubic_h1.3": {"kernel": "cubic", "coef_h": 1.3},
    "artificial_alpha0.01": {"viscosity": "artificial", "alpha": 0.01},
    "shepard30_delta0": {"shepard_every": 30, "delta": 0.0},
    "mdbc_slip": {"boundary": "mdbc_slip"},
    "shifting2": {"shifting": 2.0},
    "symplectic_cfl0.2": {"integrator": "symplectic", "cfl": 0.2},
}
"""Scheme options probed against the DEFAULT scheme (``low_damping``: Wendland C2 at h = 2.5 dp,
laminar viscosity, delta-SPH 0.1, no Shepard filter) at H/d = 0.3, d/dp = 15, Goring paddle
(``scheme_<name>_dpd15``), one setting changed each: the cubic spline at h = 1.3 dp, artificial
viscosity alpha = 0.01 in place of the laminar one, the Shepard filter every 30 steps in place
of delta-SPH, modified dynamic boundaries with free slip, particle shifting 2, the symplectic
integrator at CFL 0.2 in place of the default's leapfrog at 0.3."""

SCHEME_RESOLUTION = 15.0
"""d/dp of the scheme probes: the default resolution, whose baseline run is in the study."""

SCHEME_DURATION = 6.5
"""Simulated time of the scheme probes (s): the crest passes x = 8 m at about 5.4 s."""

PAPER = {"scheme": "paper"}
"""The seed paper's scheme (cubic spline, h = 1.3 dp, DBC, artificial viscosity, Shepard every
30): the second H/d study (``hdp_<law>_...``), its breaking runs (``breaking_paper_...``) and
propagation runs (``propp_...``), beside the default's."""

PAPER_RESOLUTIONS = (15.0, 30.0)
"""d/dp of the paper-scheme H/d study: every H/d and both laws at the first, H/d = 0.3 (Goring)
at the second."""

PROPAGATION_RATIOS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
"""H/d of the propagation-only study (``prop_Hd<H/d>_dpd<d/dp>``, :class:`sphwave.SolitaryWave`,
issue 13 section 2)."""

PLACEMENT_RATIOS = (0.1, 0.3, 0.6)
"""H/d of the placement probe (``propcol_Hd<H/d>_dpd15``): the default scheme's propagation runs
with the fluid placed by columns (``SolitaryWave(placement="columns")``) at the first d/dp of
:data:`PROPAGATION_RESOLUTIONS`, beside the lattice's ``prop_`` runs."""

PROPAGATION_PATH = 20.0
"""Depths of travel measured by the propagation-only runs (issue 13: 20 d)."""

PROPAGATION_RESOLUTIONS = (15.0, 30.0)
"""d/dp of the propagation-only study with the default scheme (every H/d); the H/d of
:data:`FINE_RATIOS` also at every ``--convergence`` d/dp above 30 (60 if asked); the paper's
scheme at the first only."""

FINE_RATIOS = (0.1, 0.3, 0.6)
"""H/d of the propagation-only runs at the ``--convergence`` d/dp finer than
:data:`PROPAGATION_RESOLUTIONS`: the two ends of the range, where the celerity misses its target
at d/dp = 30, and the middle."""

SNAPSHOT_INTERVAL = 0.1
"""Interval of the particle snapshots of the breaking runs (s), for the breaking figures."""


TANK_LAWS = ("goring", "rayleigh", "exact")
"""Paddle laws of the H/d study (``hd_<law>_...``): Goring's and the Rayleigh type, the
first-order laws the paper's tank was set for, and the exact one (Goring's method with Clamond
& Dutykh's fully nonlinear wave), which separates the first-order laws' waves from the
scheme's own damping."""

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
    """One run of the study: ``group`` (hd, paper, convergence, breaking, laws, damping, scheme,
    propagation), the case (a :class:`sphwave.Case` or :class:`sphwave.SolitaryWave`), its file
    name."""

    group: str
    name: str
    case: Any
    priority: int

    def path(self, runs: Path) -> Path:
        return runs / f"{self.name}.nc"


def propagation_case(ratio: float, resolution: float, **options: Any) -> Any:
    """The propagation-only run at H/d = ``ratio``, d/dp = ``resolution`` (``propagation.py``:
    gauges from 3 / alpha ahead of the crest to 20 depths further, every 2 d)."""
    depth = 0.3
    lead = 3.0 / float(solitary.k_grimshaw(ratio * depth, depth))
    base = SolitaryWave(
        H_over_d=ratio,
        depth=depth,
        dp=depth / resolution,
        travel=lead / depth + PROPAGATION_PATH,
        **{"threads": 1, **options},
    )
    n = int(PROPAGATION_PATH / 2) + 1
    kept = {"duration": options["duration"]} if "duration" in options else {}  # else recomputed
    return base.replace(gauges=[base.x0 + lead + 2.0 * depth * i for i in range(n)], **kept)


def plan(
    resolution: float,
    convergence: list[float],
    duration: float | None = None,
    ratios: tuple[float, ...] = PAPER_RATIOS,
) -> list[Run]:
    """The runs of the study at ``resolution`` = d/dp, cheapest and most needed first.

    File names (stable; the report finds runs by them): ``hd_<law>_Hd<H/d>_dpd<d/dp>`` the
    default scheme's H/d study (and its convergence runs at H/d = 0.3, Goring),
    ``hdp_<law>_Hd..._dpd...`` the paper's scheme, ``breaking_Hd..._dpd...`` and
    ``breaking_paper_Hd..._dpd...`` the breaking runs (Goring's law, the paper's),
    ``breaking_exact_Hd0.794_dpd...`` the default scheme's with the exact law,
    ``laws_<law>_...`` the short tank,
    ``scheme_<probe>_dpd15`` the one-setting probes, ``damping_alpha<a>_dpd10`` and
    ``sound_c<c>_dpd10`` the paper scheme's viscosity and sound-speed probes,
    ``prop_Hd..._dpd...`` and ``propp_Hd..._dpd...`` the propagation-only runs (default, paper),
    ``propcol_Hd..._dpd15`` the default's with the fluid placed by columns.
    """
    runs: list[Run] = []
    extra = {} if duration is None else {"duration": duration}
    common = dict(output_interval=OUTPUT_INTERVAL, threads=1, **extra)
    dp = 0.3 / resolution
    for tag, scheme in (("", {}), ("_paper", PAPER)):
        for ratio in (0.794, 2.0):
            name = f"breaking{tag}_Hd{ratio:.3f}_dpd{resolution:g}"
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                case = Case.paper_breaking(
                    ratio,
                    paddle="goring",  # the paper's law, against its x = 4 m
                    dp=dp,
                    gauges=[0.5, 1.0],
                    snapshot_interval=SNAPSHOT_INTERVAL,
                    **common,
                    **scheme,
                )
            prio = (0 if not tag else 2) if ratio < 1 else 6
            runs.append(Run("breaking", name, case, prio))
    # the default's own law (the exact wave), beside the paper's Goring run
    case = Case.paper_breaking(
        0.794,
        paddle="exact",
        dp=dp,
        gauges=[0.5, 1.0],
        snapshot_interval=SNAPSHOT_INTERVAL,
        **common,
    )
    runs.append(Run("breaking", f"breaking_exact_Hd0.794_dpd{resolution:g}", case, 2))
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
            runs.append(Run("laws", f"laws_{law}_Hd{ratio:.3f}_dpd{resolution:g}", case, 3))
    for law in TANK_LAWS:
        for ratio in ratios:
            case = Case.paper(ratio, dp=dp, gauges=STUDY_GAUGES, paddle=law, **common)
            name = f"hd_{law}_Hd{ratio:.3f}_dpd{resolution:g}"
            if law == "goring":
                prio = 1 if ratio == 0.3 else 2
            elif law == "exact":  # the exact wave: what the scheme does with a steady wave
                prio = 2
            else:  # the laws differ most at large H/d: those first
                prio = 2 if ratio >= 0.5 else 3
            runs.append(Run("hd", name, case, prio))
    for k, res in enumerate(PAPER_RESOLUTIONS):  # the same H/d study with the paper's scheme
        for law in ("goring", "rayleigh") if k == 0 else ("goring",):
            for ratio in ratios if k == 0 else (0.3,):
                case = Case.paper(
                    ratio, dp=0.3 / res, gauges=STUDY_GAUGES, paddle=law, **common, **PAPER
                )
                name = f"hdp_{law}_Hd{ratio:.3f}_dpd{res:g}"
                runs.append(Run("paper", name, case, 4 + k))
    for res in convergence:
        if res == resolution:
            continue
        case = Case.paper(0.3, dp=0.3 / res, gauges=STUDY_GAUGES, paddle="goring", **common)
        coarser = res < resolution
        runs.append(Run("hd", f"hd_goring_Hd0.300_dpd{res:g}", case, 1 if coarser else 7))
    runs += propagation_runs(resolution, convergence, duration)
    for alpha in (*DAMPING_ALPHAS, 0.01):  # what controls the paper scheme's crest decay
        case = Case.paper(0.3, dp=0.03, gauges=STUDY_GAUGES, alpha=alpha, **common, **PAPER)
        runs.append(Run("damping", f"damping_alpha{alpha:g}_dpd10", case, 5))
    for label, options in SCHEME_PROBES.items():  # one setting of the default changed each
        case = Case.paper(
            0.3,
            dp=0.3 / SCHEME_RESOLUTION,
            gauges=STUDY_GAUGES,
            output_interval=OUTPUT_INTERVAL,
            threads=1,
            duration=SCHEME_DURATION,
            paddle="goring",
            **options,
        )
        runs.append(Run("scheme", f"scheme_{label}_dpd{SCHEME_RESOLUTION:g}", case, 4))
    for coef in SOUND_PROBE:  # does the numerical sound speed set the celerity deficit?
        case = Case.paper(0.3, dp=0.03, gauges=STUDY_GAUGES, coef_sound=coef, **common, **PAPER)
        runs.append(Run("damping", f"sound_c{coef:g}_dpd10", case, 5))
    return sorted(runs, key=lambda r: r.priority)


def propagation_runs(
    resolution: float, convergence: list[float], duration: float | None = None
) -> list[Run]:
    """The propagation-only study: every H/d of :data:`PROPAGATION_RATIOS` at each d/dp of
    :data:`PROPAGATION_RESOLUTIONS` and at the study's ``resolution`` (default scheme), the H/d
    of :data:`FINE_RATIOS` at the finer ``convergence`` d/dp, and every H/d with the paper's
    scheme at the first d/dp; ``duration`` (s) cuts every run short (a smoke run), else each
    runs its 20 d of travel."""
    runs = []
    extra = {} if duration is None else {"duration": duration}
    full = sorted({*PROPAGATION_RESOLUTIONS, resolution})
    fine = [r for r in convergence if r > max(full)]
    for k, res in enumerate((*full, *fine)):
        for ratio in PROPAGATION_RATIOS if res in full else FINE_RATIOS:
            case = propagation_case(ratio, res, **extra)
            runs.append(Run("propagation", f"prop_Hd{ratio:.3f}_dpd{res:g}", case, 1 + 2 * k))
    res = PROPAGATION_RESOLUTIONS[0]
    for ratio in PROPAGATION_RATIOS:
        case = propagation_case(ratio, res, **PAPER, **extra)
        runs.append(Run("propagation", f"propp_Hd{ratio:.3f}_dpd{res:g}", case, 4))
    for ratio in PLACEMENT_RATIOS:  # the fluid placed by columns, beside the lattice's prop_
        case = propagation_case(ratio, res, placement="columns", **extra)
        runs.append(Run("propagation", f"propcol_Hd{ratio:.3f}_dpd{res:g}", case, 4))
    return runs
