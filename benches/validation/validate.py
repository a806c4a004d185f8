"""The validation study (issue 4): run the paper's cases, then write ``docs/validation.md``.

Usage (from a checkout, with sphwave installed)::

    python benches/validation/validate.py                # full study: d/dp = 30, convergence
                                                         # 15/30 (--convergence 15,30,60 for 60)
    python benches/validation/validate.py --quick        # d/dp = 15, convergence 10/15
    python benches/validation/validate.py --resolution 20 --jobs 2 --runs validation-runs
    python benches/validation/validate.py --report-only  # rewrite the report from the runs on disk

Each run is a NetCDF file in ``--runs`` (default ``validation-runs/`` at the top of the checkout;
kept: a finished run is not repeated), holding the measurements of :func:`sphwave.simulate`
plus the commit of the checkout it ran from. The plan (``plan.py``) holds the default scheme's
H/d study, the paper scheme's beside it, breaking, convergence, the scheme probes and the
propagation-only runs (``sphwave.SolitaryWave``). The report (``report.py`` here) reads only those
files, so every number in it comes from a run; it goes to ``--docs`` (default the checkout's
``docs/``).
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import logging
import os
import subprocess
import sys
import time
import warnings
from pathlib import Path

import netCDF4

from _sphwave import open_dataset, simulate
from plan import COMMAND, Run, plan
from report import write_report

log = logging.getLogger("sphwave.validation")

CHECKOUT = Path(__file__).resolve().parents[2]
"""The top of the checkout: the default run and report directories are there."""


def sphwave_commit() -> str:
    """$SPHWAVE_COMMIT if set (a run from an exported tree), else ``git describe`` of the
    checkout this study runs from (with -dirty), or "unknown" outside a checkout."""
    if os.environ.get("SPHWAVE_COMMIT"):
        return os.environ["SPHWAVE_COMMIT"]
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--abbrev=12"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=30,
            check=True,
        )
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def is_done(run: Run, runs: Path) -> bool:
    """Whether the run's file holds a finished run (with its snapshots, if it takes them)."""
    path = run.path(runs)
    if not path.exists():
        return False
    try:
        attrs = open_dataset(path).attrs
    except (OSError, ValueError):
        return False
    wants = run.case.snapshot_interval is not None
    return attrs.get("status") == "complete" and (not wants or "snapshot_index" in attrs)


def execute(run: Run, runs: Path, commit: str) -> str:
    """Run one case into its file (a worker process); returns a one-line summary."""
    path = run.path(runs)  # status stays "running" in it until the run completes
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = simulate(run.case, output=path, progress=False, overwrite=True)  # unfinished
    with netCDF4.Dataset(path, "a") as nc:
        nc.setncattr("sphwave_commit", commit)
        nc.setncattr("validation_group", run.group)
    return f"{run.name}: {ds.attrs['wall_time']:.0f} s wall, {ds.attrs['n_fluid']} fluid"


def run_all(todo: list[Run], runs: Path, jobs: int) -> None:
    """Run every unfinished case of ``todo``, ``jobs`` at a time, in priority order."""
    runs.mkdir(parents=True, exist_ok=True)
    commit = sphwave_commit()
    pending = [r for r in todo if not is_done(r, runs)]
    done = len(todo) - len(pending)
    log.info("%d runs to do (%d already done), commit %s", len(pending), done, commit)
    with cf.ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(execute, r, runs, commit): r for r in pending}
        for fut in cf.as_completed(futures):
            try:
                log.info("done %s", fut.result())
            except Exception as err:  # a failed run is reported, the others go on
                log.error("run %s failed: %s", futures[fut].name, err)


def main(argv: list[str] | None = None) -> int:
    """Command line of the study (see the module docstring)."""
    p = argparse.ArgumentParser(prog=COMMAND, description=__doc__)
    p.add_argument("--quick", action="store_true", help="d/dp = 15, convergence 10, 15")
    p.add_argument("--resolution", type=float, help="d/dp of the H/d and breaking runs (30)")
    p.add_argument(
        "--convergence",
        help="d/dp list of the H/d = 0.3 study (tank and propagation), e.g. 15,30,60",
    )
    p.add_argument("--duration", type=float, help="simulated time of every run (s, 10)")
    p.add_argument("--jobs", type=int, default=2, help="runs at a time (1 thread each)")
    p.add_argument("--runs", type=Path, default=CHECKOUT / "validation-runs", help="run files")
    p.add_argument("--docs", type=Path, default=CHECKOUT / "docs", help="report directory")
    p.add_argument("--report-only", action="store_true", help="no runs: report from the files")
    p.add_argument("--runs-only", action="store_true", help="no report")
    p.add_argument("--only", help="run only the runs whose names start with these (a,b,...)")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s", stream=sys.stdout)
    resolution = args.resolution or (15.0 if args.quick else 30.0)
    conv = [10.0, 15.0] if args.quick else [15.0, 30.0]
    if args.convergence:
        conv = [float(v) for v in args.convergence.split(",")]
    todo = plan(resolution, conv, args.duration)
    start = time.perf_counter()
    if args.only:
        todo = [r for r in todo if r.name.startswith(tuple(args.only.split(",")))]
    if not args.report_only:
        run_all(todo, args.runs, args.jobs)
    log.info("runs finished after %.0f s", time.perf_counter() - start)
    if not args.runs_only:
        command = " ".join([COMMAND, *(argv or sys.argv[1:])])
        write_report(args.runs, args.docs, resolution, conv, command)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
