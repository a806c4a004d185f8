"""The report's targets (issue 13, section 5): one line per target, each "met", "missed" or
"not measured", computed from the run files' measurements (never typed in).

A target over several runs is **missed** as soon as one measured run misses it (even when
others have not run), **met** only when every run it names has been measured and meets it,
and **not measured** otherwise; the line says how many of its runs were measured.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from _sphwave import PAPER_RATIOS
from measurements import Row, pick
from prop_rows import PropRow, pick_propagation
from text_tables import fmt

TARGETS = {
    "prop_loss": 0.01,
    "prop_celerity": 0.005,
    "celerity": 0.01,
    "height": 0.03,
    "decay": 0.02,
    "runup": 0.05,
    "break_x": 0.5,
}
"""Tolerances (fractions, ``break_x`` in m) of issue 13 section 5, set for d/dp = 30: the
propagation-only crest lost over 20 d (< 1 %) and celerity over c3(A) after the compressibility
column (within 0.5 %); the tank's celerity of every 2 m segment over c3 at the segment's
amplitude (within 1 %), crest at x = 4 m (within 3 % of H, Rayleigh), crest decay 2 -> 8 m
(< 2 %, Rayleigh, H/d <= 0.5), run-up over Synolakis' law at the toe's height (within 5 %,
H/d 0.1-0.4, both laws). ``break_x``: the distance from the paper's x = 4 m within which the
H/d = 0.794 break counts as where the paper has it (set here: the paper gives x = 4 m from a
figure, with no tolerance)."""

PROPAGATION_TARGET_RATIOS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
"""H/d of the propagation-only targets."""

RUNUP_RATIOS = (0.1, 0.2, 0.3, 0.4)
"""H/d of the run-up target."""

PAPER_BREAK_X = 4.0
"""Where the paper's H/d = 0.794 wave breaks (m)."""


@dataclass
class Target:
    """One target line: what, for which runs, the measured number(s), the status (True met,
    False missed, None not measured)."""

    what: str
    runs: str
    measured: str
    ok: bool | None
    reported: bool = False
    """A number reported beside the targets, with no tolerance: "reported" once measured."""
    beside: bool = False
    """A target's tolerance applied beside it, to runs or a theory the issue does not name
    (the exact paddle law, Synolakis' linear solution): "within" or "outside" it; such a
    line is also ``reported`` (it does not decide the issue's target)."""

    def __post_init__(self) -> None:
        self.reported = self.reported or self.beside

    def status(self) -> str:
        if self.beside and self.ok is not None:
            return "within (beside the target)" if self.ok else "outside (beside the target)"
        if self.reported:
            return "not measured" if self.ok is None else "reported"
        return status_text(self.ok)


def status_text(ok: bool | None) -> str:
    return "not measured" if ok is None else ("**met**" if ok else "**missed**")


def judge(errors: Sequence[float], limit: float, expected: int) -> bool | None:
    """Missed if any finite error exceeds ``limit``; met if ``expected`` finite errors all
    within it; else not measured."""
    finite = [e for e in errors if math.isfinite(e)]
    if any(abs(e) > limit for e in finite):
        return False
    return True if len(finite) >= expected else None


def _worst(
    rs: Sequence[Any],
    errors: Sequence[float],
    n_expected: int,
    signs: tuple[str, str] | None = None,
) -> str:
    """The largest |error| and its run; ``signs`` name a positive and a negative error (e.g.
    ("lost", "gained")), said beside the number."""
    pairs = [(e, r) for e, r in zip(errors, rs, strict=True) if math.isfinite(e)]
    if not pairs:
        return f"no measured runs (0 of {n_expected})"
    e, r = max(pairs, key=lambda p: abs(p[0]))
    word = "" if signs is None else f" {signs[0] if e >= 0 else signs[1]}"
    return (
        f"worst {100 * abs(e):.2f} %{word} (H/d = {r.ratio:.1f}; {len(pairs)} of {n_expected} "
        "measured)"
    )


def _near(ratio: float, values: Sequence[float]) -> bool:
    return any(abs(ratio - v) < 1e-6 for v in values)


def propagation_targets(
    props: dict[str, PropRow], res: float, prefix: str, resolutions: Sequence[float]
) -> list[Target]:
    """Loss, celerity and their fall with dp of the propagation-only runs ``<prefix>_``."""
    rs = [
        r for r in pick_propagation(props, prefix, res) if _near(r.ratio, PROPAGATION_TARGET_RATIOS)
    ]
    n = len(PROPAGATION_TARGET_RATIOS)
    where = f"{prefix}_, d/dp = {res:g}"
    loss = [r.h_lost for r in rs]
    cel = [r.c_ratio - 1.0 for r in rs]
    settled = [r.c_ratio_halves[1] - 1.0 for r in rs]
    out = [
        Target(
            "propagation, H/d 0.1-0.6: crest height lost over 20 d < 1 %",
            where,
            _worst(rs, loss, n, ("lost", "gained")),
            judge(loss, TARGETS["prop_loss"], n),
        ),
        Target(
            "propagation: celerity within 0.5 % of c(A) x c_wc/sqrt(g d) (c of the run's theory, "
            "A the fit's amplitude over its bias on that wave)",
            where,
            _worst(rs, cel, n, ("fast", "slow")),
            judge(cel, TARGETS["prop_celerity"], n),
        ),
        Target(
            "propagation: the same over the second half of the path only (the wave settled: "
            "'Has the wave settled?' under the propagation runs)",
            where,
            _worst(rs, settled, n, ("fast", "slow")),
            judge(settled, TARGETS["prop_celerity"], n),
            beside=True,
        ),
    ]
    series = []  # (ratio, [(res, loss error, celerity error)]) for H/d run at 2+ resolutions
    for ratio in PROPAGATION_TARGET_RATIOS:
        pts = []
        for res_k in sorted(resolutions):
            hit = [r for r in pick_propagation(props, prefix, res_k) if _near(r.ratio, (ratio,))]
            if hit and math.isfinite(hit[0].h_lost) and math.isfinite(hit[0].c_ratio):
                pts.append((res_k, abs(hit[0].h_lost), abs(hit[0].c_ratio - 1.0)))
        if len(pts) >= 2:
            series.append((ratio, pts))
    falls = [
        all(b[1] < a[1] and b[2] < a[2] for a, b in zip(pts[:-1], pts[1:], strict=True))
        for _, pts in series
    ]
    text = "; ".join(
        f"H/d {ratio:.1f}: "
        + ", ".join(f"d/dp {p[0]:g} loss {100 * p[1]:.2f} % c {100 * p[2]:.2f} %" for p in pts)
        for ratio, pts in series
    )
    out.append(
        Target(
            "propagation: loss and celerity errors fall as dp falls",
            f"{prefix}_, d/dp " + "/".join(f"{v:g}" for v in sorted(resolutions)),
            text or "no H/d run at two resolutions",
            (all(falls) if series else None),
        )
    )
    return out


def tank_targets(rows: dict[str, Row], res: float, prefix: str) -> list[Target]:
    """Celerity, crest at 4 m, decay and run-up of the tank runs ``<prefix>_<law>_``: the
    issue's targets on the Goring and Rayleigh laws, and the same tolerances beside them for
    the exact law and for Synolakis' linear solution."""
    n = len(PAPER_RATIOS)
    out = []
    exact = ("exact",) if prefix == "hd" else ()  # the study runs it with the default scheme
    groups = [(("goring", "rayleigh"), False)] + ([(exact, True)] if exact else [])
    for laws, beside in groups:
        both = [r for law in laws for r in pick(rows, law, res, prefix)]
        seg = [max((abs(v - 1.0) for v in r.c_segment_ratios), default=math.nan) for r in both]
        seg = [e if math.isfinite(e) else math.nan for e in seg]
        out.append(
            Target(
                ("tank, both laws" if not beside else "tank, the exact law")
                + ", H/d 0.1-0.7: celerity of every 2 m segment within 1 % of c3 at the "
                "segment's amplitude",
                f"{prefix}_{'' if not beside else 'exact_'}, d/dp = {res:g}",
                _worst(both, seg, len(laws) * n),
                judge(seg, TARGETS["celerity"], len(laws) * n),
                beside=beside,
            )
        )
    for law in ("rayleigh", "goring", *exact):
        rs = pick(rows, law, res, prefix)
        h4 = [r.h4 - 1.0 for r in rs]
        out.append(
            Target(
                f"crest at x = 4 m within 3 % of H ({law}"
                + ("" if law == "rayleigh" else ": beside the target, which is Rayleigh's")
                + ")",
                f"{prefix}_{law}_, d/dp = {res:g}",
                _worst(rs, h4, n),
                judge(h4, TARGETS["height"], n),
                beside=law != "rayleigh",
            )
        )
    for law in ("rayleigh", *exact):
        rs = [r for r in pick(rows, law, res, prefix) if r.ratio <= 0.5 + 1e-9]
        dec = [r.decay for r in rs]
        n_dec = sum(1 for v in PAPER_RATIOS if v <= 0.5 + 1e-9)
        rest = [r for r in pick(rows, law, res, prefix) if r.ratio > 0.5 + 1e-9]
        out.append(
            Target(
                f"crest decay 2 -> 8 m < 2 % ({law.capitalize()}, H/d <= 0.5"
                + ("" if law == "rayleigh" else "; beside the target, which is Rayleigh's")
                + ")",
                f"{prefix}_{law}_, d/dp = {res:g}",
                _worst(rs, dec, n_dec)
                + "".join(
                    f"; H/d {r.ratio:.1f} (reported): {fmt(100 * r.decay, '.1f')} %" for r in rest
                ),
                judge(dec, TARGETS["decay"], n_dec),
                beside=law != "rayleigh",
            )
        )
    for laws, theory in ((("goring", "rayleigh"), "law"), (("goring", "rayleigh", *exact), "")):
        both = [
            r for law in laws for r in pick(rows, law, res, prefix) if _near(r.ratio, RUNUP_RATIOS)
        ]
        ref = [r.runup_theory_toe if theory else r.runup_linear_toe for r in both]
        run = [r.runup / v - 1.0 if v > 0 else math.nan for r, v in zip(both, ref, strict=True)]
        out.append(
            Target(
                "run-up within 5 % of Synolakis' "
                + ("law" if theory else "linear solution (the law before its asymptotic step)")
                + " at the toe's measured height, H/d 0.1-0.4"
                + ("" if theory else ", every law"),
                f"{prefix}_<law>_, d/dp = {res:g}",
                _worst(both, run, len(laws) * len(RUNUP_RATIOS)),
                judge(run, TARGETS["runup"], len(laws) * len(RUNUP_RATIOS)),
                beside=not theory,
            )
        )
    return out


def breaking_target(dss: dict[str, Any], res: float, tag: str, beside: bool = False) -> Target:
    """Where and when the H/d = 0.794 wave breaks, against the paper's x = 4 m (``tag``
    "_exact" with ``beside``: the default scheme's own paddle law, beside the target, which
    is for the paper's law)."""
    name = f"breaking{tag}_Hd0.794_dpd{res:g}"
    what = "breaking, H/d = 0.794: detected within 0.5 m of the paper's x = 4 m"
    if beside:
        what = (
            "breaking with the exact paddle law (beside the target: the paper's wave is "
            "Goring's), H/d = 0.794: detected within 0.5 m of the paper's x = 4 m"
        )
    if name not in dss:
        return Target(what, name, "not run", None, beside=beside)
    a = dss[name].attrs
    x, t = float(a.get("break_x", math.nan)), float(a.get("break_t", math.nan))
    if not int(a.get("broke", 0)) or not math.isfinite(x):
        return Target(what, name, "no break detected", False, beside=beside)
    ok = abs(x - PAPER_BREAK_X) <= TARGETS["break_x"]
    return Target(what, name, f"x = {x:.2f} m at t = {t:.2f} s", ok, beside=beside)


def cost_target(rows: dict[str, Row], res: float) -> Target:
    """Wall time per simulated second of the default (hd_) and the paper's scheme (hdp_) at
    H/d = 0.3, Goring: reported, no tolerance (met once both are measured)."""
    what = "cost: wall time per simulated second, default against paper (reported)"
    name = f"Hd0.300_dpd{res:g}"
    rate = {}
    for prefix in ("hd", "hdp"):
        r = rows.get(f"{prefix}_goring_{name}")
        if r is not None:
            rate[prefix] = float(r.attrs["wall_time"]) / float(r.attrs["simulated_time"])
    runs = f"hd_/hdp_goring_{name}"
    if len(rate) < 2:
        missing = ", ".join(f"{p}_goring_{name}" for p in ("hd", "hdp") if p not in rate)
        return Target(what, runs, f"not run: {missing}", None, reported=True)
    text = (
        f"default {rate['hd']:.0f} s/s, paper {rate['hdp']:.0f} s/s "
        f"(ratio {rate['hd'] / rate['hdp']:.2f})"
    )
    return Target(what, runs, text, True, reported=True)


def targets(
    rows: dict[str, Row],
    props: dict[str, PropRow],
    dss: dict[str, Any],
    res: float,
    paper: bool = False,
    resolutions: Sequence[float] = (15.0, 30.0, 60.0),
) -> list[Target]:
    """Every target of issue 13 section 5 for the default scheme (or the paper's)."""
    pre, pprop, tag = ("hdp", "propp", "_paper") if paper else ("hd", "prop", "")
    out = [
        *propagation_targets(props, res, pprop, resolutions),
        *tank_targets(rows, res, pre),
        breaking_target(dss, res, tag),
    ]
    if not paper:
        out.append(breaking_target(dss, res, "_exact", beside=True))
        out.append(cost_target(rows, res))
    return out


def target_lines(
    rows: dict[str, Row],
    props: dict[str, PropRow],
    dss: dict[str, Any],
    res: float,
    paper: bool = False,
    resolutions: Sequence[float] = (15.0, 30.0, 60.0),
) -> list[str]:
    """The targets as a Markdown table."""
    return _table(targets(rows, props, dss, res, paper, resolutions), res)


def _table(ts: Sequence[Target], res: float) -> list[str]:
    """Targets measured at d/dp = ``res`` as the rows of a Markdown table, with its header."""
    return [
        f"| target (issue 13, set for d/dp = 30) | runs | measured at d/dp = {res:g} | status |",
        "|---|---|---|---|",
        *(f"| {t.what} | {t.runs} | {t.measured} | {t.status()} |" for t in ts),
    ]


def propagation_target_lines(
    props: dict[str, PropRow], res: float, resolutions: Sequence[float]
) -> list[str]:
    """The default scheme's propagation loss and celerity targets at ``res`` as a Markdown
    table (the propagation runs of a study whose tank runs are at another d/dp); empty if no
    propagation run at ``res`` has finished."""
    if not pick_propagation(props, "prop", res):
        return []
    return _table(propagation_targets(props, res, "prop", resolutions)[:3], res)
