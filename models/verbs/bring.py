"""The verb "bring": collect a person, then keep them with you."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_most
from factorgraph_nl.world.personal_space import PERSONAL, SOCIAL_CLOSE


@verb("bring", aliases=("take", "escort", "lead"))
def bring(figure: np.ndarray, landmark: np.ndarray | None) -> np.ndarray:
    """The figure reaches the landmark (within 1.2 m) and stays within 2.1 m afterwards.

    With t* the first step at which d ≤ 1.2 m (else the closest step):
    ``log sigmoid((1.2 m - min_t d_t) / 0.3 m) + mean_{t ≥ t*} log sigmoid((2.1 m - d_t) / 0.5 m)``.
    The margins are Hall's (:mod:`factorgraph_nl.world.personal_space`): a person is
    collected when the robot comes into their personal zone (1.2 m), as people do who
    meet to go somewhere together, and they go together within the close phase of the
    social zone (2.1 m). Where they are brought is the relation's business ("to the
    kitchen").

    Examples
    --------
    >>> person = np.array([[[0.0, 0], [0, 0], [1, 0], [2, 0]]])
    >>> collect = np.array([[[5.0, 0], [1, 0], [2, 0], [3, 0]]])
    >>> ignore = np.array([[[5.0, 0], [6, 0], [7, 0], [8, 0]]])
    >>> scores = bring(np.concatenate([collect, ignore]), np.repeat(person, 2, 0))
    >>> bool(scores[0] > -1.0 > -10 > scores[1])
    True
    """
    if landmark is None:
        return np.zeros(len(figure))
    d = gap(figure, landmark)
    steps = np.arange(d.shape[1])
    reached = d <= PERSONAL
    first = np.where(reached.any(axis=1), reached.argmax(axis=1), d.argmin(axis=1))
    after = steps[None, :] >= first[:, None]
    kept = np.where(after, soft_at_most(d, SOCIAL_CLOSE, 0.5), 0.0).sum(axis=1) / after.sum(axis=1)
    return soft_at_most(d.min(axis=1), PERSONAL, 0.3) + kept
