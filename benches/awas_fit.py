"""The moving-wall fit of benches/awas.jsonl (docs/formulation.md, "Active absorption", "Moving
the wall shows what is left" and "The near field measured"): for each resolution and target
(``awas_target``; rows without a ``target`` key ran the progressive one), the mean incident
height over 15-30 s over the height made before the reflection (3-6 s), by the flume's length
in wavelengths, and the model H/H0 = s / |1 - q e^{i(psi + theta)}|, psi = 4 pi dL / L the
added round trip, fitted by least squares from q = 0.1, theta = 0, s = 1 (exact with three
walls). Rows of the matched gain, delay compensation on (``--delay off`` for off), gauge at
2 h, drift time 10 s; a later row of the same setting and wall replaces an earlier one (a rerun
with the current code).

    python benches/awas_fit.py [--delay on|off]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

ROWS = Path(__file__).with_name("awas.jsonl")
WAVELENGTH = 1.2125
"""L (m) of the benches' wave, T = 1 s in d = 0.2 m (benches/awas.py)."""


def groups(rows: list[dict], delay: str) -> dict[tuple[float, str], dict[float, tuple]]:
    """{(dp, target): {lengths in L: (H 3-6 s, mean H 15-30 s)}}."""
    out: dict[tuple[float, str], dict[float, tuple]] = {}
    for r in rows:
        if r.get("gain") != "matched" or r.get("delay", "off") != delay:
            continue
        if r.get("gauge_distance") != 2.0 or r.get("drift_time") != 10.0:
            continue
        heights = [h for _, h, _ in r["incident_H_by_window"]]
        key = (r["dp"], r.get("target", "progressive"))
        lengths = round(r["flat_length"] / WAVELENGTH, 3)
        out.setdefault(key, {})[lengths] = (heights[1], float(np.mean(heights[5:])))
    return out


def fit(lengths: np.ndarray, ratio: np.ndarray) -> tuple[float, float, float]:
    """(q, theta (rad), s) of the model, q as fitted (negative in the docs' rows)."""
    psi = 4.0 * np.pi * (lengths - 2.0)

    def residual(p: np.ndarray) -> np.ndarray:
        return p[2] / np.abs(1.0 - p[0] * np.exp(1j * (psi + p[1]))) - ratio

    sol = least_squares(residual, [0.1, 0.0, 1.0])
    return float(sol.x[0]), float(sol.x[1]), float(sol.x[2])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--delay", choices=("on", "off"), default="on")
    args = parser.parse_args()
    rows = [json.loads(line) for line in ROWS.read_text().splitlines() if line.strip()]
    for (dp, target), points in sorted(groups(rows, args.delay).items()):
        lengths = np.array(sorted(points))
        h0 = np.array([points[x][0] for x in lengths])
        ratio = np.array([points[x][1] for x in lengths]) / h0
        table = ", ".join(
            f"{x:g} L: {r:.4f} (H0 {h:.5f})" for x, r, h in zip(lengths, ratio, h0, strict=True)
        )
        print(f"dp {dp} {target}: {table}")
        if len(lengths) >= 3:
            q, theta, s = fit(lengths, ratio)
            print(f"    |rho K_r| = {abs(q):.3f}  theta = {theta:.2f} rad (q {q:+.4f})  s {s:.4f}")


if __name__ == "__main__":
    main()
