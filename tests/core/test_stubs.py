"""The type stubs of the compiled module match it (mypy.stubtest)."""

import subprocess
import sys


def test_core_stubs_match_the_module():
    out = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "sphwave._core"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
