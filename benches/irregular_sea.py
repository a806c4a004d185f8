"""An irregular sea over its whole repeat period (issue 16's target: JONSWAP gamma 3.3, Hm0
and Tp within 5 % of the target over 200 peak periods, the spectrum within 10 % of the target
between 0.7 and 1.5 fp).

The sea of examples/irregular_waves.py (``sphwave.waves.Irregular``: Hm0 = 0.04 m, Tp = 1.2 s,
gamma 3.3, 200 components over 0.5-3 fp, seed 7, ramp 2 Tp) in d = 0.3 m, a flat tank 5 m
long whose last 2.5 m are a damping zone in front of a vertical wall, the default scheme, at
dp = 0.02 m (d/dp 15, Hm0/dp 2; "coarse dp is fine" for this target), for ``START`` + one
repeat period of the sea, 2 / df = 192 s = 160 Tp (the components are the centres of 200
equal bands, so they repeat after 2 / df); 202 s simulated = 168 Tp in all. At each gauge
(x = 1, 1.5, 2 m) over the repeat period from t = ``START``:

- each generated component's amplitude, from the record's Fourier coefficient at its own
  frequency (``sphwave.analysis.waves.crossing.component_amplitudes``: exact for a linear sea
  over a whole repeat period, no window, no leakage, no chi-squared scatter), against the
  target's sqrt(2 S(f_i) df); the spectrum S_i = a_i^2 / (2 df) against the target's per
  component between 0.7 and 1.5 fp (the largest deviation) and over bands 0.1 fp wide;
- Hm0 = 4 sqrt(sum a_i^2 / 2) of the components and 4 sqrt(m0) of Welch's spectrum of the
  record (20 s segments), against the target Hm0 and the band's (0.5-3 fp holds 99.0 % of
  m0);
- Tp from the component spectrum's peak (resolution df = 0.0125 fp) and from Welch's.

    nice python benches/irregular_sea.py [--runs DIR] [--analyse-only] [--dp DP] [--boundary B]

The run writes DIR/sea_dpd15.nc (checkpoints every 20 s; ``--dp`` another resolution,
DIR/sea_dpd<d/dp>.nc, ``--boundary`` another boundary scheme than the default's,
DIR/sea_dpd<d/dp>_<B>.nc); the analysis appends one JSON line per gauge to
benches/irregular_sea.jsonl (with its dp and boundary) and prints them.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import sphwave
from sphwave.analysis.waves.crossing import component_amplitudes
from sphwave.analysis.waves.spectrum import welch
from sphwave.physics import spectra

OUT = Path(__file__).with_name("irregular_sea.jsonl")
START = 10.0
"""Start of the analysed record (s): after the 2.4 s ramp and the shortest waves' travel to
the last gauge (at 3 fp, group speed about 0.3 m/s: about 7 s to x = 2 m)."""
GAUGES = (1.0, 1.5, 2.0)
BANDS = [(0.7 + 0.1 * i, 0.8 + 0.1 * i) for i in range(8)]
"""The 0.1 fp bands between 0.7 and 1.5 fp where the band-averaged spectrum is compared."""


def sea() -> sphwave.waves.Irregular:
    return sphwave.waves.Irregular(hm0=0.04, tp=1.2, gamma=3.3, seed=7, ramp_periods=2.0)


def repeat_period(wave: sphwave.waves.Irregular) -> float:
    """2 / df (s): the band centres f_i = (i + 1/2) df + f_min are odd multiples of df / 2."""
    f = wave.frequencies()
    return 2.0 / (f[1] - f[0])


def case(dp: float = 0.02, boundary: str | None = None) -> sphwave.Case:
    wave = sea()
    scheme = {} if boundary is None else {"boundary": boundary}
    return sphwave.Case(
        depth=0.3,
        dp=dp,
        flat_length=5.0,
        slope=90.0,
        duration=START + repeat_period(wave),
        gauges=list(GAUGES),
        output_interval=0.02,
        wave=wave,
        absorber=sphwave.DampingZone(length=2.5),
        threads=1,
        checkpoint_interval=20.0,
        **scheme,
    )


def analyse(path: Path) -> list[dict]:
    """One result per gauge (module docstring)."""
    wave = sea()
    ds = sphwave.open_dataset(path)
    dt = float(ds.attrs["output_interval"])
    t = ds.time.values
    n = round(repeat_period(wave) / dt)
    first = int(np.searchsorted(t, START - 1e-9))
    f = wave.frequencies()
    df = f[1] - f[0]
    target_amp, _ = wave.target_components(0.3)
    target_s = spectra.jonswap(f, wave.hm0, wave.tp, wave.gamma)
    fp = 1.0 / wave.tp
    inner = (f >= 0.7 * fp) & (f <= 1.5 * fp)
    out = []
    for x in GAUGES:
        eta = ds.eta.sel(gauge_x=x).values[first : first + n]
        if eta.size < n:
            raise SystemExit(f"{path} holds {eta.size} samples from {START} s, not {n}")
        amp = component_amplitudes(t[first : first + n], eta, f)
        s = amp**2 / (2.0 * df)
        ratio = s[inner] / target_s[inner]
        bands = {}
        for lo, hi in BANDS:
            keep = (f >= lo * fp) & (f < hi * fp)
            bands[f"{lo:.1f}-{hi:.1f}"] = float(np.sum(s[keep]) / np.sum(target_s[keep]))
        w = welch(eta, dt, round(20.0 / dt))
        out.append(
            {
                "gauge_x": x,
                "record_s": n * dt,
                "record_tp": n * dt / wave.tp,
                "hm0_components": float(4.0 * np.sqrt(np.sum(amp**2) / 2.0)),
                "hm0_band_target": float(4.0 * np.sqrt(np.sum(target_amp**2) / 2.0)),
                "hm0_target": wave.hm0,
                "hm0_welch": w.hm0,
                "tp_components": float(1.0 / f[int(np.argmax(s))]),
                "tp_welch": w.tp,
                "tp_target": wave.tp,
                "spectrum_ratio_min": float(ratio.min()),
                "spectrum_ratio_max": float(ratio.max()),
                "spectrum_components_within_10pct": float(np.mean(np.abs(ratio - 1.0) <= 0.1)),
                "band_ratios": bands,
                "dp": float(ds.attrs["dp"]),
                "boundary": str(ds.attrs["boundary"]),
                "steps": int(ds.attrs["steps"]),
                "particles": int(ds.attrs["n_particles"]),
                "wall_s": float(ds.attrs["wall_time"]),
            }
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--runs", type=Path, default=Path("runs"), help="run folder (default runs)")
    ap.add_argument("--analyse-only", action="store_true", help="analyse an existing run")
    ap.add_argument("--dp", type=float, default=0.02, help="particle spacing, m (default 0.02)")
    ap.add_argument(
        "--boundary",
        choices=["dbc", "mdbc", "mdbc_slip"],
        help="boundary scheme (default: the case's)",
    )
    args = ap.parse_args()
    tank = case(args.dp, args.boundary)
    name = f"sea_dpd{tank.depth / tank.dp:.0f}" + (f"_{args.boundary}" if args.boundary else "")
    path = args.runs / f"{name}.nc"
    if not args.analyse_only:
        args.runs.mkdir(parents=True, exist_ok=True)
        sphwave.simulate(tank, output=path, overwrite=True, progress=False)
    for row in analyse(path):
        line = json.dumps(row)
        print(line)
        with OUT.open("a") as f:
            f.write(line + "\n")


if __name__ == "__main__":
    main()
