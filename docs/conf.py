"""Sphinx configuration of sphwave's documentation site (``docs/``).

Build (from the repository root, after ``pip install ".[docs]"``)::

    python -m sphinx -W --keep-going -b html docs docs/_build/html

Pages: ``index.md``, the formulation and the validation report (Markdown, read by MyST), the
gallery of ``examples/`` (``gallery.md``) and the API reference of every public name of
``sphwave`` (``api.rst``, autodoc from the docstrings). The examples are shown, not run: the
test suite runs them (``tests/test_examples.py``).
"""

from __future__ import annotations

import sphwave

project = "sphwave"
author = "the sphwave developers"
copyright = "2026, the sphwave developers"
release = sphwave.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "figures", "validation"]

# MyST: $...$ and $$...$$ maths as in the Markdown files on GitHub; headings get anchors so
# that "#section" links between the pages resolve
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3

# autodoc: members in source order, type hints in the description, no import of the optional
# extras needed (sphwave.plot needs matplotlib, which the docs extra brings)
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_default_options = {"members": True}
napoleon_google_docstring = False
napoleon_numpy_docstring = True

html_theme = "alabaster"
html_static_path: list[str] = []
html_title = f"sphwave {release}"
