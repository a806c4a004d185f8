"""The documentation site's sources (``docs/``) cover what they say: the API reference every
public name of the package, the gallery every example. (The site itself is built by
``.ci/run`` with warnings as errors.)"""

from __future__ import annotations

import re
from pathlib import Path

import sphwave

DOCS = Path(__file__).resolve().parents[2] / "docs"
EXAMPLES = DOCS.parent / "examples"


def test_api_reference_documents_every_public_name():
    text = (DOCS / "api.rst").read_text()
    documented = set(re.findall(r"^\.\. (?:auto\w+|data):: (?:sphwave\.)?(\w+)\s*$", text, re.M))
    assert set(sphwave.__all__) - documented == set()


def test_gallery_shows_every_example():
    text = (DOCS / "gallery.md").read_text()
    shown = set(re.findall(r"\.\./examples/(\w+\.py)", text))
    assert shown == {p.name for p in EXAMPLES.glob("*.py")}
