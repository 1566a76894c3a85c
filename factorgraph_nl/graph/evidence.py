"""What a grounding graph observed: the robot's history, the people, the candidate paths.

The candidate paths arrive as data (:mod:`factorgraph_nl.candidates` makes them). A few
candidates' states depend on another mover's path: a person who comes along with (or
pursues) the robot, and the robot's trail behind a person it follows. Such a candidate
carries a :class:`Coupling` that says how; :mod:`factorgraph_nl.graph.couplings` scores
them. The graph never needs to know how any candidate was made.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Protocol

import numpy as np

from factorgraph_nl.errors import GraphError
from factorgraph_nl.world.entities import PersonObservation
from factorgraph_nl.world.paths import PathSet
from factorgraph_nl.world.personal_space import PersonalSpace

__all__ = ["Coupling", "Evidence", "history_array"]


class Coupling(Protocol):
    """The states of a candidate that follow from another mover's candidates.

    ``label`` names the coupled candidate (a column of a person's paths, or a row of the
    robot's); :meth:`states` gives its states against each candidate of the other mover:
    (N_robot, T, 2) for a person's column, (N_person, T, 2) for the robot's row, or None
    when it cannot be made.

    Examples
    --------
    >>> class Still:
    ...     label = "still"
    ...     def states(self, robot, person):
    ...         return np.zeros((len(robot), robot.states.shape[1], 2))
    >>> isinstance(Still().label, str)
    True
    """

    label: str

    def states(self, robot: PathSet, person: PathSet) -> np.ndarray | None:
        """The coupled candidate's states against each of the other mover's candidates.

        Examples
        --------
        >>> from factorgraph_nl.world.paths import PathSet
        >>> class Still:
        ...     label = "still"
        ...     def states(self, robot, person):
        ...         return np.zeros((len(robot), robot.states.shape[1], 2))
        >>> robot = PathSet.from_states(np.zeros((1, 2)), np.ones((3, 2, 2)), dt=1.0)
        >>> Still().states(robot, robot).shape
        (3, 3, 2)
        """
        ...


@dataclass(frozen=True, eq=False)
class Evidence:
    """What the graph observed: the robot's history and people, and the candidate paths.

    ``goals`` are the goal points the robot's goal-directed candidates were cut at (a
    backend growing its own paths adds the same variants); ``person_couplings`` and
    ``trail_couplings`` map a person's state variable to the :class:`Coupling` of its
    robot-dependent column and of the robot's trail row behind that person;
    ``personal_spaces`` holds every observed person's predicted states and margin.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> e = example_graph().evidence
    >>> e.history.tolist(), sorted(e.people), len(e.robot), sorted(e.person_paths)
    ([[2.0, 1.0]], ['person'], 13, ['person'])
    """

    history: np.ndarray  # (H, 2), the last row is the robot's current position
    people: Mapping[str, PersonObservation]
    robot: PathSet
    person_paths: Mapping[str, PathSet]
    goals: Sequence[Any] = ()
    person_couplings: Mapping[str, Coupling] = field(default_factory=dict)
    trail_couplings: Mapping[str, Coupling] = field(default_factory=dict)
    #: Everyone observed, named by the command or not: their predicted states and the
    #: margin the plan keeps from them (:mod:`factorgraph_nl.graph.clearance`).
    personal_spaces: Mapping[str, PersonalSpace] = field(default_factory=dict)
    #: Route clauses grounded for this step, by SDC index: each has ``scores(robot)``, one
    #: log-score per robot path (:mod:`factorgraph_nl.graph.routes`).
    routes: Mapping[int, Any] = field(default_factory=dict)

    def with_paths(
        self, robot: PathSet | None = None, people: Mapping[str, PathSet] | None = None
    ) -> Evidence:
        """The same observations over other candidate paths (couplings and goals kept).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> e = example_graph().evidence
        >>> len(e.with_paths(robot=e.robot.select([0])).robot)
        1
        """
        person_paths = dict(self.person_paths)
        person_paths.update(people or {})
        return Evidence(
            self.history,
            self.people,
            robot or self.robot,
            MappingProxyType(person_paths),
            self.goals,
            self.person_couplings,
            self.trail_couplings,
            self.personal_spaces,
            self.routes,
        )


def history_array(history: Any, world: Any, keep: int | None) -> np.ndarray:
    """The robot's history as (H, 2) finite positions on the map, the last ``keep`` of them.

    ``history`` may be (x, y), a (T, 2) array, an object with ``xy``, ``states`` or
    ``positions``, or None (the roadmap node nearest the middle of the map).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> history_array((2.0, 1.0), corridor_world(), None).tolist()
    [[2.0, 1.0]]
    >>> history_array((99.0, 1.0), corridor_world(), None)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.GraphError: the robot's position is off the map [99.0, 1.0]; ...
    """
    if history is None:
        if world is None:
            raise GraphError("the robot's position is needed", fix="pass history=(x, y)")
        xmin, xmax, ymin, ymax = world.map.extent()
        centre = np.array([(xmin + xmax) / 2, (ymin + ymax) / 2])
        history = world.roadmap.node_xy(world.roadmap.nearest_node(centre))
    for attribute in ("xy", "states", "positions"):
        if hasattr(history, attribute) and not isinstance(history, np.ndarray):
            history = getattr(history, attribute)
    try:
        array = np.asarray(history, dtype=float)
    except (TypeError, ValueError):
        raise GraphError(
            "history must be (T, 2) finite positions", value=history, fix="pass (x, y) rows"
        ) from None
    array = array.reshape(1, 2) if array.shape == (2,) else array
    if array.ndim != 2 or array.shape[1] != 2 or not len(array) or not np.isfinite(array).all():
        raise GraphError(
            "history must be (T, 2) finite positions", value=array.shape, fix="pass (x, y) rows"
        )
    if world is not None and not world.map.in_bounds(array[-1]):
        xmin, xmax, ymin, ymax = world.map.extent()
        raise GraphError(
            "the robot's position is off the map",
            value=array[-1].round(2).tolist(),
            fix=f"use x in [{xmin:.1f}, {xmax:.1f}] and y in [{ymin:.1f}, {ymax:.1f}]",
        )
    return array if keep is None else array[-keep:]
