"""Relations about where a path starts: from, away from, out of (and the non-spatial "for")."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import relation
from factorgraph_nl.models.relations._measure import measure
from factorgraph_nl.models.verbs._common import soft_at_least, soft_at_most
from factorgraph_nl.world.entities import Region

_SQUARE = Region(np.array([[-1.0, -1], [1, -1], [1, 1], [-1, 1]]))


@relation("from", aliases=("from behind",))
def from_(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path starts at (within 1 m of) the landmark and ends at least 2 m farther away.

    Examples
    --------
    >>> paths = np.array([[[0.0, 0], [6, 0]], [[6.0, 0], [0, 0]]])
    >>> (from_(paths, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    return soft_at_most(m.start, 1.0, 0.3) + soft_at_least(m.end - m.start, 2.0, 0.5)


@relation("away from", aliases=("away", "out of the way of"))
def away_from(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path ends at least 5 m farther from the landmark than it started.

    Distances are to the landmark's region (0 inside), as a person would measure "away from
    the kitchen"; the path should gain 5.5 m (scale 0.5 m) so that it clears 5 m.

    Examples
    --------
    >>> paths = np.array([[[2.0, 0], [9, 0]], [[2.0, 0], [3, 0]]])
    >>> (away_from(paths, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    return soft_at_least(m.end - m.start, 5.5, 0.5)


@relation("for", aliases=("with",))
def for_(path: np.ndarray, landmark: Region) -> np.ndarray:
    """Not spatial ("wait for", "look for", "go with"): the verb carries it; always 0.

    Examples
    --------
    >>> for_(np.zeros((2, 3, 2)), _SQUARE).tolist()
    [0.0, 0.0]
    """
    return np.zeros(len(path))


@relation("out of", aliases=("outside", "out"))
def out_of(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path starts inside the landmark and ends outside it, clear of its edge.

    ``log sigmoid((0.25 m - d_start) / 0.25 m) + log sigmoid((-depth_end - 0.5 m) / 0.25 m)``,
    with ``depth_end`` the signed depth of the end inside the boundary (negative outside):
    an end deep inside costs more than one just inside, as for "to", so a robot still in
    the kitchen has not nearly left it.

    Examples
    --------
    >>> paths = np.array([[[0.0, 0], [4, 0]], [[4.0, 0], [0, 0]]])
    >>> (out_of(paths, _SQUARE) > -1).tolist()
    [True, False]
    >>> stays = np.array([[[0.0, 0], [0, 0]], [[0.0, 0], [0.95, 0]]])
    >>> out_of(stays, _SQUARE).round(1).tolist()  # ends 1 m inside, then 0.05 m inside
    [-6.3, -2.6]
    """
    m = measure(path, landmark)
    return soft_at_most(m.start, 0.25, 0.25) + soft_at_least(-m.end_depth, 0.5, 0.25)
