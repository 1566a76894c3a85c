"""The verb "stop" (also "halt"): come to rest where the robot is, straight away."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import soft_at_most


@verb("stop", aliases=("halt",))
def stop(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure moves less than 0.5 m from now on (a stop is no waiting for anyone).

    ``log sigmoid((0.5 m - max_t |r_t - r_now|) / 0.2 m)`` over the future states; the
    landmark, if any ("stop at the door"), is the relation's business.

    Examples
    --------
    >>> still = np.zeros((1, 3, 2))
    >>> rolling = np.array([[[0.0, 0], [1, 0], [2, 0]]])
    >>> scores = stop(np.concatenate([still, rolling]), None, history_steps=1)
    >>> bool(scores[0] > -0.1 > -5 > scores[1])
    True
    """
    now = figure[:, history_steps - 1 : history_steps]
    moved = np.linalg.norm(figure[:, history_steps - 1 :] - now, axis=-1).max(axis=1)
    return soft_at_most(moved, 0.5, 0.2)
