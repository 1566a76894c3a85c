"""The verb "return" ("come back", "go back"): go back to where the going started.

"Return to the lobby" is going to the lobby: the relation says where, and with a place
(a landmark that does not move) the verb only says that a going happens, as for "go".
"Return to Ann" ends within 1 m of her. Bare "come back" names no place: it means back to
where the robot set out from. This family sees only its clause's window of states, so it
asks for the whole excursion inside it (the figure gets at least 2 m away and ends within
1 m of where the window starts); a grounding that knows the robot's start can pass it as
a moving-landmark track.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import soft_at_least, soft_at_most


@verb("return", aliases=("come back", "go back"))
def return_(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int) -> np.ndarray:
    """End within 1 m of a moving landmark; go out at least 2 m and come back without one.

    A landmark that never moves (a place: its centroid) scores as "go" does:
    ``log sigmoid((|r_T - r_1| - 1 m) / 0.5 m)``. A moving one:
    ``log sigmoid((1 m - |r_T - l_T|) / 0.5 m)``. Without one:
    ``log sigmoid((1 m - |r_T - r_1|) / 0.5 m) + log sigmoid((max_t |r_t - r_1| - 2 m) / 0.5 m)``.

    Examples
    --------
    >>> home = np.array([[[0.0, 0], [0.1, 0], [0.0, 0]]])  # a person at home
    >>> back = np.array([[[5.0, 0], [2, 0], [0.2, 0]]])
    >>> away = np.array([[[5.0, 0], [6, 0], [7, 0]]])
    >>> scores = return_(np.concatenate([back, away]), np.concatenate([home, home]),
    ...                  history_steps=1)
    >>> bool(scores[0] > -0.3 > -5 > scores[1])
    True
    >>> trip = np.array([[[0.0, 0], [4, 0], [0.5, 0]]])  # out and back in one window
    >>> stay = np.zeros((1, 3, 2))
    >>> bool(return_(trip, None, history_steps=1)[0] > -0.5 > -2 > return_(stay, None,
    ...      history_steps=1)[0])
    True
    """
    if landmark is not None:
        if np.ptp(landmark, axis=1).max() == 0.0:  # a place: the relation says where
            return soft_at_least(np.linalg.norm(figure[:, -1] - figure[:, 0], axis=-1), 1.0, 0.5)
        return soft_at_most(np.linalg.norm(figure[:, -1] - landmark[:, -1], axis=-1), 1.0, 0.5)
    start = figure[:, :1]
    away = np.linalg.norm(figure - start, axis=-1).max(axis=1)
    end = np.linalg.norm(figure[:, -1] - figure[:, 0], axis=-1)
    return soft_at_most(end, 1.0, 0.5) + soft_at_least(away, 2.0, 0.5)
