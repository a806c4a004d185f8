"""Reflection off the tank's vertical end wall (a probe for benches/awas.py): regular waves of
awas.py's H, T and d (0.04 m, 1 s, 0.2 m; imported from it) in a flat flume of ``lengths``
wavelengths (5 by default) ending in a vertical wall, no absorption, 18 s; awas.py's three
gauges (Mansard & Funke's; spacings L/10, L/4) half a wavelength in front of the wall and
the same triplet in front of the paddle, over windows of 3 periods. Half a wavelength from
the wall the reflection is established from about 11 s and the paddle's re-reflection arrives
after 18 s (group speed 0.93 m/s), so the window 12-15 s reads the wall alone. One JSON line
per run is appended to benches/wall_reflection.jsonl and printed:

    nice -n 10 python benches/wall_reflection.py DIR 0.01 dbc [lengths]   (dp, boundary)

Measured (18 Dec 2026, d/dp 20, one thread beside another run; 350-400 s of CPU each), the
wall's K_r at 12-15 s: DBC 0.962, mdbc 0.980, mdbc_slip 0.978 (incident 0.0369, 0.0385,
0.0383 m there), 1.02 at 15-18 s under all three, where the paddle's first re-reflected
precursors arrive.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
from awas import DEPTH, GAUGES, HEIGHT, PERIOD  # the bench this probes (benches/ on sys.path)

import sphwave
from sphwave.analysis.waves.reflection import mansard_funke
from sphwave.physics.dispersion import wave_number

DURATION, WINDOW = 18.0, 3.0
OUT = Path(__file__).with_name("wall_reflection.jsonl")


def main(args: list[str]) -> None:
    if len(args) not in (3, 4):
        raise SystemExit(__doc__)
    out, dp, boundary = Path(args[0]), float(args[1]), args[2]
    lengths = float(args[3]) if len(args) == 4 else 5.0
    wavelength = 2 * np.pi / wave_number(2 * np.pi / PERIOD, DEPTH)
    flat = round(lengths * wavelength, 3)
    x0 = flat - 0.5 * wavelength
    near_wall = [x0 + round(g - GAUGES[-1], 3) for g in GAUGES]  # the triplet, ending at x0
    near_paddle = list(GAUGES)
    case = sphwave.Case(
        depth=DEPTH,
        dp=dp,
        flat_length=flat,
        slope=90.0,
        duration=DURATION,
        gauges=near_paddle + near_wall,
        output_interval=0.02,
        wave=sphwave.waves.Regular(height=HEIGHT, period=PERIOD),
        boundary=boundary,
        threads=1,
    )
    out.mkdir(parents=True, exist_ok=True)
    start = time.process_time()
    path = out / f"wall_{boundary}_dp{dp:g}.nc"
    ds = sphwave.simulate(case, output=path, progress=False, overwrite=True)
    cpu = time.process_time() - start
    t, eta = ds["time"].values, ds["eta"].values.T
    row: dict = {"boundary": boundary, "dp": dp, "flat_length": flat}
    for name, rows, gauges in (
        ("paddle", slice(0, 3), near_paddle),
        ("wall", slice(3, 6), near_wall),
    ):
        windows = []
        for s in np.arange(0.0, DURATION - WINDOW + 1e-9, WINDOW):
            keep = (t >= s - 1e-9) & (t < s + WINDOW - 1e-9)
            r = mansard_funke(eta[rows][:, keep], gauges, 0.02, DEPTH, band=(0.5, 1.5))
            windows.append(
                [float(s), round(r.incident_hm0 / np.sqrt(2), 5), round(r.coefficient, 4)]
            )
        row[name] = windows
    row.update(cpu_s=round(cpu), steps=int(ds.attrs["steps"]))
    print(json.dumps(row), flush=True)
    with OUT.open("a") as f:
        f.write(json.dumps(row) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
