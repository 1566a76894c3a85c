"""The verb "go" (also "move", "walk", "head"): the figure moves somewhere."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import soft_at_least


@verb("go", aliases=("move",))
def go(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure moves: its planned displacement is at least 1 m (landmark unused).

    Where it goes is the spatial relation's business ("to the kitchen"); the verb only
    says that a going happens: ``log sigmoid((|r_T - r_now| - 1 m) / 0.5 m)``.

    Examples
    --------
    >>> figure = np.array([[[0.0, 0], [0, 0], [0, 0]], [[0.0, 0], [2, 0], [4, 0]]])
    >>> go(figure, None, history_steps=1).round(3).tolist()
    [-2.127, -0.002]
    """
    now = figure[:, history_steps - 1]
    return soft_at_least(np.linalg.norm(figure[:, -1] - now, axis=-1), 1.0, 0.5)
