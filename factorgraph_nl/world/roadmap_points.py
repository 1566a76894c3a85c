"""The roadmap cut into points about a metre apart, linked along their pathlets.

A pathlet can be tens of metres long. Questions about where along the roadmap someone can
get (how far a robot could run from a pursuer, how far away each place to look is) need
finer steps than its nodes: :func:`roadmap_points` cuts every pathlet into pieces of at
most ``SPACING`` m and links consecutive points, with a KD-tree of the points and the
links as a sparse matrix for :func:`scipy.sparse.csgraph.dijkstra`. It is built once per
roadmap and kept with it.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.sparse import coo_matrix
from scipy.spatial import cKDTree

from factorgraph_nl.world.paths import arc_lengths

__all__ = ["SPACING", "RoadmapPoints", "roadmap_points"]

#: Metres between consecutive points along a pathlet (at most).
SPACING = 1.0

_BUILT: weakref.WeakKeyDictionary[Any, RoadmapPoints] = weakref.WeakKeyDictionary()


@dataclass
class RoadmapPoints:
    """Points along the roadmap (the nodes first, in node id order) and their links.

    ``matrix`` is symmetric, each entry the length (m) of the shortest link between two
    points. ``cache`` holds what users compute from the points and keep with them.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> points = roadmap_points(corridor_world().roadmap)
    >>> points.xy.shape[1], points.matrix.shape[0] == len(points.xy)
    (2, True)
    """

    xy: np.ndarray
    tree: cKDTree
    matrix: Any
    cache: dict[Any, Any]

    def nearest(self, xy: np.ndarray) -> np.ndarray:
        """Index of the point nearest each of ``xy`` (N, 2).

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> points = roadmap_points(corridor_world().roadmap)
        >>> index = points.nearest(np.array([[10.0, 1.0]]))
        >>> bool(np.linalg.norm(points.xy[index[0]] - [10.0, 1.0]) <= SPACING)
        True
        """
        _, index = self.tree.query(np.asarray(xy, dtype=float).reshape(-1, 2))
        return np.atleast_1d(index)


def _links(roadmap: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    points = [np.asarray(roadmap.nodes_xy(), dtype=float)]
    count = len(points[0])
    rows, cols, lengths = [], [], []
    for pathlet in roadmap.pathlets:
        line = np.asarray(pathlet.polyline, dtype=float)
        arc = arc_lengths(line)
        pieces = max(1, int(np.ceil(arc[-1] / SPACING)))
        at = np.linspace(0.0, arc[-1], pieces + 1)[1:-1]
        inner = np.stack([np.interp(at, arc, line[:, 0]), np.interp(at, arc, line[:, 1])], 1)
        ids = [pathlet.u, *range(count, count + len(inner)), pathlet.v]
        points.append(inner)
        count += len(inner)
        rows += ids[:-1]
        cols += ids[1:]
        lengths += [max(arc[-1] / pieces, 1e-6)] * pieces
    return np.concatenate(points), np.array(rows, int), np.array(cols, int), np.array(lengths)


def roadmap_points(roadmap: Any) -> RoadmapPoints:
    """The roadmap's points and links (built on first use, then kept with the roadmap).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> roadmap = corridor_world().roadmap
    >>> roadmap_points(roadmap) is roadmap_points(roadmap)
    True
    """
    found = _BUILT.get(roadmap)
    if found is not None:
        return found
    xy, rows, cols, weights = _links(roadmap)
    rows, cols = np.concatenate([rows, cols]), np.concatenate([cols, rows])
    weights = np.concatenate([weights, weights])
    # the shortest of parallel links (two pathlets between the same nodes) is kept
    order = np.lexsort((weights, cols, rows))
    rows, cols, weights = rows[order], cols[order], weights[order]
    first = np.ones(len(rows), dtype=bool)
    first[1:] = (rows[1:] != rows[:-1]) | (cols[1:] != cols[:-1])
    n = len(xy)
    matrix = coo_matrix((weights[first], (rows[first], cols[first])), shape=(n, n)).tocsr()
    found = RoadmapPoints(xy, cKDTree(xy), matrix, {})
    _BUILT[roadmap] = found
    return found
