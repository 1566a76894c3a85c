"""Scoring candidates whose states depend on another mover's candidates.

A person's robot-dependent column (they come along once collected, or pursue the robot)
pairs row-wise with ``robot_path``: each robot candidate gives them other states. The
robot's trail row behind a followed person pairs column-wise with that person's
continuations. The candidate set says which candidates these are and how their states
follow (:class:`~factorgraph_nl.graph.evidence.Coupling`); this module looks them up for
the factors and caches the states per graph.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["robot_dependent_column", "robot_dependent_row", "trail_row"]


def _cached(graph: Any, key: tuple, make) -> Any:
    scratch = getattr(graph, "_scratch", None)
    if scratch is not None and key in scratch:
        return scratch[key]
    found = make()
    if scratch is not None and found is not None:
        scratch[key] = found
    return found


def robot_dependent_column(graph: Any, variable: str | None) -> tuple[int, np.ndarray] | None:
    """The robot-dependent column of a person's state variable and its (N_robot, T, 2) states.

    None when ``variable`` is not a person's or has no such candidate. Cached per graph.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> robot_dependent_column(example_graph(), "person_path[person]") is None
    True
    """
    found = _coupling(graph, variable)
    if found is None:
        return None
    coupling, paths = found

    def make() -> tuple[int, np.ndarray]:
        states = coupling.states(graph.paths("robot_path"), paths)
        return paths.labels.index(coupling.label), states

    return _cached(graph, ("comes along", variable), make)


def _coupling(graph: Any, variable: str | None) -> tuple[Any, Any] | None:
    """(coupling, person paths) of a person variable with a robot-dependent candidate."""
    if variable is None or variable == "robot_path" or graph._evidence is None:
        return None
    coupling = graph.evidence.person_couplings.get(variable)
    if coupling is None:
        return None
    paths = graph.paths(variable)
    return None if coupling.label not in paths.labels else (coupling, paths)


def robot_dependent_row(
    graph: Any, variable: str | None, row: int
) -> tuple[int, np.ndarray] | None:
    """The robot-dependent column of a person's state variable and its (T, 2) states for
    robot candidate ``row`` only.

    The graph's cached column when it has one; otherwise that row alone is computed (a plan
    reads its own row: computing every robot candidate's would cost a whole column).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> robot_dependent_row(example_graph(), "person_path[person]", 0) is None
    True
    """
    found = _coupling(graph, variable)
    if found is None:
        return None
    coupling, paths = found
    scratch = getattr(graph, "_scratch", None)
    key = ("comes along", variable)
    if scratch is not None and key in scratch:
        column, states = scratch[key]
        return column, states[row]
    states = coupling.states(graph.paths("robot_path").select([row]), paths)
    return paths.labels.index(coupling.label), states[0]


def trail_row(graph: Any, variable: str | None) -> tuple[int, np.ndarray] | None:
    """The robot's trail row behind the person of ``variable`` and its states against each
    of that person's continuations, (N_person, T, 2); None when there is no such row.

    Cached per graph.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> trail_row(example_graph(), "person_path[person]") is None  # the person stands
    True
    """
    if variable is None or variable == "robot_path" or graph._evidence is None:
        return None
    coupling = graph.evidence.trail_couplings.get(variable)
    robot = graph.paths("robot_path")
    if coupling is None or coupling.label not in robot.labels:
        return None

    def make() -> tuple[int, np.ndarray] | None:
        states = coupling.states(robot, graph.paths(variable))
        return None if states is None else (robot.labels.index(coupling.label), states)

    return _cached(graph, ("trail", variable), make)
