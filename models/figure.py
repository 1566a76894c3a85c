"""Figure families: p(figure phrase | entity) (Eq. 4, first term).

The figure is implicit ("(you)", the robot) in almost every command; an explicit figure
("the person goes to the kitchen") is matched like a landmark phrase.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from factorgraph_nl.models.landmarks import EXACT, UNMATCHED, normalise, person_landmark
from factorgraph_nl.models.registry import figure
from factorgraph_nl.world.entities import Entity

__all__ = ["person_figure", "robot_figure"]

_ROBOT_WORDS = {"", "you", "yourself", "robot", "wheelchair", "forklift"}


@figure("robot")
def robot_figure(phrase: str | None, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | robot): certain for an implicit figure or "you"/"the robot".

    Examples
    --------
    >>> robot = Entity("you", "robot", "you")
    >>> robot_figure(None, [robot]).tolist(), np.exp(robot_figure("the man", [robot])).round(6)
    ([0.0], array([0.0001]))
    """
    name = normalise(phrase)
    score = 0.0 if name in _ROBOT_WORDS else (EXACT if name == "you" else UNMATCHED)
    return np.full(len(entities), score)


@figure("person")
def person_figure(phrase: str | None, entities: Sequence[Entity]) -> np.ndarray:
    """log p(phrase | person) for an explicit figure; an implicit one is never a person.

    Examples
    --------
    >>> bob = Entity("bob", "person", "bob")
    >>> np.exp(person_figure("bob", [bob])).round(2).tolist(), person_figure(None, [bob]).tolist()
    ([0.9], [-inf])
    """
    if not normalise(phrase):
        return np.full(len(entities), -np.inf)
    return person_landmark(phrase, entities)
