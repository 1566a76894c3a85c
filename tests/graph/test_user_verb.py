"""A verb declared outside the package (docs/examples/approach_verb.py), end to end."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.models.registry import load_plugin, lookup, names, unregister
from factorgraph_nl.sdc import SDC, Phrase
from factorgraph_nl.testing import corridor_world, exhaustive_argmin

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "docs" / "examples" / "approach_verb.py"
# What the parser gives for "Approach the person.": lemma "approach", normalised to "meet".
APPROACH = SDC(
    verb=Phrase("Approach", 0, 8),
    landmark=Phrase("the person", 9, 19),
    verb_lemma="approach",
    verb_name="meet",
)


@pytest.fixture()
def plugin():
    load_plugin(str(EXAMPLE))
    yield lookup("verb", "approach")
    unregister("verb", "approach")


def test_the_plugin_registers_approach(plugin) -> None:
    assert "approach" in names("verb")
    assert plugin.function.__code__.co_filename == str(EXAMPLE)
    load_plugin(str(EXAMPLE))  # loading twice is harmless


def test_approach_scores_by_hand(plugin) -> None:
    person = np.zeros((2, 3, 2))
    closer = np.array([[5.0, 0], [3, 0], [1, 0]])
    away = np.array([[5.0, 0], [6, 0], [7, 0]])
    scores = plugin(np.stack([closer, away]), person, history_steps=1, dt=1.0)
    # closer ends 1 m off: 0; away ends 7 m off (5 beyond 2 m) and 2 m farther than now
    assert scores.tolist() == [0.0, -7.0]


def test_graph_uses_the_user_verb_and_plans_with_it(plugin) -> None:
    world = corridor_world()
    config = CandidateConfig(depth=3, max_paths=30, horizon_seconds=20, max_person_paths=3)
    graph = build_graph(
        [APPROACH],
        world,
        history=[2.0, 1.0],
        people={"person": [[15.0, 1.0]]},
        candidates=config,
    )
    verb = next(f for f in graph.factors if f.kind == "verb")
    assert verb.family == "approach"
    plan = exhaustive_argmin(graph)
    gap = np.linalg.norm(plan.robot_states[-1] - plan.people_states["person"][-1])
    assert gap <= 2.0
    assert "approach" in plan.explain().lower()


def test_without_the_plugin_the_parser_verb_is_used() -> None:
    unregister("verb", "approach")
    graph = build_graph(
        [APPROACH],
        corridor_world(),
        history=[2.0, 1.0],
        people={"person": [[15.0, 1.0]]},
        candidates=CandidateConfig(depth=1, max_paths=5, horizon_seconds=5),
    )
    assert next(f for f in graph.factors if f.kind == "verb").family == "meet"


def test_fgnl_graph_with_the_plugin(tmp_path) -> None:
    out = tmp_path / "approach.dot"
    env = {**os.environ, "FGNL_PLUGINS": str(EXAMPLE)}
    code = (
        "import sys; from factorgraph_nl.cli import main; "
        f"sys.exit(main(['graph', 'Approach the person.', '--out', {str(out)!r}]))"
    )
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    text = out.read_text()
    assert "Approach" in text or "approach" in text
    from factorgraph_nl.sim.first_step import first_step_graph  # the same graph, in-process

    load_plugin(str(EXAMPLE))
    try:
        graph = first_step_graph("Approach the person.")
        assert next(f for f in graph.factors if f.kind == "verb").family == "approach"
    finally:
        unregister("verb", "approach")


def test_the_tutorial_python_snippet_runs(monkeypatch, capsys) -> None:
    import re

    text = (ROOT / "docs" / "tutorial_new_verb.md").read_text()
    snippet = next(b for b in re.findall(r"```python\n(.*?)```", text, re.S) if "load_plugin" in b)
    monkeypatch.chdir(ROOT)
    try:
        exec(compile(snippet, "tutorial_new_verb.md", "exec"), {})
    finally:
        unregister("verb", "approach")
    out = capsys.readouterr().out
    assert 'verb "approach"' in out and out.strip().splitlines()[-1].startswith("total")
