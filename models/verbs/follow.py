"""The verb "follow": keep close behind a moving person."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_least, soft_at_most


@verb("follow")
def follow(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure stays within a few metres of the landmark (a person) without touching.

    With d_t the figure-landmark distance over the plan (the current state onwards):
    mean_t log sigmoid((4 m - d_t) / 0.5 m) + mean_t log sigmoid((d_t - 0.6 m) / 0.2 m)
    + log sigmoid((2.5 m - d_T) / 0.5 m): near on most steps (the judge's 4 m), never
    colliding, and within 2.5 m at the end (half a metre inside the judge's 3 m: a follower
    closes up when the person stops). Without a landmark: 0 (uninformative).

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
        soft_at_most(d, 4.0, 0.5).mean(axis=1)
        + soft_at_least(d, 0.6, 0.2).mean(axis=1)
        + soft_at_most(d[:, -1], 2.5, 0.5)
    )
