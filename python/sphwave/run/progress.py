"""Progress bars (tqdm): over the simulated time of a run, with steps/s; and the one factory
every bar of sphwave (a sweep's too) is made by."""

from __future__ import annotations

import sys
import time
from typing import Any


def interactive() -> bool:
    """Whether stderr is a terminal or the code runs in a Jupyter kernel."""
    if "ipykernel" in sys.modules:
        return True
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


def tqdm_bar(enabled: bool | None, **kwargs: Any) -> Any:
    """A tqdm bar with ``kwargs`` if ``enabled`` (None: only when :func:`interactive`), else
    None. In a Jupyter kernel, the notebook's widget bar (``tqdm.auto``, which needs the
    optional ipywidgets: imported only then)."""
    if enabled is None:
        enabled = interactive()
    if not enabled:
        return None
    if "ipykernel" in sys.modules:
        from tqdm.auto import tqdm  # type: ignore[import-untyped]
    else:
        from tqdm import tqdm  # type: ignore[import-untyped]
    return tqdm(**kwargs)


class ProgressBar:
    """tqdm bar over simulated time (s); ``enabled`` None means only when interactive."""

    def __init__(self, duration: float, enabled: bool | None = None) -> None:
        self._bar: Any = tqdm_bar(
            enabled,
            total=duration,
            unit="s sim",
            desc="sphwave",
            bar_format="{l_bar}{bar}| {n:.3f}/{total:.3f} s [{elapsed}<{remaining}{postfix}]",
        )
        self._t0 = time.perf_counter()
        self._total = duration

    def update(self, t: float, steps: int) -> None:
        """Advance the bar to simulated time ``t`` (s) after ``steps`` steps."""
        if self._bar is None:
            return
        rate = steps / max(time.perf_counter() - self._t0, 1e-9)
        self._bar.set_postfix_str(f"{rate:.0f} steps/s", refresh=False)
        # the position is set, not incremented: a sum of increments drifts past the total by
        # rounding (tqdm's "clamping frac" warning); the engine may also land 1e-12 s past it
        self._bar.n = min(t, self._total)
        self._bar.refresh()

    def close(self) -> None:
        """Close the bar."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
