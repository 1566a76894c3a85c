"""The verb "wait" (also "stay"): stay put, for someone if a landmark is given.

"stop" has its own family (:mod:`.stop`): a stop waits for nobody.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_most


@verb("wait", aliases=("stay", "remain"))
def wait(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure moves less than 1 m over the plan; with a landmark, it ends within 2 m.

    ``log sigmoid((1 m - max_t |r_t - r_now|) / 0.3 m)``, plus for "wait for P"
    ``log sigmoid((2 m - d_T) / 0.5 m)``: the person is expected to come to the robot.

    Examples
    --------
    >>> still = np.zeros((1, 3, 2))
    >>> away = np.array([[[0.0, 0], [2, 0], [4, 0]]])
    >>> scores = wait(np.concatenate([still, away]), None, history_steps=1)
    >>> bool(scores[0] > -0.1 > -5 > scores[1])
    True
    """
    now = figure[:, history_steps - 1 : history_steps]
    moved = np.linalg.norm(figure[:, history_steps - 1 :] - now, axis=-1).max(axis=1)
    score = soft_at_most(moved, 1.0, 0.3)
    if landmark is not None:
        score = score + soft_at_most(gap(figure, landmark)[:, -1], 2.0, 0.5)
    return score
