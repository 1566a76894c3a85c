"""Every candidate path a command's grounding graph needs, from the observations.

Given what a command is about (a :class:`~factorgraph_nl.graph.grounded_command.GraphStructure`,
read here through its fields only), the robot's history and the people seen:

- the robot's breadth-first candidates (Alg. 1), with goal-directed ones cut where they
  reach a landmark (:mod:`factorgraph_nl.candidates.goals`);
- each person's continuations over the roadmap;
- for a person who is brought, or who follows the robot, a candidate that comes along with
  it; for a person the robot keeps away from who walks at it, one that pursues it
  (:mod:`factorgraph_nl.candidates.comes_along`, :mod:`factorgraph_nl.candidates.pursuit`);
- for a person a follow clause follows, the robot's trail behind them
  (:mod:`factorgraph_nl.candidates.trail`);
- for everyone observed, named or not, their predicted states and the margin the plan
  keeps from them (:mod:`factorgraph_nl.candidates.personal_spaces`);
- for every route clause (a turn, an ordinal door, the hall), its grounding and scores, and
  goal-directed candidates that do what it asks (:mod:`factorgraph_nl.candidates.routes`).

The couplings of the last two say how their states follow from the other mover's paths;
the graph scores them without knowing how they were made.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from factorgraph_nl.candidates.breadth_first import person_candidates, robot_candidates
from factorgraph_nl.candidates.comes_along import (
    COMES_ALONG,
    ROBOT_DEPENDENT,
    ComesAlongCoupling,
    follows_robot,
    most_likely,
    with_comes_along,
)
from factorgraph_nl.candidates.goals import landmark_goals
from factorgraph_nl.candidates.personal_spaces import invited_people, personal_spaces
from factorgraph_nl.candidates.prediction import align_track
from factorgraph_nl.candidates.pursuit import PURSUES, approaches_robot
from factorgraph_nl.candidates.routes import route_goals, route_scores
from factorgraph_nl.candidates.trail import TrailCoupling, trail_candidate
from factorgraph_nl.models.prior import occupancy_by_step
from factorgraph_nl.models.verb_roles import (
    collects_landmark,
    evades_landmark,
    follows_landmark,
    modelled_verb,
)
from factorgraph_nl.world.occupancy import not_occupied
from factorgraph_nl.world.paths import PathSet

__all__ = ["CommandCandidates", "command_candidates", "landmark_people", "robot_goals"]


@dataclass(frozen=True, eq=False)
class CommandCandidates:
    """The candidate paths of one planning step, with what the graph needs to score them.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> e = example_graph().evidence
    >>> c = CommandCandidates(e.robot, dict(e.person_paths))
    >>> len(c.robot), sorted(c.people), c.goals
    (13, ['person'], [])
    """

    robot: PathSet
    people: Mapping[str, PathSet]
    goals: list[Any] = field(default_factory=list)
    person_couplings: Mapping[str, Any] = field(default_factory=dict)
    trail_couplings: Mapping[str, Any] = field(default_factory=dict)
    personal_spaces: Mapping[str, Any] = field(default_factory=dict)
    routes: Mapping[int, Any] = field(default_factory=dict)


def landmark_people(structure: Any, verb_test: Callable[[str | None], bool]) -> list[str]:
    """People in the landmark domain of a clause whose verb passes ``verb_test``.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> landmark_people(g.structure, follows_landmark), landmark_people(g.structure, bool)
    (['person'], ['person'])
    """
    found = []
    for k, sdc in enumerate(structure.sdcs):
        if not verb_test(modelled_verb(sdc)):
            continue
        for label in structure.domains.get(f"landmark[{k}]", ()):
            entity = structure.entities[label]
            if entity.kind == "person" and entity.name in structure.people_used:
                found.append(entity.name)
    return list(dict.fromkeys(found))


def robot_goals(structure: Any, observed: Mapping[str, Any], here: Any = None) -> list:
    """Goal points of every entity a landmark may ground to (goal-directed candidates).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> here = g.evidence.history[-1]
    >>> sorted(goal.label for goal in robot_goals(g.structure, g.evidence.people, here))
    ['kitchen', 'kitchen|in', 'person']
    """
    return landmark_goals(
        structure.entities, structure.landmark_labels(), structure.world, observed, here
    )


def _log_free(paths: PathSet, world: Any) -> np.ndarray:
    """The person prior's occupancy term of each candidate (0 free, -inf through a wall)."""
    future = paths.states[:, paths.history_steps - 1 :]
    return occupancy_by_step(future, not_occupied(world.map), world.map.resolution)


def _with_trails(robot: PathSet, structure: Any, tracks, person_paths, config, world):
    """The robot's candidates plus a trail candidate per person a follow clause follows."""
    couplings = {}
    for name in landmark_people(structure, follows_landmark):
        paths = person_paths[name]
        best = most_likely(paths, speed=config.person_speed, log_free=_log_free(paths, world))
        route = getattr(world.roadmap, "route", None)
        trail = trail_candidate(
            robot.states[0, : robot.history_steps],
            tracks[name],
            paths.future[best],
            name=name,
            dt=config.dt,
            robot_speed=config.robot_speed,
            future_steps=config.future_steps,
            depth=robot.pathlets.shape[1],
            segment_points=config.segment_points,
            segment_is_free=world.roadmap.segment_is_free,
            route=route,
        )
        if trail is not None and trail.labels[0] not in robot.labels:
            robot = robot.concat(trail)
            couplings[f"person_path[{name}]"] = TrailCoupling(
                trail.labels[0],
                tracks[name],
                world.roadmap.segment_is_free,
                config.robot_speed,
                route,
            )
    return robot, couplings


def command_candidates(
    structure: Any, history: np.ndarray, observed: Mapping[str, Any]
) -> CommandCandidates:
    """The candidate paths of ``structure`` from the robot's ``history`` and the people seen.

    ``history`` is (H, 2) at ``structure.config.dt`` (its last row the robot's position);
    ``observed`` maps every person the structure uses to a
    :class:`~factorgraph_nl.world.entities.PersonObservation` at the same ``dt``.

    Examples
    --------
    >>> from factorgraph_nl.graph.grounded_command import ground_command
    >>> from factorgraph_nl.graph.structure import normalise_people
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.world.path_config import CandidateConfig
    >>> people = normalise_people({"person": [[6.0, 1.0]]})
    >>> s = ground_command([sdc("follow", None, "the person")], corridor_world(), people=people,
    ...                    config=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
    >>> c = command_candidates(s, np.array([[2.0, 1.0]]), people)
    >>> c.robot.labels[0], sorted(c.people), sorted(c.person_couplings)
    ('stay', ['person'], [])
    """
    config, world = structure.config, structure.world
    goals = robot_goals(structure, observed, history[-1])
    routes = route_scores(structure, history, world)  # turns, doors, halls
    goals = [*goals, *route_goals(routes, world.roadmap)]
    robot = robot_candidates(world.roadmap, history, config, goals=goals)
    tracks = {
        name: align_track(observed[name].observed, len(history)) for name in structure.people_used
    }
    person_paths = {
        name: person_candidates(world.roadmap, tracks[name], config)
        for name in structure.people_used
    }
    following = [n for n in tracks if follows_robot(history, tracks[n], dt=config.dt)]
    # Someone the robot keeps away from who walks at it, or after it, is a pursuer: that
    # future comes first (a chaser does not wait to be "collected").
    pursuing = [
        name
        for name in landmark_people(structure, evades_landmark)
        if name in following or approaches_robot(history, tracks[name], dt=config.dt)
    ]
    for label, chosen in (
        (PURSUES, pursuing),
        (COMES_ALONG, [*landmark_people(structure, collects_landmark), *following]),
    ):
        for name in dict.fromkeys(chosen):
            person_paths[name] = with_comes_along(  # kept if it has one already
                person_paths[name],
                speed=config.person_speed,
                log_free=_log_free(person_paths[name], world),
                label=label,
            )
    person_couplings = {}
    for name, paths in person_paths.items():
        label = next((known for known in ROBOT_DEPENDENT if known in paths.labels), None)
        if label == PURSUES:
            coupling = ComesAlongCoupling(label, config.person_speed, world.roadmap)
            person_couplings[f"person_path[{name}]"] = coupling
        elif label is not None:
            person_couplings[f"person_path[{name}]"] = ComesAlongCoupling(label, config.robot_speed)
    robot, trail_couplings = _with_trails(robot, structure, tracks, person_paths, config, world)
    own = {name: person_candidates(world.roadmap, tracks[name], config) for name in tracks}
    invited = invited_people(structure, landmark_people)
    spaces = personal_spaces(structure, history, observed, own, invited)
    return CommandCandidates(
        robot, person_paths, goals, person_couplings, trail_couplings, spaces, routes
    )
