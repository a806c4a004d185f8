"""The boundary probe (issue 13, section 4): the default scheme's DBC boundaries against
modified dynamic boundaries with free slip (``boundary="mdbc_slip"``) on the study's own runs at
d/dp = 15: the propagation-only wave at H/d 0.3 and 0.5 and the Rayleigh tank at H/d 0.3 and
0.5, each run once with each boundary, the rest of the case unchanged.

    python benches/validation/boundary_probe.py --dbc RUNS_DBC --mdbc RUNS_MDBC [--jobs 2] \
        [--boundary mdbc_slip | mdbc]

Runs missing from either directory are run first (one thread each; the DBC ones are the
study's own files, named as in ``plan.py``, so ``--dbc`` can be the study's ``--runs``); then
a markdown table of the study's measures (``measurements.py``) for each pair is printed.

Measured 2026-12-18 (commit 5d332b0's tank, whose beach toe has no hole; one thread beside a
long run; the DBC propagation files are the study's, 1997509, the same case)::

    run                        boundary   H(x1) or H(4)  loss/decay  c ratio  R vs law  wall
    prop_Hd0.300_dpd15         dbc           0.9947         1.54 %   0.9985            228 s
    prop_Hd0.300_dpd15         mdbc_slip     0.9947         1.54 %   0.9987             95 s
    prop_Hd0.500_dpd15         dbc           0.9946         1.02 %   0.9994            133 s
    prop_Hd0.500_dpd15         mdbc_slip     0.9949         1.00 %   0.9995             71 s
    hd_rayleigh_Hd0.300_dpd15  dbc           1.0174         0.99 %   1.0049    +9.6 %  122 s
    hd_rayleigh_Hd0.300_dpd15  mdbc_slip     1.0243        -0.03 %   1.0066   +11.9 %  207 s
    hd_rayleigh_Hd0.500_dpd15  dbc           1.0652        -2.32 %   1.0057    -1.5 %  146 s
    hd_rayleigh_Hd0.500_dpd15  mdbc_slip     1.0752        -3.23 %   1.0077    +1.0 %  181 s

(loss over 20 d of travel for prop_, crest decay 2-8 m for hd_; c over the theory's speed at
the measured amplitude; run-up against Synolakis' law at the toe's measured height.)

No fluid particle was lost. On the flat bed the placed wave does not feel the wall scheme.
In the tank mDBC's paddle makes the Rayleigh law's wave 0.7-1.0 % higher still (the law's
wave is already above H, "Paddle laws" in docs/validation.md), the celerity 0.2 % faster and
the run-up 4-5 % higher: for the Rayleigh targets mDBC is no better than DBC at d/dp 15. (A
first run of this probe compared the study's gauges with the SolitaryWave's default ones,
which ``replace`` had restored: ``probed`` keeps them, tests/test_boundary_probe.py.)

The no-slip variant, ``--boundary mdbc``, once its mirrored velocity entered the viscous terms
only (ec6959a, 2026-12-18; the DBC runs rerun on the same core, one thread beside a long run;
the DBC rows' numbers are the table's above to the digits shown)::

    run                        boundary   H(x1) or H(4)  loss/decay  c ratio  R vs law  wall
    prop_Hd0.300_dpd15         mdbc          0.9947         1.55 %   0.9986            102 s
    prop_Hd0.500_dpd15         mdbc          0.9949         1.01 %   0.9995             83 s
    hd_rayleigh_Hd0.300_dpd15  mdbc          1.0242        -0.09 %   1.0067   +14.6 %  125 s
    hd_rayleigh_Hd0.500_dpd15  mdbc          1.0751        -3.19 %   1.0077    +1.4 %  122 s

Nothing lost. The no-slip wall gives the free-slip one's waves (crest within 0.01 %, celerity
within 0.01 %): under the default scheme its tangential stress is the laminar term's with
nu = 1e-6 m2/s (times ``alpha_boundary_factor`` 1), water's, which over these few seconds
does next to nothing. The run-up differs more (+14.6 against +11.9 % at H/d 0.3, +1.4 against
+1.0 % at 0.5): the thin up-rush on the 1:19.85 beach is where the two velocities differ most,
and the sign (more run-up on the no-slip wall) is not what friction would give; not
explained, and one run each, so read it as the run-up's sensitivity to the wall.

With mDBC's Shepard fallback extrapolated hydrostatically (18 Dec, 7569068;
``--boundary B`` into fresh directories, the DBC files those of the table above; one thread
beside a long run)::

    run                        boundary   H(x1) or H(4)  loss/decay  c ratio  R vs law  wall
    prop_Hd0.300_dpd15         mdbc          0.9947         1.55 %   0.9986             85 s
    prop_Hd0.500_dpd15         mdbc          0.9949         1.01 %   0.9995             68 s
    hd_rayleigh_Hd0.300_dpd15  mdbc          1.0249         0.09 %   1.0057    +6.8 %  106 s
    hd_rayleigh_Hd0.500_dpd15  mdbc          1.0752        -3.05 %   1.0076    +2.6 %  111 s
    prop_Hd0.300_dpd15         mdbc_slip     0.9947         1.54 %   0.9987            132 s
    prop_Hd0.500_dpd15         mdbc_slip     0.9949         1.00 %   0.9995             91 s
    hd_rayleigh_Hd0.300_dpd15  mdbc_slip     1.0249         0.05 %   1.0056    +7.5 %  142 s
    hd_rayleigh_Hd0.500_dpd15  mdbc_slip     1.0752        -3.06 %   1.0077    +2.7 %  104 s

Nothing lost. The flat-bed wave is unchanged (its walls' ghost nodes have their first-order
fit); in the tank the crest and celerity move by 0.1 % or less, and the run-up at H/d 0.3 falls
from +14.6 / +11.9 % to +6.8 / +7.5 % (now below DBC's +9.6 %), at H/d 0.5 it rises from +1.4 /
+1.0 % to +2.6 / +2.7 %: where the shoreline runs up the beach the wall at the waterline now
holds the water up instead of letting it sink into the slope, and the two variants agree within
0.7 % where they differed by 2.7 %.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import dataclasses
import math
import warnings
from pathlib import Path

from _sphwave import open_dataset
from measurements import measure
from plan import plan
from prop_rows import measure_propagation
from validate import execute, is_done, sphwave_commit

NAMES = (
    "prop_Hd0.300_dpd15",
    "prop_Hd0.500_dpd15",
    "hd_rayleigh_Hd0.300_dpd15",
    "hd_rayleigh_Hd0.500_dpd15",
)
"""The study's runs probed (``plan.plan(15, ...)`` names)."""

PROBED = ("mdbc_slip", "mdbc")
"""The boundary schemes a probe can set, the first the default: the one setting changed in the
probe's runs."""


def runs(dbc: Path, mdbc: Path, boundary: str = PROBED[0]) -> list[tuple[object, Path]]:
    """(run, directory) for each probed run and boundary: the study's run into ``dbc``, its
    copy with ``boundary`` (one of :data:`PROBED`) into ``mdbc``."""
    if boundary not in PROBED:
        raise ValueError(f"boundary must be one of {PROBED}, not {boundary!r}")
    by = {r.name: r for r in plan(15.0, [10.0, 15.0])}
    out = []
    for name in NAMES:
        r = by[name]
        out.append((r, dbc))
        out.append((dataclasses.replace(r, case=probed(r.case, boundary)), mdbc))
    return out


def probed(case: object, boundary: str) -> object:
    """``case`` with ``boundary``, all else kept: its gauges and duration are passed on, since
    ``SolitaryWave.replace`` recomputes a derived default it is not given (the propagation
    runs' gauges are the study's, not the case's default ones)."""
    return case.replace(boundary=boundary, gauges=case.gauges, duration=case.duration)


def row(path: Path) -> str:
    """One markdown row of the run at ``path`` (a finished study run)."""
    ds = open_dataset(path)
    a = ds.attrs
    lost, wall = int(a.get("n_lost", 0)), float(a["wall_time"])
    if path.stem.startswith("prop"):
        p = measure_propagation(path.stem, ds)
        return (
            f"| {path.stem} | {a['boundary']} | H(x1)/H {p.h_first:.4f}; lost over 20 d "
            f"{100 * p.h_lost:.2f} %; c/(c_theory c_wc) {p.c_ratio:.4f}; E(end)/E(0) "
            f"{p.energy_kept:.4f} | {lost} | {wall:.0f} |"
        )
    r = measure(path.stem, ds)
    h, d = float(a["wave_height"]), float(a["depth"])
    syn = r.runup / r.runup_theory_toe - 1.0 if r.runup_theory_toe > 0 else math.nan
    return (
        f"| {path.stem} | {a['boundary']} | H(4)/H {r.h4:.4f}; decay 2-8 m "
        f"{100 * r.decay:.2f} %; c/c3(A_m) {r.c_grimshaw_ratio:.4f}; R/d {r.runup / d:.3f} "
        f"({100 * syn:+.1f} % on Synolakis at H_toe); shelf {r.shelf_mean() / h:.4f} H "
        f"| {lost} | {wall:.0f} |"
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--dbc", type=Path, required=True, help="the study's runs (DBC)")
    p.add_argument("--mdbc", type=Path, required=True, help="the probe's runs (mDBC)")
    p.add_argument("--boundary", choices=PROBED, default=PROBED[0], help="the probe's scheme")
    p.add_argument("--jobs", type=int, default=2, help="runs at a time (1 thread each)")
    args = p.parse_args()
    todo = [(r, d) for r, d in runs(args.dbc, args.mdbc, args.boundary) if not is_done(r, d)]
    commit = sphwave_commit()
    with cf.ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for fut in [pool.submit(execute, r, d, commit) for r, d in todo]:
            print(fut.result(), flush=True)
    print("| run | boundary | measures | lost particles | wall (s) |")
    print("|---|---|---|---|---|")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name in NAMES:
            for d in (args.dbc, args.mdbc):
                print(row(d / f"{name}.nc"))


if __name__ == "__main__":
    main()
