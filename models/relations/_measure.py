"""Measurements of paths against a region, shared by the built-in relations.

Every quantity is computed on first use only: "to" needs just the end points, so it
never pays for the distance of every point of every path piece.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from factorgraph_nl.world.entities import Region

__all__ = ["PathMeasure", "measure"]


class PathMeasure:
    """Distances of the points of N paths (N, K, 2) to a region (0 inside) and its centre.

    Examples
    --------
    >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
    >>> paths = np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]],
    ...                   [[0.0, 3.0], [3.0, 3.0], [5.0, 3.0]]])
    >>> m = PathMeasure(paths, square)  # the first path ends inside, the second 2 m above it
    >>> m.end.tolist(), m.end_depth.tolist(), m.length.tolist()
    ([0.0, 2.0], [1.0, -2.0], [5.0, 5.0])
    """

    def __init__(self, path: np.ndarray, region: Region) -> None:
        self.path = np.asarray(path, dtype=float)
        self.region = region

    @cached_property
    def inside(self) -> np.ndarray:
        """(N, K) bool: the point lies in the region.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.inside.tolist()
        [[False, False, True]]
        """
        return self.region.contains(self.path)

    @cached_property
    def distance(self) -> np.ndarray:
        """(N, K): distance to the region, 0 inside.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.distance.tolist()
        [[4.0, 1.0, 0.0]]
        """
        return np.where(self.inside, 0.0, self.region.boundary_distance(self.path))

    @cached_property
    def centre(self) -> np.ndarray:
        """(N, K): distance to the region's centroid.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.centre.tolist()  # the centroid is (5, 0)
        [[5.0, 2.0, 0.0]]
        """
        return np.linalg.norm(self.path - self.region.centroid, axis=-1)

    @cached_property
    def start(self) -> np.ndarray:
        """(N,): distance of the first point.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.start.tolist()
        [4.0]
        """
        return self.region.distance(self.path[:, 0])

    @cached_property
    def end(self) -> np.ndarray:
        """(N,): distance of the last point.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.end.tolist()
        [0.0]
        """
        return self.region.distance(self.path[:, -1])

    @cached_property
    def end_depth(self) -> np.ndarray:
        """(N,): how far inside the region the last point is (negative: outside).

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.end_depth.tolist()  # (5, 0) is 1 m from the nearest side
        [1.0]
        """
        last = self.path[:, -1]
        depth = self.region.boundary_distance(last)
        return np.where(self.region.contains(last), depth, -depth)

    @cached_property
    def closest(self) -> np.ndarray:
        """(N,): the closest approach.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.closest.tolist()
        [0.0]
        """
        return self.distance.min(axis=1)

    @cached_property
    def length(self) -> np.ndarray:
        """(N,): path length.

        Examples
        --------
        >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # x in 4..6
        >>> m = PathMeasure(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
        >>> m.length.tolist()
        [5.0]
        """
        return np.linalg.norm(np.diff(self.path, axis=1), axis=-1).sum(axis=1)


def measure(path: np.ndarray, region: Region) -> PathMeasure:
    """Measure paths (N, K, 2) against ``region``.

    Examples
    --------
    >>> m = measure(np.array([[[0.0, 0.0], [5.0, 0.0]]]), Region.disc((5.0, 0.0), 1.0))
    >>> m.start.tolist(), m.end.tolist(), m.inside.tolist()
    ([4.0], [0.0], [[False, True]])
    """
    return PathMeasure(path, region)
