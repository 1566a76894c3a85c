"""The controller of Alg. 2 and one-shot planning: observations -> candidates -> graph -> plan.

- :func:`build_graph` / :func:`with_observations`: a command's grounding graph from the
  robot's history and the people seen (grounding, candidate paths, graph).
- :func:`solve`: the best plan of a graph by a named backend.
- :class:`Controller`: re-plans as observations come in and says what to drive.
"""

from factorgraph_nl.control.controller import Controller
from factorgraph_nl.control.controller_config import ControllerConfig, Outcome
from factorgraph_nl.control.graph_building import build_graph, observe, with_observations
from factorgraph_nl.control.planning import solve, solve_or_fallback

__all__ = [
    "Controller",
    "ControllerConfig",
    "Outcome",
    "build_graph",
    "observe",
    "solve",
    "solve_or_fallback",
    "with_observations",
]
