"""Shared fixtures: the compiled core (a test that needs it fails, never skips, without it) and
the fake core."""

from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import fakecore  # noqa: E402


@pytest.fixture(scope="session")
def core():
    """``sphwave._core``; a test that asks for it fails with the import error if the extension
    is missing or broken (in CI a broken build must fail the run, not skip the physics)."""
    try:
        from sphwave import _core
    except ImportError as err:
        pytest.fail(
            f"the compiled core sphwave._core does not import ({err}); build it with "
            "`pip install -e .` (the tests of the physics need it and are not skipped)",
            pytrace=False,
        )
    return _core


@pytest.fixture
def fake_core(monkeypatch) -> SimpleNamespace:
    """Replace the compiled engine by the still-water fake for one test."""
    import sphwave.run.simulate

    mod = fakecore.module()
    monkeypatch.setattr(sphwave.run.simulate, "_core_module", lambda: mod)
    return mod


@pytest.fixture
def sigint_raises():
    """SIGINT raises KeyboardInterrupt during the test, whatever the runner set: a shell that
    starts pytest in the background (``cmd &`` without job control) leaves SIGINT ignored, and
    Python then installs no handler of its own. Restored afterwards."""
    import signal

    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, before)
