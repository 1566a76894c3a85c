"""The controller's plan bookkeeping: restricting, continuing and driving plans (Alg. 2).

Kept apart from :mod:`factorgraph_nl.control.controller` so that module holds the loop and its
switching rules only.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.world.personal_space import PERSONAL


def _horizon_for(graph: GroundingGraph, roadmap: Any, longest: float) -> CandidateConfig | None:
    """A longer horizon when the best-matching landmark is beyond the graph's reach, or None.

    Candidates cover ``horizon_seconds`` of driving; a landmark farther along the roadmap
    than that (a person behind a wall, 35 m round) leaves every candidate short of it, and
    the plan that gets nearest as the crow flies can be a dead end. The horizon is
    stretched (up to ``longest`` seconds) so the route to that landmark fits, once per
    phase: the graph is rebuilt only when the active clauses change.
    """
    config = graph.config
    goals = {goal.label: goal for goal in graph.goals}
    here = graph.evidence.history[-1]
    needed = 0.0
    for factor in graph.factors:
        if factor.kind != "landmark":
            continue
        labels = graph.variables[factor.variables[0]].labels
        goal = goals.get(labels[int(np.argmax(graph.log_table(factor)))])
        if goal is None:
            continue
        try:
            route = roadmap.route(here, np.asarray(goal.point))
        except FgnlError:
            continue
        length = float(np.linalg.norm(np.diff(route, axis=0), axis=-1).sum())
        needed = max(needed, length / config.robot_speed + 2.0)
    if needed <= config.horizon_seconds:
        return None
    return dataclasses.replace(config, horizon_seconds=min(needed, longest))


def _likely_continuations(graph: GroundingGraph, margin: float) -> GroundingGraph:
    """Keep each person's continuations within ``margin`` nats of their most likely one.

    The person prior alone ranks them; planning jointly over every continuation lets the
    robot assume whatever future suits the command best (that the person chasing it will
    turn round). ``inf`` keeps them all (the paper's joint search).
    """
    if not math.isfinite(margin):
        return graph
    kept = {}
    for factor in graph.factors:
        if factor.kind != "prior" or factor.variables[0] == "robot_path":
            continue
        scores = graph.log_table(factor)
        keep = np.flatnonzero(scores >= scores.max() - margin)
        if len(keep) < len(scores):
            name = factor.variables[0]
            person = next(p for p in graph.evidence.person_paths if f"person_path[{p}]" == name)
            kept[person] = graph.paths(name).select(keep)
    return graph.with_candidates(people=kept) if kept else graph


def _restricted(graph: GroundingGraph, robot: Sequence[int]) -> GroundingGraph:
    """The graph over some robot candidates only, its tables sliced rather than recomputed.

    Slicing the already computed tables costs nothing; recomputing them (the verb
    features) would double the planning time.
    """
    robot = list(robot)
    restricted = graph.with_candidates(robot=graph.evidence.robot.select(robot))
    for factor in graph.factors:
        table = graph.log_table(factor)
        if "robot_path" in factor.variables:
            table = np.take(table, robot, axis=factor.variables.index("robot_path"))
        restricted._cache[factor.name] = table  # same evidence: the tables are exact
    return restricted


def _pieces(label: str) -> tuple[str, ...]:
    return () if label == "stay" else tuple(label.split(","))


def _continues(old: tuple[str, ...], new: tuple[str, ...]) -> bool:
    """Whether path ``new`` carries on along what is left of path ``old``.

    >>> _continues(("+1", "-2", "+3"), ("-2", "+3", "+4")), _continues(("+1",), ("-1",))
    (True, False)
    """
    if not old:
        return not new
    return any(new[: len(old) - j] == old[j:] for j in range(len(old)))


def _route(here: np.ndarray, plan: Any) -> np.ndarray:
    """The plan's path as a dense polyline from ``here`` (its pathlet pieces, in order).

    Only the plan itself is read: backends that grow their own paths plan over another
    candidate set than the controller's graph, so the plan's indices mean nothing there.

    >>> from types import SimpleNamespace as P
    >>> _route(np.zeros(2), P(robot_pieces=(), robot_states=np.ones((1, 2)))).tolist()
    [[0.0, 0.0], [1.0, 1.0]]
    """
    pieces = list(getattr(plan, "robot_pieces", ()))
    if not pieces:
        return np.vstack([here, np.asarray(plan.robot_states, dtype=float).reshape(-1, 2)])
    return np.vstack([here, *pieces])


#: How close the robot must come to the person it is to meet for the meeting to have
#: happened: within their personal zone (Hall's 1.2 m), the distance of a conversation.
#: The controller checks it every simulation step and ends the clause on that step.
MEET_RADIUS = PERSONAL


def met_in_history(robot: np.ndarray, person: np.ndarray, places: Sequence[Any] = ()) -> bool:
    """Whether the robot has met the person: some step within :data:`MEET_RADIUS` of them,
    inside every place in ``places`` at that step.

    ``robot`` and ``person`` are the two tracks (T, 2) since the clause began, one state
    per simulation step; ``places`` have ``contains(xy)``.

    Examples
    --------
    >>> from factorgraph_nl.world.places import Place
    >>> room = Place.from_polygon("room", [[0, 0], [4, 0], [4, 4], [0, 4]])
    >>> robot = np.array([[1.0, 1.0], [1.0, 1.0], [6.0, 1.0]])
    >>> walker = np.array([[5.0, 1.0], [2.0, 1.0], [6.5, 1.0]])
    >>> met_in_history(robot, walker), met_in_history(robot[[0, 2]], walker[[0, 2]], [room])
    (True, False)
    """
    n = min(len(robot), len(person))
    if n == 0:
        return False
    close = np.linalg.norm(robot[:n] - person[:n], axis=-1) <= MEET_RADIUS
    for place in places:
        close &= np.asarray(place.contains(robot[:n]), dtype=bool)
    return bool(close.any())
