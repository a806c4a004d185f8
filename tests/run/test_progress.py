"""The progress bar over simulated time never passes its total: the engine's times may land a
little past the sample times (and a sum of increments drifts), which tqdm reported as
"TqdmWarning: clamping frac to range [0, 1]" at the end of a run."""

from __future__ import annotations

import warnings

from sphwave.run.progress import ProgressBar


def test_the_bar_ends_at_its_total_without_a_warning(capsys):
    bar = ProgressBar(0.3, enabled=True)
    t = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a TqdmWarning fails the test
        for _ in range(3):
            t += 0.1  # 0.30000000000000004 at the end, past the total
            bar.update(t, steps=100)
        bar.update(0.3 + 1e-12, steps=101)
        inner = bar._bar
        assert inner.n == 0.3
        bar.close()
    assert "0.300/0.300 s" in capsys.readouterr().err
