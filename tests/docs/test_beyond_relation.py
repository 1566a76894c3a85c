"""The spatial-relation tutorial's example (docs/examples/beyond_relation.py), end to end."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.language import parse_command
from factorgraph_nl.models.registry import load_plugin, lookup, names, unregister
from factorgraph_nl.testing import corridor_world, exhaustive_argmin
from factorgraph_nl.world.entities import Region

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "docs" / "examples" / "beyond_relation.py"
SQUARE = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # centre (5, 0)
CONFIG = CandidateConfig(depth=3, max_paths=40, horizon_seconds=30, max_person_paths=1)


@pytest.fixture()
def beyond():
    load_plugin(str(EXAMPLE))
    yield lookup("relation", "beyond")
    unregister("relation", "beyond")


def _log_sigmoid(x: float) -> float:
    return -float(np.log1p(np.exp(-x)))


def test_the_plugin_registers_beyond_and_its_alias(beyond) -> None:
    assert "beyond" in names("relation")
    assert lookup("relation", "farther than").function is beyond.function


def test_scores_follow_the_documented_formula(beyond) -> None:
    paths = np.array(
        [
            [[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]],  # 10 m along the landmark's direction
            [[0.0, 0.0], [2.5, 0.0], [5.0, 0.0]],  # stops at the centre
            [[0.0, 0.0], [-5.0, 0.0], [-10.0, 0.0]],  # the other way
        ]
    )
    scores = beyond(paths, SQUARE)
    # farther = travelled - 5 m; cosine = +1, +1, -1 (by hand)
    expected = [
        _log_sigmoid((10 - 5 - 2) / 0.5) + _log_sigmoid((1 - 0.7) / 0.1),
        _log_sigmoid((5 - 5 - 2) / 0.5) + _log_sigmoid((1 - 0.7) / 0.1),
        _log_sigmoid((10 - 5 - 2) / 0.5) + _log_sigmoid((-1 - 0.7) / 0.1),
    ]
    np.testing.assert_allclose(scores, expected, rtol=1e-9)
    assert scores[0] > -0.2 > scores[1] and scores[0] > scores[2]


def _graph(command: str) -> GroundingGraph:
    return build_graph(
        parse_command(command), corridor_world(), history=[1.0, 1.0], candidates=CONFIG
    )


def _best_end_under_relation(graph: GroundingGraph) -> np.ndarray:
    """The end of the robot path the relation factor alone prefers (best over Φ)."""
    factor = next(f for f in graph.factors if f.kind == "relation")
    table = graph.log_table(factor)
    axis = factor.variables.index("robot_path")
    others = tuple(i for i in range(table.ndim) if i != axis)
    best = int(np.argmax(table.max(axis=others)))
    return graph.paths("robot_path").states[best, -1]


def test_the_relation_factor_prefers_paths_that_end_beyond(beyond) -> None:
    # The corridor runs along x from the office (x 0-4) to the kitchen (x 16-20); the lounge
    # is up the branch at x 9-11, y 4-6. Seen from x = 1, beyond the lounge is the far end
    # of the corridor; "to the lounge" ends in the branch.
    beyond_graph = _graph("Go beyond the lounge.")
    assert next(f for f in beyond_graph.factors if f.kind == "relation").family == "beyond"
    assert _best_end_under_relation(beyond_graph)[0] > 13.0
    to_end = _best_end_under_relation(_graph("Go to the lounge."))
    assert to_end[1] > 3.5 and 8.5 < to_end[0] < 11.5


def test_the_plan_scores_the_relation_with_the_family(beyond) -> None:
    graph = _graph("Go beyond the lounge.")
    plan = exhaustive_argmin(graph)
    assert 'relation "beyond"' in plan.explain()
    # log_sigmoid terms are <= 0, so the relation's cost is finite and not negative
    assert 0.0 <= plan.factor_costs["sdc0.relation"] < np.inf


def test_fgnl_compare_with_the_plugin() -> None:
    code = (
        "import sys; from factorgraph_nl.cli import main; "
        "sys.exit(main(['compare', 'Go beyond the kitchen.', '--backends', 'enumerate']))"
    )
    env = {**os.environ, "FGNL_PLUGINS": str(EXAMPLE)}
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "enumerate" in done.stdout and "kitchen" in done.stdout
    without = {k: v for k, v in os.environ.items() if k != "FGNL_PLUGINS"}
    builtin = subprocess.run(
        [sys.executable, "-c", code], env=without, capture_output=True, text=True
    )
    # without the plugin "beyond" is the built-in alias of "past"
    assert builtin.returncode == 0, builtin.stderr
    assert "kitchen" in builtin.stdout


def test_a_plugin_loaded_before_the_built_ins_shadows_the_alias() -> None:
    # A fresh process: the plugin is registered before anything loads the built-ins.
    code = (
        "from factorgraph_nl.models.registry import load_plugin, lookup, unregister; "
        f"load_plugin({str(EXAMPLE)!r}); "
        "print(lookup('relation', 'beyond').module); "
        "unregister('relation', 'beyond'); "
        "print(lookup('relation', 'beyond') is lookup('relation', 'past'))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    module, restored = done.stdout.split()
    assert module != "factorgraph_nl.models.learned" and "relations" not in module
    assert restored == "True"
