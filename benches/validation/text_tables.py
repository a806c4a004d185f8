"""The report's tables of measurements: the runs, the H/d study, the paddle laws in the short
tank, convergence and the paper's Table 1."""

from __future__ import annotations

import math
from typing import Any

from _sphwave import PAPER_RATIOS, crest, solitary, table1
from measurements import PAPER_GAUGES, Row, convergence_rows, pick
from prop_rows import PropRow


def fmt(v: float, spec: str = ".3f") -> str:
    """A number for a table, "n/a" for NaN."""
    return "n/a" if v is None or not math.isfinite(v) else format(v, spec)


def run_table(dss: dict[str, Any]) -> list[str]:
    """The runs: resolution, particles, steps, wall time, commit."""
    lines = [
        "| run | d/dp | dp (m) | fluid | all particles | steps | simulated (s) | wall (s) | "
        "lost | commit |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, ds in dss.items():
        a = ds.attrs
        lines.append(
            f"| {name} | {a['depth'] / a['dp']:.0f} | {a['dp']:g} | {a['n_fluid']} | "
            f"{a['n_particles']} | {a['steps']} | {a['simulated_time']:.2f} | "
            f"{a['wall_time']:.0f} | {a['n_lost']} | {a.get('sphwave_commit', 'unknown')} |"
        )
    return lines


def hd_table(rows: list[Row]) -> list[str]:
    """The H/d study of one law and resolution."""
    lines = [
        "| H/d | H(2)/H | H(4)/H | H(6)/H | H(8)/H | max eta(4)/H | decay 2-8 m | "
        "c/sqrt(g(d+H)) | c/sqrt(g(d+H_m)) | c 2-4, 4-6, 6-8 m (m/s) | k_fit/k1 | "
        "k_fit/k_Grimshaw | rms fit | rms vs target | R/d | R/d Synolakis | H_toe/H | "
        "R/d Synolakis at H_toe | R/d linear at H_toe | mass | max volume drift | lost | break |",
        "|" + "---|" * 23,
    ]
    for r in rows:
        h = r.attrs["wave_height"]
        hs = [r.heights.get(x, math.nan) / h for x in PAPER_GAUGES]
        d = r.attrs["depth"]
        lines.append(
            f"| {r.ratio:.1f} | "
            + " | ".join(fmt(v) for v in hs)
            + f" | {fmt(r.maxima.get(4.0, math.nan) / h)}"
            + f" | {fmt(100 * r.decay, '.1f')} % | {fmt(r.c_ratio)} | {fmt(r.c_local_ratio)} | "
            + ", ".join(fmt(c, ".3f") for c in r.celerity_pairs)
            + f" | {fmt(r.shape.k / r.k1)} | {fmt(r.shape.k / r.kg)} | "
            f"{fmt(r.shape.fit_rms)} | {fmt(r.shape.target_rms)} | {fmt(r.runup / d)} | "
            f"{fmt(r.runup_theory / d)} | {fmt(r.toe_height / h)} | "
            f"{fmt(r.runup_theory_toe / d)} | {fmt(r.runup_linear_toe / d)} | "
            f"{fmt(r.cons['mass'], '.4f')} | "
            f"{fmt(r.cons['volume_drift'], '.2e')} | {r.cons['lost']:.0f} | "
            f"{'t = ' + fmt(r.break_t, '.2f') + ' s' if r.broke else 'none'} |"
        )
    return lines


def speed_table(rows: list[Row]) -> list[str]:
    """Celerity against the exact (third-order) speed at the measured amplitude, the weakly
    compressible fluid's own long-wave speed, and the gauges' datum and shelf."""
    lines = [
        "| H/d | A_m/H | c/sqrt(g(d+H)) | c/c3(A_m) | c/c3(A) 2-4, 4-6, 6-8 m | "
        "c_wc/sqrt(gd) | c/(c3(A_m) c_wc/sqrt(gd)) | datum(2)/H | shelf(4)/H | "
        "shelf 2-8 m/H |",
        "|" + "---|" * 10,
    ]
    for r in rows:
        h = r.attrs["wave_height"]
        wc = r.c_compressible_ratio
        lines.append(
            f"| {r.ratio:.1f} | {fmt(r.h_mean / h)} | {fmt(r.c_ratio)} | "
            f"{fmt(r.c_grimshaw_ratio)} | "
            + ", ".join(fmt(v) for v in r.c_segment_ratios)
            + f" | {fmt(wc, '.4f')} | {fmt(r.c_grimshaw_ratio / wc)} | "
            f"{fmt(r.datums.get(2.0, math.nan) / h, '.4f')} | "
            f"{fmt(r.shelves.get(4.0, math.nan) / h, '.4f')} | {fmt(r.shelf_mean() / h, '.4f')} |"
        )
    return lines


def laws_lines(dss: dict[str, Any]) -> list[str]:
    """The short-tank comparison of the paddle laws: crest heights and celerity."""
    runs = {n: ds for n, ds in dss.items() if n.startswith("laws_")}
    if not runs:
        return ["Not measured (no short-tank runs finished)."]
    lines = [
        "| law | H/d | d/dp | H(1)/H | H(1.5)/H | H(2)/H | H(2.5)/H | c 1-2.5 m / sqrt(g(d+H)) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, ds in sorted(runs.items(), key=lambda kv: (kv[1].attrs["H_over_d"], kv[0])):
        a = ds.attrs
        xs, hs, ts, _ = crest.crests(ds)
        c = crest.celerity_fit(xs, ts) / solitary.celerity(a["wave_height"], a["depth"])
        lines.append(
            f"| {a['paddle']} | {a['H_over_d']:.1f} | {a['depth'] / a['dp']:.0f} | "
            + " | ".join(fmt(h / a["wave_height"]) for h in hs)
            + f" | {fmt(c)} |"
        )
    return lines


def convergence_lines(rows: dict[str, Row]) -> list[str]:
    """The convergence study at H/d = 0.3 and whether the crest error falls with dp."""
    conv = convergence_rows(rows)
    lines = [
        "| d/dp | dp (m) | fluid particles | H(4)/H | H(8)/H | decay 2-8 m | c/sqrt(g(d+H)) | "
        "R/d | wall (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in conv:
        a = r.attrs
        lines.append(
            f"| {r.resolution:.0f} | {a['dp']:g} | {a['n_fluid']} | {fmt(r.h4)} | "
            f"{fmt(r.heights.get(8.0, math.nan) / a['wave_height'])} | "
            f"{fmt(100 * r.decay, '.1f')} % | {fmt(r.c_ratio)} | "
            f"{fmt(r.runup / a['depth'])} | {a['wall_time']:.0f} |"
        )
    errs = [abs(r.h4 - 1) for r in conv]
    if len(conv) >= 2:
        falls = all(b < a for a, b in zip(errs, errs[1:], strict=False))
        verdict = "falls" if falls else "does **not** fall monotonically"
        lines += [
            "",
            f"Crest error at x = 4 m against d/dp = "
            f"{', '.join(f'{r.resolution:.0f}' for r in conv)}: "
            f"{', '.join(f'{100 * e:.1f} %' for e in errs)}: it {verdict} as dp falls.",
        ]
    else:
        lines += ["", "Fewer than two resolutions finished: convergence not measured."]
    return lines


def table1_lines(rows: dict[str, Row], res: float) -> list[str]:
    """The paper's Table 1 with the measured columns of both laws at d/dp = ``res``."""
    t1 = table1()
    by = {
        law: {round(r.ratio, 3): r for r in pick(rows, law, res)} for law in ("goring", "rayleigh")
    }
    lines = [
        "| H/d | H (m) | d (m) | 2 pi/k (m) | 2 pi/k_fit at 4 m, Goring | H(4)/H Goring | "
        "c/c_th Goring | H(4)/H Rayleigh | c/c_th Rayleigh |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for i, ratio in enumerate(PAPER_RATIOS):
        g = by["goring"].get(round(ratio, 3))
        r = by["rayleigh"].get(round(ratio, 3))
        lines.append(
            f"| {ratio:.1f} | {t1['H'].values[i]:.3f} | {t1['d'].values[i]:.3f} | "
            f"{t1['two_pi_over_k'].values[i]:.3f} | "
            f"{fmt(2 * math.pi / g.shape.k) if g else 'not run'} | "
            f"{fmt(g.h4) if g else 'not run'} | {fmt(g.c_ratio) if g else 'not run'} | "
            f"{fmt(r.h4) if r else 'not run'} | {fmt(r.c_ratio) if r else 'not run'} |"
        )
    return lines


def propagation_table(rows: list[PropRow]) -> list[str]:
    """The propagation-only runs: crest kept, lost over 20 d, celerity, energy, cost."""
    lines = [
        "| run | scheme | theory | H/d | d/dp | H(x1)/H | H lost over 20 d | H lost, end gauges | "
        "c_wc/sqrt(g d) | "
        "fit's A/H on the theory's wave | c/(c(A_fit) c_wc/sqrt(g d)) | "
        "c/(c(A) c_wc/sqrt(g d)) | E(end)/E(0) | largest E/E(0) (at t, s) | particles | "
        "wall (s) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        a = r.attrs
        lines.append(
            f"| {r.name} | {r.scheme} | {r.theory} | {r.ratio:.1f} | {r.resolution:.0f} | "
            f"{fmt(r.h_first, '.4f')} | {fmt(100 * r.h_lost, '.2f')} % | "
            f"{fmt(100 * r.h_lost_ends, '.2f')} % | "
            f"{fmt(r.c_compressible, '.4f')} | {fmt(r.fit_bias, '.4f')} | "
            f"{fmt(r.c_ratio_fit, '.4f')} | {fmt(r.c_ratio, '.4f')} | "
            f"{fmt(r.energy_kept, '.4f')} | {fmt(r.energy_peak, '.4f')} "
            f"({fmt(r.energy_peak_t, '.2f')}) | {a.get('n_particles', '?')} | "
            f"{float(a.get('wall_time', math.nan)):.0f} |"
        )
    return lines


def settling_table(rows: list[PropRow]) -> list[str]:
    """Whether each propagation run's wave has settled into a solitary wave: the celerity over
    the first and the second half of the path, the fitted width at the first and the last
    gauge against the theory's wave of the same amplitude."""
    lines = [
        "| run | c/c(A), first half | c/c(A), second half | c/c(A) by the records' lags | "
        "k/k(A) at x1 | k/k(A) at x_last |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        (c1, c2), (k1, k2) = r.c_ratio_halves, r.width_ends
        lines.append(
            f"| {r.name} | {fmt(c1, '.4f')} | {fmt(c2, '.4f')} | {fmt(r.c_ratio_lag, '.4f')} | "
            f"{fmt(k1, '.3f')} | {fmt(k2, '.3f')} |"
        )
    return lines
