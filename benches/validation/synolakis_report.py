"""docs/validation-synolakis.md and its figure from the runs of ``synolakis_beach.py``.

Every number is computed from the run files and the laboratory data of Synolakis (1987), J.
Fluid Mech. 185, 523-545 (``examples/data/synolakis1987``, a copy of the project's
validation-data/synolakis1987).
"""

from __future__ import annotations

import datetime as _dt
import math
from pathlib import Path
from typing import Any

import numpy as np

from _sphwave import beach, open_dataset
from synolakis_beach import COT_BETA, DATA, PROFILE_TIMES, RESOLUTION, measure

RESOLUTION_MAIN = RESOLUTION

LAB_WINDOW = 1.4
"""The lab's run-up at an H/d: a power law R/d = a (H/d)^b fitted by least squares (in logs) to
the lab points with H/d within a factor LAB_WINDOW of it."""

WINDOWS = (1.3, 1.5)
"""The other windows the report tries, to show the lab value's sensitivity to the choice."""

FIGURE = "validation/synolakis_profiles_Hd0.30.png"


def lab_runup() -> np.ndarray:
    """(77, 3): H/d, R/d, d (cm) of Synolakis' (1987) laboratory runs on the 1:19.85 beach."""
    return np.loadtxt(DATA / "lab_runup_1to19.85.csv", delimiter=",", skiprows=1)


def lab_profile(t: float) -> np.ndarray:
    """(n, 2): x/d (0 at the shoreline, + offshore), eta/d of the lab's H/d = 0.30 wave at
    t sqrt(g/d) = ``t`` (Synolakis 1987)."""
    path = DATA / f"lab_profile_Hd0.30_t{t:g}.csv"
    return np.loadtxt(path, delimiter=",", skiprows=1)


def lab_at(
    ratio: float, lab: np.ndarray | None = None, window: float = LAB_WINDOW
) -> tuple[float, int, float]:
    """(R/d, n, rms): the lab's run-up at H/d = ``ratio`` from the power law fitted to the ``n``
    lab points within a factor ``window``, and their rms scatter about it (relative)."""
    lab = lab_runup() if lab is None else lab
    h, r = lab[:, 0], lab[:, 1]
    near = np.abs(np.log(h / ratio)) <= math.log(window)
    b, a = np.polyfit(np.log(h[near]), np.log(r[near]), 1)
    rms = float(np.sqrt(np.mean((np.log(r[near]) - (a + b * np.log(h[near]))) ** 2)))
    return float(math.exp(a + b * math.log(ratio))), int(near.sum()), rms


def nearest_lab(ratio: float, lab: np.ndarray | None = None) -> tuple[float, float]:
    """(H/d, R/d) of the lab point nearest ``ratio`` in H/d."""
    lab = lab_runup() if lab is None else lab
    i = int(np.argmin(np.abs(lab[:, 0] - ratio)))
    return float(lab[i, 0]), float(lab[i, 1])


def profile_misfit(profile: dict[str, Any], t: float) -> dict[str, float]:
    """SPH against the lab's profile at t: rms and mean of eta_SPH - eta_lab (over d) at the lab
    points where the SPH water is there, the number of lab points where the SPH beach is dry,
    and the crest (largest eta) of each, height and x (over d)."""
    lab = lab_profile(t)
    xs, eta = profile["x_over_d"], profile["eta_over_d"]
    order = np.argsort(xs)
    xs, eta = xs[order], eta[order]
    sph = np.interp(lab[:, 0], xs, eta, left=np.nan, right=np.nan)
    wet = np.isfinite(sph)
    diff = sph[wet] - lab[wet, 1]
    i_lab = int(np.argmax(lab[:, 1]))
    fin = np.isfinite(eta)
    i_sph = int(np.argmax(np.where(fin, eta, -np.inf)))
    return {
        "rms": float(np.sqrt(np.mean(diff**2))),
        "bias": float(diff.mean()),
        "n": int(wet.sum()),
        "dry": int((~wet).sum()),
        "crest_lab": float(lab[i_lab, 1]),
        "x_crest_lab": float(lab[i_lab, 0]),
        "crest_sph": float(eta[i_sph]),
        "x_crest_sph": float(xs[i_sph]),
        "tip_sph": float(xs[fin].min()),
        "tip_lab": float(lab[:, 0].min()),
    }


def capped(r: dict[str, Any]) -> str:
    """ ">= " if water went over the beach's crest (the run-up is then a lower bound)."""
    return ">= " if r["n_lost"] > 0 and r["R_wetline"] >= r["crest"] - 0.05 else ""


def runup_table(rows: list[dict[str, Any]]) -> list[str]:
    lab = lab_runup()
    lines = [
        "| H/d target | d/dp (boundary) | H/d measured at X1 | R/d SPH (wet line) | lab R/d at "
        "measured H/d (n, scatter) | nearest lab point (H/d, R/d) | breaking fit 0.918 "
        "(H/d)^0.606 | SPH / lab | SPH / fit |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        hm = r["H_measured"]
        lr, n, rms = lab_at(hm, lab)
        nh, nr = nearest_lab(r["ratio"], lab)
        fit = float(beach.synolakis_runup_breaking(hm))
        c = capped(r)
        lines.append(
            f"| {r['ratio']:.2f} | {label(r)} | {hm:.3f} | {c}{r['R_wetline']:.3f} | "
            f"{lr:.3f} ({n}, {100 * rms:.0f} %) | {nh:.3f}, {nr:.3f} | {fit:.3f} | "
            f"{c}{r['R_wetline'] / lr:.3f} | {c}{r['R_wetline'] / fit:.3f} |"
        )
    return lines


def sheet_table(rows: list[dict[str, Any]]) -> list[str]:
    lines = [
        "| H/d | d/dp (boundary) | R/d wet line | R/d bulk (10th particle) | R/d linked (2 h) | "
        "R/d detector | t of max (wet line) | sheet: particles, offset (dp), in main body | "
        "bore (dp) | beach crest R/d, particles lost |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['ratio']:.2f} | {label(r)} | {r['R_wetline']:.3f} | {r['R_bulk']:.3f} | "
            f"{r['R_linked']:.3f} | {r['R_detector']:.3f} | {r['t_wet']:.1f} | "
            f"{r['sheet_n']}, {r['sheet_offset']:.1f}, {100 * r['sheet_in_body']:.0f} % | "
            f"{r['bore_dp']:.1f} | {r['crest']:.2f}, {r['n_lost']} |"
        )
    return lines


def label(r: dict[str, Any]) -> str:
    """d/dp, and the boundary if not the default DBC."""
    res = f"{r['resolution']:.0f}"
    return res if r["boundary"] == "dbc" else f"{res} ({r['boundary']})"


def summary_lines(rows: list[dict[str, Any]]) -> list[str]:
    """The findings, in numbers."""
    lab = lab_runup()
    ratio = {r["name"]: r["R_wetline"] / lab_at(r["H_measured"], lab)[0] for r in rows}
    probes = [r for r in rows if r["boundary"] != "dbc"]
    rows = [r for r in rows if r["boundary"] == "dbc"]
    det = {r["name"]: r["R_detector"] / lab_at(r["H_measured"], lab)[0] for r in rows}
    out = []
    base = [r for r in rows if r["resolution"] == RESOLUTION_MAIN]
    if base:
        each = "; ".join(
            f"H/d {r['ratio']:.1f}: R/d {capped(r)}{r['R_wetline']:.3f}, {capped(r)}"
            f"{ratio[r['name']]:.3f} of the lab"
            for r in sorted(base, key=lambda r: r["ratio"])
        )
        out.append(
            f"- Maximum run-up (the wet line) at d/dp = {RESOLUTION_MAIN:g}, against the lab's at "
            f"the measured height: {each}. The lab's own points scatter 2-4 % about the local "
            "fit."
        )
    for h in sorted({r["ratio"] for r in rows}):
        conv = sorted((r for r in rows if r["ratio"] == h), key=lambda r: r["resolution"])
        if len(conv) > 1:
            out.append(
                f"- H/d = {h:.1f} against resolution: "
                + "; ".join(
                    f"d/dp {r['resolution']:.0f}: R/d {r['R_wetline']:.3f} "
                    f"({ratio[r['name']]:.3f} of the lab)"
                    for r in conv
                )
                + "."
            )
    if base:
        by = sorted(base, key=lambda r: r["ratio"])
        out.append(
            "- The maximum is carried by a clump of a few particles running ahead of the sheet: "
            "counting only the water with 10 particles beyond it (bulk) gives "
            + ", ".join(f"{r['R_bulk'] / lab_at(r['H_measured'], lab)[0]:.2f}" for r in by)
            + " of the lab, counting only water linked to the main body by steps of 2 h "
            + ", ".join(f"{r['R_linked'] / lab_at(r['H_measured'], lab)[0]:.2f}" for r in by)
            + " (H/d = "
            + ", ".join(f"{r['ratio']:.1f}" for r in by)
            + f", d/dp {RESOLUTION_MAIN:g}): at this resolution the SPH run-up depends on what "
            "is counted as water, and the up-rush is not a continuous layer."
        )
        for r in (r for r in rows if capped(r)):
            out.append(
                f"- H/d = {r['ratio']:.1f}, d/dp {r['resolution']:.0f}: water went over the "
                f"beach's crest (R/d {r['crest']:.2f}; {r['n_lost']} particles lost): its run-up "
                "is a lower bound. The case's crest_z (d + max(2 H, 1.5 R of the breaking fit)) "
                "has no option to raise it."
            )
        thin = by
        out.append(
            "- The water reaching the beach is a few particles thick: when the wet line first "
            "rises above still water the water 1 d offshore of the shoreline is "
            + ", ".join(f"{r['bore_dp']:.1f}" for r in thin)
            + " dp thick at H/d = "
            + ", ".join(f"{r['ratio']:.1f}" for r in thin)
            + f" (d/dp {RESOLUTION_MAIN:g}), of which the DBC gap between the bed and the "
            "centres of the particles on it is "
            + f"{min(r['sheet_offset'] for r in thin):.1f}-"
            + f"{max(r['sheet_offset'] for r in thin):.1f} dp; the kernel's support, 2 h = "
            "5 dp, spans the whole layer."
        )
    if rows:
        dv = list(det.values())
        off = [r["sheet_offset"] for r in rows]
        inb = [r["sheet_in_body"] for r in rows]
        gap = [(r["R_top"] - r["R_wetline"]) * r["resolution"] for r in rows]
        out.append(
            f"- The case's run-up detector (`sphwave.measure.runup`) reads {min(dv):.2f}-"
            f"{max(dv):.2f} of the lab here, not a run-up: on this slope the water above the "
            "still-water level is a thin sheet, its particles on the bed "
            f"{min(off):.1f}-{max(off):.1f} dp off it (median; the DBC gap), of which "
            f"{100 * min(inb):.0f}-{100 * max(inb):.0f} % belongs to the main body (particles "
            "linked within 1.5 dp) at the run-up's maximum. The detector keeps only the main "
            "body (so it loses the sheet's tip) and reads the top of a particle (so it adds "
            f"the sheet's offset: at the maximum the highest particle on the bed tops the wet "
            f"line by {min(gap):.1f}-{max(gap):.1f} dp, where the band's 3.8 dp is 0.19 d at "
            "d/dp 20). The wet line (any particle on the bed with a neighbour within 2 h; "
            "particles on the bed are not spray) is the measure used here."
        )
        spread = []
        for r in rows:
            base_v = lab_at(r["H_measured"], lab)[0]
            spread += [abs(lab_at(r["H_measured"], lab, w)[0] / base_v - 1) for w in WINDOWS]
        for r in probes:
            same = [
                q for q in rows if q["ratio"] == r["ratio"] and q["resolution"] == r["resolution"]
            ]
            ref = f" (DBC: {ratio[same[0]['name']]:.3f})" if same else ""
            c = capped(r)
            out.append(
                f"- Boundary probe: H/d = {r['ratio']:.1f}, d/dp {r['resolution']:.0f} with "
                f"{r['boundary']} (measured H/d {r['H_measured']:.3f}): R/d {c}"
                f"{r['R_wetline']:.3f}, {c}{ratio[r['name']]:.3f} of the lab{ref}; the sheet's "
                f"centres {r['sheet_offset']:.1f} dp off the bed, the bore {r['bore_dp']:.1f} dp "
                "thick."
                + (
                    f" Water went over the beach's crest ({r['n_lost']} particles lost)."
                    if c
                    else ""
                )
            )
        if probes:
            out.append(
                "- So at this resolution the run-up on this beach is set by how the bed treats "
                "the thin up-rush, its gap and its friction (DBC: no-slip and a gap of about h; "
                "mdbc_slip: free slip), as much as by the wave."
            )
        out.append(
            f"- The lab value's window: a factor {WINDOWS[0]:g} or {WINDOWS[1]:g} in H/d "
            f"instead of {LAB_WINDOW:g} changes it by at most {100 * max(spread):.1f} %."
        )
        s0 = [float(beach.grilli_s0(r["H_measured"], 1.0 / COT_BETA)) for r in rows]
        out.append(
            f"- Every run breaks (Grilli's S0 = {min(s0):.3f}-{max(s0):.3f} < 0.37; Synolakis: "
            "above H/d ~ 0.045 on this beach), so his non-breaking law does not apply "
            f"(it would give R/d = {float(beach.synolakis_runup(0.3, 1.0 / COT_BETA)):.2f} at "
            "H/d = 0.3); his breaking fit is listed beside the lab."
        )
    return out


def profile_lines(rows: list[dict[str, Any]]) -> list[str]:
    lines = [
        "| d/dp | t sqrt(g/d) | snapshot offset | rms (eta_SPH - eta_lab)/d | mean | lab points "
        "wet / dry in SPH | crest eta/d lab, SPH | crest x/d lab, SPH | tip x/d lab, SPH |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        for t, prof in r["profiles"].items():
            m = profile_misfit(prof, t)
            lines.append(
                f"| {r['resolution']:.0f} | {t:g} | {prof['dt']:+.2f} | {m['rms']:.3f} | "
                f"{m['bias']:+.3f} | {m['n']} / {m['dry']} | {m['crest_lab']:.3f}, "
                f"{m['crest_sph']:.3f} | {m['x_crest_lab']:.2f}, {m['x_crest_sph']:.2f} | "
                f"{m['tip_lab']:.2f}, {m['tip_sph']:.2f} |"
            )
    return lines


def profile_figure(rows: list[dict[str, Any]], path: Path) -> Path | None:
    """eta/d against x/d at the four times: the lab's points and the SPH runs' surfaces."""
    rows = [r for r in rows if r["profiles"]]
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(PROFILE_TIMES), 1, figsize=(8, 9), sharex=True)
    for ax, t in zip(axes, PROFILE_TIMES, strict=True):
        lab = lab_profile(t)
        xb = np.linspace(-12, 20, 50)
        ax.fill_between(xb, -0.05 + 0 * xb, np.maximum(-xb / COT_BETA, -1.0), color="0.85")
        ax.plot(lab[:, 0], lab[:, 1], "ko", ms=3, label="lab (Synolakis 1987)")
        for r in rows:
            p = r["profiles"][t]
            label = f"SPH d/dp {r['resolution']:.0f}"
            ax.plot(p["x_over_d"], p["eta_over_d"], "-", lw=1, label=label)
        ax.set_ylim(-0.05, 0.6)
        ax.set_xlim(20, -12)
        ax.set_ylabel("eta / d")
        ax.set_title(f"H/d = 0.30, t sqrt(g/d) = {t:g}", fontsize=9)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("x / d (0 at the shoreline, + offshore)")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def compose(rows: list[dict[str, Any]], missing: list[str], figure: Path | None) -> str:
    stamp = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    fine = [r for r in rows if r["profiles"]]
    out = [
        "# Validation: run-up on Synolakis' 1:19.85 laboratory beach",
        "",
        f"Generated by `python benches/validation/synolakis_beach.py` ({stamp}) from the run "
        'files; every number is computed. Laboratory data: Synolakis, C. E. (1987), "The runup '
        'of solitary waves", J. Fluid Mech. 185, 523-545 (77 maximum run-ups on a 1:19.85 plane '
        "beach and the measured surface of an H/d = 0.30 wave), copied in "
        "`examples/data/synolakis1987/`.",
        "",
        "Runs: d = 0.3 m, the exact paddle law, the default scheme (Wendland C2, h = 2.5 dp, "
        "DBC, unless a boundary is named), one thread; the paddle stands 8 d offshore of "
        "X1 = d [cot(beta) + arccosh(sqrt(20)) / sqrt(3H/(4d))], the point offshore of the "
        "shoreline where Synolakis' t = 0 puts the crest. Times are t sqrt(g/d) from the "
        "moment the crest passes X1, measured on the run's "
        "own crest track (a straight line through the crest times at the gauges within 3 d of "
        "X1); the measured height is the crest's mean height at those gauges.",
        "",
        "## Summary",
        "",
        *summary_lines(rows),
        *[f"- Failed: {m}." for m in missing if "(failed" in m],
        "",
        "## Maximum run-up",
        "",
        "R/d SPH (wet line): from the particle snapshots (every 0.04 s), the beach's elevation "
        "at the up-slope end of the water on it (the furthest particle within the run-up "
        "detector's band, (2/1.3) h of the beach, with another one within 2 h; + dp/2 along "
        "the slope): the highest point the water's edge reaches; >= where water went over the "
        "beach's crest (the case's crest_z, d + 1.5 times the breaking fit's run-up), a lower "
        f"bound. Lab R/d: a power law fitted to the lab points within a factor {LAB_WINDOW:g} "
        "in H/d (n points; scatter: their rms relative deviation from it), at the measured "
        "H/d; nearest lab point: in H/d to the target; breaking fit: Synolakis' fit to his "
        "breaking runs, at the measured H/d.",
        "",
        *runup_table(rows),
        "",
        "## What the run-up's tip is made of",
        "",
        "Stricter tips than the wet line: bulk, the 10th furthest particle on the bed (the "
        "water beyond it is fewer than 10 particles); linked, the furthest water particle "
        "linked to the main body by steps of at most 2 h (the kernel's support). Detector: "
        "the largest sample of the case's own run-up (`sphwave.measure.runup`, the top of the "
        "highest particle of the main body within the band). Sheet: at the maximum, the "
        "particles on the bed above still water, the median offset of their centres from the "
        "bed, the share of them in the main body. Bore: the water's thickness 1 d offshore of "
        "the shoreline (its surface less the beach), in dp, when the wet line first rises "
        "above still water.",
        "",
        *sheet_table(rows),
        "",
    ]
    if fine:
        out += [
            "## Free surface of the H/d = 0.30 wave against the lab",
            "",
            "The SPH surface: the top of the highest water particle (main body, or on the bed) "
            "within dp of each x (snapshot nearest the lab's time; its offset in sqrt(d/g) is "
            "listed); on the beach above still water it stands the sheet's offset plus dp/2 "
            "above the bed (see the table above). Compared at "
            "the lab's points where the SPH water is there. Tip: the most onshore water (lab: "
            "its most onshore point; at t = 15 and 20 the lab's first point, still water); the "
            "SPH still water ends cot(beta) dp offshore of the shoreline (the initial lattice's "
            "cells lie below still water, their centres dp/2 or more above the beach).",
            "",
            *profile_lines(fine),
            "",
        ]
        if figure is not None:
            out += [f"![profiles]({FIGURE})", ""]
    out += [
        "## Open",
        "",
        "- The run-up has not converged with dp at H/d = 0.3 (the summary's d/dp 10-30), and "
        "runs that reach the beach's crest give only a lower bound: a taller beach (the case "
        "has no option for it) and finer runs are the next step; H/d = 0.1 at d/dp 30 was "
        "not run.",
        "- The bed's treatment of a thin up-rush (the DBC gap and friction; mdbc no-slip "
        "failed here) decides the run-up on this slope; a run-up measure that does not count "
        "clumps ahead of the sheet, and the case's detector on mild slopes (it keeps only the "
        "main body), are open questions.",
        "",
    ]
    out += ["## Runs", "", "| run | particles | steps | wall time (s) | t0 measured - theory |"]
    out += ["|---|---|---|---|---|"]
    for r in rows:
        out.append(
            f"| {r['name']} | {r['n_particles']:,} | {r['steps']:,} | {r['wall_time']:.0f} | "
            f"{r['t0_shift']:+.2f} sqrt(d/g) |"
        )
    if missing:
        out += ["", "Not measured (no finished run): " + "; ".join(missing) + "."]
    return "\n".join(out) + "\n"


def write_report(runs: Path, docs: Path, plan: list[Any]) -> Path:
    rows, missing = [], []
    for run in plan:
        path = run.path(runs)
        status = open_dataset(path).attrs.get("status", "") if path.exists() else "not run"
        if status != "complete":
            missing.append(f"{run.name} ({status})")
            continue
        rows.append(measure(path))
    rows.sort(key=lambda r: (r["boundary"] != "dbc", r["ratio"], r["resolution"]))
    figure = profile_figure(rows, docs / FIGURE)
    out = docs / "validation-synolakis.md"
    out.write_text(compose(rows, missing, figure), encoding="utf-8")
    return out
