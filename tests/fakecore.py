"""A stand-in for ``sphwave._core`` that keeps the water still: it exercises the Python layer's
bookkeeping (recording, NetCDF, interruption, failure) without the compiled engine."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import goring_closed_form as goring
import numpy as np


class SimulationError(RuntimeError):
    """Same role as ``sphwave._core.SimulationError``."""


class Engine:
    """Still water: particles never move; ``advance`` takes 10 fake steps per call."""

    fail_after: float | None = None  # raise SimulationError when asked to go past this time (s)
    interrupt_after: float | None = None  # raise KeyboardInterrupt past this time (s)

    def __init__(
        self,
        x: Any,
        z: Any,
        vx: Any,
        vz: Any,
        mass: Any,
        rho: Any,
        kind: Any,
        *,
        group: Any = None,
        dp: float,
        h: float,
        c0: float,
        motions: Any = (),
        domain: Any = None,
        **_: Any,
    ) -> None:
        self._pos = np.column_stack([x, z]).astype(float)
        self._kind = np.asarray(kind, dtype=np.uint8)
        self._rho = np.asarray(rho, dtype=float)
        self._mass = np.asarray(mass, dtype=float)
        self.dp, self.h, self.c0, self.motions = dp, h, c0, list(motions)
        self.time, self.steps, self.dt = 0.0, 0, 0.0
        self.dt_range = (0.0, 0.0)
        self.n_particles, self.n_lost = self._kind.size, 0

    def advance(self, t_end: float) -> int:
        if self.interrupt_after is not None and t_end > self.interrupt_after:
            raise KeyboardInterrupt
        if self.fail_after is not None and t_end > self.fail_after:
            raise SimulationError(f"fake blow-up at t = {self.time:.3f} s")
        self.dt = (t_end - self.time) / 10
        self.dt_range = (self.dt, self.dt)
        self.time = t_end
        self.steps += 10
        return 10

    def step(self, n: int = 1) -> None:
        """``n`` fake steps of the nominal CFL length 0.2 h / c0 (for the CLI's estimate)."""
        self.dt = 0.2 * self.h / self.c0
        self.time += n * self.dt
        self.steps += n

    def check_health(self, max_lost_fraction: float | None = None) -> None:
        """Still water is always healthy."""

    def positions(self) -> np.ndarray:
        return self._pos.copy()

    def kinds(self) -> np.ndarray:
        return self._kind.copy()

    def lost(self) -> np.ndarray:
        return np.zeros(self._kind.size, dtype=bool)

    def densities(self) -> np.ndarray:
        return self._rho.copy()

    def masses(self) -> np.ndarray:
        return self._mass.copy()

    def velocities(self) -> np.ndarray:
        return np.zeros_like(self._pos)

    def pressures(self) -> np.ndarray:
        return 1000.0 * 9.81 * (self._rho - 1000.0)  # any smooth function of density

    def free_surface(self, xs: Any, z_min: Any, z_max: float) -> np.ndarray:
        fluid = self._pos[self._kind == 0]
        out = np.full(len(xs), np.nan)
        for i, x in enumerate(xs):
            col = fluid[np.abs(fluid[:, 0] - x) <= 0.5 * self.dp + 1e-12]
            if col.size:
                out[i] = col[:, 1].max() + 0.5 * self.dp
        return out

    def motion_at(self, group: int, t: float) -> tuple[float, float, float, float]:
        m = self.motions[group]
        if m["law"] == "harmonic":  # the paddle of a wave train: the sum, without its ramp
            arg = np.multiply(m["frequencies"], t) + m["phases"]
            x = float(np.dot(m["amplitudes"], np.sin(arg)))
            u = float(np.dot(np.multiply(m["amplitudes"], m["frequencies"]), np.cos(arg)))
            return x, 0.0, u, 0.0
        if m["law"] == "table":  # a tabulated paddle: linear in place of the core's Hermite
            x = float(np.interp(t, m["time"], m["displacement"]))
            return x, 0.0, float(np.interp(t, m["time"], m["velocity"])), 0.0
        x, u = goring.motion(t, m["wave_height"], m["depth"])
        return x, 0.0, u, 0.0


def module() -> SimpleNamespace:
    """A fresh fake module (class attributes reset)."""
    Engine.fail_after = None
    Engine.interrupt_after = None
    return SimpleNamespace(Engine=Engine, SimulationError=SimulationError)
