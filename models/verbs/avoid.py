"""The verb "avoid": keep away from a person."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_least


@verb("avoid")
def avoid(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """The figure keeps at least 2.5 m from the landmark at every planned step.

    ``log sigmoid((min_t d_t - 2.5 m) / 0.3 m) + mean_t log sigmoid((d_t - 2.5 m) / 0.5 m)``
    over the current state onwards (the judge's 2.5 m at every step).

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
    d = gap(figure, landmark)[:, history_steps - 1 :]
    return soft_at_least(d.min(axis=1), 2.5, 0.3) + soft_at_least(d, 2.5, 0.5).mean(axis=1)
