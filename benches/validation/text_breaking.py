"""The report's section on breaking: each breaking run against the paper and Grilli et al."""

from __future__ import annotations

import math
import os
import warnings
from pathlib import Path
from typing import Any

from _sphwave import BREAKING_LIMIT, Case, beach, tan_deg
from text_tables import fmt

PAPER_BREAK_X = 4.0
"""Where the paper's H/d = 0.794 wave breaks (m; Ghadimi et al. 2012, section on breaking)."""


def breaking_lines(dss: dict[str, Any], figures: dict[str, Path], docs: Path) -> list[str]:
    lines: list[str] = []
    for name, ds in sorted(dss.items()):
        if not name.startswith("breaking_"):
            continue
        a = ds.attrs
        ratio, slope = float(a["H_over_d"]), float(a["slope"])
        s0 = beach.grilli_s0(ratio, tan_deg(slope))
        lines += [
            f"### H/d = {ratio:.3f}, flat {a['flat_length']:g} m, 1:10 beach, "
            f"d/dp = {a['depth'] / a['dp']:.0f}, {a.get('paddle', '?')} paddle ({name})",
            "",
            f"- run status: {a['status']} after {a['simulated_time']:.2f} s simulated, "
            f"{a['wall_time']:.0f} s wall; {a['n_lost']} particles lost "
            "(left the domain box)",
            f"- detected break (`broke`, `break_x`, `break_t`): {a.get('broke')}, "
            f"x = {fmt(float(a.get('break_x', math.nan)), '.2f')} m, "
            f"t = {fmt(float(a.get('break_t', math.nan)), '.2f')} s (from the run's "
            "`overhang_x` record with the current 2-sample rule; the run's own attributes: "
            f"x = {fmt(float(a.get('recorded_break_x', math.nan)), '.2f')} m, "
            f"t = {fmt(float(a.get('recorded_break_t', math.nan)), '.2f')} s)",
            f"- Grilli et al. (1997): S0 = 1.521 tan(beta)/sqrt(H/d) = {s0:.3f} "
            f"-> {beach.grilli_breaker_type(s0)}",
        ]
        if ratio < 1.0:
            hb = beach.grilli_breaking_depth(ratio, tan_deg(slope)) * float(a["depth"])
            xb = float(a["flat_length"]) + (float(a["depth"]) - hb) / math.tan(math.radians(slope))
            bx = float(a.get("break_x", math.nan))
            lines += [
                "- breaking depth h_b/d = 0.149/S0^0.523 (coefficients as remembered from "
                "Grilli et al. 1997, not checked against the paper here: indicative) = "
                f"{hb / float(a['depth']):.3f} "
                f"-> x_b = {xb:.2f} m; the paper: x = {PAPER_BREAK_X:g} m; detected "
                f"{fmt(bx, '.2f')} m ({fmt(bx - PAPER_BREAK_X, '+.2f')} m from the paper, "
                f"{fmt(bx - xb, '+.2f')} m from Grilli's x_b)",
            ]
        if ratio > BREAKING_LIMIT:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                Case.paper_breaking(ratio, dp=float(a["dp"]))
            said = "; ".join(str(w.message) for w in caught) or "no warning"
            bx = float(a.get("break_x", math.nan))
            lines.append(f'- the case warns (`BreakingWaveWarning`): "{said}"')
            if ratio > 1.0:
                lines.append(
                    "- the paper: the wave reaches 0.6 m over x = 1.4 to 1.6 m and starts "
                    f"breaking at once; detected x = {fmt(bx, '.2f')} m"
                )
        if name in figures:
            rel = os.path.relpath(figures[name], docs)
            lines += ["", f"![breaking sequence, {name}]({rel})"]
        lines.append("")
    return lines or ["No breaking run finished: not measured.", ""]
