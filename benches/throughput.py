"""End-to-end throughput of ``sphwave.simulate()`` on the paper's tank (issue 5) and on the
dam break (issue 14).

For d/dp = 15, 30 and 60 (dp = 0.02, 0.01, 0.005 m at d = 0.3 m), and for ``sphwave.DamBreak()``
as built (its default column, dp = 0.02 m, the default scheme; ``--dambreak-duration`` s of
it, 0 to leave it out), on 1 and 2 threads, each run in its own process, this measures:
wall time per simulated second, particle-steps per second (over the whole run and over the
time inside the core's ``Engine.advance``), the fraction of wall time spent outside
``advance`` (Python, gauges, output), peak resident memory and bytes per particle. Results go
to ``benches/throughput.json`` and to the table between the throughput markers of
``benches/RESULTS.md``.

Runs are short on purpose (default 1.0 / 0.5 / 0.15 s of simulated time for d/dp = 15 / 30 /
60, at the case's default output interval of 0.05 s) so that the whole script takes
minutes instead of hours; the cost per step hardly depends on the duration. Heavy imports
(xarray) happen before the timing; the case setup (particle generation) is timed apart.

    python benches/throughput.py [--ratios 15 30 60] [--threads 1 2] [--durations 0.5 0.3 0.1]
        [--dambreak-duration 0.3]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
BEGIN = "<!-- throughput:begin -->"
END = "<!-- throughput:end -->"


def _rss_kib(field: str) -> int:
    """VmRSS / VmHWM of this process (KiB), from /proc (Linux)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    return 0


class _Timed:
    """Wraps a core Engine, accumulating the wall time spent in each method call."""

    def __init__(self, engine: Any, clock: dict[str, float]) -> None:
        object.__setattr__(self, "_engine", engine)
        object.__setattr__(self, "_clock", clock)

    def __getattr__(self, name: str) -> Any:
        value = getattr(self._engine, name)
        if not callable(value):
            return value
        clock = self._clock

        def timed(*args: Any, **kwargs: Any) -> Any:
            t0, c0 = time.perf_counter(), time.process_time()
            clock.setdefault("first_call_at", t0)
            clock.setdefault("first_call_cpu", c0)
            try:
                return value(*args, **kwargs)
            finally:
                clock[name] = clock.get(name, 0.0) + time.perf_counter() - t0
                clock[name + " cpu"] = clock.get(name + " cpu", 0.0) + time.process_time() - c0

        return timed


DAMBREAK = 0
"""The ``ratio`` that stands for the dam break in :func:`run_one` and the table."""


def run_one(
    ratio: int,
    threads: int,
    duration: float,
    warmup: bool = True,
    options: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """One simulate() in this process, of the paper's tank at d/dp = ``ratio`` or of the dam
    break (``ratio`` = ``DAMBREAK``) (``options``: more parameters of the case); returns its
    measurements."""
    import types

    import xarray  # noqa: F401  (one-time import cost, kept out of the timing)

    import sphwave
    from sphwave.run import simulate as runner

    depth = 0.3
    clock: dict[str, float] = {}
    real_core = runner._core_module()
    engines: list[Any] = []

    def engine_factory(*args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        e = real_core.Engine(*args, **kwargs)
        clock["Engine()"] = time.perf_counter() - t0
        engines.append(e)
        return _Timed(e, clock)

    proxy = types.SimpleNamespace(**{k: getattr(real_core, k) for k in dir(real_core)})
    proxy.Engine = engine_factory
    runner._core_module = lambda: proxy  # type: ignore[assignment]

    if ratio == DAMBREAK:
        case: Any = sphwave.DamBreak(duration=duration, threads=threads, **(options or {}))
        dp = case.dp
    else:
        dp = depth / ratio
        case = sphwave.Case(
            depth=depth, dp=dp, duration=duration, threads=threads, **(options or {})
        )
    if warmup:
        # one output interval of a coarse tank first: the lazy imports of the run (scipy,
        # dask, ...) are a one-time cost of the process, not of the time loop
        sphwave.simulate(sphwave.Case(dp=0.03, duration=0.05, threads=threads), progress=False)
        engines.clear()
        clock.clear()
    rss0 = _rss_kib("VmRSS")
    t0, c0 = time.perf_counter(), time.process_time()
    sphwave.simulate(case, progress=False)
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    setup = clock.pop("first_call_at", t0) - t0
    setup_cpu = clock.pop("first_call_cpu", c0) - c0
    peak = _rss_kib("VmHWM")
    engine = engines[0]
    n = int(engine.n_particles)
    steps = int(engine.steps)
    in_advance = clock.get("advance", 0.0)
    cpu_advance = clock.get("advance cpu", 0.0)
    measure = sum(
        v for k, v in clock.items() if k not in ("advance", "Engine()") and not k.endswith(" cpu")
    )
    loop = wall - setup
    # on a shared machine wall times stretch; Python work is single-threaded, so its CPU time
    # is its idle-machine wall time, and the core's advance would take its CPU time over the
    # threads: the outside fraction an idle machine would show
    cpu_outside_loop = (cpu - setup_cpu) - cpu_advance
    idle_estimate = cpu_outside_loop / (cpu_outside_loop + cpu_advance / threads)
    return {
        "d_over_dp": ratio,
        "warmup": warmup,
        "dp": dp,
        "threads": threads,
        "particles": n,
        "simulated_s": float(engine.time),
        "output_interval_s": case.output_interval,
        "steps": steps,
        "wall_s": wall,
        "wall_per_simulated_s": wall / float(engine.time),
        "core_advance_s": in_advance,
        "core_measure_s": measure,
        "engine_build_s": clock.get("Engine()", 0.0),
        "setup_s": setup,
        "outside_advance_fraction": (wall - in_advance) / wall,
        "outside_advance_fraction_after_setup": (loop - in_advance) / loop,
        "outside_advance_fraction_cpu_estimate": idle_estimate,
        "cpu_s": cpu,
        "cpu_advance_s": cpu_advance,
        "particle_steps_per_cpu_s_in_advance": n * steps / cpu_advance if cpu_advance > 0 else None,
        "particle_steps_per_s": n * steps / wall,
        "particle_steps_per_s_in_advance": n * steps / in_advance if in_advance > 0 else None,
        "peak_rss_mib": peak / 1024,
        "rss_before_case_mib": rss0 / 1024,
        "bytes_per_particle_peak_rss": peak * 1024 / n,
        "bytes_per_particle_above_baseline": (peak - rss0) * 1024 / n,
        "calls_s": clock,
    }


def machine() -> dict[str, Any]:
    model = ""
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    mem = ""
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            mem = f"{int(line.split()[1]) / 1024**2:.1f} GiB"

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=HERE, capture_output=True, text=True, check=False
        ).stdout.strip()

    dirty = bool(git("status", "--porcelain", "--untracked-files=no", "--", "rust"))
    import sphwave

    return {
        "cpu": model,
        "cores": os.cpu_count(),
        "memory": mem,
        "platform": platform.platform(),
        "python": platform.python_version(),
        "sphwave": sphwave.__version__,
        "sphwave_core_file": str(Path(sphwave.__file__).parent),
        "commit": git("rev-parse", "--short", "HEAD") + (" (core modified)" if dirty else ""),
        "core_build": os.environ.get("SPHWAVE_CORE_BUILD", "the installed sphwave._core"),
        "load_average_at_start": os.getloadavg(),
    }


def table(results: list[dict[str, Any]]) -> str:
    rows = [
        "| d/dp | particles | threads | simulated | steps | wall | setup | wall / simulated s "
        "| M particle-steps/s (wall) | M particle-steps/s (in advance) "
        "| M particle-steps per CPU-s (in advance) | outside advance (all / after setup "
        "/ idle-machine estimate) | peak RSS | bytes/particle (peak RSS / above baseline) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        name = "dam break" if r["d_over_dp"] == DAMBREAK else r["d_over_dp"]
        rows.append(
            f"| {name} | {r['particles']} | {r['threads']} | {r['simulated_s']:.2f} s "
            f"| {r['steps']} | {r['wall_s']:.1f} s | {r['setup_s']:.2f} s "
            f"| {r['wall_per_simulated_s']:.0f} s "
            f"| {r['particle_steps_per_s'] / 1e6:.2f} "
            f"| {r['particle_steps_per_s_in_advance'] / 1e6:.2f} "
            f"| {r['particle_steps_per_cpu_s_in_advance'] / 1e6:.2f} "
            f"| {100 * r['outside_advance_fraction']:.1f} % / "
            f"{100 * r['outside_advance_fraction_after_setup']:.1f} % / "
            f"{100 * r['outside_advance_fraction_cpu_estimate']:.1f} % "
            f"| {r['peak_rss_mib']:.0f} MiB | {r['bytes_per_particle_peak_rss']:.0f} / "
            f"{r['bytes_per_particle_above_baseline']:.0f} |"
        )
    return "\n".join(rows)


def _loads(xs: Any) -> str:
    return ", ".join(f"{x:.2f}" for x in xs)


def write_markdown(results: list[dict[str, Any]], info: dict[str, Any], path: Path) -> None:
    block = "\n".join(
        [
            BEGIN,
            f"Machine: {info['cpu']}, {info['cores']} cores, {info['memory']}; {info['platform']}; "
            f"Python {info['python']}; sphwave {info['sphwave']} at commit {info['commit']} "
            f"(core: {info['core_build']}); "
            f"load average at start {_loads(info['load_average_at_start'])}, "
            f"at end {_loads(info['load_average_at_end'])}.",
            "",
            table(results),
            "",
            "Generated by `python benches/throughput.py`; raw numbers in "
            "`benches/throughput.json`.",
            END,
        ]
    )
    replace_block(path, BEGIN, END, block)


def replace_block(path: Path, begin: str, end: str, block: str) -> None:
    """Put ``block`` (which starts with ``begin`` and ends with ``end``) in place of the text
    between those markers in ``path``, or at its end if it has none."""
    text = path.read_text() if path.exists() else "# sphwave benchmark results\n"
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        text = head + block + tail
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    path.write_text(text)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--ratios", type=int, nargs="+", default=[15, 30, 60])
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--durations", type=float, nargs="+", default=[1.0, 0.5, 0.15])
    ap.add_argument(
        "--dambreak-duration",
        type=float,
        default=0.3,
        help="simulated seconds of sphwave.DamBreak() (0: leave it out)",
    )
    ap.add_argument("--json", type=Path, default=HERE / "throughput.json")
    ap.add_argument("--markdown", type=Path, default=HERE / "RESULTS.md")
    ap.add_argument("--no-warmup", action="store_true", help="time the lazy imports too")
    ap.add_argument(
        "--one", nargs=3, metavar=("RATIO", "THREADS", "DURATION"), help=argparse.SUPPRESS
    )
    args = ap.parse_args()
    if args.one:
        ratio, threads, duration = int(args.one[0]), int(args.one[1]), float(args.one[2])
        print(json.dumps(run_one(ratio, threads, duration, not args.no_warmup)))
        return
    if len(args.durations) != len(args.ratios):
        ap.error("give one duration per ratio")
    info = machine()
    results = []
    runs = list(zip(args.ratios, args.durations, strict=True))
    if args.dambreak_duration > 0:
        runs.append((DAMBREAK, args.dambreak_duration))
    for ratio, duration in runs:
        for threads in args.threads:
            what = "the dam break" if ratio == DAMBREAK else f"d/dp = {ratio}"
            print(
                f"{what}, {threads} thread(s), {duration} s ...",
                file=sys.stderr,
                flush=True,
            )
            out = subprocess.run(
                [sys.executable, __file__, "--one", str(ratio), str(threads), str(duration)]
                + (["--no-warmup"] if args.no_warmup else []),
                capture_output=True,
                text=True,
                check=True,
            )
            r = json.loads(out.stdout.strip().splitlines()[-1])
            print(
                f"  {r['particles']} particles, {r['steps']} steps, {r['wall_s']:.1f} s wall, "
                f"{r['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s, "
                f"{100 * r['outside_advance_fraction']:.2f} % outside advance, "
                f"peak RSS {r['peak_rss_mib']:.0f} MiB",
                file=sys.stderr,
                flush=True,
            )
            results.append(r)
    info["load_average_at_end"] = os.getloadavg()
    info["children_max_rss_mib"] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    args.json.write_text(json.dumps({"machine": info, "runs": results}, indent=2) + "\n")
    write_markdown(results, info, args.markdown)
    print(table(results))


if __name__ == "__main__":
    main()
