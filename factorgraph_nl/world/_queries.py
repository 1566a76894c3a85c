"""Queries on a roadmap: nearest node and pathlet, free space, routes, free points in places.

Mixed into :class:`factorgraph_nl.world.roadmap.Roadmap`; the examples are there.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from factorgraph_nl.errors import PlacesError
from factorgraph_nl.world._polyline import cells_crossed, densify

__all__ = ["RoadmapQueries", "segment_in_mask"]


def segment_in_mask(occupancy_map: Any, mask: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
    """Whether every cell the segment a-b touches is True in ``mask`` (exact, not sampled).

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> m = OccupancyMap.from_array(np.zeros((3, 3)), resolution=1.0)
    >>> mask = np.ones((3, 3), dtype=bool)
    >>> mask[1, 1] = False
    >>> segment_in_mask(m, mask, [0.5, 0.5], [2.5, 0.5])
    True
    >>> segment_in_mask(m, mask, [0.5, 0.5], [2.5, 2.5])
    False
    """
    ends = occupancy_map.world_to_local(np.array([a, b], dtype=np.float64))
    resolution = occupancy_map.resolution
    start, end = ends[0] / resolution, ends[1] / resolution
    rows, cols = mask.shape
    # Most segments asked about run well clear of every False cell. Points under a cell
    # apart, each in a cell more than 2 cells (centre to centre) from any False cell, prove
    # it: every cell the segment touches has its centre within 0.71 + 0.5 + 0.71 = 1.92
    # cells of one such point's cell centre.
    # (Only for read-only masks: a mask that may still change is not cached.)
    if not mask.flags.writeable and _clear_of_false_cells(mask, start, end):
        return True
    cells = cells_crossed(start, end, unique=False)
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < rows) & (cells[:, 1] >= 0) & (cells[:, 1] < cols)
    return bool(inside.all() and mask[cells[:, 0], cells[:, 1]].all())


def _clear_of_false_cells(mask: np.ndarray, start: np.ndarray, end: np.ndarray) -> bool:
    # Sample points under a cell apart; each must lie in the mask, in a cell more than 2
    # cells from any False cell.
    count = 2 + int(np.linalg.norm(end - start))
    samples = np.floor(start + np.linspace(0.0, 1.0, count)[:, None] * (end - start))
    rows, cols = samples[:, 1].astype(np.int64), samples[:, 0].astype(np.int64)
    inside = (rows >= 0) & (rows < mask.shape[0]) & (cols >= 0) & (cols < mask.shape[1])
    return bool(inside.all() and (_clearance_cells(mask)[rows, cols] > 2.0).all())


_CLEARANCE: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _clearance_cells(mask: np.ndarray) -> np.ndarray:
    """Distance (cells, centre to centre) from each cell to the nearest False cell.

    Cached per mask object; only read-only masks are asked (a roadmap's are), so a cached
    transform cannot go stale.
    """
    known = _CLEARANCE.get(id(mask))
    if known is None or known[0] is not mask:
        from scipy.ndimage import distance_transform_edt

        if len(_CLEARANCE) > 16:
            _CLEARANCE.clear()
        # (Cells beyond the mask's edge count as False: pad before the transform.)
        padded = np.pad(np.asarray(mask, dtype=bool), 1, constant_values=False)
        known = (mask, distance_transform_edt(padded)[1:-1, 1:-1])
        _CLEARANCE[id(mask)] = known
    return known[1]


class RoadmapQueries:
    """Query methods; expects the attributes of ``Roadmap``.

    A mixin: :class:`~factorgraph_nl.world.roadmap.Roadmap` inherits these methods, and
    each method's own example runs on a small plus-shaped ``Roadmap``.

    Examples
    --------
    >>> from factorgraph_nl.world.roadmap import _example_roadmap
    >>> roadmap = _example_roadmap()
    >>> isinstance(roadmap, RoadmapQueries)
    True
    >>> bool(roadmap.is_free(np.array([2.5, 2.5]))), bool(roadmap.is_free(np.array([0.5, 0.5])))
    (True, False)
    """

    graph: Any
    pathlets: tuple
    map: Any
    free_mask: np.ndarray
    clearance_map: np.ndarray
    reachable: np.ndarray
    _cache: dict

    # --- nodes and pathlets -------------------------------------------------------------
    def node_xy(self, node: int) -> np.ndarray:
        """(x, y) of a node.

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> _example_roadmap().node_xy(0).shape
        (2,)
        """
        return np.array(self.graph.nodes[node]["xy"], dtype=np.float64)

    def nodes_xy(self) -> np.ndarray:
        """(N, 2) positions of all nodes, in node id order.

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> _example_roadmap().nodes_xy().shape
        (5, 2)
        """
        if "nodes_xy" not in self._cache:
            xy = [self.graph.nodes[n]["xy"] for n in sorted(self.graph.nodes)]
            self._cache["nodes_xy"] = np.array(xy, dtype=np.float64).reshape(-1, 2)
        return self._cache["nodes_xy"].copy()

    def nearest_node(self, xy: np.ndarray) -> int:
        """Id of the node closest to a point.

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> roadmap = _example_roadmap()
        >>> roadmap.graph.degree(roadmap.nearest_node(np.array([2.5, 2.5])))
        4
        """
        if "node_tree" not in self._cache:
            self._cache["node_tree"] = cKDTree(self.nodes_xy())
        _, index = self._cache["node_tree"].query(np.asarray(xy, dtype=np.float64))
        return int(sorted(self.graph.nodes)[int(index)])

    def _samples(self) -> tuple[cKDTree, np.ndarray, np.ndarray, np.ndarray]:
        if "samples" not in self._cache:
            spacing = self.map.resolution / 2.0
            points, owners, positions = [], [], []
            for pathlet in self.pathlets:
                samples, arc = densify(pathlet.polyline, spacing)
                points.append(samples)
                owners.append(np.full(len(samples), pathlet.id))
                positions.append(arc)
            xy = np.vstack(points)
            self._cache["samples"] = (
                cKDTree(xy),
                xy,
                np.concatenate(owners),
                np.concatenate(positions),
            )
        return self._cache["samples"]

    def nearest_pathlet(self, xy: np.ndarray) -> tuple[int, float, float]:
        """(pathlet id, distance in m, arc position in m along it) of the closest pathlet.

        Distances are to pathlet points sampled every half cell.

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> pathlet, distance, position = _example_roadmap().nearest_pathlet([2.45, 4.0])
        >>> distance < 0.15
        True
        """
        tree, _, owners, positions = self._samples()
        distance, index = tree.query(np.asarray(xy, dtype=np.float64))
        return int(owners[index]), float(distance), float(positions[index])

    def nearest_joinable_pathlet(
        self, xy: np.ndarray, *, within: float = 5.0, checks: int = 256
    ) -> tuple[int, float, float]:
        """Like :meth:`nearest_pathlet`, but the closest point a free straight line reaches.

        The closest pathlet point can lie behind a thin wall; a mover joins the roadmap
        at the nearest point, no more than ``within`` metres farther than the closest,
        whose straight segment from ``xy`` stays in free space (at most ``checks`` of
        them are tried, spread evenly by distance). When none does, or ``xy`` is not in
        free space itself, it is the closest point, as :meth:`nearest_pathlet` gives.

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> roadmap = _example_roadmap()
        >>> roadmap.nearest_joinable_pathlet([2.45, 4.0]) == roadmap.nearest_pathlet([2.45, 4.0])
        True
        """
        tree, xy_samples, owners, positions = self._samples()
        point = np.asarray(xy, dtype=np.float64)
        closest, nearest = tree.query(point)
        fallback = int(owners[nearest]), float(closest), float(positions[nearest])
        if self.segment_is_free(point, xy_samples[nearest]) or not self.is_free(point[None])[0]:
            return fallback
        near = np.asarray(tree.query_ball_point(point, closest + within), dtype=int)
        distances = np.linalg.norm(xy_samples[near] - point, axis=1)
        order = near[np.argsort(distances, kind="stable")]
        for index in order[:: max(1, len(order) // checks)]:
            if self.segment_is_free(point, xy_samples[index]):
                distance = float(np.linalg.norm(xy_samples[index] - point))
                return int(owners[index]), distance, float(positions[index])
        return fallback

    # --- free space ---------------------------------------------------------------------
    def _mask_at(self, mask: np.ndarray, xy: np.ndarray) -> np.ndarray:
        cells = self.map.world_to_cell(np.asarray(xy, dtype=np.float64))
        rows, cols = mask.shape
        inside = (cells[..., 0] >= 0) & (cells[..., 0] < rows)
        inside &= (cells[..., 1] >= 0) & (cells[..., 1] < cols)
        r = np.clip(cells[..., 0], 0, rows - 1)
        c = np.clip(cells[..., 1], 0, cols - 1)
        return inside & mask[r, c]

    def is_free(self, xy: np.ndarray) -> np.ndarray:
        """Whether the robot's disc fits at each point (inflated free space; False outside).

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> _example_roadmap().is_free(np.array([[2.5, 2.5], [0.1, 0.1]])).tolist()
        [True, False]
        """
        return self._mask_at(self.free_mask, xy)

    def is_reachable(self, xy: np.ndarray) -> np.ndarray:
        """Whether each point is in the free space connected to the corridors (``reachable``;
        False outside the map).

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> _example_roadmap().is_reachable(np.array([[2.5, 2.5], [-9.0, 0.0]])).tolist()
        [True, False]
        """
        return self._mask_at(self.reachable, xy)

    def segment_is_free(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight segment a-b stays in inflated free space (sampled densely).

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> roadmap = _example_roadmap()
        >>> roadmap.segment_is_free([2.5, 0.5], [2.5, 4.5]), roadmap.segment_is_free(
        ...     [2.5, 0.5], [4.5, 2.5])
        (True, False)
        """
        return segment_in_mask(self.map, self.free_mask, a, b)

    def clearance_at(self, xy: np.ndarray) -> np.ndarray:
        """Distance (m) from each point's cell to the nearest obstacle (0 outside the map).

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> round(float(_example_roadmap().clearance_at([2.45, 2.45])), 2)  # to corner (1.95, 1.95)
        0.71
        """
        cells = self.map.world_to_cell(np.asarray(xy, dtype=np.float64))
        inside = self.map._cells_in_bounds(cells)
        r = np.clip(cells[..., 0], 0, self.map.shape[0] - 1)
        c = np.clip(cells[..., 1], 0, self.map.shape[1] - 1)
        return np.where(inside, self.clearance_map[r, c], 0.0)

    # --- places -------------------------------------------------------------------------
    def free_point_in(self, place: Any) -> np.ndarray:
        """A reachable point inside a place: its centroid if the robot fits there, else the
        grid point inside with the most clearance (ties: nearest the centroid).

        Examples
        --------
        >>> from factorgraph_nl.world.roadmap import _example_roadmap
        >>> class Box:
        ...     centroid = np.array([0.2, 0.2])   # in the wall
        ...     def contains(self, xy):
        ...         xy = np.asarray(xy)
        ...         return (abs(xy[..., 0] - 0.5) < 0.6) & (abs(xy[..., 1] - 2.5) < 0.6)
        >>> _example_roadmap().free_point_in(Box()).round(2).tolist()
        [0.65, 2.45]
        """
        centroid = np.asarray(place.centroid, dtype=np.float64).reshape(2)
        if self._mask_at(self.reachable, centroid) and bool(place.contains(centroid)):
            return centroid
        cells = self._candidate_cells(place)
        points = self.map.cell_to_world(cells)
        inside = (
            np.asarray(place.contains(points), dtype=bool)
            & self.reachable[cells[:, 0], cells[:, 1]]
        )
        if not inside.any():
            raise PlacesError(
                "place has no free point the robot can reach",
                value=getattr(place, "name", str(centroid.tolist())),
                source=self.map.name,
                fix="move or enlarge the place so it covers open floor connected to the corridors",
            )
        points, cells = points[inside], cells[inside]
        clearance = self.clearance_map[cells[:, 0], cells[:, 1]]
        distance = np.linalg.norm(points - centroid, axis=1)
        best = np.lexsort((distance, -clearance))[0]
        return points[best]

    def _candidate_cells(self, place: Any) -> np.ndarray:
        """Grid cells in the place's bounding box (the whole map when it has none)."""
        polygon = getattr(place, "polygon", None)
        if polygon is not None and len(polygon):
            corners = np.asarray(polygon, dtype=np.float64)
        elif getattr(place, "radius", None) is not None:
            center, radius = np.asarray(place.center, dtype=np.float64), float(place.radius)
            corners = center + radius * np.array([[-1, -1], [1, 1], [-1, 1], [1, -1]])
        else:
            xmin, xmax, ymin, ymax = self.map.extent()
            corners = np.array([[xmin, ymin], [xmax, ymax], [xmin, ymax], [xmax, ymin]])
        cells = self.map.world_to_cell(corners)
        low = np.clip(cells.min(axis=0), 0, np.array(self.map.shape) - 1)
        high = np.clip(cells.max(axis=0), 0, np.array(self.map.shape) - 1)
        rows, cols = np.mgrid[low[0] : high[0] + 1, low[1] : high[1] + 1]
        return np.stack([rows.ravel(), cols.ravel()], axis=-1)
