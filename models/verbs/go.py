"""The verb "go" (also "move", "walk", "head"): the figure moves somewhere."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import soft_at_least


@verb("go", aliases=("move",))
def go(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure moves: it ends at least 1 m from where it started (landmark unused).

    Where it goes is the spatial relation's business ("to the kitchen"); the verb only
    says that a going happens, over the whole sequence, history included (a robot that
    has already gone has done the going, and need not leave to go again):
    ``log sigmoid((|r_T - r_1| - 1 m) / 0.5 m)``.

    Examples
    --------
    >>> figure = np.array([[[0.0, 0], [0, 0], [0, 0]], [[0.0, 0], [2, 0], [4, 0]]])
    >>> go(figure, None, history_steps=1).round(3).tolist()
    [-2.127, -0.002]
    >>> arrived = np.array([[[0.0, 0], [4, 0], [4, 0]]])  # went in the history, stays
    >>> go(arrived, None, history_steps=2).round(3).tolist()
    [-0.002]
    """
    start = figure[:, 0]
    return soft_at_least(np.linalg.norm(figure[:, -1] - start, axis=-1), 1.0, 0.5)
