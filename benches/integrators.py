"""Largest good CFL per integrator (issue 14 item 2): the dam break's front against Martin &
Moyce (1952) Table 2 (front speed over T in [1.4, 3], RMS after the best release shift, the
method of tests/cases/test_dambreak.py) and the paper's tank (d/dp = 12, H/d = 0.3, 5 s): the
crest at x = 4 m and the celerity from gauges at 2, 3, 4 m. One run per CFL, 2 threads; a
blow-up prints its error (that CFL does not run to the end).

    nice -n 5 python benches/integrators.py dam leapfrog 0.2 0.3 0.4 0.5
    nice -n 5 python benches/integrators.py tank symplectic 0.2 0.4
"""

import sys
import time

import numpy as np

import sphwave
from sphwave.measure.crest import celerity_fit, crests

G, A = 9.81, 1.0
MM = np.array(
    [
        (0.41, 1.11),
        (0.84, 1.22),
        (1.19, 1.44),
        (1.43, 1.67),
        (1.63, 1.89),
        (1.83, 2.11),
        (1.98, 2.33),
        (2.20, 2.56),
        (2.32, 2.78),
        (2.51, 3.00),
        (2.65, 3.22),
        (2.83, 3.44),
        (2.98, 3.67),
        (3.11, 3.89),
        (3.33, 4.11),
    ]
)


def dambreak(integrator, cfl):
    case = sphwave.DamBreak(
        width=A,
        height=2 * A,
        tank_length=5 * A,
        tank_height=3 * A,
        dp=A / 25,
        duration=3.1 / np.sqrt(G / A),
        output_interval=0.005,
        integrator=integrator,
        cfl=cfl,
        threads=2,
    )
    t0 = time.perf_counter()
    ds = sphwave.simulate(case, progress=False)
    wall = time.perf_counter() - t0
    t = ds["time"].values * np.sqrt(2 * G / A)
    z = ds["x_front"].values / A
    sel = (MM[:, 0] >= 1.4) & (MM[:, 0] <= 3.0)
    mm = np.polyfit(MM[sel, 0], MM[sel, 1], 1)[0]
    mine = (t >= 1.4) & (t <= 3.0)
    speed = np.polyfit(t[mine], z[mine], 1)[0]
    data = MM[(MM[:, 0] >= 0.8) & (MM[:, 0] <= 3.0)]
    rms = min(
        np.sqrt(np.mean((np.interp(data[:, 0] - s, t, z) - data[:, 1]) ** 2))
        for s in np.linspace(0, 0.5, 501)
    )
    steps = int(ds.attrs.get("steps", -1)) if "steps" in ds.attrs else -1
    return dict(
        speed_pct=100 * (speed / mm - 1),
        rms=rms,
        wall=wall,
        steps=steps,
        sim=float(ds["time"].values[-1]),
        n=int(ds.attrs.get("n_particles", -1)),
    )


def tank(integrator, cfl, duration=5.0):
    case = sphwave.Case(
        depth=0.3,
        wave_height=0.09,
        dp=0.025,
        duration=duration,
        gauges=[2.0, 3.0, 4.0],
        output_interval=0.02,
        integrator=integrator,
        cfl=cfl,
        threads=2,
    )
    t0 = time.perf_counter()
    ds = sphwave.simulate(case, progress=False)
    wall = time.perf_counter() - t0
    xs, h, tt, _ = crests(ds)
    c = celerity_fit(xs, tt)
    steps = int(ds.attrs.get("steps", -1)) if "steps" in ds.attrs else -1
    return dict(
        crest4=float(h[xs == 4.0][0]),
        celerity=float(c),
        wall=wall,
        steps=steps,
        sim=duration,
        n=int(ds.attrs.get("n_particles", -1)),
    )


if __name__ == "__main__":
    which, integrator = sys.argv[1], sys.argv[2]
    for cfl in map(float, sys.argv[3:]):
        try:
            r = (dambreak if which == "dam" else tank)(integrator, cfl)
        except Exception as err:  # a blow-up: this CFL does not run to the end
            r = dict(error=str(err)[:200])
        print(which, integrator, cfl, r, flush=True)
