"""render(): suffixes, engines, graphviz fallback, atomic writes and deterministic pictures."""

from __future__ import annotations

import os
import stat
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.errors import FgnlError, GraphError
from factorgraph_nl.graph.spec import GraphSpec, SpecEdge, SpecNode
from factorgraph_nl.render import factor_graph as render_module
from factorgraph_nl.render.factor_graph import render
from factorgraph_nl.render.style import FACTOR_COLOURS

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _fake_dot(folder: Path, script: str) -> str:
    path = folder / "dot"
    path.write_text("#!/bin/sh\n" + script + "\n")
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return str(path)


@pytest.fixture
def no_graphviz(monkeypatch):
    monkeypatch.setattr(render_module.shutil, "which", lambda name: None)


def test_dot_suffix_writes_the_dot_text(tmp_path, three_sdc_spec) -> None:
    result = render(three_sdc_spec, tmp_path / "g.dot")
    assert result.engine == "dot-text"
    assert (tmp_path / "g.dot").read_text(encoding="utf-8") == render_module.to_dot(three_sdc_spec)


@pytest.mark.parametrize("name", ["g.jpg", "g.pdf", "g", "g.svg.bak"])
def test_unknown_suffix_is_one_line_listing_the_valid_ones(tmp_path, three_sdc_spec, name):
    with pytest.raises(FgnlError, match=r"valid choices: \.dot, \.png, \.svg") as info:
        render(three_sdc_spec, tmp_path / name)
    assert "\n" not in str(info.value)
    assert list(tmp_path.iterdir()) == []


def test_matplotlib_png_is_drawn_with_the_kind_colours(tmp_path, three_sdc_spec, no_graphviz):
    import matplotlib.image

    result = render(three_sdc_spec, tmp_path / "g.png")
    assert result.engine == "matplotlib" and result.note == ""
    data = (tmp_path / "g.png").read_bytes()
    assert data.startswith(PNG_MAGIC)
    pixels = matplotlib.image.imread(tmp_path / "g.png")[..., :3]
    height, width = pixels.shape[:2]
    assert width > height  # three SDC blocks side by side
    present = {node.kind for node in three_sdc_spec.factors}
    assert present >= {"figure", "verb", "relation", "landmark", "prior"}
    for kind, colour in FACTOR_COLOURS.items():
        if kind not in present:
            continue  # a condition factor only where a clause has a condition
        rgb = np.array([int(colour[i : i + 2], 16) for i in (1, 3, 5)]) / 255
        close = np.all(np.abs(pixels - rgb) < 2 / 255, axis=-1)
        assert close.sum() > 500, f"no {kind} factor box in the picture"


def test_matplotlib_svg_is_well_formed_xml(tmp_path, three_sdc_spec, no_graphviz) -> None:
    render(three_sdc_spec, tmp_path / "g.svg")
    root = ET.parse(tmp_path / "g.svg").getroot()
    assert root.tag.endswith("svg")


@pytest.mark.parametrize("suffix", [".png", ".svg"])
def test_pictures_are_byte_for_byte_deterministic(tmp_path, three_sdc_spec, suffix):
    first = render(three_sdc_spec, tmp_path / f"a{suffix}", engine="matplotlib")
    second = render(three_sdc_spec, tmp_path / f"b{suffix}", engine="matplotlib")
    assert first.path.read_bytes() == second.path.read_bytes()


def test_graphviz_is_used_when_found(tmp_path, monkeypatch, three_sdc_spec) -> None:
    # a stand-in 'dot' that records its arguments and echoes a tiny SVG
    fake = _fake_dot(tmp_path, f'echo "$@" > {tmp_path}/args; cat > /dev/null; echo "<svg/>"')
    monkeypatch.setattr(render_module.shutil, "which", lambda name: fake)
    out = tmp_path / "out"
    out.mkdir()
    result = render(three_sdc_spec, out / "g.svg")
    assert result.engine == "graphviz"
    assert (out / "g.svg").read_text().strip() == "<svg/>"
    assert (tmp_path / "args").read_text().split() == ["-Tsvg"]


def test_graphviz_failure_falls_back_to_matplotlib_and_says_so(tmp_path, monkeypatch, spec):
    fake = _fake_dot(tmp_path, "echo 'Error: syntax' >&2; exit 1")
    monkeypatch.setattr(render_module.shutil, "which", lambda name: fake)
    result = render(spec, tmp_path / "g.png")
    assert result.engine == "matplotlib"
    assert "graphviz exited with status 1: Error: syntax" in result.note
    assert "matplotlib instead" in result.note
    assert (tmp_path / "g.png").read_bytes().startswith(PNG_MAGIC)


def test_graphviz_insisted_on_but_failing_leaves_no_file(tmp_path, monkeypatch, spec) -> None:
    fake = _fake_dot(tmp_path, "exit 3")
    monkeypatch.setattr(render_module.shutil, "which", lambda name: fake)
    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(FgnlError, match="graphviz exited with status 3"):
        render(spec, out / "g.svg", engine="graphviz")
    assert list(out.iterdir()) == []


def test_graphviz_insisted_on_but_missing(tmp_path, spec, no_graphviz) -> None:
    with pytest.raises(FgnlError, match=r"needs graphviz.s .dot. program on PATH"):
        render(spec, tmp_path / "g.svg", engine="graphviz")
    with pytest.raises(FgnlError, match="valid choices: auto, graphviz, matplotlib"):
        render(spec, tmp_path / "g.svg", engine="neato")


def test_unwritable_targets_leave_nothing_behind(tmp_path, spec) -> None:
    with pytest.raises(FgnlError, match="output folder does not exist"):
        render(spec, tmp_path / "missing" / "g.svg")
    (tmp_path / "taken.dot").mkdir()
    with pytest.raises(FgnlError, match="cannot write output file"):
        render(spec, tmp_path / "taken.dot")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken.dot"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root can write anywhere")
def test_read_only_folder(tmp_path, three_sdc_spec) -> None:
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        with pytest.raises(FgnlError, match="cannot write output file"):
            render(three_sdc_spec, folder / "g.dot")
    finally:
        folder.chmod(0o700)


def test_invalid_spec_writes_nothing(tmp_path) -> None:
    bad = GraphSpec("t", [SpecNode("f", "factor", "verb", "go", sdc=0)], [SpecEdge("f", "x")])
    with pytest.raises(GraphError):
        render(bad, tmp_path / "g.png", engine="matplotlib")
    assert list(tmp_path.iterdir()) == []
