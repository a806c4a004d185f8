"""The scheme's own damping: a solitary wave placed in a flat tank (:class:`sphwave.SolitaryWave`,
no paddle, no beach), crest height lost over 20 depths of travel and celerity against the
speed of the initial state's theory (``--set theory=exact`` or ``grimshaw``, the case's
option).

The same runs (:func:`plan.propagation_case`, measured by
:func:`measurements.measure_propagation`) are part of the study's plan: ``prop_Hd<H/d>_dpd<d/dp>``
(the default scheme) and ``propp_...`` (the paper's) in ``validate.py``'s run folder, reported
in ``docs/validation.md``. This script runs them without files, for a quick look.

Usage (from a checkout, with sphwave installed; each run a few minutes on 2 cores)::

    nice -n 10 python benches/validation/propagation.py               # H/d 0.1 0.3 0.5, d/dp 10 15
    nice -n 10 python benches/validation/propagation.py --ratios 0.3 --resolutions 10
    nice -n 10 python benches/validation/propagation.py --ratios 0.3 --resolutions 10 \
        --set viscosity=laminar delta=0.1 shepard_every=0 shifting=2    # another scheme

For each run: H(x1) / H at the first gauge x1 = x0 + 3 / alpha (the crest after the start's
adjustment), the crest lost from x1 to x1 + 20 d, the mean celerity over those gauges over
the theory's speed (Grimshaw's c3, or the exact wave's) of the mean measured amplitude times
the weakly compressible column's factor
c_lin(c0) / sqrt(g d) (:func:`~sphwave.physics.solitary.long_wave_speed_compressible`), the
energy kept at the end, and the wall time.

Measured 2026-12-16 (commit 6f3c9b5, the then default, now ``scheme="paper"``: cubic spline,
h = 1.3 dp, DBC, alpha 0.01, Shepard every 30, coef_sound 10; 2 shared cores, nice 10)::

    H/d  d/dp  H(x1)/H  H lost over 20 d  c/c3(A)  c/c3(H)  E(end)/E(0)  particles  wall
    0.1    10   1.0648           60.00 %   0.8330   0.8203       1.3700       9356    169 s
    0.3    10   0.9974           24.37 %   0.9786   0.9623       0.5059       7001     81 s
    0.5    10   0.8983           20.63 %   0.9972   0.9631       0.5610       6247     90 s
    0.5    15   0.9103            9.15 %   0.9932   0.9733       0.6024      12926    284 s
    0.3    15   0.9669           13.79 %   0.9791   0.9681       0.4414      14470    363 s

Boundary schemes (commit 5df0d0d, same defaults, ``--ratios 0.3 --resolutions 10 --set
boundary=B threads=2``; machine heavily loaded, so the wall times are only relative)::

    boundary   H(x1)/H  H lost over 20 d  c/c3(A)  c/c3(H)  E(end)/E(0)  wall
    dbc         0.9974           24.37 %   0.9786   0.9623       0.5059   360 s
    mdbc        0.9860           31.73 %   0.9624   0.9435       0.4525   558 s
    mdbc_slip   1.0090           23.11 %   0.9867   0.9736       1.1262   423 s

The ``mdbc`` row is of the no-slip variant with its mirrored velocity in continuity too; with
it in the viscous terms only (ec6959a, 2026-12-18; 1 thread beside another run; c/c(A) the
exact wave's speed at the measured amplitude times the compressible column, E from the
surface)::

    scheme, boundary      H(x1)/H  H lost over 20 d  c/c(A)  E(end)/E(0)  particles  wall
    paper, mdbc            1.0054           24.51 %   0.9785       0.5364       7003     66 s
    default, dbc           1.0297            4.68 %   1.0005       0.9596       8151     22 s
    default, mdbc          1.0296            4.69 %   1.0007       0.9617       8151     37 s
    default, mdbc_slip     1.0297            4.68 %   1.0007       0.9620       8151     37 s

(``--ratios 0.3 --resolutions 10 --set boundary=B threads=1 [scheme=paper]``): the no-slip
wall now damps the wave as DBC does (24.5 % against DBC's 24.4 % under the paper's scheme; it
was 31.7 %), and under the default scheme the three walls lose the same 4.7 % at d/dp 10.

H/d = 0.1 at d/dp = 15 was not run (about 10 minutes). At H/d = 0.1, d/dp = 10 the wave is one
dp high: its crest is not resolved.

The E(end)/E(0) above are of the former potential energy, the particles' sum m g z less that
of a uniform layer: the particle layer's own settling moved it by 10.5 J/m in 5 s in a still
tank (16 % of the wave's energy). Since 2026-12-17 E_p is read from the surface
(docs/formulation.md, "Measurements"); re-measured (``--ratios 0.3 --resolutions 10 --set
threads=1 [scheme]``, 1 shared core under load, so the wall times are only relative)::

    scheme (--set)                                   H lost over 20 d  c/c3(A)  E(end)/E(0)  wall
    default (paper's: cubic 1.3 dp, Shepard 30)              24.37 %   0.9786       0.4805   533 s
    kernel=wendland coef_h=2 viscosity=laminar
      delta=0.1 shepard_every=0                               1.76 %   1.0004       0.9815   742 s

The default scheme (``low_damping``) with the exact initial state (``theory="exact"``, the
case's default), measured 2026-12-17 on an AMD EPYC 2-core VM (one thread per run, two runs at
a time beside other jobs, so the wall times are only relative; cores of c59ebf7 and 70bfda7,
which give the same bits) with /work/runs/probe24/go.py, a copy of :func:`run` that keeps the
files: lost = 1 - H(last gauge) / H(first gauge), c over the exact wave's speed at the mean
measured amplitude times the compressible factor; ``heights`` in the rows file show the
per-gauge readings scatter by about 1 % of H at d/dp 30::

    H/d  d/dp  setting      H(x1)/H  H lost over 20 d  c/c(A)  E(end)/E(0)  particles  wall
    0.3    15  default       0.9836           0.71 %   1.0033       0.9846      15324    89 s
    0.5    15  default       0.9824           5.75 %   1.0188       0.9183      13695    91 s
    0.3    30  default       0.9966           2.26 %   1.0077       0.9628      54559   810 s
    0.5    30  default       0.9948           2.59 %   1.0127       0.9517      48718  1121 s
    0.6    30  default       0.9805           3.91 %   1.0164       0.9318      46607  1057 s
    0.5    30  shifting=2    0.9954           1.76 %   1.0110       0.9526      48718  3178 s
    0.6    30  shifting=2    0.9887           2.33 %   1.0131       0.9534      46607  3077 s
    0.6    30  delta=0.2     0.9797           3.67 %   1.0165       0.9347      46607   619 s
    0.6    30  coef_h=1.7    0.9707           3.85 %   1.0126       0.9202      46607   400 s
    0.3    15  coef_h=2.5    0.9947           1.30 %   0.9992       0.9874      16179    65 s
    0.5    15  coef_h=2.5    0.9946           0.73 %   1.0020       0.9987      14459    95 s
    0.6    15  coef_h=2.5    1.0016           4.58 %   1.0217       0.9333      13837    46 s
    0.1    30  coef_h=2.5    1.0353          -0.53 %   1.0064       1.0020      75182   861 s
    0.3    30  coef_h=2.5    1.0095           0.37 %   1.0016       0.9978      56251   489 s
    0.5    30  coef_h=2.5    1.0002           0.26 %   1.0041       0.9993      50227   391 s
    0.6    30  coef_h=2.5    0.9859           0.04 %   1.0108       0.9746      48050   432 s
    0.6    15  coef_h=3.0    0.9988           1.73 %   1.0035       0.9954      14572    53 s
    0.6    30  coef_h=3.0    0.9944          -0.71 %   1.0029       1.0080      49497   452 s
    0.3    30  coef_h=3.0    1.0149          -0.70 %   1.0009       1.0079      57947  1580 s
    0.5    30  coef_h=3.0    1.0025          -0.09 %   1.0020       1.0049      51740   959 s
    0.1    30  coef_h=3.0    1.0456          -0.57 %   1.0027       1.0094      77435   425 s
    0.3    30  coef_h=3.0    1.0149          -0.91 %   1.0002       1.0096      57947   327 s
    0.3    15  h2.5 cs=20    0.9941           0.75 %   0.9988       0.9937      16179   334 s
    0.5    15  h2.5 cs=20    0.9950           0.28 %   1.0013       1.0049      14459   294 s

(Stop 23, the default at H/d 0.6, d/dp 15: 11.86 %, 1.0290, 0.875. "default" is h = 2 dp, the
default until 2026-12-17, when h = 2.5 dp became it; the coef_h = 3.0 rows at H/d 0.3 and 0.5
ran on 2026-12-17 at load 6-7, as did "h2.5 cs=20", coef_h=2.5 with coef_sound=20: its celerity,
compressibility column divided out, is within 0.07 % of coef_sound 10's, so the column is
right.) From d/dp 15 to 30 the h = 2 dp default's loss falls at H/d
0.5-0.6 but grows at 0.3 (0.71 -> 2.26 %, energy 0.985 -> 0.963): a second loss that does not
fall with dp, not explained. The kernel's support is the lever: with h = 2.5 dp the crest stays
within the gauges' scatter over 20 d at d/dp 30 for H/d 0.1-0.6 (h = 1.7 dp is worse than 2),
the error falls from d/dp 15 to 30, and the celerity is within 0.5 % at H/d 0.3 and 0.5
(0.64 % fast at 0.1, 1.08 % at 0.6). h = 3 dp is within 0.3 % at H/d 0.3-0.6 but the crest
grows by 0.1-0.7 % and the energy by 0.5-0.8 % over 20 d, for 1.44 times h = 2.5 dp's pairs
(not chosen: it also sits at the top of coef_h's range). Rerun on 2026-12-18 (the last two
coef_h=3.0 rows, 2 threads, /work/runs/probe29 and probe30, commit 8def09b/d6d235c; H/d 0.1 is
new): the celerity is within 0.3 % at H/d 0.1 too (1.0027, against h = 2.5 dp's 1.0064), but on
the least-squares line through every gauge (the study's measure since 18 Dec) the crest grows
by 1.46 % (H/d 0.1) and 1.32 % (0.3) over the 20 d, outside the 1 % target (h = 2.5 dp: 1.41 %
and -0.15 %), and the energy rises by 0.9-1.0 %, in the first 2-3 s (as h = 2.5 dp's, by
0.4-0.6 %: an adjustment of the placed wave, with E_k falling while the surface's E_p rises,
then a slow decay), so the wider kernel trades the small wave's speed for its height.
h = 2.5 dp's cost per simulated second is about h = 2 dp's (the two H/d 0.5, d/dp 15 rows ran
side by side: 5,738 steps in 95 s against 7,145 in 91 s; 1.56 times the pairs, a 1.25 times
longer step).
Shifting (Lind) helps the crest less; its runs ran at a heavier load (their wall is not a cost).

The default (h = 2.5 dp) with mDBC free-slip walls against DBC, the study's ``prop_`` rows at
d/dp 15 (``--ratios 0.1 0.3 0.6 --resolutions 15 --set boundary=mdbc_slip threads=1``,
2026-12-18, commit b2c51dd, one thread beside two other runs)::

    H/d  d/dp  boundary   H(x1)/H  H lost over 20 d  c/c(A)  E(end)/E(0)  wall
    0.1    15  dbc         0.9021          -6.79 %   1.0049       1.0030   478 s
    0.1    15  mdbc_slip   0.9009          -6.84 %   1.0052       1.0053   239 s
    0.3    15  dbc         0.9947           1.54 %   0.9985       0.9874   228 s
    0.3    15  mdbc_slip   0.9947           1.54 %   0.9987       0.9871   144 s
    0.6    15  dbc         1.0016           4.17 %   1.0178       0.9333   128 s
    0.6    15  mdbc_slip   1.0019           3.77 %   1.0187       0.9347   141 s

On the flat bed the wall scheme hardly matters to the placed wave (the loss within 0.4 %, the
celerity within 0.1 % of DBC's); in the flume, mDBC's gain is at the paddle's face, where
DBC's stand-off makes the wave 2-3 % low (docs/formulation.md, regular waves in the flume).
"""

from __future__ import annotations

import argparse
import time

from _sphwave import simulate
from plan import propagation_case
from prop_rows import measure_propagation


def run(
    ratio: float, resolution: int, options: dict[str, object] | None = None
) -> dict[str, float]:
    """One propagation run at H/d = ``ratio`` and d/dp = ``resolution`` (the study's case,
    :func:`plan.propagation_case`), measured (:func:`measurements.measure_propagation`);
    ``options`` are solver options of the case (SolverOptions' fields)."""
    case = propagation_case(ratio, resolution, **(options or {}))
    start = time.perf_counter()
    ds = simulate(case, progress=False)
    wall = time.perf_counter() - start
    p = measure_propagation(f"prop_Hd{ratio:.3f}_dpd{resolution:g}", ds)
    return {
        "H_over_d": ratio,
        "d_over_dp": resolution,
        "H_first": p.h_first,
        "H_lost": p.h_lost,
        "c_over_c3": p.c_ratio,
        "energy_kept": p.energy_kept,
        "n_particles": float(ds.attrs["n_particles"]),
        "wall": wall,
    }


def parse_option(text: str) -> tuple[str, object]:
    """("name", value) of "name=value": an int, a float, else the text."""
    name, _, value = text.partition("=")
    for kind in (int, float):
        try:
            return name, kind(value)
        except ValueError:
            pass
    return name, value


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ratios", type=float, nargs="+", default=[0.1, 0.3, 0.5])
    parser.add_argument("--resolutions", type=int, nargs="+", default=[10, 15])
    parser.add_argument(
        "--set",
        nargs="+",
        default=[],
        metavar="NAME=VALUE",
        help="solver options of every run, e.g. viscosity=laminar delta=0.1 coef_h=2",
    )
    args = parser.parse_args()
    options = dict(parse_option(text) for text in args.set)
    if options:
        print("options:", options)
    print("H/d  d/dp  H(x1)/H  H lost over 20 d  c/c(A)  E(end)/E(0)  particles  wall")
    for res in args.resolutions:
        for ratio in args.ratios:
            r = run(ratio, res, options=options)
            print(
                f"{r['H_over_d']:.1f}  {res:4d}  {r['H_first']:7.4f}  {100 * r['H_lost']:14.2f} %"
                f"  {r['c_over_c3']:7.4f}  {r['energy_kept']:11.4f}"
                f"  {r['n_particles']:9.0f}  {r['wall']:5.0f} s",
                flush=True,
            )


if __name__ == "__main__":
    main()
