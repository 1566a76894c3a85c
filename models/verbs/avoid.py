"""The verb "avoid": keep away from a person."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import closest_gap, gap, soft_at_least
from factorgraph_nl.world.personal_space import SOCIAL


@verb("avoid")
def avoid(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure keeps out of the landmark's social zone at every planned step.

    ``log sigmoid((min d - 3.6 m) / 0.3 m) + mean_t log sigmoid((d_t - 3.6 m) / 0.5 m)``
    over the current state onwards. 3.6 m is where Hall's social zone ends
    (:data:`~factorgraph_nl.world.personal_space.SOCIAL`): farther, two people are not
    dealing with each other at all, which is what avoiding someone asks. ``min d`` is the
    closest they come, between states too (:func:`closest_gap`): planned states are a
    second apart, and a robot that passes a walker head-on covers 2 m in that second.

    Examples
    --------
    >>> person = np.array([[[0.0, 0], [1, 0], [2, 0]]])
    >>> clear = person + [0, 6.0]
    >>> bump = person + [0, 0.5]
    >>> scores = avoid(np.concatenate([clear, bump]), np.repeat(person, 2, 0), history_steps=1)
    >>> bool(scores[0] > -0.1 > -5 > scores[1])
    True
    """
    if landmark is None:
        return np.zeros(len(figure))
    figure, landmark = np.asarray(figure, dtype=float), np.asarray(landmark, dtype=float)
    now = history_steps - 1
    d = gap(figure, landmark)[:, now:]
    closest = d.min(axis=1)
    if d.shape[1] > 1:
        closest = closest_gap(figure[:, now:], landmark[:, now:]).min(axis=1)
    return soft_at_least(closest, SOCIAL, 0.3) + soft_at_least(d, SOCIAL, 0.5).mean(axis=1)
