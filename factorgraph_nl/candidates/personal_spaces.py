"""Everyone the robot observes, as personal space for the plan to keep clear of.

The graph's clearance factor (:mod:`factorgraph_nl.graph.clearance`) needs, for every
person observed — named by the command or a bystander it never mentions — where they are
predicted to be and how much room to leave them.

- The command's own people are predicted as the graph plans against them: the
  continuation over the roadmap that the person prior ranks first.
- Everyone else (a crowd's bystanders, people the command does not mention) is predicted
  by the building (:class:`~factorgraph_nl.candidates.building_prediction.BuildingPredictor`):
  one future per branch of the way ahead, weighted by the places beyond it and by their
  track so far, each a personal space of that weight (the plan pays the expected cost).
  This costs about a millisecond a person, where a search of the roadmap per bystander
  cost tens.

The margin is Hall's personal zone
(:data:`~factorgraph_nl.world.personal_space.PERSONAL`), or only its close phase
(:data:`~factorgraph_nl.world.personal_space.PERSONAL_CLOSE`) for someone the command asks
the robot to approach (to meet, follow or bring them): being invited into someone's
personal zone is not being invited into their intimate one.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from factorgraph_nl.candidates.building_prediction import BuildingPredictor
from factorgraph_nl.candidates.comes_along import most_likely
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
    >>> from factorgraph_nl.candidates.breadth_first import person_candidates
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

    A bystander walking down the corridor has a future per branch ahead; the heaviest
    keeps their name, the others ``name#2``, ...

    >>> walker = normalise_people({"cy": [[5.0, 1.0], [5.8, 1.0], [6.6, 1.0]]})
    >>> spaces = personal_spaces(s, np.array([[2.0, 1.0]] * 3), walker, {}, [])
    >>> round(sum(space.weight for space in spaces.values()), 6), spaces["cy"].weight >= 0.5
    (1.0, True)
    """
    config, world = structure.config, structure.world
    found, others = {}, []
    for name, seen in observed.items():
        margin = PERSONAL_CLOSE if name in invited else PERSONAL
        paths = person_paths.get(name)
        if paths is None:
            others.append((name, margin, np.asarray(seen.observed, dtype=float).reshape(-1, 2)))
            continue
        found[name] = PersonalSpace(predicted_states(paths, world, config.person_speed), margin)
    if not others:
        return found
    predictions = BuildingPredictor.for_world(world).predict_many(
        [track for _, _, track in others], dt=config.dt, steps=config.future_steps
    )
    for (name, margin, _), prediction in zip(others, predictions, strict=True):
        order = np.argsort(-prediction.weights, kind="stable")
        for rank, k in enumerate(order):
            key = name if rank == 0 else f"{name}#{rank + 1}"
            found[key] = PersonalSpace(
                prediction.futures[k], margin, weight=float(prediction.weights[k])
            )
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
