"""Relations about where a path ends: to, into, in/at, towards, near."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import relation
from factorgraph_nl.models.relations._measure import measure
from factorgraph_nl.models.verbs._common import soft_at_least, soft_at_most
from factorgraph_nl.world.entities import Region

_SQUARE = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))


#: Metres: how far inside a place a path should end to be "in" it rather than on its edge.
INSIDE_MARGIN = 0.25


def _ends_inside(m) -> np.ndarray:
    # Signed depth of the end point: a path ending on the boundary, or just outside, is not
    # yet "in the kitchen" (a person would say it is at the door).
    return soft_at_least(m.end_depth, INSIDE_MARGIN, 0.15)


@relation("to", aliases=("until",))
def to(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path ends inside the landmark, clear of its edge.

    ``log sigmoid((depth_end - 0.25 m) / 0.15 m)``, with ``depth_end`` the signed distance
    of the end point inside the landmark's boundary (negative outside).

    Examples
    --------
    >>> paths = np.array([[[0.0, 0], [5, 0]], [[0.0, 0], [3.9, 0]], [[0.0, 0], [1, 0]]])
    >>> to(paths, _SQUARE).round(2).tolist()
    [-0.01, -2.43, -21.67]
    """
    return _ends_inside(measure(path, landmark))


@relation("into")
def into(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path starts outside and ends inside the landmark.

    Examples
    --------
    >>> paths = np.array([[[0.0, 0], [5, 0]], [[5.0, 0], [5.5, 0]]])
    >>> (into(paths, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    return _ends_inside(m) + soft_at_least(m.start, 0.25, 0.25)


@relation("in", aliases=("at", "inside", "within", "on", "on top of", "among"))
def in_(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path ends inside the landmark, and is inside for much of its last half.

    Examples
    --------
    >>> paths = np.array([[[5.0, 0], [5.5, 0]], [[0.0, 0], [1, 0]]])
    >>> (in_(paths, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    half = m.inside[:, m.inside.shape[1] // 2 :].mean(axis=1)
    return _ends_inside(m) + np.log(0.5 + 0.5 * half)


@relation("towards", aliases=("toward", "before"))
def towards(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The distance to the landmark's centre at least halves, or the path ends inside.

    Examples
    --------
    >>> paths = np.array([[[0.0, 0], [3, 0]], [[0.0, 0], [-3, 0]]])
    >>> (towards(paths, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    start, end = m.centre[:, 0], m.centre[:, -1]
    # A little past halfway (0.45), sharply: just short of half is not "towards" to a judge.
    scale = np.maximum(0.05 * start, 0.3)
    halved = soft_at_most(end, 0.45 * start, scale)
    return np.maximum(halved, soft_at_most(m.end, 0.25, 0.25))


# Without the landmark's orientation, "behind", "in front of", "to the left of", "to the right
# of" and "opposite" are read as near: the path ends close to the landmark (on some side).
@relation(
    "near",
    aliases=(
        "close to",
        "next to",
        "beside",
        "behind",
        "in front of",
        "to the left of",
        "to the right of",
        "opposite",
    ),
)
def near(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path ends within 2 m of the landmark.

    Examples
    --------
    >>> paths = np.array([[[0.0, 0], [3, 0]], [[0.0, 0], [-3, 0]]])
    >>> (near(paths, _SQUARE) > -1).tolist()
    [True, False]
    """
    return soft_at_most(measure(path, landmark).end, 2.0, 0.5)
