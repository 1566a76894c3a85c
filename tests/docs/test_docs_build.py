"""The docs' own Sphinx directives (docs/_ext), on a tiny project built with -W.

The full docs build (every page, the API reference, the results page) runs in ``.ci/run``
with ``-W``: it takes minutes, because it runs the closed loop, the benchmark and the ROC
curves, so it is not repeated here. These tests build a one-page project that uses each
directive of ``docs/_ext/fgnl_docs.py`` in a few seconds, and check what each produces,
including that a failing block fails a ``-W`` build and that missing code degrades to a
"not built yet" note.
"""

from __future__ import annotations

import io
import sys
from pathlib import Path

import pytest

pytest.importorskip("sphinx")
pytest.importorskip("myst_parser")

from sphinx.application import Sphinx
from sphinx.util.docutils import docutils_namespace

DOCS = Path(__file__).resolve().parents[2] / "docs"
CONF = """
import sys
sys.path.insert(0, {ext!r})
extensions = ["myst_parser", "fgnl_docs", "docstring_tables"]
exclude_patterns = ["_build", "_generated"]
"""


def _build(tmp_path: Path, page: str) -> tuple[str, str, Path]:
    source = tmp_path / "docs"
    source.mkdir()
    (source / "conf.py").write_text(CONF.format(ext=str(DOCS / "_ext")))
    (source / "index.md").write_text(page)
    out = tmp_path / "html"
    warnings = io.StringIO()
    with docutils_namespace():  # each build registers its nodes afresh
        app = Sphinx(
            str(source),
            str(source),
            str(out),
            str(tmp_path / "doctrees"),
            "html",
            status=io.StringIO(),
            warning=warnings,
            freshenv=True,
            warningiserror=False,
        )
        app.build()
    return (out / "index.html").read_text(), warnings.getvalue(), source


def test_each_directive_runs_at_build_time(tmp_path) -> None:
    page = """# Page

```{fgnl-cli} parse "Go to the kitchen." --json
```

```{fgnl-file} note.txt
written by the build
```

```{fgnl-exec}
print(open("note.txt").read().upper())
```

```{fgnl-exec}
:output: markdown
print("| a | b |")
print("|---|---|")
print("| 1 | 2 |")
```

```{factor-graph}
Go to the kitchen.
```
"""
    html, warnings, source = _build(tmp_path, page)
    assert "WARNING" not in warnings, warnings
    # what fgnl parse printed (the parse --json form), not what the page said
    assert "&quot;relation&quot;: &quot;to&quot;" in html or '"relation": "to"' in html
    assert "WRITTEN BY THE BUILD" in html
    assert "<table" in html and "<td><p>2</p></td>" in html
    pictures = list((source / "_generated" / "index").glob("factor-graph-*.png"))
    assert len(pictures) == 1 and pictures[0].read_bytes()[:4] == b"\x89PNG"
    assert "1 SDC(s)" in html


def test_missing_code_degrades_to_a_note(tmp_path) -> None:
    page = """# Page

```{fgnl-cli} no-such-command --quick
```

```{fgnl-exec}
:requires: factorgraph_nl.no_such_module
print("never run")
```

```{fgnl-exec}
:requires: os.path:no_such_function
print("never run")
```
"""
    html, warnings, _ = _build(tmp_path, page)
    assert "WARNING" not in warnings, warnings
    assert html.count("Not built yet") == 3
    assert "factorgraph_nl._cli.no-such-command" in html
    assert "never run" not in html.replace('print("never run")', "")


def test_a_failing_block_is_a_warning(tmp_path) -> None:
    page = """# Page

```{fgnl-exec}
raise ValueError("broken example")
```

```{fgnl-cli} parse ""
```

```{fgnl-exec}
:figure: nothing.png
x = 1
```
"""
    _, warnings, _ = _build(tmp_path, page)
    assert "broken example" in warnings
    assert "exited 2, expected [0]" in warnings
    assert "did not write the figure 'nothing.png'" in warnings


def test_malformed_docstring_tables_are_found() -> None:
    sys.path.insert(0, str(DOCS / "_ext"))
    try:
        from docstring_tables import malformed_tables
    finally:
        sys.path.remove(str(DOCS / "_ext"))
    lines = [
        "Intro",
        "",
        "===  ====",
        "``long``  x",
        "===  ====",
        "",
        "===  ====",
        "a    b",
        "===  ====",
    ]
    assert malformed_tables(lines) == [(2, 4)]


def test_the_extensions_docstring_examples() -> None:
    import doctest

    sys.path.insert(0, str(DOCS / "_ext"))
    try:
        import docstring_tables
        import fgnl_docs
    finally:
        sys.path.remove(str(DOCS / "_ext"))
    for module in (fgnl_docs, docstring_tables):
        result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
        assert result.failed == 0 and result.attempted > 0, module.__name__
