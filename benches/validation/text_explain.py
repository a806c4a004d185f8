"""What the runs say about the missed targets: resolution, viscosity, sound speed, paddle law,
the wave's own height."""

from __future__ import annotations

import math

from _sphwave import GRAVITY, PAPER_RATIOS, solitary
from measurements import Row, convergence_rows, damping_rows, pick
from prop_rows import fit_bias


def _trend(values: list[float]) -> str:
    if len(values) < 2 or not all(math.isfinite(v) for v in values):
        return "not measured"
    if all(b > a for a, b in zip(values, values[1:], strict=False)):
        return "grows"
    if all(b < a for a, b in zip(values, values[1:], strict=False)):
        return "falls"
    return "is not monotonic"


def nu_art(r: Row) -> float:
    """Kinematic viscosity of Monaghan's artificial viscosity in 2D, nu = alpha h c0 / 8 (m^2/s;
    Monaghan 2005, Rep. Prog. Phys. 68, 1703-1759)."""
    a = r.attrs
    return float(a["alpha"]) * float(a["h"]) * float(a["c0"]) / 8.0


def _max4(r: Row) -> float:
    return r.maxima.get(4.0, math.nan) / r.attrs["wave_height"]


def _increment(r: Row) -> float:
    d, h = r.attrs["depth"], r.attrs["wave_height"]
    lin = math.sqrt(GRAVITY * d)
    return (r.celerity - lin) / (solitary.celerity(h, d) - lin)


def explanation_lines(rows: dict[str, Row], res: float) -> list[str]:
    """What the runs say about the missed targets: resolution, viscosity, paddle law."""
    conv = convergence_rows(rows)
    probe = damping_rows(rows)
    base = rows.get("hd_goring_Hd0.300_dpd10")
    out = []
    if len(conv) >= 2:
        res_s = ", ".join(f"{r.resolution:.0f}" for r in conv)
        out.append(
            f"- Resolution (H/d = 0.3, Goring, d/dp = {res_s}): decay 2-8 m "
            + ", ".join(f"{100 * r.decay:.1f} %" for r in conv)
            + f" ({_trend([r.decay for r in conv])} as d/dp grows); c/sqrt(g(d+H)) "
            + ", ".join(f"{r.c_ratio:.3f}" for r in conv)
            + f" (its error {_trend([abs(r.c_ratio - 1) for r in conv])})."
        )
    if len(probe) >= 2:
        al = ", ".join(f"{r.attrs['alpha']:g}" for r in probe)
        decays = [r.decay for r in probe]
        out.append(
            f"- Artificial viscosity (H/d = 0.3, d/dp = 10, alpha = {al}): decay "
            + ", ".join(f"{100 * v:.1f} %" for v in decays)
            + f", so the decay {_trend(decays)} with alpha; c/sqrt(g(d+H)) "
            + ", ".join(f"{r.c_ratio:.3f}" for r in probe)
            + "."
        )
    for ratio in PAPER_RATIOS:
        g = next((r for r in pick(rows, "goring", res) if abs(r.ratio - ratio) < 1e-9), None)
        y = next((r for r in pick(rows, "rayleigh", res) if abs(r.ratio - ratio) < 1e-9), None)
        if g and y:
            out.append(
                f"- Paddle law at H/d = {ratio:.1f}, d/dp = {res:g}: H(4)/H Goring {g.h4:.3f}, "
                f"Rayleigh {y.h4:.3f}; c ratio {g.c_ratio:.3f} and {y.c_ratio:.3f}; decay "
                f"{100 * g.decay:.1f} % and {100 * y.decay:.1f} %."
            )
    sound = sorted(
        [r for r in rows.values() if r.name.startswith("sound_")] + ([base] if base else []),
        key=lambda r: r.attrs["coef_sound"],
    )
    if len(sound) >= 2:
        out.append(
            "- Sound speed (H/d = 0.3, d/dp = 10, coef_sound = "
            + ", ".join(f"{r.attrs['coef_sound']:g}" for r in sound)
            + "): c/sqrt(g(d+H)) "
            + ", ".join(f"{r.c_ratio:.3f}" for r in sound)
            + "; decay 2-8 m "
            + ", ".join(f"{100 * r.decay:.1f} %" for r in sound)
            + "; H(4)/H "
            + ", ".join(f"{r.h4:.3f}" for r in sound)
            + "."
        )
    every = sorted(  # the runs whose viscous term is Monaghan's (not the laminar one)
        (
            r
            for r in {id(r): r for r in [*conv, *probe, *sound]}.values()
            if r.attrs.get("viscosity", "artificial") == "artificial"
        ),
        key=lambda r: nu_art(r),
    )
    if len(every) >= 3:
        out.append(
            "- Against the artificial viscosity nu = alpha h c0 / 8 of each run above "
            "(Monaghan 2005), the decay 2-8 m: "
            + "; ".join(
                f"nu = {nu_art(r):.2e} m^2/s (d/dp {r.resolution:.0f}, alpha "
                f"{r.attrs['alpha']:g}, coef_sound {r.attrs['coef_sound']:g}): "
                f"{100 * r.decay:.1f} %"
                for r in every
            )
            + f". The decay {_trend([r.decay for r in every])} with nu."
        )
    rs = pick(rows, "goring", res) + pick(rows, "rayleigh", res)
    if rs:
        out.append(
            f"- Celerity against the wave's own height (d/dp = {res:g}): c/sqrt(g(d+H)) for "
            "the target H and c/sqrt(g(d+H_m)) for the mean fitted height H_m from 2 to 8 m: "
            + "; ".join(
                f"{r.law} {r.ratio:.1f}: {r.c_ratio:.3f} -> {r.c_local_ratio:.3f}" for r in rs
            )
            + ". The part of the celerity error that goes away is the crest decay's."
        )
        out.append(
            "- Celerity against the linear long-wave speed sqrt(g d) and the nonlinear "
            "increment achieved, (c - sqrt(g d)) / (sqrt(g (d + H)) - sqrt(g d)): "
            + "; ".join(
                f"{r.law} {r.ratio:.1f}: {r.celerity / math.sqrt(GRAVITY * r.attrs['depth']):.3f}"
                f", {_increment(r):.2f}"
                for r in rs
            )
            + " (an increment of 1 is the solitary wave's speed-up; 0 is a linear wave)."
        )
    if rs:
        out.append(
            "- Crest height by the two measures at x = 4 m (sech^2 fit amplitude / largest "
            "sample, both over H): "
            + "; ".join(f"{r.law} {r.ratio:.1f}: {r.h4:.3f} / {_max4(r):.3f}" for r in rs)
            + ". Where the largest sample is higher, either the surface's noise (small H/d: "
            "H is a few dp) or a crest sharper than sech^2 (large H/d) makes the difference; "
            "the targets above use the fit amplitude."
        )
    out += runup_lines(rows) + law_lines(rows)
    cs = [r.c_ratio for r in conv]
    if len(cs) >= 3 and max(cs) - min(cs) < 0.01:
        out.append(
            f"- The celerity ratio hardly moves with resolution (spread {max(cs) - min(cs):.3f} "
            "over d/dp = " + ", ".join(f"{r.resolution:.0f}" for r in conv) + "): the deficit "
            "is not a resolution effect, so a lost depth proportional to dp (for instance the "
            "boundary particles' stand-off from the bed) does not explain it; the deficit "
            f"against alpha: {_trend([1 - r.c_ratio for r in probe])}, against c0: "
            f"{_trend([1 - r.c_ratio for r in sound])}. Not tested: the CFL number "
            "(the kernel, the Shepard filter and the walls' viscosity: see the scheme probes)."
        )
    else:
        out.append(
            "- Not tested: the kernel, the CFL number, and a lost depth from the boundary "
            "particles' stand-off from the bed."
        )
    return out


def _tank_runs(rows: dict[str, Row]) -> list[Row]:
    runs = [r for n, r in rows.items() if n.startswith("hd_")]
    return sorted(runs, key=lambda r: (r.resolution, r.law, r.ratio))


def runup_lines(rows: dict[str, Row]) -> list[str]:
    """Run-up against Synolakis' law and against the linear solution it approximates."""
    rs = [r for r in _tank_runs(rows) if r.runup_linear_toe > 0 and r.runup_theory_toe > 0]
    if not rs:
        return []
    off = [abs(r.runup / r.runup_linear_toe - 1.0) for r in rs if r.ratio <= 0.4 + 1e-9]
    return [
        "- Run-up on the 45 degree beach, R over Synolakis' law and over his linear solution "
        "(`synolakis_runup_linear`), both at the toe's measured height, and the solution over "
        "the law (law, d/dp, H/d: R/law, R/solution, solution/law): "
        + "; ".join(
            f"{r.law} {r.resolution:.0f} {r.ratio:.1f}: {r.runup / r.runup_theory_toe:.3f}, "
            f"{r.runup / r.runup_linear_toe:.3f}, {r.runup_linear_toe / r.runup_theory_toe:.3f}"
            for r in rs
        )
        + ". The law is the solution's asymptotic form for a wave short against the beach; "
        "here the toe is one depth from the shoreline and the wave several depths long, so "
        "the solution lies above the law"
        + (
            f", and the runs at H/d <= 0.4 are within {100 * max(off):.1f} % of the solution "
            "(worst)."
            if off
            else "."
        )
    ]


def _interval(laws: dict[str, Row]) -> float:
    return float(laws["exact"].attrs["output_interval"])


def law_lines(rows: dict[str, Row]) -> list[str]:
    """The three paddle laws at the same H/d and resolution: decay and crest at 4 m."""
    out = []
    by: dict[tuple[float, float], dict[str, Row]] = {}
    for r in _tank_runs(rows):
        by.setdefault((r.resolution, round(r.ratio, 3)), {})[r.law] = r
    for (res, ratio), laws in sorted(by.items()):
        if "exact" not in laws or len(laws) < 2:
            continue
        out.append(
            f"- Paddle laws at H/d = {ratio:.1f}, d/dp = {res:.0f} (H(4)/H, decay 2-8 m): "
            + "; ".join(
                f"{law} {r.h4:.3f}, {100 * r.decay:.1f} %" for law, r in sorted(laws.items())
            )
            + ". The exact law makes the steady wave, so its decay is the scheme's own; the "
            "first-order laws' waves change shape as they run. The crest fit reads the exact "
            "wave of this H/d at "
            + f"{fit_bias('exact', ratio, laws['exact'].attrs['depth'], _interval(laws)):.3f}"
            + " of its height (`fit_bias`)."
        )
    return out
