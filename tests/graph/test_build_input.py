"""GroundingGraph.build and run_scenario: bad arguments are one-line errors, not tracebacks."""

from __future__ import annotations

import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.errors import BackendError, GraphError, ScenarioError
from factorgraph_nl.testing import corridor_world, sdc

GO = [sdc("go", "to", "the kitchen")]


def test_the_command_text_is_not_sdcs() -> None:
    with pytest.raises(GraphError, match=r"takes SDCs, not the command's text.*parse_command"):
        build_graph("Go to the kitchen.", corridor_world(), history=[2.0, 1.0])


@pytest.mark.parametrize(
    ("history", "said"), [("abc", "history must be"), ([1e6, 1e6], "off the map")]
)
def test_a_bad_robot_history(history, said) -> None:
    with pytest.raises(GraphError, match=said):
        build_graph(GO, corridor_world(), history=history)


@pytest.mark.parametrize(("kwargs", "error"), [
    ({"max_time": 0}, ScenarioError), ({"max_time": -1.0}, ScenarioError),
    ({"backend": "bfs"}, BackendError),
])  # fmt: skip
def test_run_scenario_checks_its_arguments_before_running(kwargs, error) -> None:
    from factorgraph_nl.sim.run import run_scenario
    from factorgraph_nl.sim.scenario import default_scenario

    with pytest.raises(error):
        run_scenario(default_scenario(), "Go to the kitchen.", **kwargs)
