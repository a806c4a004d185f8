"""Figures of the validation report (PNG): gauges with theory, run-up, decay, convergence,
breaking snapshots. Each function returns the file it wrote, or None without the data."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from _sphwave import beach, crest, read_snapshots, solitary, tan_deg
from measurements import Row, convergence_rows, pick

GAUGES = (2.0, 4.0, 6.0, 8.0)


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(plt: Any, fig: Any, path: Path) -> Path:
    """Write ``fig`` to ``path`` (PNG, 90 dpi), close it, return the path."""
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def gauges_figure(rows: list[Row], path: Path) -> Path | None:
    """eta/H against t at x = 2, 4, 6, 8 m for each H/d, with H sech^2(k1 c (t - t_crest))
    (target H, Boussinesq k1, c = sqrt(g (d + H))) centred on each measured crest."""
    if not rows:
        return None
    plt = _plt()
    fig, axes = plt.subplots(len(rows), 1, figsize=(9, 1.9 * len(rows)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, r in zip(axes, rows, strict=True):
        ds, h, d = r.ds, r.attrs["wave_height"], r.attrs["depth"]
        t = ds["time"].values
        xs, _, times, _ = crest.crests(ds)
        k1, c = solitary.k_boussinesq(h, d), solitary.celerity(h, d)
        for n, x in enumerate(GAUGES):
            j = int(np.argmin(abs(xs - x)))
            color = f"C{n}"
            ax.plot(t, ds["eta"].values[:, j] / h, color=color, lw=1.0, label=f"x = {x:g} m")
            if math.isfinite(times[j]):
                ax.plot(
                    t, solitary.profile(c * t, h, k1, c * times[j]) / h, color=color, ls=":", lw=1
                )
        ax.set_ylabel("eta/H")
        ax.set_ylim(-0.3, 1.3)
        ax.text(0.01, 0.8, f"H/d = {r.ratio:.1f}", transform=ax.transAxes)
    axes[0].legend(ncol=4, fontsize=7, loc="upper right")
    axes[-1].set_xlabel("t (s)   (dotted: H sech^2(k1 (x - c t)) on the measured crest)")
    return _save(plt, fig, path)


def runup_figure(by_law: dict[str, list[Row]], path: Path) -> Path | None:
    """Maximum run-up R/d against H/d for each law, with Synolakis' law."""
    if not any(by_law.values()):
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4))
    hd = np.linspace(0.05, 0.75, 50)
    synolakis = [beach.synolakis_runup(v, tan_deg(45.0)) for v in hd]
    ax.plot(hd, synolakis, "k-", label="Synolakis (1987)")
    for n, (law, rows) in enumerate(by_law.items()):
        if rows:
            ax.plot(
                [r.ratio for r in rows],
                [r.runup / r.attrs["depth"] for r in rows],
                "o--",
                color=f"C{n}",
                label=f"sphwave, {law}",
            )
    ax.set_xlabel("H/d")
    ax.set_ylabel("R/d")
    ax.set_title("maximum run-up on the 45 degree beach")
    ax.legend()
    return _save(plt, fig, path)


def decay_figure(by_law: dict[str, list[Row]], path: Path) -> Path | None:
    """Crest height over target H against gauge x for each H/d (solid Goring, dashed Rayleigh)."""
    if not any(by_law.values()):
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = {"goring": "-", "rayleigh": "--"}
    for law, rows in by_law.items():
        for r in rows:
            xs = np.array(sorted(x for x in r.heights if x <= 8.5))
            hs = np.array([r.heights[x] for x in xs]) / r.attrs["wave_height"]
            n = int(round(10 * r.ratio)) - 1
            lab = f"H/d = {r.ratio:.1f}" if law == "goring" else None
            ax.plot(xs, hs, styles.get(law, ":"), color=f"C{n}", label=lab)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("gauge x (m)")
    ax.set_ylabel("crest height / target H")
    ax.set_title("crest height along the flat (solid: Goring, dashed: Rayleigh)")
    ax.legend(fontsize=7, ncol=2)
    return _save(plt, fig, path)


def convergence_figure(rows: list[Row], path: Path) -> Path | None:
    """|H(4 m)/H - 1| and |c / sqrt(g (d + H)) - 1| against d/dp (H/d = 0.3, Goring)."""
    if len(rows) < 2:
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.5, 4))
    res = [r.resolution for r in rows]
    ax.loglog(res, [abs(r.h4 - 1) for r in rows], "o-", label="|H(4 m)/H - 1|")
    ax.loglog(res, [abs(r.c_ratio - 1) for r in rows], "s-", label="|c/sqrt(g(d+H)) - 1|")
    ax.loglog(res, [abs(r.decay) for r in rows], "^-", label="|decay 2-8 m|")
    ax.set_xlabel("d/dp")
    ax.set_ylabel("relative error")
    ax.set_title("H/d = 0.3, Goring paddle")
    ax.legend(fontsize=8)
    return _save(plt, fig, path)


def breaking_figure(ds: Any, path: Path, n: int = 6) -> Path | None:
    """Fluid particles at ``n`` snapshots around the detected break (or spread over the run),
    coloured by speed, with the beach; the paper's Figs 11-14."""
    index = ds.attrs.get("snapshot_index")
    if not index:
        return None
    try:
        snaps = read_snapshots(Path(ds.attrs["file"]).parent / index)
    except (OSError, ValueError):
        return None
    t = snaps["time"].values
    tb = float(ds.attrs.get("break_t", math.nan))
    if math.isfinite(tb):
        want = tb + 0.1 * np.arange(-2, n - 2)
    else:
        want = np.linspace(t[0], t[-1], n)
    picks = sorted({int(np.argmin(abs(t - w))) for w in want})
    plt = _plt()
    fig, axes = plt.subplots(len(picks), 1, figsize=(9, 1.5 * len(picks)), sharex=True)
    axes = np.atleast_1d(axes)
    fluid = snaps["kind"].values == 0
    a = ds.attrs
    toe, tanb = float(a["flat_length"]), math.tan(math.radians(float(a["slope"])))
    bx = np.linspace(0, float(a["shoreline_x"]) + 3, 200)
    for ax, i in zip(axes, picks, strict=True):
        ok = fluid & ~snaps["lost"].values[i]
        x, z = snaps["x"].values[i][ok], snaps["z"].values[i][ok]
        speed = np.hypot(snaps["u"].values[i][ok], snaps["w"].values[i][ok])
        ax.scatter(x, z, c=speed, s=1.5, cmap="viridis", vmin=0, vmax=3)
        ax.plot(bx, np.where(bx > toe, (bx - toe) * tanb, 0.0), "k-", lw=0.8)
        if math.isfinite(float(a.get("break_x", math.nan))):
            ax.axvline(float(a["break_x"]), color="r", lw=0.6, ls=":")
        ax.set_ylim(0, float(a["depth"]) + 1.6 * float(a["wave_height"]) + 0.05)
        bxd = float(a.get("break_x", math.nan))
        if math.isfinite(bxd):
            ax.set_xlim(bxd - 1.2, bxd + 1.8)
        ax.set_aspect("equal")
        ax.text(0.01, 0.85, f"t = {t[i]:.2f} s", transform=ax.transAxes)
    axes[-1].set_xlabel("x (m)  (colour: speed 0-3 m/s; dotted red: detected break_x)")
    return _save(plt, fig, path)


def make_all(
    rows: dict[str, Row], dss: dict[str, Any], fig_dir: Path, resolution: float
) -> dict[str, Path]:
    """Every figure the data allow; name -> file."""
    out: dict[str, Path | None] = {}
    res = f"dpd{resolution:g}"
    by_law = {law: pick(rows, law, resolution) for law in ("goring", "rayleigh")}
    for law, lrows in by_law.items():
        out[f"gauges_{law}"] = gauges_figure(lrows, fig_dir / f"gauges_{law}_{res}.png")
    out["runup"] = runup_figure(by_law, fig_dir / f"runup_{res}.png")
    out["decay"] = decay_figure(by_law, fig_dir / f"decay_{res}.png")
    conv = convergence_rows(rows)
    out["convergence"] = convergence_figure(conv, fig_dir / "convergence_Hd0.3.png")
    for name, ds in dss.items():
        if name.startswith("breaking_"):
            out[name] = breaking_figure(ds, fig_dir / f"{name}.png")
    return {k: v for k, v in out.items() if v is not None}
