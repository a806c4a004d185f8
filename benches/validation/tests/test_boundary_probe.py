"""The boundary probe changes the boundary scheme of the study's runs and nothing else."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from boundary_probe import PROBED, runs


@pytest.mark.parametrize("boundary", PROBED)
def test_each_probed_run_is_the_study_run_with_only_the_boundary_changed(boundary):
    pairs = runs(Path("dbc"), Path("mdbc"), boundary)
    assert len(pairs) == 8
    for (study, _), (probe, _) in zip(pairs[::2], pairs[1::2], strict=True):
        assert probe.name == study.name
        assert probe.case.boundary == boundary != study.case.boundary
        # every other field, the gauges (the propagation runs' are the study's own, not the
        # SolitaryWave's default ones) and the duration included
        a = dataclasses.asdict(study.case)
        b = dataclasses.asdict(probe.case)
        assert {k for k in a if a[k] != b[k]} == {"boundary"}, study.name


def test_an_unknown_boundary_is_refused():
    with pytest.raises(ValueError, match="boundary must be one of"):
        runs(Path("dbc"), Path("mdbc"), "dbc")
