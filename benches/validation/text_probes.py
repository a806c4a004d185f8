"""The report's probes of the scheme: artificial viscosity, wall viscosity, Shepard filter,
delta-SPH (one setting of the default changed each), and the H/d study with the paper's
scheme."""

from __future__ import annotations

import math
from typing import Any

from measurements import Row, damping_rows, pick
from plan import PAPER_RESOLUTIONS, SCHEME_RESOLUTION
from text_tables import fmt, hd_table, speed_table
from text_targets import TARGETS, target_lines


def damping_lines(rows: dict[str, Row]) -> list[str]:
    """The artificial-viscosity probe: crest heights, decay and celerity against alpha."""
    probe = damping_rows(rows)
    if not probe:
        return ["Not measured (no damping runs finished)."]
    lines = [
        "| alpha | H(2)/H | H(8)/H | decay 2-8 m | c/sqrt(g(d+H)) |",
        "|---|---|---|---|---|",
    ]
    for r in probe:
        h = r.attrs["wave_height"]
        lines.append(
            f"| {r.attrs['alpha']:g} | {fmt(r.heights.get(2.0, math.nan) / h)} | "
            f"{fmt(r.heights.get(8.0, math.nan) / h)} | {fmt(100 * r.decay, '.1f')} % | "
            f"{fmt(r.c_ratio)} |"
        )
    return lines


SCHEME_COLUMNS = (
    "kernel",
    "coef_h",
    "viscosity",
    "alpha",
    "shepard_every",
    "delta",
    "boundary",
    "shifting",
    "integrator",
)
"""The settings shown for each scheme probe (the run file's global attributes)."""


def _scheme(r: Row) -> str:
    return " | ".join(str(r.attrs.get(k, "?")) for k in SCHEME_COLUMNS)


def scheme_rows(rows: dict[str, Row]) -> tuple[Row | None, list[Row]]:
    """The default run at the probes' resolution and the scheme probes."""
    base = rows.get(f"hd_goring_Hd0.300_dpd{SCHEME_RESOLUTION:g}")
    probe = sorted((r for r in rows.values() if r.name.startswith("scheme_")), key=lambda r: r.name)
    return base, probe


def scheme_lines(rows: dict[str, Row]) -> list[str]:
    """The scheme probes against the default scheme at the same resolution."""
    base, probe = scheme_rows(rows)
    if not probe:
        return ["Not measured (no scheme probes finished)."]
    lines = [
        "| run | " + " | ".join(SCHEME_COLUMNS) + " | H(2)/H | H(4)/H | "
        "H(8)/H | decay 2-8 m | c/sqrt(g(d+H)) | c/c3(A_m) |",
        "|---|" + "---|" * len(SCHEME_COLUMNS) + "---|---|---|---|---|---|",
    ]
    for r in [*([base] if base else []), *probe]:
        h = r.attrs["wave_height"]
        lines.append(
            f"| {r.name} | {_scheme(r)} | {fmt(r.heights.get(2.0, math.nan) / h)} | "
            f"{fmt(r.h4)} | {fmt(r.heights.get(8.0, math.nan) / h)} | "
            f"{fmt(100 * r.decay, '.1f')} % | {fmt(r.c_ratio)} | {fmt(r.c_grimshaw_ratio)} |"
        )
    return lines


def scheme_explanation(rows: dict[str, Row]) -> list[str]:
    """One line: what each scheme option does to the decay and the celerity."""
    base, probe = scheme_rows(rows)
    if base is None or not probe:
        return []
    return [
        f"- Scheme probes (H/d = 0.3, d/dp = {base.resolution:.0f}; default: decay "
        f"{100 * base.decay:.1f} %, c/c3(A_m) {base.c_grimshaw_ratio:.3f}): "
        + "; ".join(
            f"{r.name.removeprefix('scheme_').rsplit('_dpd', 1)[0]}: decay "
            f"{100 * r.decay:.1f} %, c/c3(A_m) {r.c_grimshaw_ratio:.3f}"
            for r in probe
        )
        + "."
    ] + _meeting_both(base, probe)


def _meeting_both(base: Row, probe: list[Row]) -> list[str]:
    ok = [
        r
        for r in probe
        if abs(r.decay) < TARGETS["decay"] and abs(r.c_grimshaw_ratio - 1) <= TARGETS["celerity"]
    ]
    what = (
        f"the decay (< {100 * TARGETS['decay']:g} %) and the celerity (within "
        f"{100 * TARGETS['celerity']:g} % of c3(A_m)) targets at d/dp = {base.resolution:.0f}"
    )
    if not ok:
        return [f"- No scheme probe meets both {what}."]
    return [f"- Probes meeting both {what}: " + ", ".join(r.name for r in ok) + "."]


def paper_lines(
    rows: dict[str, Row], props: dict[str, Any], dss: dict[str, Any], res: float
) -> list[str]:
    """The second H/d study: the paper's scheme (``scheme="paper"``, runs ``hdp_``), its
    targets beside the default's, and its H/d tables."""
    out = [
        '## The same study with the paper\'s scheme (`scheme="paper"`)',
        "",
        "The same tanks, paddles and measurements as the main study, with the seed paper's "
        "scheme (cubic spline at h = 1.3 dp, DBC, artificial viscosity alpha = 0.01, Shepard "
        "filter every 30 steps): runs `hdp_<law>_...`, `breaking_paper_...`, `propp_...`.",
        "",
    ]
    for res_k in sorted({*PAPER_RESOLUTIONS, res}):  # the study's d/dp too: its breaking runs
        out += [
            f"### Targets with the paper's scheme, d/dp = {res_k:g}",
            "",
            *target_lines(rows, props, dss, res_k, paper=True),
            "",
        ]
    found = False
    for res_k in PAPER_RESOLUTIONS:
        for law in ("goring", "rayleigh"):
            rs = pick(rows, law, res_k, "hdp")
            if not rs:
                continue
            found = True
            out += [f"### {law.capitalize()} paddle, paper's scheme, d/dp = {res_k:g}", ""]
            out += [*hd_table(rs), "", *speed_table(rs), ""]
    if not found:
        out += ["Not measured (no `hdp_` runs finished).", ""]
    return out
