"""The verb "meet": start apart, end together."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_least, soft_at_most


@verb("meet")
def meet(figure: np.ndarray, landmark: np.ndarray | None) -> np.ndarray:
    """The figure starts more than 3 m from the landmark and ends within about 1.2 m of it.

    ``log sigmoid((d_1 - 3 m) / 0.5 m) + 2 log sigmoid((1.2 m - d_T) / 0.5 m)``, where d_1 is
    the distance at the first state seen (history included: "meet" needs the history). The
    end is asked a little inside the judge's 1.5 m: people who meet stand close.

    Examples
    --------
    >>> person = np.array([[[0.0, 0], [0, 0], [0, 0]]])
    >>> arrive = np.array([[[6.0, 0], [3, 0], [1, 0]]])
    >>> stay = np.array([[[6.0, 0], [6, 0], [6, 0]]])
    >>> meet(np.concatenate([arrive, stay]), np.repeat(person, 2, 0)).round(2).tolist()
    [-1.03, -19.2]
    """
    if landmark is None:
        return np.zeros(len(figure))
    d = gap(figure, landmark)
    return soft_at_least(d[:, 0], 3.0, 0.5) + 2.0 * soft_at_most(d[:, -1], 1.2, 0.5)
