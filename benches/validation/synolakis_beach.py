"""Run-up on Synolakis' (1987) laboratory beach: a solitary wave on a 1:19.85 plane beach.

Synolakis, C. E. (1987), "The runup of solitary waves", J. Fluid Mech. 185, 523-545: 77
laboratory run-ups R/d against H/d and the measured free surface of an H/d = 0.30 (breaking)
wave at t sqrt(g/d) = 15, 20, 25, 30 (``validation-data/synolakis1987``; the repository's copy
is ``examples/data/synolakis1987``). The runs (:func:`plan`): d = 0.3 m, the exact paddle law,
the default scheme, H/d = 0.1, 0.2, 0.3, 0.4 at d/dp = 20, H/d = 0.3 at d/dp = 10 and 30, H/d = 0.1
with modified dynamic boundaries (:data:`BOUNDARY_PROBES`); the paddle
stands 8 d offshore of X1, where Synolakis' time origin puts the crest (t = 0 when the crest
is X1 = d [cot(beta) + arccosh(sqrt(20)) / sqrt(3H/(4d))] offshore of the shoreline). Usage::

    nice -n 10 python benches/validation/synolakis_beach.py --runs /work/runs/synolakis26
    python benches/validation/synolakis_beach.py --runs DIR --report-only

runs what is missing, one at a time (one thread each), then writes docs/validation-synolakis.md
and docs/validation/synolakis_profiles_Hd0.30.png from the run files (``synolakis_report.py``).

The report in docs is of the runs before 18 Dec 2026, whose no-slip probe
(``syn_Hd0.100_dpd20_mdbc``) blew up at 0.7 s. Since the no-slip variant's mirrored velocity
enters the viscous terms only (ec6959a) it runs (rerun alone on 18 Dec, 8052713's core, 315 s
wall, one thread; its report by ``write_report`` on that run only): H/d 0.091 at X1, R/d >=
0.350 on the wet line (the beach's crest: a lower bound, as mdbc_slip's), 0.227 on the bulk
(10th particle; mdbc_slip 0.326, DBC 0.038), 0.209 linked (0.124, 0.050), the detector's
0.243 (0.207, 0.177), the lab's 0.274; sheet 177 particles 1.8 dp off the bed (mdbc_slip 2.0,
DBC 2.8), bore 4.3 dp (1.9, 4.1); one particle removed for its density at 13.2 s (mdbc_slip lost
9 over the crest). The whole report was not regenerated (the other runs are hours).

With mDBC's Shepard fallback extrapolated hydrostatically (7569068; both probes rerun on 18 Dec,
one thread each beside a long run, 509 and 421 s wall; ``write_report`` on them only): H/d 0.091
at X1; no-slip ``mdbc`` R/d 0.301 on the wet line, now below the beach's crest (a maximum, not a
bound: 1.10 of the lab's 0.274), bulk 0.162, linked 0.159, the detector's 0.242 (0.88 of the
lab's; DBC 0.177); ``mdbc_slip`` >= 0.353 (the crest), bulk 0.259, linked 0.142, detector 0.237;
none lost under either (the no-slip run lost one, mdbc_slip nine, before). The sheet at the
maximum: 116 and 103 particles, 2.0 and 1.1 dp off the bed; the bore 1.2 and 4.1 dp.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.sparse import coo_matrix  # type: ignore[import-untyped]
from scipy.sparse.csgraph import connected_components  # type: ignore[import-untyped]
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

from _sphwave import (
    GRAVITY,
    Case,
    exact_paddle,
    main_body,
    open_dataset,
    read_index,
    read_snapshots,
    simulate,
    tongue_band,
)

CHECKOUT = Path(__file__).resolve().parents[2]
DATA = Path(os.environ.get("SYNOLAKIS_DATA", CHECKOUT / "examples" / "data" / "synolakis1987"))
"""The laboratory data (Synolakis 1987): the repository's copy of validation-data/synolakis1987."""

COT_BETA = 19.85
SLOPE = "1:19.85"
DEPTH = 0.3
"""Still-water depth d (m); the lab's were 6-38 cm (the H/d = 0.3 runs near 15-20 cm)."""

RATIOS = (0.1, 0.2, 0.3, 0.4)
"""H/d of the runs: the lab's breaking range (waves break above H/d ~ 0.045 on this beach)."""

RESOLUTION = 20.0
"""d/dp of every H/d; H/d = 0.3 also at :data:`COARSE` and :data:`FINE`."""

FINE = 30.0
COARSE = 10.0
"""H/d = 0.3 also at d/dp = FINE and COARSE (the resolution of the fast test)."""

LEAD = 8.0
"""Depths of flat between the paddle and X1 (where Synolakis' t = 0 puts the crest)."""

T_END = 55.0
"""The runs end at t sqrt(g/d) = T_END in Synolakis' time (theory's origin, :func:`t_origin`)."""

PROFILE_TIMES = (15.0, 20.0, 25.0, 30.0)
OUTPUT_INTERVAL = 0.02
SNAPSHOT_INTERVAL = 0.04
"""Particle snapshots every 0.04 s (0.23 sqrt(d/g)): the profiles and the tongue's tip."""

GAUGE_SPACING = 0.5
"""Gauges every 0.5 d from 1 d to the shoreline (the crest track and the measured height)."""


def x1(ratio: float) -> float:
    """Synolakis' X1 / d: the crest's distance offshore of the shoreline at t = 0."""
    return COT_BETA + math.acosh(math.sqrt(20.0)) / math.sqrt(0.75 * ratio)


def case(
    ratio: float,
    resolution: float,
    depth: float = DEPTH,
    lead: float = LEAD,
    t_end: float = T_END,
    **options: object,
) -> Case:
    """The tank: ``lead`` d of flat before X1, then the 1:19.85 beach; the exact paddle law;
    to t sqrt(g/d) = ``t_end`` in Synolakis' time (theory's origin)."""
    flat = (x1(ratio) - COT_BETA + lead) * depth
    shore = flat + COT_BETA * depth
    n = int(math.floor((shore / depth - 1.0) / GAUGE_SPACING - 1e-9))
    gauges = [depth * (1.0 + GAUGE_SPACING * i) for i in range(n + 1)]
    duration = t_origin(ratio, depth, lead) + t_end * math.sqrt(depth / GRAVITY)
    kw: dict[str, object] = dict(
        slope=SLOPE,
        H_over_d=ratio,
        depth=depth,
        flat_length=flat,
        paddle="exact",
        dp=depth / resolution,
        duration=round(duration, 2),
        gauges=gauges,
        output_interval=OUTPUT_INTERVAL,
        snapshot_interval=SNAPSHOT_INTERVAL,
        threads=1,
    )
    kw.update(options)
    return Case(**kw)  # type: ignore[arg-type]


def t_origin(ratio: float, depth: float = DEPTH, lead: float = LEAD) -> float:
    """Theory's time (s) when the crest is at X1: the exact law's paddle starts with its wave
    offset lambda behind the paddle (crest at x = -lambda), which then travels at the exact
    celerity c: t = (LEAD d + lambda) / c."""
    law = exact_paddle(ratio * depth, depth)
    return (lead * depth + law.offset) / law.celerity


@dataclass(frozen=True)
class Run:
    """One run: its file's name, H/d, d/dp and the boundary (:data:`BOUNDARY_PROBES`)."""

    name: str
    ratio: float
    resolution: float
    boundary: str | None = None

    def case(self) -> Case:
        extra = {} if self.boundary is None else {"boundary": self.boundary}
        return case(self.ratio, self.resolution, **extra)

    def path(self, runs: Path) -> Path:
        return runs / f"{self.name}.nc"


BOUNDARY_PROBES = ("mdbc", "mdbc_slip")
"""Boundaries tried at H/d = 0.1, d/dp = 20 beside the default's DBC (``_<boundary>`` runs):
modified dynamic boundaries (English et al. 2022), no-slip and free-slip, which keep no gap of
h between the water and the bed."""


def plan() -> list[Run]:
    """The runs, in the order they are made."""
    out = [Run(f"syn_Hd{r:.3f}_dpd{RESOLUTION:g}", r, RESOLUTION) for r in (0.3, 0.1, 0.2, 0.4)]
    out.append(Run(f"syn_Hd0.300_dpd{COARSE:g}", 0.3, COARSE))
    for b in BOUNDARY_PROBES:
        out.append(Run(f"syn_Hd0.100_dpd{RESOLUTION:g}_{b}", 0.1, RESOLUTION, b))
    return out + [Run(f"syn_Hd0.300_dpd{FINE:g}", 0.3, FINE)]


# -- measurement ----------------------------------------------------------------------------


def crest_track(ds) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(x, t, H) of the crest at each gauge (m, s, m): the time and height of the largest eta
    (parabola through the three samples about it) on the gauges up to the toe."""
    eta = ds["eta"].values  # (time, gauge)
    t = ds["time"].values
    xs = ds["gauge_x"].values
    flat = float(ds.attrs["flat_length"])
    out = []
    for j, x in enumerate(xs):
        if x > flat:
            break
        e = np.nan_to_num(eta[:, j], nan=-np.inf)
        i = int(np.argmax(e))
        if 0 < i < len(t) - 1 and np.all(np.isfinite(e[i - 1 : i + 2])):
            a, b, c = e[i - 1], e[i], e[i + 1]
            den = a - 2 * b + c
            s = 0.5 * (a - c) / den if den < 0 else 0.0
            out.append((x, t[i] + s * (t[1] - t[0]), b - 0.25 * (a - c) * s))
    return tuple(np.array(v) for v in zip(*out, strict=True))  # type: ignore[return-value]


def measured_origin(ds) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """(t0, H) : the time (s) the crest passes X1, by a straight line through the crest times
    at the gauges within 3 d of X1 and at least the paddle's stroke + d from its rest position
    (the paddle passes over the first ones), and the crest's height there (m, their mean)."""
    d = float(ds.attrs["depth"])
    ratio = float(ds.attrs["H_over_d"])
    shore = float(ds.attrs["flat_length"]) + COT_BETA * d
    xs, ts, hs = crest_track(ds)
    at = shore - x1(ratio) * d
    clear = xs >= float(ds.attrs["stroke"]) + d
    near = clear & (np.abs(xs - at) <= 3.0 * d + 1e-9)
    slope, icpt = np.polyfit(xs[near], ts[near], 1)
    return float(slope * at + icpt), float(hs[near].mean())


def on_bed(x: np.ndarray, z: np.ndarray, flat: float, tan_b: float, dp: float, coef_h: float):  # type: ignore[no-untyped-def]
    """Mask of the particles lying on the beach: x past the toe, within the run-up detector's
    tongue band ((2/1.3) h) of the beach surface, normal to it."""
    beta = math.atan(tan_b)
    height = (z - (x - flat) * tan_b) * math.cos(beta)
    return (x > flat) & (height <= tongue_band(dp, coef_h)) & (height >= -dp)


def water(x: np.ndarray, z: np.ndarray, flat: float, tan_b: float, dp: float, coef_h: float):  # type: ignore[no-untyped-def]
    """Mask of the water: the main body (particles linked within 1.5 dp) and every particle
    lying on the beach (:func:`on_bed`): on a mild slope the up-rush is a sheet one particle
    thick whose particles are further apart than the main body's link, spray is not on the
    bed."""
    return main_body(np.column_stack([x, z]), dp) | on_bed(x, z, flat, tan_b, dp, coef_h)


def wet_line(x: np.ndarray, z: np.ndarray, flat: float, tan_b: float, dp: float, coef_h: float):  # type: ignore[no-untyped-def]
    """(elevation of the wet line, top of the highest particle on the bed) (m, from the bed
    of the flat): the wet line is the beach's elevation at the up-slope end of the sheet, the
    furthest particle on the bed (:func:`on_bed`) with another one within 2 h (a lone drop
    does not count), plus dp/2 along the slope."""
    bed = on_bed(x, z, flat, tan_b, dp, coef_h)
    if bed.sum() < 2:
        return math.nan, math.nan
    pts = np.column_stack([x[bed], z[bed]])
    dist, _ = cKDTree(pts).query(pts, k=2)
    paired = dist[:, 1] <= 2.0 * coef_h * dp
    if not paired.any():
        return math.nan, math.nan
    beta = math.atan(tan_b)
    xt = pts[paired, 0].max() + 0.5 * dp * math.cos(beta)
    return float((xt - flat) * tan_b), float(pts[paired, 1].max() + 0.5 * dp)


BULK = 10
"""The sheet's bulk tip: the BULK-th furthest particle on the bed (the water beyond it, fewer
than BULK particles, is a clump running ahead of the sheet)."""


def sheet_tips(x: np.ndarray, z: np.ndarray, flat: float, tan_b: float, dp: float, coef_h: float):  # type: ignore[no-untyped-def]
    """(bulk, connected) elevations (m, from the bed of the flat) of two stricter tips of the
    water on the beach: the :data:`BULK`-th furthest particle on the bed, and the furthest
    particle of the water (main body and particles on the bed) linked to the main body by
    steps of at most 2 h, the kernel's support."""
    bed = on_bed(x, z, flat, tan_b, dp, coef_h)
    if bed.sum() < BULK:
        return math.nan, math.nan
    bulk = (np.sort(x[bed])[-BULK] - flat) * tan_b
    body = main_body(np.column_stack([x, z]), dp)
    wet = body | bed
    pts = np.column_stack([x[wet], z[wet]])
    pairs = cKDTree(pts).query_pairs(2.0 * coef_h * dp, output_type="ndarray")
    n = pts.shape[0]
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    main = np.bincount(labels[body[wet]]).argmax()
    return float(bulk), float((pts[labels == main, 0].max() - flat) * tan_b)


def surface(x: np.ndarray, z: np.ndarray, grid: np.ndarray, dp: float) -> np.ndarray:
    """Free surface (m) on ``grid`` (m) from the water's particles ``x``, ``z``: the top
    (centre + dp/2) of the highest one within dp of each grid x; NaN where there is none."""
    order = np.argsort(x)
    x, z = x[order], z[order]
    lo = np.searchsorted(x, grid - dp)
    hi = np.searchsorted(x, grid + dp)
    out = np.full(grid.size, np.nan)
    for k, (a, b) in enumerate(zip(lo, hi, strict=True)):
        if b > a:
            out[k] = z[a:b].max() + 0.5 * dp
    return out


def measure(path: Path) -> dict[str, object]:
    """The run's numbers (all lengths over d, times in sqrt(d/g)): target and measured H/d,
    the run-up detector's maximum R/d and its time, the wet line's maximum R/d from the
    snapshots (:func:`wet_line`; with the top of the highest particle on the bed then), the
    time origins, and the surface profiles at :data:`PROFILE_TIMES`."""
    ds = open_dataset(path)
    a = ds.attrs
    d, dp = float(a["depth"]), float(a["dp"])
    flat, tan_b = float(a["flat_length"]), math.tan(math.radians(float(a["slope"])))
    ratio = float(a["H_over_d"])
    tau = math.sqrt(d / GRAVITY)
    t0, h_meas = measured_origin(ds)
    shore = flat + COT_BETA * d
    t0_theory = t_origin(ratio, d, (shore - x1(ratio) * d) / d)
    r = ds["runup"].values
    i_max = int(np.nanargmax(r))
    t = ds["time"].values
    index = snapshot_times(path)
    coef_h = float(a["coef_h"])
    # the wet line from every snapshot after the crest passes X1 (the run-up's)
    sel = [k for k, ts in enumerate(index) if ts >= t0]
    feet, tops = np.full(len(sel), np.nan), np.full(len(sel), np.nan)
    bulk, linked = np.full(len(sel), np.nan), np.full(len(sel), np.nan)
    for lo in range(0, len(sel), 40):  # in blocks, to bound the memory
        snaps = read_snapshots(path, times=sel[lo : lo + 40])
        fluid = snaps["kind"].values == 0
        for k in range(snaps.sizes["time"]):
            keep = fluid & ~snaps["lost"].values[k]
            xk, zk = snaps["x"].values[k][keep], snaps["z"].values[k][keep]
            feet[lo + k], tops[lo + k] = wet_line(xk, zk, flat, tan_b, dp, coef_h)
            bulk[lo + k], linked[lo + k] = sheet_tips(xk, zk, flat, tan_b, dp, coef_h)
    k_max = int(np.nanargmax(feet))
    sheet = sheet_stats(read_snapshots(path, times=[sel[k_max]]), flat, tan_b, d, dp, coef_h)
    k_in = int(np.argmax(feet > d))  # the first snapshot with the wet line above still water
    first = read_snapshots(path, times=[sel[k_in]])
    sheet["bore_dp"] = bore_thickness(first, flat, tan_b, d, dp, coef_h) / dp
    profiles = {}
    if math.isclose(ratio, 0.3):
        grid = shore - np.arange(-12.0, 21.0, 0.05) * d
        for ts in PROFILE_TIMES:
            want = t0 + ts * tau
            k = int(np.argmin(np.abs(np.array(index) - want)))
            s = read_snapshots(path, times=[k])
            keep = (s["kind"].values == 0) & ~s["lost"].values[0]
            xk, zk = s["x"].values[0][keep], s["z"].values[0][keep]
            wet = water(xk, zk, flat, tan_b, dp, coef_h)
            eta = surface(xk[wet], zk[wet], grid, dp) - d
            profiles[ts] = {
                "x_over_d": (shore - grid) / d,
                "eta_over_d": eta / d,
                "dt": (index[k] - want) / tau,
            }
    return {
        "name": path.stem,
        "ratio": ratio,
        "resolution": d / dp,
        "boundary": str(a["boundary"]),
        "H_measured": h_meas / d,
        "R_detector": float(r[i_max]) / d,
        "t_R": (float(t[i_max]) - t0) / tau,
        "R_top": (float(tops[k_max]) - d) / d,
        "R_wetline": (float(feet[k_max]) - d) / d,
        "t_wet": (index[sel[k_max]] - t0) / tau,
        "wet_end": (float(feet[-1]) - d) / d,
        "R_bulk": (float(np.nanmax(bulk)) - d) / d,
        "R_linked": (float(np.nanmax(linked)) - d) / d,
        "crest": (float(a["crest_z"]) - d) / d,
        "n_lost": int(a["n_lost"]),
        "t0": t0,
        "t0_theory": t0_theory,
        "t0_shift": (t0 - t0_theory) / tau,
        "runup_end": float(r[-1]) / d,
        "end": (float(t[-1]) - t0) / tau,
        "wall_time": float(a["wall_time"]),
        "n_particles": int(a["n_particles"]),
        "steps": int(a["steps"]),
        "profiles": profiles,
        **sheet,
    }


def bore_thickness(snap, flat: float, tan_b: float, d: float, dp: float, coef_h: float) -> float:  # type: ignore[no-untyped-def]
    """Thickness (m) of the water 1 d offshore of the still-water shoreline (its surface,
    :func:`surface`, less the beach there), in one snapshot."""
    keep = (snap["kind"].values == 0) & ~snap["lost"].values[0]
    x, z = snap["x"].values[0][keep], snap["z"].values[0][keep]
    at = flat + (COT_BETA - 1.0) * d
    wet = water(x, z, flat, tan_b, dp, coef_h)
    top = surface(x[wet], z[wet], np.array([at]), dp)[0]
    return float(top - (at - flat) * tan_b)


def sheet_stats(snap, flat: float, tan_b: float, d: float, dp: float, coef_h: float):  # type: ignore[no-untyped-def]
    """The up-rush sheet at the run-up's maximum (one snapshot): its particles on the bed
    above the still-water shoreline, how far their centres stand off the bed (median, in dp)
    and the fraction of them in the main body (linked within 1.5 dp)."""
    keep = (snap["kind"].values == 0) & ~snap["lost"].values[0]
    x, z = snap["x"].values[0][keep], snap["z"].values[0][keep]
    onshore = on_bed(x, z, flat, tan_b, dp, coef_h) & (z > d)
    body = main_body(np.column_stack([x, z]), dp)
    off = (z - (x - flat) * tan_b) * math.cos(math.atan(tan_b))
    n = int(onshore.sum())
    return {
        "sheet_n": n,
        "sheet_offset": float(np.median(off[onshore]) / dp) if n else math.nan,
        "sheet_in_body": float(body[onshore].mean()) if n else math.nan,
    }


def snapshot_times(path: Path) -> list[float]:
    """Times (s) of the run's particle snapshots."""
    return [t for t, _ in read_index(path)]


DONE = ("complete", "failed")
"""A run's file whose status starts with one of these is not run again."""


def run_missing(runs: Path, todo: list[Run]) -> None:
    """Run every run of ``todo`` whose file is neither complete nor failed, one at a time (a
    run that fails keeps its file, whose status says why, and the others go on)."""
    runs.mkdir(parents=True, exist_ok=True)
    for run in todo:
        path = run.path(runs)
        if path.exists() and open_dataset(path).attrs.get("status", "").startswith(DONE):
            continue
        start = time.perf_counter()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                ds = simulate(run.case(), output=path, progress=False, overwrite=True)
        except Exception as err:  # e.g. SimulationError: reported, the next run goes on
            print(f"{run.name} failed: {err}", flush=True)
            continue
        print(
            f"{run.name}: {time.perf_counter() - start:.0f} s wall, {ds.attrs['n_particles']} "
            f"particles, {ds.attrs['steps']} steps",
            flush=True,
        )


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=Path, default=CHECKOUT / "validation-runs" / "synolakis")
    p.add_argument("--docs", type=Path, default=CHECKOUT / "docs")
    p.add_argument("--report-only", action="store_true")
    p.add_argument("--runs-only", action="store_true")
    p.add_argument("--only", help="run only the runs whose names start with these (a,b,...)")
    args = p.parse_args(argv)
    todo = plan()
    if args.only:
        todo = [r for r in todo if r.name.startswith(tuple(args.only.split(",")))]
    if not args.report_only:
        run_missing(args.runs, todo)
    if not args.runs_only:
        from synolakis_report import write_report

        write_report(args.runs, args.docs, plan())
    return 0


if __name__ == "__main__":
    sys.exit(main())
