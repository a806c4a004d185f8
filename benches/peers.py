"""PySPH 1.0b2's dam break and ``sphwave.DamBreak`` side by side, in one run (issue 14's first
target): the same column (1 m x 2 m in a 4 m x 4 m tank), dx = 0.0125 m, c0 = 10 sqrt(2 g H),
alpha = 0.1, to tf = 0.3 s, 2 threads; PySPH once a round, then sphwave with each integrator
at its CFL, ``--rounds`` rounds, so that a change of the machine's load hits both codes.

Set PySPH up first (its own venv; it compiles for a long while):

    nice -n 10 ../shared/peers/pysph-dambreak.sh setup /work/venvs/peers-pysph

then (medians of 3 rounds; writes benches/peers.json and the peers' section of RESULTS.md):

    nice -n 5 python benches/peers.py --pysph /work/venvs/peers-pysph

PySPH is run as ../shared/peers/pysph-dambreak.sh runs it (``db2d.py --openmp --pfreq 1000000
--dx 0.0125 --tf 0.3``, OMP_NUM_THREADS=2) but with its output on, so that its last state (the
particles at tf, its step count) can be read; it writes the state at t = 0 and at the end only.
Its wall time is the whole process's (start-up and the cached compiled code included, about
1-2 s) and the solver's own "Run took" from its log.

What sphwave matches (PySPH's ``WCSPHScheme`` as ``dam_break_2d.py`` sets it, read from the
installed example): the kernel (PySPH's ``WendlandQuintic`` is the Wendland C2 function, 2D,
support 2h: sphwave's ``kernel="wendland"``), h = 1.3 dx, rho0, Tait gamma 7, c0, Monaghan's
viscosity alpha 0.1 and beta 0 on fluid and wall pairs, no density filter (no Shepard, no
delta-SPH), no shifting, walls as particles whose density follows the continuity equation
(sphwave's ``boundary="dbc"``), the time-step criterion (Monaghan & Kos: CFL min(h / (c +
max mu), sqrt(h / |f|)); PySPH takes c0 where sphwave takes the local c). What it cannot:
PySPH's PEC integrator (one evaluation a step) with CFL 0.3 and the step damped over the first
50 steps (``n_damp``), its ``update_h`` (h follows the density) and Hughes & Graham's
wall-pressure correction (``hg_correction``), its wall layout (4 layers, ``get_2d_tank``), its
initial state (rho0 everywhere; sphwave starts hydrostatic). Every sphwave setting is passed
explicitly (SPHWAVE below): none relies on a default.

The front of both codes is sphwave's ``x_front`` (the main body's largest x plus dx/2, from
the left wall's face: half a spacing left of PySPH's innermost wall particles, as in sphwave).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
from integrators import MM, replace_section  # benches/integrators.py (MM: Martin & Moyce)
from throughput import machine  # benches/throughput.py: CPU, cores, commit, load

import sphwave
from sphwave.measure.body import main_body

HERE = Path(__file__).resolve().parent
BEGIN, END = "<!-- peers:begin -->", "<!-- peers:end -->"
G = 9.81
WIDTH, HEIGHT, TANK = 1.0, 2.0, 4.0
DX, TF, THREADS = 0.0125, 0.3, 2
C0 = 10.0 * math.sqrt(2 * G * HEIGHT)  # PySPH's co (62.64 m/s)
ALPHA = 0.1
CFLS = {"symplectic": 0.5, "leapfrog": 0.4}
"""The CFL of each integrator here: the largest that ran to the end at dp = a/25 and T = 4.4
(benches/integrators.py dam: the leapfrog blew up at 0.5) and at this case's dx, where the
front at t = 0.3 s moved by under 1 % from CFL 0.4 to 0.6 (RESULTS.md, "Peers")."""

SPHWAVE = dict(
    alpha=ALPHA,
    alpha_boundary_factor=1.0,
    delta=0.0,
    viscosity="artificial",
    nu=1e-6,  # unused with the artificial viscosity
    laminar_alpha=0.0,  # unused with the artificial viscosity
    shifting=0.0,
    shifting_surface_threshold=1.5,  # unused without shifting
    coef_h=1.3,
    coef_sound=C0 / math.sqrt(G * HEIGHT),  # the same c0 as ``c0`` below
    shepard_every=0,
    kernel="wendland",
    boundary="dbc",
    density_out="stop",  # PySPH removes no particle: a density out of the band stops the run
    scheme="low_damping",  # supplies no setting: every one of its settings is given above
    threads=THREADS,
)


def martin_moyce_front(t: float) -> float:
    """Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, Table 2 (a = 2.25 in, n^2 = 2; the
    copy in benches/integrators.py), the front x (m) of a column of width WIDTH at t (s),
    interpolated linearly in T = t sqrt(2 g / a)."""
    return float(np.interp(t * math.sqrt(2 * G / WIDTH), MM[:, 0], MM[:, 1])) * WIDTH


def front(x: np.ndarray, z: np.ndarray, dp: float) -> float:
    """sphwave's x_front: the largest x of the main body of water plus dp/2 (m)."""
    pts = np.column_stack([x, z])
    return float(pts[main_body(pts, dp), 0].max()) + 0.5 * dp


def sphwave_case(integrator: str) -> sphwave.DamBreak:
    names = {f.name for f in dataclasses.fields(sphwave.options.SolverOptions) if f.init}
    settings = dict(SPHWAVE, integrator=integrator, cfl=CFLS[integrator])
    missing = names - set(settings)
    if missing:  # a setting added on main: pass it here, never rely on its default
        raise SystemExit(f"pass these solver settings explicitly: {sorted(missing)}")
    return sphwave.DamBreak(
        width=WIDTH,
        height=HEIGHT,
        tank_length=TANK,
        tank_height=TANK,
        dp=DX,
        duration=TF,
        output_interval=0.05,
        c0=C0,
        **settings,
    )


def run_sphwave(integrator: str) -> dict[str, Any]:
    case = sphwave_case(integrator)
    load = os.getloadavg()[0]
    t0 = time.perf_counter()
    ds = sphwave.simulate(case, progress=False)
    wall = time.perf_counter() - t0
    steps = int(ds.attrs["steps"])
    # the leapfrog evaluates once more before its first step (the kept rates of state 0)
    evals = 2 * steps if integrator == "symplectic" else steps + 1
    return dict(
        code=f"sphwave {integrator}",
        cfl=case.cfl,
        wall=wall,
        steps=steps,
        evaluations=evals,
        particles=int(ds.attrs["n_particles"]),
        x_front=float(ds["x_front"].values[-1]),
        t_end=float(ds["time"].values[-1]),
        load=load,
    )


READ_PYSPH = """
import json, sys
from pysph.solver.utils import get_files, load
files = get_files(sys.argv[1])
first, last = load(files[0]), load(files[-1])
f, b = last["arrays"]["fluid"], first["arrays"]["boundary"]
s = last["solver_data"]
print(json.dumps(dict(x=f.x.tolist(), y=f.y.tolist(), t=float(s["t"]), count=int(s["count"]),
                      wall=float(b.x[(b.x < 0.5) & (b.y > 0.5)].max()),  # the left wall
                      x0=float(first["arrays"]["fluid"].x.max()))))
"""


def run_pysph(venv: Path, dx: float = DX, tf: float = TF) -> dict[str, Any]:
    py, script = venv / "bin" / "python", venv / "db2d.py"
    env = dict(os.environ, OMP_NUM_THREADS=str(THREADS))
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(py), str(script), "--openmp", "--pfreq", "1000000", "-d", out]
        cmd += ["--dx", str(dx), "--tf", str(tf)]
        t0 = time.perf_counter()
        done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False)
        wall = time.perf_counter() - t0
        logs = "".join(p.read_text() for p in Path(out).glob("*.log"))
        took = re.search(r"Run took: ([0-9.]+) secs", done.stdout + logs)
        # the example's post_process, after the run, plots with matplotlib (not installed):
        # a failure there is fine, one before "Run took" is not
        if took is None:
            raise RuntimeError(f"PySPH failed: {done.stdout[-2000:]}{done.stderr[-2000:]}")
        npart = re.search(r"NPART total=(\d+)", done.stdout)
        state = subprocess.run(
            [str(py), "-c", READ_PYSPH, out], capture_output=True, text=True, check=True
        )
    s = json.loads(state.stdout.strip().splitlines()[-1])
    face = s["wall"] + 0.5 * DX  # the left wall's face, as sphwave's (x = 0 there)
    return dict(
        code="PySPH 1.0b2",
        cfl=0.3,
        wall=wall,
        solver_wall=float(took.group(1)) if took else math.nan,
        steps=s["count"],
        evaluations=s["count"] + 1,  # PEC: one a step, and one before the first
        particles=int(npart.group(1)) if npart else -1,
        x_front=front(np.array(s["x"]), np.array(s["y"]), DX) - face,
        column_width=s["x0"] + 0.5 * DX - face,
        t_end=s["t"],
        load=load,
    )


def summary(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """Medians over the rounds of one code's runs (steps and front are the same every round:
    both codes are deterministic)."""
    med = {k: statistics.median(r[k] for r in runs) for k in ("wall", "x_front", "steps")}
    first = runs[0]
    return dict(
        code=first["code"],
        cfl=first["cfl"],
        particles=first["particles"],
        evaluations=first["evaluations"],
        walls=[r["wall"] for r in runs],
        solver_walls=[r.get("solver_wall", math.nan) for r in runs],
        loads=[r["load"] for r in runs],
        **med,
        particle_steps_per_s=first["particles"] * med["steps"] / med["wall"],
        wall_per_simulated_s=med["wall"] / first["t_end"],
        t_end=first["t_end"],
    )


def table(rows: list[dict[str, Any]], mm: float) -> str:
    peer = next((r for r in rows if r["code"].startswith("PySPH")), None)

    def vs(a: float, key: str) -> str:
        return f"{100 * (a / peer[key] - 1):+.1f} %" if peer else "n/a"

    out = [
        "| code | CFL | particles | steps | force evaluations | wall (median; the 3 runs) | "
        "vs PySPH | M particle-steps/s | wall / simulated s | x_front(0.3 s) | vs Martin & "
        "Moyce | vs PySPH's front | load at each run's start |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        walls = ", ".join(f"{w:.1f}" for w in r["walls"])
        solver = ""
        if r["code"].startswith("PySPH"):
            solver = "; solver loop " + ", ".join(f"{w:.1f}" for w in r["solver_walls"])
        out.append(
            f"| {r['code']} | {r['cfl']:g} | {r['particles']} | {r['steps']:.0f} | "
            f"{r['evaluations']} | {r['wall']:.1f} s ({walls}{solver}) | "
            f"{r['wall'] / peer['wall'] if peer else math.nan:.2f} | "
            f"{r['particle_steps_per_s'] / 1e6:.2f} | "
            f"{r['wall_per_simulated_s']:.0f} s | {r['x_front']:.4f} m | "
            f"{100 * (r['x_front'] / mm - 1):+.1f} % | "
            f"{vs(r['x_front'], 'x_front')} | " + ", ".join(f"{x:.1f}" for x in r["loads"]) + " |"
        )
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--pysph", type=Path, default=Path.home() / ".cache/sphwave-peers/pysph")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--integrators", nargs="+", default=list(CFLS))
    ap.add_argument("--cfl", nargs=2, action="append", metavar=("INTEGRATOR", "CFL"))
    ap.add_argument("--no-pysph", action="store_true", help="sphwave only (a CFL sweep)")
    ap.add_argument("--json", type=Path, default=HERE / "peers.json")
    ap.add_argument("--markdown", type=Path, default=HERE / "RESULTS.md")
    args = ap.parse_args()
    for name, cfl in args.cfl or []:
        CFLS[name] = float(cfl)
    info = machine()
    info["nproc"] = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
    mm = martin_moyce_front(TF)
    # untimed warm-up: PySPH compiles its generated code once (cached), sphwave's lazy imports
    if not args.no_pysph:
        run_pysph(args.pysph, dx=0.05, tf=0.002)
    sphwave.simulate(
        sphwave_case(args.integrators[0]).replace(dp=0.1, duration=0.01, output_interval=0.01)
    )
    runs: dict[str, list[dict[str, Any]]] = {}
    for k in range(args.rounds):
        jobs = [] if args.no_pysph else [("pysph", None)]
        jobs += [("sphwave", name) for name in args.integrators]
        for kind, name in jobs:
            r = run_pysph(args.pysph) if kind == "pysph" else run_sphwave(name)
            runs.setdefault(r["code"], []).append(r)
            print(
                f"round {k + 1}: {r['code']} cfl {r['cfl']:g}: {r['wall']:.1f} s, {r['steps']} "
                f"steps, {r['particles']} particles, x_front {r['x_front']:.4f} m "
                f"(Martin & Moyce {mm:.4f} m), load {r['load']:.1f}",
                file=sys.stderr,
                flush=True,
            )
        report(args, info, mm, runs, k + 1)


def report(args: Any, info: dict[str, Any], mm: float, runs: dict[str, Any], done: int) -> None:
    """peers.json and the peers' section of RESULTS.md from the rounds done so far (written
    after every round, so that a run cut short keeps what it measured)."""
    info["load_average_at_end"] = os.getloadavg()
    info["rounds_done"] = done
    rows = [summary(v) for v in runs.values()]
    args.json.write_text(
        json.dumps(
            {"machine": info, "martin_moyce_front": mm, "rows": rows, "runs": runs}, indent=1
        )
        + "\n"
    )
    text = table(rows, mm)
    print(text)
    if not args.no_pysph:
        loads = lambda xs: ", ".join(f"{x:.2f}" for x in xs)  # noqa: E731
        replace_section(
            args.markdown,
            BEGIN,
            END,
            f"Machine: {info['cpu']}, `nproc` {info['nproc']}, {info['memory']}; sphwave at "
            f"commit {info['commit']}; {THREADS} threads each; {done} round(s) of "
            f"{args.rounds} (medians over the rounds done); load average at start "
            f"{loads(info['load_average_at_start'])}, at end "
            f"{loads(info['load_average_at_end'])}. Martin & Moyce's front at t = {TF:g} s "
            f"(T = {TF * math.sqrt(2 * G / WIDTH):.3f}, Table 2 interpolated): {mm:.4f} m.\n\n"
            + text
            + "\n\nGenerated by `python benches/peers.py`; raw numbers in `benches/peers.json`.",
        )


if __name__ == "__main__":
    main()
