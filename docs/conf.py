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
    "sphinx_copybutton",  # a copy button on every code block
    "sphinx_gallery.gen_gallery",  # docs/gallery/*.py run at build time, output and pictures shown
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
    "gallery",  # the gallery's sources; sphinx-gallery writes their pages to tutorials/gallery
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

# The theme networkx and scikit-learn use: navigation on the left and the page's own
# contents on the right at desktop widths, a menu button below ~960 px, code that scrolls.
html_theme = "pydata_sphinx_theme"
html_title = "factorgraph_nl"
html_static_path = ["_static"]
html_css_files = ["fgnl.css"]
html_theme_options = {
    "navigation_depth": 2,
    "show_toc_level": 2,
    "navbar_align": "left",
    "header_links_before_dropdown": 4,
    "navbar_persistent": ["search-button"],  # an icon: the wide field wrapped the links
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
}
html_sidebars = {"**": ["sidebar-nav-bs"]}
pygments_style = "sphinx"

# Copy buttons leave out the prompt of shell and Python examples.
copybutton_prompt_text = r"\$ |>>> |\.\.\. "
copybutton_prompt_is_regexp = True

# The tutorials gallery: each script in docs/gallery runs once per build (about a minute in
# all on 2 cores); its printed output and its figures appear on its page.
sphinx_gallery_conf = {
    "examples_dirs": str(HERE / "gallery"),
    "gallery_dirs": str(HERE / "tutorials" / "gallery"),
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "reset_modules": ("matplotlib",),
    "capture_repr": (),
    "show_memory": False,
    "line_numbers": False,
    "plot_gallery": "True",
}

nitpicky = False
suppress_warnings = ["myst.header"]
