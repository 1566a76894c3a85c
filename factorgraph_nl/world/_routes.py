"""Routes through a roadmap: link points to pathlets, shortest path over nodes, shortcutting.

Mixed into :class:`factorgraph_nl.world.roadmap.Roadmap`; the examples are there.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from factorgraph_nl.errors import MapError
from factorgraph_nl.world._polyline import polyline_between
from factorgraph_nl.world.skeleton import four_connect

__all__ = ["RouteQueries"]

_LINK_CANDIDATES = 400  # nearest pathlet samples tried when linking a point to the roadmap
MAX_SNAP = 1.0  # metres: how far a point in a wall may be moved onto reachable free space


class RouteQueries:
    """Route methods; expects the attributes of ``Roadmap`` and the ``RoadmapQueries`` mixin.

    A mixin: :class:`~factorgraph_nl.world.roadmap.Roadmap` inherits these methods, and
    each method's own example runs on a small plus-shaped ``Roadmap``.

    Examples
    --------
    >>> from factorgraph_nl.world.roadmap import _example_roadmap
    >>> roadmap = _example_roadmap()
    >>> isinstance(roadmap, RouteQueries)
    True
    >>> roadmap.route(np.array([0.5, 2.5]), np.array([2.5, 4.5])).tolist()
    [[0.5, 2.5], [2.45, 2.45], [2.5, 4.5]]
    """

    graph: Any
    pathlets: tuple
    map: Any
    free_mask: np.ndarray
    clearance_map: np.ndarray
    reachable: np.ndarray
    _cache: dict

    def _entry_point(self, name: str, xy: np.ndarray) -> np.ndarray:
        """xy itself when reachable, else the nearest reachable cell centre if close enough."""
        if self._mask_at(self.reachable, xy):
            return xy
        nearest = self._nearest_reachable(xy)
        in_other_part = bool(self._mask_at(self.free_mask, xy))
        if in_other_part or np.linalg.norm(nearest - xy) > MAX_SNAP:
            where = "free space the roadmap does not reach" if in_other_part else "an obstacle"
            raise MapError(
                f"route {name} is in {where}",
                value=f"({xy[0]:.2f}, {xy[1]:.2f})",
                source=self.map.name,
                fix="choose a point in the free space connected to the corridors "
                "(Roadmap.reachable; Roadmap.free_point_in finds one in a place)",
            )
        return nearest

    def nearest_reachable(self, xy: np.ndarray) -> np.ndarray:
        """Centre of the reachable cell nearest to a point's cell (the point may be in a wall).

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> roadmap = _example_roadmap()
        >>> bool(roadmap.is_free(roadmap.nearest_reachable([0.0, 0.0])))
        True
        """
        return self._nearest_reachable(xy)

    def _nearest_reachable(self, xy: np.ndarray) -> np.ndarray:
        if "nearest_reachable" not in self._cache:
            _, indices = ndimage.distance_transform_edt(~self.reachable, return_indices=True)
            self._cache["nearest_reachable"] = indices
        cells = self.map.world_to_cell(xy)
        r = int(np.clip(cells[0], 0, self.map.shape[0] - 1))
        c = int(np.clip(cells[1], 0, self.map.shape[1] - 1))
        indices = self._cache["nearest_reachable"]
        return self.map.cell_to_world(np.array([indices[0, r, c], indices[1, r, c]]))

    def _link(self, xy: np.ndarray) -> tuple[int, float, np.ndarray]:
        """A pathlet point reachable from xy by a straight free segment: (pathlet, arc, point)."""
        tree, points, owners, positions = self._samples()
        count = min(_LINK_CANDIDATES, len(points))
        _, indices = tree.query(xy, k=count)
        indices = np.atleast_1d(indices)
        tried: set[tuple[int, int]] = set()
        for index in indices.tolist():
            # one try per pathlet and half metre is enough: neighbours see the same walls
            bucket = (int(owners[index]), int(positions[index] // 0.5))
            if bucket in tried:
                continue
            tried.add(bucket)
            if self.segment_is_free(xy, points[index]):
                return int(owners[index]), float(positions[index]), points[index]
        return self._link_through_grid(xy)

    def _link_through_grid(self, xy: np.ndarray) -> tuple[int, float, np.ndarray]:
        """Fallback: walk the free grid to the nearest pathlet cell (e.g. around a corner)."""
        from skimage.graph import MCP_Geometric

        _, points, owners, positions = self._samples()
        costs = np.where(self.free_mask, 1.0, np.inf)
        start = self.map.world_to_cell(xy)
        sample_cells = self.map.world_to_cell(points)
        finder = MCP_Geometric(costs)
        cumulative, _ = finder.find_costs([tuple(start)])
        reached = cumulative[sample_cells[:, 0], sample_cells[:, 1]]
        if not np.isfinite(reached).any():
            raise MapError(
                "point is not connected to the roadmap",
                value=f"({xy[0]:.2f}, {xy[1]:.2f})",
                source=self.map.name,
                fix="choose a point in the free space the corridors reach",
            )
        best = int(np.argmin(reached))
        return int(owners[best]), float(positions[best]), points[best]

    def _grid_path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        from skimage.graph import MCP_Geometric

        costs = np.where(self.free_mask, 1.0, np.inf)
        finder = MCP_Geometric(costs)
        start, end = self.map.world_to_cell(a), self.map.world_to_cell(b)
        finder.find_costs([tuple(start)], [tuple(end)])
        cells = four_connect(
            np.array(finder.traceback(tuple(end))), self.free_mask, self.clearance_map
        )
        return np.vstack([a, self.map.cell_to_world(cells)[1:-1], b])

    def _node_distances(self) -> tuple[Any, dict]:
        if "csgraph" not in self._cache:
            size = max(self.graph.nodes, default=-1) + 1
            best: dict[tuple[int, int], Any] = {}
            for pathlet in self.pathlets:
                if pathlet.u == pathlet.v:
                    continue
                pair = (min(pathlet.u, pathlet.v), max(pathlet.u, pathlet.v))
                if pair not in best or pathlet.length < best[pair].length:
                    best[pair] = pathlet
            rows = [p[0] for p in best] + [p[1] for p in best]
            cols = [p[1] for p in best] + [p[0] for p in best]
            weights = [max(q.length, 1e-9) for q in best.values()] * 2
            matrix = csr_matrix((weights, (rows, cols)), shape=(size, size))
            self._cache["csgraph"] = (matrix, best)
        return self._cache["csgraph"]

    def _through_roadmap(self, entry, exit_) -> np.ndarray:
        (p_in, s_in, _), (p_out, s_out, _) = entry, exit_
        first, last = self.pathlets[p_in], self.pathlets[p_out]
        options = []
        if p_in == p_out:
            options.append((abs(s_out - s_in), None))
        matrix, best = self._node_distances()
        sources = [first.u, first.v]
        distances, predecessors = dijkstra(matrix, indices=sources, return_predecessors=True)
        for i, a in enumerate(sources):
            cost_a = s_in if a == first.u else first.length - s_in
            for b in (last.u, last.v):
                cost_b = s_out if b == last.u else last.length - s_out
                options.append((cost_a + distances[i, b] + cost_b, (i, a, b)))
        _, choice = min(options, key=lambda option: option[0])
        if choice is None:
            return polyline_between(first.polyline, s_in, s_out)
        i, a, b = choice
        nodes = [b]
        while nodes[-1] != a:
            nodes.append(int(predecessors[i, nodes[-1]]))
        nodes.reverse()
        pieces = [polyline_between(first.polyline, s_in, 0.0 if a == first.u else first.length)]
        for n0, n1 in itertools.pairwise(nodes):
            pathlet = best[(min(n0, n1), max(n0, n1))]
            pieces.append(pathlet.polyline if pathlet.u == n0 else pathlet.polyline[::-1])
        pieces.append(polyline_between(last.polyline, 0.0 if b == last.u else last.length, s_out))
        return np.vstack(pieces)

    def _shortcut(self, points: np.ndarray) -> np.ndarray:
        """Greedy string pulling: skip vertices while the straight segment stays free."""
        kept = [0]
        i = 0
        while i < len(points) - 1:
            step, good = 1, i + 1
            while i + step < len(points) and self.segment_is_free(points[i], points[i + step]):
                good = i + step
                step *= 2
            low, high = good, min(i + step, len(points))  # free at low, blocked at high
            while high - low > 1:
                mid = (low + high) // 2
                if self.segment_is_free(points[i], points[mid]):
                    low = mid
                else:
                    high = mid
            kept.append(low)
            i = low
        return points[kept]

    def route(self, start_xy: np.ndarray, goal_xy: np.ndarray) -> np.ndarray:
        """A collision-free polyline from start to goal through the roadmap (shortcut greedily).

        A point outside inflated free space (e.g. touching a wall) is first joined to the
        nearest reachable cell, at most ``MAX_SNAP`` metres away, by a straight segment that
        is not checked. A point in free space that the roadmap cannot reach (a room behind a
        too-narrow door), or farther than that from it, raises MapError.

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> path = _example_roadmap().route([0.5, 2.5], [2.5, 4.5])
        >>> path[0].tolist(), path[-1].tolist(), len(path) >= 3
        ([0.5, 2.5], [2.5, 4.5], True)
        """
        ends = []
        for name, xy in (("start", start_xy), ("goal", goal_xy)):
            xy = np.asarray(xy, dtype=np.float64).reshape(2)
            if not self.map.in_bounds(xy):
                xmin, xmax, ymin, ymax = self.map.extent()
                raise MapError(
                    f"route {name} is outside the map",
                    value=f"({xy[0]:.2f}, {xy[1]:.2f})",
                    source=self.map.name,
                    fix=f"use x in [{xmin:.1f}, {xmax:.1f}] and y in [{ymin:.1f}, {ymax:.1f}]",
                )
            ends.append(xy)
        start, goal = ends
        a, b = self._entry_point("start", start), self._entry_point("goal", goal)
        if self.segment_is_free(a, b):
            middle = np.vstack([a, b])
        else:
            entry, exit_ = self._link(a), self._link(b)
            inner = self._through_roadmap(entry, exit_)  # sub-polylines of free pathlets
            middle = np.vstack(
                [self._link_path(a, inner[0]), inner[1:-1], self._link_path(inner[-1], b)]
            )
            middle = self._shortcut(middle)
        path = np.vstack([start, middle, goal])
        keep = np.ones(len(path), dtype=bool)
        keep[1:] = np.any(np.diff(path, axis=0) != 0.0, axis=1)
        path = path[keep]
        return path if len(path) >= 2 else np.vstack([start, goal])  # both ends, even if equal

    def _link_path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """a to b: straight when free (the usual link), else a grid path (grid-linked entries)."""
        if self.segment_is_free(a, b):
            return np.vstack([a, b])
        return self._grid_path(a, b)
