"""Time to solution on the paper's tank by integrator and CFL (issue 14's second target).

The paper's tank (``sphwave.Case``: H/d = 0.3, d = 0.3 m, 9.7 m flat, 45 degree beach) with
the default scheme at d/dp = ``--ratio``, run with each ``--config`` INTEGRATOR:CFL (default:
the default's leapfrog at 0.3 against "today's" symplectic at 0.2, the issue's baseline) for
``--duration`` simulated seconds on ``--threads`` threads, each run in its own process
(``benches/throughput.py``'s ``run_one``), the configurations alternated over ``--rounds``
rounds so that a shared machine's load falls on all of them alike. It reports, per
configuration, the medians over the rounds of wall time per simulated second, CPU time per
simulated second (what the load does not stretch as much), steps and particle-steps per
second, and each configuration's wall against the first's. Raw lines go to
``benches/time_to_solution.jsonl``, the table between the markers in ``benches/RESULTS.md``.

The issue's target is stated for 10 s: the steps per simulated second hardly change along the
run (the step is set by the sound speed), so a shorter run measures the same ratio; the
table says what was run.

    python benches/time_to_solution.py [--ratio 30] [--duration 1.0] [--threads 2] \\
        [--rounds 3] [--config leapfrog:0.3 symplectic:0.2]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from throughput import machine, replace_block, run_one  # noqa: E402

BEGIN = "<!-- time_to_solution:begin -->"
END = "<!-- time_to_solution:end -->"


def parse_config(text: str) -> dict[str, Any]:
    """INTEGRATOR:CFL -> the case's options."""
    name, _, cfl = text.partition(":")
    if not name or not cfl:
        raise argparse.ArgumentTypeError(f"config must be INTEGRATOR:CFL, got {text!r}")
    return {"integrator": name, "cfl": float(cfl)}


def one(ratio: int, threads: int, duration: float, config: str) -> dict[str, Any]:
    """One run in a new process; its measurements with the configuration and the load."""
    load = os.getloadavg()[0]
    out = subprocess.run(
        [sys.executable, __file__, "--one", str(ratio), str(threads), str(duration), config],
        capture_output=True,
        text=True,
        check=True,
    )
    result = json.loads(out.stdout.strip().splitlines()[-1])
    return {"config": config, "load_at_start": load, **result}


def table(results: list[dict[str, Any]], configs: list[str]) -> str:
    """Markdown: one row per configuration, medians over its runs."""
    rows = [
        "| integrator:CFL | particles | steps | wall / simulated s (median; runs) | CPU / "
        "simulated s | M particle-steps/s (wall) | wall against the first | load at starts |",
        "|---|---|---|---|---|---|---|---|",
    ]
    first = None
    for config in configs:
        runs = [r for r in results if r["config"] == config]
        walls = [r["wall_per_simulated_s"] for r in runs]
        cpus = [r["cpu_s"] / r["simulated_s"] for r in runs]
        rates = [r["particle_steps_per_s"] / 1e6 for r in runs]
        loads = ", ".join(f"{r['load_at_start']:.1f}" for r in runs)
        wall = statistics.median(walls)
        first = wall if first is None else first
        rows.append(
            f"| {config} | {runs[0]['particles']} | {runs[0]['steps']} | {wall:.1f} s "
            f"({', '.join(f'{w:.1f}' for w in walls)}) | {statistics.median(cpus):.1f} s | "
            f"{statistics.median(rates):.2f} | {wall / first:.2f} | "
            f"{loads} |"
        )
    return "\n".join(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--ratio", type=int, default=30, help="d/dp (default 30)")
    ap.add_argument("--duration", type=float, default=1.0, help="simulated s (default 1)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--config", nargs="+", default=["leapfrog:0.3", "symplectic:0.2"])
    ap.add_argument("--jsonl", type=Path, default=HERE / "time_to_solution.jsonl")
    ap.add_argument("--markdown", type=Path, default=HERE / "RESULTS.md")
    ap.add_argument("--one", nargs=4, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.one:
        ratio, threads, duration, config = args.one
        options = parse_config(config)
        print(json.dumps(run_one(int(ratio), int(threads), float(duration), True, options)))
        return
    for config in args.config:
        parse_config(config)  # refuse a bad one before any run
    info = machine()
    results = []
    for k in range(args.rounds):
        for config in args.config:
            print(f"round {k + 1}: {config} ...", file=sys.stderr, flush=True)
            r = one(args.ratio, args.threads, args.duration, config)
            print(
                f"  {r['steps']} steps, {r['wall_s']:.1f} s wall, {r['cpu_s']:.1f} s CPU",
                file=sys.stderr,
                flush=True,
            )
            with args.jsonl.open("a") as f:
                f.write(json.dumps({"machine": info, **r}) + "\n")
            results.append(r)
    head = (
        f"Machine: {info['cpu']}, {info['cores']} cores, {info['memory']}; sphwave at "
        f"{info.get('commit', '?')}; the paper's tank, H/d = 0.3, d/dp = {args.ratio}, "
        f"{args.duration:g} s simulated, {args.threads} thread(s), {args.rounds} round(s); "
        f"load average at the end {os.getloadavg()[0]:.1f}.\n\n"
    )
    text = head + table(results, args.config)
    block = f"{BEGIN}\n{text}\n\nGenerated by `python benches/time_to_solution.py`.\n{END}"
    replace_block(args.markdown, BEGIN, END, block)
    print(text)


if __name__ == "__main__":
    main()
