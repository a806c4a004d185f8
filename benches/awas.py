"""Active absorption at the paddle (issue 16, "Absorption": in a flat tank ending in a vertical
wall, the height in front of the paddle stays within 5 % of the target for 30 periods with
absorption on; show how it grows with it off). The fast version is
tests/cases/test_awas.py (14 s at d/dp = 10).

Regular waves of height ``HEIGHT`` and period ``PERIOD`` in d = 0.2 m (kd = 1.04, L = 1.21 m)
at spacing ``dp``, the default scheme (leapfrog at CFL 0.3), in a flat tank 2 L long ending in
a vertical wall (slope = 90, no damping zone); the incident wave in front of the paddle by
Mansard & Funke's (1980) three-gauge analysis at x = 0.45, 0.571, 0.75 m (spacings L/10 and
L/4) over consecutive windows of ``WINDOW`` periods (the band 0.5-1.5 f, the first harmonic).
The wall reflects everything; without absorption the paddle re-reflects it and the incident
height grows, with it the paddle lets it out. Rows since 18 Dec 2026 also hold the incident
first harmonic of the least-squares fit of an incident and a reflected wave through a gauge
array from 0.2 to 1.8 m every 0.05 m (``array_H_by_window``, its ``target_5pct_met_array``;
``harmonics`` at the dispersion relation's k) and the range of Mansard & Funke's reading over
triplets along the array (``mf_range_by_window``; spacings 0.10 and 0.30 m, the array's
nearest to GAUGES' L/10 and L/4): in this nearly standing
wave (Kr 0.9-1) the triplet's reading moves with its place, by +-10 % at d/dp 10 and +-3.5 %
at d/dp 40 (mDBC), so one triplet's height is a reading of the method as much as of the wave.
The gauges are passive: adding the array leaves every record of the triplet bit for bit.
Each run appends one JSON line to benches/awas.jsonl and prints it. An argument is
``mode[:dp[:gauge_distance[:drift_time[:lengths[:max_drift]]]]]``,
mode ``matched`` (the default gain omega / m1(kd); ``on`` is the same), ``shallow`` (the old
gain sqrt(g/d)) or ``off``; ``+delay`` after the gain turns the gauge's delay compensation on,
``+full`` the target with the piston's near field (``awas_target = "full"``; rows before the
setting, without a ``target`` key, ran the progressive target); ``+mslip`` (any mode, ``off``
too) runs the tank with ``boundary = "mdbc_slip"``, ``+mnoslip`` with ``boundary = "mdbc"``
(the no-slip variant; rows without a ``boundary`` key ran DBC):
DBC's gap at the paddle makes the wave low (benches/regular_waves.py);
``lengths`` the flume's length in wavelengths (2 by default): moving the wall by L/8 or L/4
changes the phase at which what the paddle fails to absorb comes back onto the wave it makes;
``max_drift`` the stroke limit of the correction (m; the core's default otherwise):

    nice -n 10 python benches/awas.py matched shallow off   # dp = 0.02 m, 30 periods
    nice -n 10 python benches/awas.py matched:0.01          # dp = 0.01 m
    nice -n 10 python benches/awas.py matched:0.02:4:20     # gauge at 4 h, drift time 20 s
    nice -n 10 python benches/awas.py matched+delay:0.01    # the delay compensation on
    nice -n 10 python benches/awas.py matched:0.02:2:10:2.25  # the wall L/4 further
    nice -n 10 python benches/awas.py matched:0.02:2:10:2:0.05  # stroke limit 5 cm
    nice -n 10 python benches/awas.py matched+delay+full:0.01  # the near field in the target
    nice -n 10 python benches/awas.py matched+delay+mslip:0.01 off+mslip:0.01  # mDBC walls
    nice -n 10 python benches/awas.py matched+delay+mnoslip:0.01  # mDBC, no-slip

Rows before the gain setting (no ``gain`` key) ran the gain sqrt(g/d) as ``awas``.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

import sphwave
from sphwave.analysis.waves.harmonics import harmonics
from sphwave.analysis.waves.reflection import mansard_funke
from sphwave.physics.dispersion import wave_number

DEPTH, PERIOD, HEIGHT = 0.2, 1.0, 0.04
GAUGES = (0.45, 0.571, 0.75)
"""Mansard & Funke's three gauges (m from the paddle at rest)."""
ARRAY = tuple(round(0.2 + 0.05 * i, 3) for i in range(33))
"""The gauge array (m), 0.2-1.8 m every 0.05 m (1.3 L, 33 gauges; GAUGES among them or beside
them): the least-squares incident wave through all of them, and Mansard & Funke's reading on
triplets along it (its spread)."""
WINDOW = 3
"""Periods per analysis window."""
OUT = Path(__file__).with_name("awas.jsonl")


def flume(
    absorption: sphwave.Awas | None,
    dp: float,
    periods: int,
    lengths: float = 2.0,
    boundary: str = "dbc",
) -> sphwave.Case:
    """The tank: ``lengths`` L of flat bed ending in a vertical wall, regular waves, gauges
    near the paddle."""
    length = 2.0 * np.pi / wave_number(2.0 * np.pi / PERIOD, DEPTH)
    return sphwave.Case(
        depth=DEPTH,
        dp=dp,
        flat_length=round(lengths * length, 3),
        slope=90.0,
        duration=periods * PERIOD,
        gauges=sorted(set(GAUGES) | set(ARRAY)),
        output_interval=0.02,
        wave=sphwave.waves.Regular(height=HEIGHT, period=PERIOD),
        absorption=absorption,
        boundary=boundary,
        threads=1,
    )


def _triplet(x: np.ndarray, x0: float) -> list[int]:
    """The array's gauges nearest x0 + GAUGES' offsets."""
    return [int(np.argmin(np.abs(x - (x0 + g - GAUGES[0])))) for g in GAUGES]


def incident_heights(ds, case: sphwave.Case) -> list[dict]:
    """Per window of WINDOW periods from t = 0: its start (s); Mansard & Funke's incident H (m)
    and reflection coefficient on GAUGES ("mf", "kr"); the incident first harmonic's height
    2 |A_1| (m) and |R_1 / A_1| of the least-squares fit through the whole array ("array",
    "array_kr"; ``harmonics`` at the dispersion relation's k); and the range of Mansard &
    Funke's incident H over triplets of the array's gauges nearest GAUGES' offsets (0.10 and
    0.30 m: L/12 and L/4) starting every 0.1 m from 0.2 to 1.4 m
    ("mf_range"), which in a nearly standing wave moves with the triplet's place."""
    t, eta = ds["time"].values, ds["eta"].values.T
    x = np.asarray(case.gauges, dtype=float)
    own = _triplet(x, GAUGES[0])
    along = [_triplet(x, x0) for x0 in np.arange(0.2, 1.4 + 1e-9, 0.1)]
    dt, depth = case.output_interval, case.depth
    out = []
    span = WINDOW * PERIOD
    for start in np.arange(0.0, case.duration - span + 1e-9, span):
        keep = (t >= start - 1e-9) & (t < start + span - 1e-9)
        r = mansard_funke(eta[own][:, keep], x[own], dt, depth, band=(0.5, 1.5))
        h = harmonics(t[keep], eta[:, keep], x, 1.0 / PERIOD, depth)
        mf = [
            mansard_funke(eta[g][:, keep], x[g], dt, depth, band=(0.5, 1.5)).incident_hm0
            / np.sqrt(2.0)
            for g in along
        ]
        out.append(
            {
                "start": float(start),
                "mf": r.incident_hm0 / np.sqrt(2.0),
                "kr": r.coefficient,
                "array": 2.0 * abs(h.incident),
                "array_kr": abs(h.reflected) / abs(h.incident),
                "mf_range": (min(mf), max(mf)),
            }
        )
    return out


def run(
    absorption: sphwave.Awas | None,
    dp: float,
    periods: int = 30,
    lengths: float = 2.0,
    boundary: str = "dbc",
) -> dict:
    case = flume(absorption, dp, periods, lengths, boundary)
    start = time.process_time()
    ds = sphwave.simulate(case, output=None, progress=False)
    cpu = time.process_time() - start
    rows = incident_heights(ds, case)
    first = rows[1]  # 3-6 s: generated, before the wall's reflection is back
    later = rows[1:]
    dev = max(abs(r["mf"] / HEIGHT - 1.0) for r in later)
    dev_array = max(abs(r["array"] / HEIGHT - 1.0) for r in later)
    return {
        "absorption": "awas" if absorption else "off",
        **({} if absorption is None else absorption.to_mapping()),
        **({} if boundary == "dbc" else {"boundary": boundary}),
        "dp": dp,
        "periods": periods,
        "flat_length": case.flat_length,
        "incident_H_by_window": [[r["start"], round(r["mf"], 5), round(r["kr"], 3)] for r in rows],
        "incident_H_3_6s": round(first["mf"], 5),
        "max_dev_vs_3_6s": round(max(abs(r["mf"] / first["mf"] - 1.0) for r in later), 4),
        "max_dev_vs_target": round(dev, 4),
        "target_5pct_met": bool(dev <= 0.05),
        "array_H_by_window": [
            [r["start"], round(r["array"], 5), round(r["array_kr"], 3)] for r in rows
        ],
        "mf_range_by_window": [
            [r["start"], round(r["mf_range"][0], 5), round(r["mf_range"][1], 5)] for r in rows
        ],
        "max_dev_vs_target_array": round(dev_array, 4),
        "target_5pct_met_array": bool(dev_array <= 0.05),
        "paddle_x_range": [
            round(float(ds["paddle_x"].min()), 4),
            round(float(ds["paddle_x"].max()), 4),
        ],
        "steps": int(ds.attrs["steps"]),
        "cpu_s": round(cpu, 1),
    }


def main(args: list[str]) -> None:
    for arg in args:
        mode, *rest = arg.split(":")
        dp = float(rest[0]) if rest else 0.02
        gain, *flags = mode.split("+")
        unknown = set(flags) - {"delay", "full", "mslip", "mnoslip"}
        if unknown or {"mslip", "mnoslip"} <= set(flags):
            raise SystemExit(
                f"flags {sorted(flags)} in {arg!r}: +delay, +full and one of +mslip, +mnoslip"
            )
        boundary = "mdbc_slip" if "mslip" in flags else "mdbc" if "mnoslip" in flags else "dbc"
        absorption = None
        if gain != "off":
            settings = {
                "gain": "matched" if gain == "on" else gain,
                "delay": "on" if "delay" in flags else "off",
                "target": "full" if "full" in flags else "progressive",
            }
            for name, value in zip(("gauge_distance", "drift_time"), rest[1:3], strict=False):
                settings[name] = float(value)
            if len(rest) > 4:
                settings["max_drift"] = float(rest[4])
            absorption = sphwave.Awas(**settings)
        lengths = float(rest[3]) if len(rest) > 3 else 2.0
        row = run(absorption, dp, lengths=lengths, boundary=boundary)
        line = json.dumps(row)
        print(line, flush=True)
        with OUT.open("a") as f:
            f.write(line + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
