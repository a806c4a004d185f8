"""Shared fixtures: the compiled core (tests skip without it) and the fake core."""

from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import fakecore  # noqa: E402


@pytest.fixture
def core():
    """``sphwave._core``, or skip the test if the extension is not built."""
    return pytest.importorskip("sphwave._core")


@pytest.fixture
def fake_core(monkeypatch) -> SimpleNamespace:
    """Replace the compiled engine by the still-water fake for one test."""
    import sphwave.run.simulate

    mod = fakecore.module()
    monkeypatch.setattr(sphwave.run.simulate, "_core_module", lambda: mod)
    return mod
