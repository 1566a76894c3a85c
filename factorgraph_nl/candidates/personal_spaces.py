"""Everyone the robot observes, as personal space for the plan to keep clear of.

The graph's clearance factor (:mod:`factorgraph_nl.graph.clearance`) needs, for every
person observed — named by the command or a bystander it never mentions — where they are
predicted to be and how much room to leave them. The prediction is the planner's own: the
continuation over the roadmap that the person prior ranks first (the same prediction the
command's own people are planned against). The margin is Hall's personal zone
(:data:`~factorgraph_nl.world.personal_space.PERSONAL`), or only its close phase
(:data:`~factorgraph_nl.world.personal_space.PERSONAL_CLOSE`) for someone the command asks
the robot to approach (to meet, follow or bring them): being invited into someone's
personal zone is not being invited into their intimate one.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from factorgraph_nl.candidates.breadth_first import person_candidates
from factorgraph_nl.candidates.comes_along import most_likely
from factorgraph_nl.candidates.prediction import align_track
from factorgraph_nl.models.prior import occupancy_by_step
from factorgraph_nl.models.verb_roles import evades_landmark
from factorgraph_nl.world.occupancy import not_occupied
from factorgraph_nl.world.paths import PathSet
from factorgraph_nl.world.personal_space import PERSONAL, PERSONAL_CLOSE, PersonalSpace

__all__ = ["invited_people", "personal_spaces", "predicted_states"]


def predicted_states(paths: PathSet, world: Any, speed: float) -> np.ndarray:
    """The most likely continuation's states from now on (F, 2).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> from factorgraph_nl.world.path_config import CandidateConfig
    >>> world = corridor_world()
    >>> paths = person_candidates(world.roadmap, np.array([[8.0, 1.0]]),
    ...                           CandidateConfig(horizon_seconds=4))
    >>> predicted_states(paths, world, 0.8)[0].tolist()
    [8.0, 1.0]
    """
    future = paths.states[:, paths.history_steps - 1 :]
    log_free = occupancy_by_step(future, not_occupied(world.map), world.map.resolution)
    return future[most_likely(paths, speed=speed, log_free=log_free)]


def personal_spaces(
    structure: Any,
    history: np.ndarray,
    observed: Mapping[str, Any],
    person_paths: Mapping[str, PathSet],
    invited: list[str],
) -> dict[str, PersonalSpace]:
    """Every observed person's predicted states and margin.

    ``person_paths`` are the candidates already made for the command's own people (the
    others get theirs here); ``invited`` names the people the command asks the robot to
    approach.

    Examples
    --------
    >>> from factorgraph_nl.graph.grounded_command import ground_command
    >>> from factorgraph_nl.graph.structure import normalise_people
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.world.path_config import CandidateConfig
    >>> people = normalise_people({"ann": [[6.0, 1.0]], "bob": [[9.0, 1.0]]})
    >>> s = ground_command([sdc("go", "to", "kitchen")], corridor_world(), people=people,
    ...                    config=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
    >>> spaces = personal_spaces(s, np.array([[2.0, 1.0]]), people, {}, [])
    >>> sorted(spaces), spaces["bob"].soft_margin, spaces["bob"].states[0].tolist()
    (['ann', 'bob'], 1.2, [9.0, 1.0])
    """
    config, world = structure.config, structure.world
    found = {}
    for name, seen in observed.items():
        paths = person_paths.get(name)
        if paths is None:
            track = align_track(np.asarray(seen.observed, dtype=float), len(history))
            paths = person_candidates(world.roadmap, track, config)
        states = predicted_states(paths, world, config.person_speed)
        found[name] = PersonalSpace(states, PERSONAL_CLOSE if name in invited else PERSONAL)
    return found


def invited_people(structure: Any, landmark_people: Any) -> list[str]:
    """People a clause other than an avoid asks the robot to approach (meet, follow, bring).

    Examples
    --------
    >>> from factorgraph_nl.candidates.command_paths import landmark_people
    >>> from factorgraph_nl.testing import example_graph
    >>> invited_people(example_graph().structure, landmark_people)
    ['person']
    """
    return landmark_people(structure, lambda verb: verb is not None and not evades_landmark(verb))
