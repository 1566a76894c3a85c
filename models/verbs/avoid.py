"""The verb "avoid": keep away from a person."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import closest_gap, gap, soft_at_least


@verb("avoid")
def avoid(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure keeps at least 2.5 m from the landmark at every planned step.

    ``log sigmoid((min d - 2.5 m) / 0.3 m) + mean_t log sigmoid((d_t - 2.5 m) / 0.5 m)``
    over the current state onwards (the judge's 2.5 m at every step). ``min d`` is the
    closest they come, between states too (:func:`closest_gap`): planned states are a
    second apart, and a robot that passes a walker head-on covers 2 m in that second.

    Examples
    --------
    >>> person = np.array([[[0.0, 0], [1, 0], [2, 0]]])
    >>> clear = person + [0, 5.0]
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
    return soft_at_least(closest, 2.5, 0.3) + soft_at_least(d, 2.5, 0.5).mean(axis=1)
