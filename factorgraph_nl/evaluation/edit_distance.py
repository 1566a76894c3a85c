"""Fig. 7's path distance: map a path onto the roadmap's pathlets, then Levenshtein.

A path becomes the sequence of pathlets it passes along (each point's nearest pathlet,
repeats collapsed); two paths differ by the edit distance between their sequences, each
pathlet counting as one character, as in the paper.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["levenshtein", "path_distance", "pathlet_sequence"]


def levenshtein(a: Sequence[Any], b: Sequence[Any]) -> int:
    """The edit distance (insertions, deletions, substitutions, each cost 1) of two sequences.

    Examples
    --------
    >>> levenshtein("kitten", "sitting"), levenshtein([], [1, 2]), levenshtein([3], [3])
    (3, 2, 0)
    """
    a, b = list(a), list(b)
    previous = np.arange(len(b) + 1)
    for i, item in enumerate(a, start=1):
        current = np.empty_like(previous)
        current[0] = i
        substitution = previous[:-1] + np.array([item != other for other in b], dtype=int)
        current[1:] = np.minimum(substitution, previous[1:] + 1)
        # Insertions chain along the row: a running minimum of (cost - index).
        current = np.minimum.accumulate(current - np.arange(len(b) + 1)) + np.arange(len(b) + 1)
        previous = current
    return int(previous[-1])


def pathlet_sequence(roadmap: Any, path: np.ndarray, every: int = 5) -> list[int]:
    """The pathlets a path passes along: nearest pathlet of every ``every``-th point, deduplicated.

    Examples
    --------
    >>> from factorgraph_nl.world.roadmap import _example_roadmap
    >>> roadmap = _example_roadmap()
    >>> len(pathlet_sequence(roadmap, np.array([[2.45, 4.0]] * 10))) == 1
    True
    """
    points = np.asarray(path, dtype=float).reshape(-1, 2)
    points = points[~np.isnan(points).any(axis=1)]
    if not len(points):
        return []
    picked = np.unique(np.r_[np.arange(0, len(points), max(1, int(every))), len(points) - 1])
    sequence: list[int] = []
    for xy in points[picked]:
        pathlet = roadmap.nearest_pathlet(xy)[0]
        if not sequence or sequence[-1] != pathlet:
            sequence.append(pathlet)
    return sequence


def path_distance(roadmap: Any, first: np.ndarray, second: np.ndarray) -> int:
    """Edit distance between the pathlet sequences of two paths.

    Examples
    --------
    >>> from factorgraph_nl.world.roadmap import _example_roadmap
    >>> path = np.array([[2.45, 4.0], [2.45, 4.2]])
    >>> path_distance(_example_roadmap(), path, path)
    0
    """
    return levenshtein(pathlet_sequence(roadmap, first), pathlet_sequence(roadmap, second))
