"""The controller's side of yielding (:mod:`factorgraph_nl.candidates.yield_paths`): one object per
run.

:class:`Yielder` finds "avoid X | to L" in the active clauses' graph, works out the reference
route once per phase, and adds the oncoming future and the yield candidates at every
re-plan (for a person who is not oncoming, the ways round and waits are timed against their
own most likely walk, so that a robot whose way is now clear is not left with only a way
round that meets them); when the soonest safe wait ends beyond the horizon it asks for a
longer one, which the controller builds with :func:`stretched` (and keeps for the rest of
the phase, as it keeps a horizon stretched for a far landmark).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from factorgraph_nl.candidates.yield_paths import (
    ONCOMING,
    YIELD_PREFIX,
    oncoming_walk,
    yield_candidates,
)
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.world.paths import PathSet

__all__ = ["Yielder", "stretched"]


def _best(graph: Any, variable: str) -> Any:
    """The entity the landmark factor of ``variable`` matches best, or None."""
    for factor in graph.factors:
        if factor.kind == "landmark" and factor.variables[0] == variable:
            labels = graph.variables[variable].labels
            return graph.entities[labels[int(np.argmax(graph.log_table(factor)))]]
    return None


def _task(graph: Any) -> tuple[str, Any] | None:
    """(avoided person's name, destination goal) when the graph is "avoid X | to L", else None."""
    from factorgraph_nl.candidates.comes_along import evades_landmark

    evading = [k for k, sdc in enumerate(graph.sdcs) if evades_landmark(sdc.verb_name)]
    places = [k for k, sdc in enumerate(graph.sdcs) if sdc.verb is None and sdc.relation_name]
    if not evading or not places:  # most commands: nothing to look up
        return None
    person = destination = None
    for k in (*evading, *places):
        variable = f"landmark[{k}]"
        entity = _best(graph, variable) if variable in graph.variables else None
        if entity is not None and entity.kind == "person" and k in evading:
            person = entity.name
        elif entity is not None and entity.kind == "place" and k in places:
            destination = entity.label
    if person is None or destination is None or f"person_path[{person}]" not in graph.variables:
        return None
    goal = next((g for g in graph.goals if g.label == destination), None)
    return None if goal is None else (person, goal)


def _own_walk(graph: Any, variable: str, steps: int) -> np.ndarray | None:
    """The person's most likely continuation of their own (F, 2), standing at its end
    up to ``steps`` states; None when they have none (only robot-dependent futures)."""
    from factorgraph_nl.candidates.comes_along import ROBOT_DEPENDENT

    paths = graph.paths(variable)
    for factor in graph.factors:
        if factor.kind == "prior" and factor.variables[0] == variable:
            scores = np.asarray(graph.log_table(factor), dtype=float).copy()
            break
    else:
        return None
    for k, label in enumerate(paths.labels):
        if label in ROBOT_DEPENDENT or label == ONCOMING:
            scores[k] = -np.inf
    if not np.isfinite(scores.max()):
        return None
    future = paths.states[int(np.argmax(scores)), paths.history_steps :]
    if len(future) < steps:
        future = np.vstack([future, np.repeat(future[-1:], steps - len(future), axis=0)])
    return future[:steps]


class Yielder:
    """The controller's side of yielding: reference routes per task, candidates per re-plan.

    ``max_horizon`` (seconds) is how far ahead yield plans are timed; when the soonest safe
    one arrives beyond the graph's horizon, :meth:`augment` asks for a longer one
    (:attr:`wanted`, seconds), so that a wait for a slow walker can be planned at all.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> Yielder().augment(g, key=(0, 0), driving=()) is g  # no "avoid X | to L" in it
    True
    """

    def __init__(self, max_horizon: float = 60.0) -> None:
        self.max_horizon = max_horizon
        self.wanted: float | None = None
        self._reference: dict[tuple, np.ndarray] = {}

    def augment(self, graph: Any, *, key: tuple, driving: tuple[str, ...]) -> Any:
        """``graph`` with the oncoming future and yield candidates, when they apply.

        ``key`` names the controller's phase (the reference route is worked out once per
        phase, from where the robot was); ``driving`` is the label pieces of the plan being
        driven (its spot is kept while still safe). Sets :attr:`wanted`.

        Examples
        --------
        Someone walks west down the corridor towards a robot told to avoid them on its way
        east to the kitchen: their oncoming walk joins the person's candidate futures.

        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> from factorgraph_nl.graph.grounding_graph import GroundingGraph
        >>> from factorgraph_nl.control import build_graph
        >>> from factorgraph_nl.candidates.breadth_first import CandidateConfig
        >>> from factorgraph_nl.candidates.yield_paths import ONCOMING
        >>> g = build_graph(
        ...     [sdc("avoid", None, "the person"), sdc(None, "to", "kitchen")], corridor_world(),
        ...     history=[[5.0, 1.0], [6.0, 1.0], [7.0, 1.0], [8.0, 1.0]],
        ...     people={"person": [[18.0, 1.0], [17.2, 1.0], [16.4, 1.0], [15.6, 1.0]]},
        ...     candidates=CandidateConfig(depth=3, max_paths=20, horizon_seconds=20))
        >>> yielder = Yielder()
        >>> augmented = yielder.augment(g, key=(0, 1), driving=())
        >>> ONCOMING in g.variables["person_path[person]"].labels
        False
        >>> augmented.variables["person_path[person]"].labels[-1] == ONCOMING
        True
        >>> yielder.augment(augmented, key=(0, 1), driving=()) is augmented  # done already
        True
        """
        self.wanted = None
        task = _task(graph)
        if task is None:
            return graph
        name, goal = task
        world = graph.world
        history = graph.evidence.history
        point = np.asarray(goal.point, dtype=float)
        ref_key = (key, name, goal.label)
        if ref_key not in self._reference:
            try:
                self._reference[ref_key] = world.roadmap.route(history[0], point)
            except FgnlError:
                self._reference[ref_key] = np.vstack([history[0], point])
        variable = f"person_path[{name}]"
        paths = graph.paths(variable)
        config = graph.config
        steps = config.future_steps
        longest = max(steps, round(self.max_horizon / config.dt))
        track = paths.states[0, : paths.history_steps]
        future = oncoming_walk(
            self._reference[ref_key],
            track,
            dt=config.dt,
            future_steps=longest,
            route=world.roadmap.route,
        )
        if ONCOMING in paths.labels or any(
            label.startswith(YIELD_PREFIX) for label in graph.evidence.robot.labels
        ):
            return graph  # augmented already
        people = None
        if future is not None:
            oncoming = PathSet.from_states(
                track,
                future[None, :steps],
                dt=config.dt,
                labels=(ONCOMING,),
                depth=paths.depth,
                segment_points=config.segment_points,
            )
            people = {name: paths.concat(oncoming)}
        else:
            # Not coming down our way: the ways round are timed against their own most
            # likely walk (someone who turned off may be walking the other way round).
            future = _own_walk(graph, variable, longest)
        if future is None:
            return graph
        robot = graph.evidence.robot
        keep = tuple(
            int(p[len(YIELD_PREFIX) :])
            for p in driving
            if p.startswith(YIELD_PREFIX) and p[len(YIELD_PREFIX) :].isdigit()
        )
        found = yield_candidates(
            world.roadmap,
            history,
            point,
            future,
            dt=config.dt,
            speed=config.robot_speed,
            future_steps=steps,
            depth=robot.depth,
            segment_points=config.segment_points,
            keep=keep,
        )
        if found.arrival is not None and found.arrival > steps:
            self.wanted = min((found.arrival + 2) * config.dt, self.max_horizon)
        if found.paths is not None:
            robot = robot.concat(found.paths)
        elif people is None:
            return graph
        return graph.with_candidates(robot=robot, people=people)


def stretched(graph: Any, seconds: float) -> Any:
    """``graph`` built again over a ``seconds`` horizon (same clauses and evidence).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.graph.grounding_graph import GroundingGraph
    >>> from factorgraph_nl.control import build_graph
    >>> from factorgraph_nl.candidates.breadth_first import CandidateConfig
    >>> g = build_graph([sdc("go", "to", "kitchen")], corridor_world(),
    ...     history=[2.0, 1.0], candidates=CandidateConfig(max_paths=20, horizon_seconds=8))
    >>> stretched(g, 12.0).config.horizon_seconds
    12.0
    """
    import dataclasses
    import warnings

    from factorgraph_nl.control.graph_building import build_graph

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the phrases were checked when it was first built
        return build_graph(
            graph.sdcs,
            graph.world,
            history=graph.evidence.history,
            people=graph.evidence.people,
            candidates=dataclasses.replace(graph.config, horizon_seconds=seconds),
            command=graph.title,
        )
