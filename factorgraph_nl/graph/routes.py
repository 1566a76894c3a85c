"""The factor of a route clause: "turn left", "take the second door on your right".

Which junction a turn may happen at, which opening is the second on the right, how far the
hall runs: all of that is grounded from the robot's history and the map when the candidate
paths are made (:mod:`factorgraph_nl.candidates.routes`), and arrives in the evidence as one
scorer per route clause (``Evidence.routes``). The factor reads it: one log-potential per
robot candidate path. A route factor is a relation factor (the relation of a path to the
route the words describe) whose landmark is the route itself, so it has no landmark or
segment variable.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.graph.factors import Factor

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = ["RouteFactor"]


@dataclass(frozen=True)
class RouteFactor(Factor):
    """p(route_k | robot path): the route clause's scores of every robot candidate.

    Examples
    --------
    >>> import numpy as np
    >>> from factorgraph_nl.control import build_graph
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.world.path_config import CandidateConfig
    >>> g = build_graph([sdc("go", "down", "the hall")], corridor_world(), history=[2.0, 1.0],
    ...                 candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
    >>> route = next(f for f in g.factors if f.name == "sdc0.route")
    >>> route.variables, route.label
    (('robot_path',), 'relation "go down the hall"')
    >>> table = g.log_table(route)
    >>> bool(table[g.variables["robot_path"].labels.index("stay")] < table.max())
    True
    """

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        scorer = graph.evidence.routes.get(self.sdc)
        robot = graph.paths("robot_path")
        if scorer is None:  # evidence made without route scores: the factor is neutral
            return np.zeros(len(robot.labels))
        return np.asarray(scorer.scores(robot), dtype=float)
