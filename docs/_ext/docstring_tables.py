"""Show a docstring's malformed simple table as preformatted text instead of failing.

A reST simple table whose cell text runs into the gap between columns ("Text in column
margin") is an error, and the docs build treats errors as failures. Such a table is still
readable as plain text, so this hook turns it into a literal block when (and only when) it is
malformed; the docstring's owner can then widen the ``===`` border at leisure.
"""

from __future__ import annotations

import re

from sphinx.util import logging

LOGGER = logging.getLogger(__name__)
_BORDER = re.compile(r"^(\s*)(=+)(\s+=+)+\s*$")


def _gaps(border: str) -> list[int]:
    """Column indices of the spaces between the ``=`` runs of a border line."""
    return [
        i
        for i, ch in enumerate(border.rstrip())
        if ch == " " and i >= len(border) - len(border.lstrip())
    ]


def malformed_tables(lines: list[str]) -> list[tuple[int, int]]:
    """(first, last) line indices of simple tables with text in a column margin.

    Examples
    --------
    >>> good = ["==  ==", "a   b", "==  =="]
    >>> malformed_tables(good)
    []
    >>> bad = ["==  ==", "abc b", "==  =="]
    >>> malformed_tables(bad)
    [(0, 2)]
    """
    found = []
    i = 0
    while i < len(lines):
        if _BORDER.match(lines[i]):
            border = lines[i]
            end = next((j for j in range(i + 1, len(lines)) if lines[j] == border), None)
            if end is None:
                i += 1
                continue
            gaps = _gaps(border)
            body = [row for row in lines[i + 1 : end] if not _BORDER.match(row)]
            if any(k < len(row) and row[k] != " " for row in body for k in gaps):
                found.append((i, end))
            i = end + 1
        else:
            i += 1
    return found


def _repair(app, what, name, obj, options, lines) -> None:  # autodoc-process-docstring
    for first, last in reversed(malformed_tables(lines)):
        LOGGER.info(f"docstring_tables: {name}: malformed table shown as text", type="fgnl")
        block = ["::", ""] + ["    " + row for row in lines[first : last + 1]] + [""]
        lines[first : last + 1] = block


def setup(app):
    """Register the hook (Sphinx calls this)."""
    app.setup_extension("sphinx.ext.autodoc")
    app.connect("autodoc-process-docstring", _repair, priority=400)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
