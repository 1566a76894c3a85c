"""The verb "follow": keep close behind a moving person."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_least, soft_at_most
from factorgraph_nl.world.personal_space import PERSONAL_CLOSE, SOCIAL, SOCIAL_CLOSE


@verb("follow")
def follow(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure stays near the landmark (a person) without crowding them.

    With d_t the figure-landmark distance over the plan (the current state onwards):
    mean_t log sigmoid((3.6 m - d_t) / 0.5 m) + mean_t log sigmoid((d_t - 0.75 m) / 0.2 m)
    + log sigmoid((2.1 m - d_T) / 0.5 m). The margins are Hall's proxemic zones
    (:mod:`factorgraph_nl.world.personal_space`): a follower is with the person, inside
    their social zone (3.6 m) on most steps; never inside the close phase of their
    personal zone (0.75 m), which would crowd them; and at the end within the close phase
    of the social zone (2.1 m), where people who are together stand when one stops.
    Without a landmark: 0 (uninformative).

    Examples
    --------
    >>> person = np.array([[[0.0, 0], [1, 0], [2, 0]]])
    >>> behind = person - [1.5, 0]
    >>> far = person - [9.0, 0]
    >>> scores = follow(np.concatenate([behind, far]), np.repeat(person, 2, 0), history_steps=1)
    >>> bool(scores[0] > scores[1])
    True
    """
    if landmark is None:
        return np.zeros(len(figure))
    d = gap(figure, landmark)[:, history_steps - 1 :]
    return (
        soft_at_most(d, SOCIAL, 0.5).mean(axis=1)
        + soft_at_least(d, PERSONAL_CLOSE, 0.2).mean(axis=1)
        + soft_at_most(d[:, -1], SOCIAL_CLOSE, 0.5)
    )
