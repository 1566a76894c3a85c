"""Render a factor graph: spec -> DOT text, SVG or PNG.

A :class:`~factorgraph_nl.graph.grounding_graph.GroundingGraph` becomes a plain
:class:`~factorgraph_nl.graph.spec.GraphSpec` (``graph.to_spec()``), and this module turns the spec
into a file chosen by its suffix:

- ``.dot``: DOT text (:func:`to_dot`), readable, and drawable by graphviz;
- ``.svg`` / ``.png``: a picture. When the graphviz ``dot`` program is on ``PATH`` it lays the
  graph out; otherwise (or if it fails) matplotlib draws it with a deterministic layered
  layout (:mod:`factorgraph_nl.render.matplotlib_graph`), so graphviz is never required.

Every file is written atomically: on any error no output file is left behind.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.fileio.outputs import atomic_output
from factorgraph_nl.graph.spec import GraphSpec
from factorgraph_nl.render.dot import to_dot

__all__ = ["ENGINES", "SUFFIXES", "Rendered", "graphviz_available", "render", "to_dot"]

#: Output suffixes :func:`render` understands.
SUFFIXES: tuple[str, ...] = (".dot", ".png", ".svg")
#: Layout engines: ``auto`` uses graphviz when present, else matplotlib.
ENGINES: tuple[str, ...] = ("auto", "graphviz", "matplotlib")
GRAPHVIZ_TIMEOUT = 30.0  # seconds; dot takes well under one on these small graphs


@dataclass(frozen=True)
class Rendered:
    """What :func:`render` wrote and how.

    Attributes
    ----------
    path : pathlib.Path
        The file written.
    engine : str
        ``"dot-text"``, ``"graphviz"`` or ``"matplotlib"``.
    note : str
        Why matplotlib was used although graphviz was asked for or found, else ``""``.

    Examples
    --------
    >>> Rendered(Path("g.dot"), "dot-text").note
    ''
    """

    path: Path
    engine: str
    note: str = ""


def graphviz_available() -> bool:
    """Whether the graphviz ``dot`` program is on ``PATH``.

    Examples
    --------
    >>> isinstance(graphviz_available(), bool)
    True
    """
    return shutil.which("dot") is not None


def _run_graphviz(dot_text: str, fmt: str, target: Path) -> str:
    """Lay out with ``dot``; return ``""`` on success, else why it failed."""
    program = shutil.which("dot")
    if program is None:
        return "graphviz 'dot' is not on PATH"
    command = [program, f"-T{fmt}", "-Gdpi=150"] if fmt == "png" else [program, f"-T{fmt}"]
    try:
        done = subprocess.run(
            command,
            input=dot_text.encode("utf-8"),
            capture_output=True,
            timeout=GRAPHVIZ_TIMEOUT,
            check=False,
        )
    except (OSError, subprocess.SubprocessError) as err:
        return f"graphviz failed ({type(err).__name__}: {err})"
    if done.returncode != 0 or not done.stdout:
        message = done.stderr.decode("utf-8", "replace").strip().splitlines()
        return f"graphviz exited with status {done.returncode}: {' '.join(message)[:200]}"
    target.write_bytes(done.stdout)
    return ""


def render(spec: GraphSpec, out_path: str | os.PathLike[str], *, engine: str = "auto") -> Rendered:
    """Write a spec to ``out_path`` as DOT text, SVG or PNG, chosen by the suffix.

    Parameters
    ----------
    spec : GraphSpec
        Validated before anything is written.
    out_path : path-like
        Ends in ``.dot``, ``.svg`` or ``.png``.
    engine : {"auto", "graphviz", "matplotlib"}
        For pictures: ``auto`` uses graphviz when its ``dot`` program is on ``PATH`` and falls
        back to matplotlib if it fails; ``graphviz`` insists on it (an error if missing);
        ``matplotlib`` never uses it. Ignored for ``.dot``.

    Returns
    -------
    Rendered
        The path, the engine used and a note when graphviz fell back to matplotlib.

    Raises
    ------
    FgnlError
        On an unknown suffix or engine, an invalid spec or an unwritable path; no file is
        left behind.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from factorgraph_nl.graph.spec import SpecEdge, SpecNode
    >>> spec = GraphSpec("Go.", [SpecNode("r", "variable", "state", "r_{1:T}"),
    ...                          SpecNode("verb[0]", "factor", "verb", "go", sdc=0)],
    ...                  [SpecEdge("verb[0]", "r")])
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> render(spec, folder / "g.dot").engine
    'dot-text'
    >>> render(spec, folder / "g.svg", engine="matplotlib").engine
    'matplotlib'
    >>> render(spec, folder / "g.jpg")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: unsupported output suffix '.jpg'; valid choices: .dot, ...
    """
    target = Path(out_path)
    suffix = target.suffix.lower()
    if suffix not in SUFFIXES:
        raise FgnlError(
            "unsupported output suffix",
            value=suffix or target.name,
            choices=SUFFIXES,
            fix="name the output FILE.svg, FILE.png or FILE.dot",
        )
    if engine not in ENGINES:
        raise FgnlError(
            "unknown rendering engine", value=engine, choices=ENGINES, fix="pass a valid engine"
        )
    if engine == "graphviz" and suffix != ".dot" and not graphviz_available():
        raise FgnlError(
            "the graphviz engine needs graphviz's 'dot' program on PATH",
            fix="install graphviz, or use the auto or matplotlib engine",
        )
    spec.validate()
    dot_text = to_dot(spec)
    try:
        with atomic_output(target) as tmp:
            if suffix == ".dot":
                tmp.write_text(dot_text, encoding="utf-8")
                return Rendered(target, "dot-text")
            fmt = suffix.lstrip(".")
            note = ""
            if engine in ("auto", "graphviz") and graphviz_available():
                note = _run_graphviz(dot_text, fmt, tmp)
                if not note:
                    return Rendered(target, "graphviz")
                if engine == "graphviz":
                    raise FgnlError(note, fix="fix the graphviz installation or use matplotlib")
                note += "; drew it with matplotlib instead"
            from factorgraph_nl.render.matplotlib_graph import draw_matplotlib

            draw_matplotlib(spec, tmp, fmt=fmt)
            return Rendered(target, "matplotlib", note)
    except OSError as err:
        raise FgnlError(
            "cannot write output file",
            value=str(target),
            fix=f"choose a writable --out path ({err.strerror or type(err).__name__})",
        ) from err
