"""Sphinx configuration; the README gives the build command (warnings are errors)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
os.environ.setdefault("MPLBACKEND", "Agg")

project = "factorgraph_nl"
author = "factorgraph_nl developers"
copyright = "factorgraph_nl developers, BSD-3-Clause"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "fgnl_docs",  # docs/_ext: factor-graph, fgnl-cli, fgnl-exec, fgnl-file, run at build time
    "docstring_tables",  # docs/_ext: a malformed table in a docstring is shown as text
]
templates_path = ["_templates"]

source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = [
    "_build",
    "_templates",
    "_generated",
    "**/_generated",
    "examples",
    "Thumbs.db",
    ".DS_Store",
]
# Markdown pages name each other with relative links; headings get anchors for cross-links.
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
myst_dmath_double_inline = True

# API reference: one page per module, generated from the docstrings at every build.
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_typehints = "none"  # numpydoc's Parameters sections say the types
autodoc_member_order = "bysource"
numpydoc_show_class_members = False  # autodoc's :members: already lists them
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()  # style is ruff's and review's job, not the build's

html_theme = "alabaster"
html_title = "factorgraph_nl"
html_static_path: list[str] = []
html_theme_options = {"page_width": "1280px", "sidebar_width": "240px"}
pygments_style = "sphinx"

nitpicky = False
suppress_warnings = ["myst.header"]
