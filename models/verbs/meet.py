"""The verb "meet": start apart, end together, and get together sooner rather than later."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.models.verbs._common import gap, soft_at_least, soft_at_most
from factorgraph_nl.world.personal_space import PERSONAL, PERSONAL_CLOSE, SOCIAL_CLOSE

#: Closer than this (m) is not a better meeting: people who meet stand in each other's
#: personal zone but outside its close phase (Hall's 0.75 m); the goal-directed candidates
#: stop about this far from a person (``goals.PERSON_STANDOFF``).
TOGETHER = PERSONAL_CLOSE
#: Weight of the mean closeness over the planned states: of two plans that end together,
#: the one that gets there sooner (not the one that wanders first) is the meeting.
SOONER = 0.1


@verb("meet")
def meet(figure: np.ndarray, landmark: np.ndarray | None, *, history_steps: int = 1) -> np.ndarray:
    """The figure starts apart from the landmark and ends within their personal zone.

    ``log sigmoid((d_1 - 2.1 m) / 0.5 m) + 2 log sigmoid((1.2 m - max(d_T, 0.75 m)) / 0.5 m)
    + 0.1 mean_t log sigmoid((1.2 m - d_t) / 0.5 m)``, where d_1 is the distance at the first
    state seen (history included: "meet" needs the history), d_T at the last, and the mean
    runs over the current state onwards. The margins are Hall's
    (:mod:`factorgraph_nl.world.personal_space`): two people have not yet met while they
    are farther apart than the close phase of the social zone (2.1 m), and they have met
    when they stand in each other's personal zone (1.2 m), the distance of a conversation;
    no closer than :data:`TOGETHER` counts, and the mean prefers meeting sooner. Without
    the last two, a search deep enough to find a long loop that ends right beside the
    person (beam) preferred it to walking up to them, re-planned the same loop every
    second and never met.

    Examples
    --------
    >>> person = np.zeros((1, 4, 2))
    >>> arrive = np.array([[[6.0, 0], [3, 0], [1, 0], [1, 0]]])
    >>> late = np.array([[[6.0, 0], [6, 0], [6, 0], [1, 0]]])
    >>> stay = np.array([[[6.0, 0], [6, 0], [6, 0], [6, 0]]])
    >>> scores = meet(np.concatenate([arrive, late, stay]), np.repeat(person, 3, 0))
    >>> bool(scores[0] > scores[1] > scores[2])
    True
    """
    if landmark is None:
        return np.zeros(len(figure))
    d = gap(figure, landmark)
    end = np.maximum(d[:, -1], TOGETHER)
    sooner = soft_at_most(d[:, history_steps - 1 :], PERSONAL, 0.5).mean(axis=1)
    apart = soft_at_least(d[:, 0], SOCIAL_CLOSE, 0.5)
    return apart + 2.0 * soft_at_most(end, PERSONAL, 0.5) + SOONER * sooner
