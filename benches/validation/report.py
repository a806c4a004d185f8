"""``docs/validation.md`` from the validation runs on disk: the text, the tables and the figures.

Every number is computed from the run files written by ``validate.py`` (see
``measurements.py``); a run that is missing is reported as not measured. Figures go to
``docs/validation/*.png``.
"""

from __future__ import annotations

import datetime as _dt
import os
from pathlib import Path
from typing import Any

import numpy as np

import figures as figs
from _sphwave import DEFAULT_COEF_H, BreakDetector, estimate_counts, tongue_band
from measurements import Row, load_runs, measure, pick
from plan import COMMAND, FULL_COMMAND, TANK_LAWS, plan
from prop_rows import PropRow, measure_propagation, pick_propagation
from text_breaking import breaking_lines
from text_explain import explanation_lines
from text_probes import damping_lines, paper_lines, scheme_explanation, scheme_lines
from text_tables import (
    convergence_lines,
    hd_table,
    laws_lines,
    propagation_table,
    run_table,
    settling_table,
    speed_table,
    table1_lines,
)
from text_targets import propagation_target_lines, target_lines

TARGET_RESOLUTION = 30.0
"""d/dp at which issue 13 sets its targets: the report also tabulates the tank runs there."""

DETECTOR = BreakDetector.__module__
"""The module of the break detector, as the report names it (``sphwave.breaking`` today)."""


def write_report(
    runs: Path, docs: Path, resolution: float, convergence: list[float], command: str = ""
) -> Path:
    """Write ``docs/validation.md`` and its figures from the run files; its path."""
    dss = load_runs(runs)
    probes = ("hd_", "hdp_", "damping_", "sound_", "scheme_")
    rows = {n: measure(n, ds) for n, ds in dss.items() if n.startswith(probes)}
    props = {n: measure_propagation(n, ds) for n, ds in dss.items() if n.startswith("prop")}
    fig_dir = docs / "validation"
    fig_dir.mkdir(parents=True, exist_ok=True)
    figures = figs.make_all(rows, dss, fig_dir, resolution)
    text = compose(rows, props, dss, figures, resolution, convergence, docs, command)
    out = docs / "validation.md"
    out.write_text(text, encoding="utf-8")
    return out


def now() -> str:
    """UTC time stamp of the report."""
    return _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")


def missing_runs(dss: dict[str, Any], res: float, convergence: list[float]) -> list[str]:
    """Names of the study's runs (``plan.plan``) with no finished file."""
    return [r.name for r in plan(res, convergence) if r.name not in dss]


def cost_lines(dss: dict[str, Any]) -> list[str]:
    """Measured cost rate and the estimated duration of the full study."""
    rates, steps_per = [], {}
    for name, ds in dss.items():
        a = ds.attrs
        rates.append(a["n_particles"] * a["steps"] / max(a["wall_time"], 1e-9))
        key = name.rsplit("_dpd", 1)[0]
        steps_per[key] = (a["steps"] * a["dp"] / a["simulated_time"], a["dp"])
    if not rates:
        return ["No runs: cost not measured."]
    rate, fastest = float(np.median(rates)), float(np.max(rates))
    work, fine = 0.0, 0.0
    for run in plan(30.0, [15.0, 30.0, 60.0]):
        key = run.name.rsplit("_dpd", 1)[0]
        ref = steps_per.get(key) or next(iter(steps_per.values()))
        steps = ref[0] * run.case.duration / run.case.dp
        counts = getattr(run.case, "_estimate_counts", None)
        cost = (counts() if counts else estimate_counts(run.case))[0] * steps
        work += cost
        fine += cost if run.name.endswith("_dpd60") else 0.0
    total = work / rate
    return [
        f"Measured median rate of these runs: {rate:.3g} particle-steps per second per run "
        f"(one thread each, on a 2-core machine shared with other jobs, load {_load()}).",
        f"Estimated cost of the full study ({FULL_COMMAND}: d/dp = 30, convergence "
        f"15/30/60, both laws, breaking, damping, sound and scheme probes, the paper "
        f"scheme's study, the propagation runs): {total / 3600:.1f} run-hours at "
        f"that rate, so about {total / 3600 / 2:.1f} h with 2 jobs "
        "(the steps per run scale as 1/dp, the particles as 1/dp^2).",
        f"At the fastest rate measured here ({fastest:.3g} particle-steps/s, the least "
        f"contended run) it is {work / fastest / 3600:.1f} run-hours, "
        f"{work / fastest / 3600 / 2:.1f} h with 2 jobs, with the d/dp = 60 runs of "
        f"`--convergence 15,30,60`, {100 * fine / work:.0f} % of that work (the default "
        "`--convergence 15,30` leaves them out). On free cores the study "
        + (
            "fits the issue's 'few hours'; on a machine shared as this one was, it does not."
            if work / fastest / 7200 <= 4
            else "exceeds the issue's 'few hours', and on a machine shared as this one was, "
            "more so."
        ),
    ]


def _props(props: dict[str, PropRow], prefix: str) -> list[PropRow]:
    """Every propagation run ``<prefix>_``, by d/dp then H/d."""
    res = sorted({r.resolution for n, r in props.items() if n.startswith(f"{prefix}_")})
    return [r for v in res for r in pick_propagation(props, prefix, round(v, 6))]


def _load() -> str:
    try:
        return ", ".join(f"{v:.1f}" for v in os.getloadavg())
    except OSError:
        return "unknown"


def _at_30(res: float, tanks: bool, props: bool) -> str:
    """How much of d/dp = 30, the targets' resolution, the report shows: the whole study, its
    tank runs there (``tanks``) and the propagation runs, the propagation runs alone
    (``props``), or nothing."""
    if res == 30:
        return ", the resolution of this study."
    if tanks:
        return (
            ", at which this report shows the runs that finished there (the propagation-only "
            "runs and the tank runs listed under 'The same checks at d/dp = 30'): see the last "
            "section for the rest."
        )
    if props:
        return (
            ", at which this report shows only the propagation-only runs (those that finished); "
            "the tank's targets are **not** shown there: see the last section."
        )
    return ", which this report does **not** show: see the last section."


def compose(
    rows: dict[str, Row],
    props: dict[str, PropRow],
    dss: dict[str, Any],
    figures: dict[str, Path],
    res: float,
    convergence: list[float],
    docs: Path,
    command: str = "",
) -> str:
    """The whole report as Markdown."""

    def fig(key: str, caption: str) -> list[str]:
        if key not in figures:
            return [f"*{caption}: not drawn (its runs have not finished).*", ""]
        return [f"![{caption}]({os.path.relpath(figures[key], docs)})", ""]

    wall = sum(float(ds.attrs["wall_time"]) for ds in dss.values())
    missing = missing_runs(dss, res, convergence)
    n_rayleigh = len(pick(rows, "rayleigh", res))
    resolutions = sorted({15.0, 30.0, res, *convergence})
    coarse = sorted({r.resolution for r in rows.values() if r.name.startswith("hd_")} - {res})
    checked = [  # the resolutions with tank runs enough for their own targets table
        other
        for other in coarse
        if len(pick(rows, "goring", other)) >= 2 or pick(rows, "rayleigh", other)
    ]
    also = [
        line
        for other in checked
        for line in (
            "",
            f"### The same checks at d/dp = {other:g}",
            "",
            *target_lines(rows, props, dss, other, resolutions=resolutions),
        )
    ]
    shown = res == 30 or 30.0 in checked  # else the propagation runs' targets at 30 alone
    prop30 = [] if shown else propagation_target_lines(props, 30.0, resolutions)
    if prop30:
        also += ["", "### The propagation-only targets at d/dp = 30", "", *prop30]
    target_note = "The issue's targets are set for d/dp = 30" + _at_30(res, shown, bool(prop30))
    out = [
        "# Validation of the sphwave wave tank",
        "",
        f"Written by `{command or COMMAND}` "
        "(`benches/validation/report.py`) at "
        f"{now()} from "
        f"{len(dss)} finished runs; every number below is computed from those run files. "
        f"H/d study and breaking at **d/dp = {res:g}**; convergence runs at d/dp = "
        f"{', '.join(f'{v:g}' for v in convergence)} (those that finished). {target_note}",
        "",
        f"Total wall time of the runs: {wall:.0f} s ({wall / 3600:.2f} run-hours, summed; "
        "the runs ran concurrently, one thread each, on a shared 2-core machine).",
        "",
        "## Targets",
        "",
        *target_lines(rows, props, dss, res, resolutions=resolutions),
        *also,
        "",
        "### What the runs say about the missed targets",
        "",
        *explanation_lines(rows, res),
        *scheme_explanation(rows),
        "",
        "## Non-breaking study: d = 0.3 m, 9.7 m flat, 45 degree beach, 10 s",
        "",
        "Columns: crest height at the gauges over the target H (the amplitude A of "
        "eta(t) = A sech^2(w (t - t0)) fitted over the first crest, before the beach's "
        "reflection can arrive; max eta(4) is the largest sample, biased up by the surface's "
        "noise); decay 1 - H(8)/H(2) of the least-squares line through the crest heights at "
        "the 13 gauges from 2 to 8 m; celerity from the least-squares "
        "slope of x against crest time over the gauges from 2 to 8 m (every 0.5 m), and between "
        "the paper's gauge pairs; k_fit of eta(t) = A sech^2(k c (t - t0)) fitted at x = 4 m "
        "over the crest (eta > 0.3 of it), against Boussinesq's k1 = sqrt(3 H4/(4 d^3)) and "
        "Grimshaw's alpha for the measured height H4; rms misfit of that fit and of the target "
        "profile H sech^2(k1 (x - c t)) within 1/(k1 c) of the crest, over H; maximum run-up "
        "against Synolakis' 2.831 sqrt(cot beta) (H/d)^(5/4); fluid mass kept (fixed-mass "
        "particles less lost ones); largest drift of the volume sum m/rho; lost particles; "
        f"the first break detected (`{DETECTOR}`). H_toe is the incident wave's height at the "
        "beach's toe, the 2-8 m least-squares crest line evaluated there (the gauges nearer the "
        "beach see the incident and the reflected wave at once), and Synolakis' law is "
        "evaluated at it as well as at H.",
        "",
        'Celerity and levels (docs/formulation.md, "Measurements"): each gauge\'s datum is '
        "its mean level before the wave arrives (t < t0 - 3/w) and the crest is fitted as "
        "eta - datum = A sech^2(w (t - t0)) + b; A_m is the mean A from 2 to 8 m. The "
        "celerity is compared with Grimshaw's (1971) third-order speed c3, c3^2/(g d) = 1 + e "
        "- e^2/20 - 3 e^3/70 with e = A/d, at A_m over 2-8 m and at each 2 m segment's own "
        "mean A. c_wc is the weakly compressible fluid's own long-wave speed, c_wc^2 = (c0^2/"
        "gamma) (s - s^(-1/(gamma-1))), s = 1 + (gamma-1) g d/c0^2 (about 1 - g d/(4 c0^2) in "
        "c/sqrt(g d); the form g d/(1 + g d/c0^2) overstates the slowing twice): a property of "
        "WCSPH, not an error; the next column divides it out. The shelf is the mean level "
        "after the crest has passed (t > t0 + 3/w, to the incident cutoff) over the datum.",
        "",
    ]
    for res_k in sorted({res, TARGET_RESOLUTION}):  # the study's d/dp and the targets'
        for law in TANK_LAWS:
            rs = pick(rows, law, res_k)
            if not rs and (res_k != res or law == "exact"):
                continue  # the laws and resolutions the study has not run are not listed
            out += [f"### {law.capitalize()} paddle, d/dp = {res_k:g}", ""]
            out += hd_table(rs) if rs else ["Not run yet."]
            out += [""]
            if rs:
                out += [f"Celerity and levels, {law.capitalize()} paddle, d/dp = {res_k:g}:", ""]
                out += [*speed_table(rs), ""]
    out += [
        "### The two paddle laws in a short tank (3.5 m flat, crest measured to x = 2.5 m)",
        "",
        f"Besides the full-tank runs above ({n_rayleigh} of 7 H/d with the Rayleigh law at "
        f"d/dp = {res:g}), a cheap comparison of both laws at the same resolution (crest "
        "height: sech^2 fit amplitude).",
        "",
        *laws_lines(dss),
        "",
        "### Table 1 of the paper, extended with the measured columns",
        "",
        *table1_lines(rows, res),
        "",
        "## Convergence, H/d = 0.3, Goring paddle",
        "",
        *convergence_lines(rows),
        "",
        "## What controls the paper scheme's crest decay: artificial viscosity (H/d = 0.3, "
        "d/dp = 10)",
        "",
        *damping_lines(rows),
        "",
        "## Scheme probes: one setting of the default changed each (H/d = 0.3, Goring)",
        "",
        "The default scheme's run of the study (`low_damping`: Wendland C2 at "
        f"h = {DEFAULT_COEF_H:g} dp, laminar "
        "viscosity, delta-SPH 0.1, no Shepard filter, leapfrog at CFL 0.3) against the same "
        "tank with one setting "
        "changed (`plan.SCHEME_PROBES`): the cubic spline at h = 1.3 dp, artificial viscosity "
        "alpha = 0.01, the Shepard filter every 30 steps with delta = 0, mDBC with free slip, "
        "particle shifting 2, the symplectic integrator at CFL 0.2 in place of the leapfrog at "
        "0.3. The probes run 6.5 s (the crest passes 8 m at about 5.4 s), the default run 10 s.",
        "",
        *scheme_lines(rows),
        "",
        *paper_lines(rows, props, dss, res),
        "## Propagation only: a solitary wave in a flat tank (`sphwave.SolitaryWave`)",
        "",
        "A solitary wave placed at t = 0 (the run's `theory`: `grimshaw` Grimshaw's third "
        "order, `exact` the fully nonlinear wave), no paddle, no beach; gauges from "
        "3/alpha ahead of the crest to 20 depths further, every 2 d. H(x1)/H at the first "
        "gauge; H lost 1 - H(x_last)/H(x1) on the least-squares line through every gauge's "
        "crest height (one gauge's fit scatters by about 1 % along the path at H/d 0.6; the "
        "target reads the line), `H lost, end gauges` the same from the first and last "
        "gauges' fits alone; the mean celerity over the theory's speed c(A) at "
        "the mean measured amplitude times the weakly compressible column c_wc/sqrt(g d) (its own "
        "column before); E(end)/E(0) the energy (kinetic + potential above the still state) "
        "kept, and its largest E/E(0) with the time: the placed wave's energy first rises, "
        "over a second or two, in the surface's E_p rather than in E_k, by an excess that "
        "falls in proportion to dp (compare the rows of one H/d at d/dp 15, 30, 60): an "
        "adjustment of the placed particles' surface, not energy the scheme makes. `prop_` "
        "the default scheme, `propp_` the paper's, `propcol_` the default with "
        'the fluid placed by columns (`placement="columns"`: each column of width dp holds '
        "the wave's volume above it, where the lattice's columns hold whole dp). The "
        "amplitude: the crest fit "
        "A sech^2(w (t - t0)) + b reads the theory's own wave low where its crest is sharper "
        "than sech^2 (the fit's A/H on that wave sampled as the runs are, `fit_bias` in "
        "measurements.py: 0.998 at H/d 0.1, 0.983 at 0.5, 0.975 at 0.6 for the exact wave), "
        "which makes c(A_fit) too low; c(A) takes A = A_fit / (that ratio), and the targets "
        "use it.",
        "",
        *(
            propagation_table([r for p in ("prop", "propp", "propcol") for r in _props(props, p)])
            if props
            else ["Not measured (no propagation runs finished)."]
        ),
        "",
        *(settling_lines([r for p in ("prop", "propcol") for r in _props(props, p)])),
        "## Breaking on the 1:10 beach",
        "",
        f"Detection (`{DETECTOR}`): the free surface of the main body of water is "
        "multivalued, some 2 dp wide column holding particles above a vertical gap of more than "
        "3 dp (a jet over air), the jet clear of the bed by more than the band (2 / 1.3) h "
        f"({tongue_band(1.0, DEFAULT_COEF_H):.2f} dp with the default scheme), over air that opens "
        "towards the shore, moving shoreward faster than sqrt(g h) (docs/formulation.md, "
        '"Breaking detection"), sampled every output interval (0.02 s).',
        "",
        *breaking_lines(dss, figures, docs),
        "## Figures",
        "",
        *fig("gauges_goring", f"eta(t) at 2, 4, 6, 8 m, Goring, d/dp = {res:g}"),
        *fig("gauges_rayleigh", f"eta(t) at 2, 4, 6, 8 m, Rayleigh, d/dp = {res:g}"),
        *fig("decay", "crest height along the flat"),
        *fig("runup", "maximum run-up against H/d"),
        *fig("convergence", "convergence at H/d = 0.3"),
        "## Runs",
        "",
        *run_table(dss),
        "",
        "## Not yet measured, and the full study",
        "",
        (
            f"- Runs of the study not finished ({len(missing)}): " + ", ".join(missing) + "."
            if missing
            else "- Every run of the study finished."
        ),
        f"- To run it: `{FULL_COMMAND}` (runs are kept in `validation-runs/`; rerunning "
        "resumes, `--report-only` rewrites this file).",
        *[f"- {line}" for line in cost_lines(dss)],
        "",
    ]
    return "\n".join(out)


def settling_lines(rows: list[PropRow]) -> list[str]:
    """The settling table of the default scheme's propagation runs, with its explanation."""
    if not rows:
        return []
    return [
        "Has the wave settled? The crest fit's wave number k = w/c over the one the same fit "
        "reads on the theory's wave of the measured amplitude (1 for a solitary wave of that "
        "height; k ~ sqrt(A)), at the first and the last gauge, and c/c(A) (as in the table "
        "above) over each half of the path. A wave placed on the lattice is a staircase of "
        "the theory's (its columns hold whole dp), and the SPH fluid adjusts the placed "
        "state: where k/k(A) at the first gauge is below 1, the crest starts wider than a "
        "solitary wave of its height and reshapes itself along the path. Whether a "
        "celerity error sits in the first half, while the wave reshapes, or stays over the "
        "whole path, the two halves tell. The celerity target above reads the whole path; "
        "the line beside it, the second half. `c/c(A) by the records' lags` measures the "
        "whole path's celerity without the crest fit: each gauge's lag behind the first at "
        "the largest cross-correlation of the first gauge's crest with its record "
        "(`lag_celerity`); where it agrees with the fit's, the fit's crest times are not "
        "what makes a wave read fast.",
        "",
        *settling_table(rows),
        "",
    ]
