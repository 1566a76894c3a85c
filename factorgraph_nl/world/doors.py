"""Door openings and junctions of a map: the landmarks of route directions.

"Take the second door on your right" counts *openings*: places where the free space
narrows between a room and the corridor it opens on. They are found on the roadmap, which
runs along the middle of the free space: walking a pathlet, the clearance (the distance to
the nearest obstacle, :attr:`~factorgraph_nl.world.roadmap.Roadmap.clearance_map`) dips to a
local minimum no wider than a door and widens again on both sides. Each opening has a centre,
a width (twice the clearance there), the direction of the pathlet through it (``axis``) and
the two points a little way along the pathlet on either side (``sides``), one of which lies
in the room.

"Turn left at the junction" counts *junctions*: the roadmap's nodes where three or more
pathlets meet (:func:`junctions`).

Both are facts about the map, like its rooms: the planner and the judge read the same
openings and each applies its own numbers to them.

Examples
--------
>>> import numpy as np
>>> from factorgraph_nl.world.maps import OccupancyMap
>>> from factorgraph_nl.world.roadmap import build_roadmap
>>> grid = np.full((60, 100), 100, dtype=np.int8)
>>> grid[5:20, 5:95] = 0     # a corridor 1.5 m wide ...
>>> grid[30:55, 20:45] = 0   # ... a room below it ...
>>> grid[20:30, 30:38] = 0   # ... joined by a 0.8 m door
>>> roadmap = build_roadmap(OccupancyMap.from_array(grid, resolution=0.1))
>>> [door] = find_openings(roadmap)   # one opening, about where the door is
>>> bool(abs(door.xy[0] - 3.4) < 0.2 and 0.4 < door.width <= 0.8)
True
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.world.paths import arc_lengths

__all__ = ["Opening", "find_openings", "junctions", "straight_on_to_wall", "way_ahead"]

#: The widest opening (m) that counts as a door; wider narrowings are corridor bends.
DOOR_WIDTH = 1.6
#: How much wider (m of clearance) the free space must get on both sides of an opening.
WIDENING = 0.25
#: How far (m) along the pathlet to look for the widening on each side.
LOOK = 1.5
#: Openings closer than this (m) are one opening.
MERGE = 1.6
_STEP = 0.05  # metres between samples along a pathlet


@dataclass(frozen=True, eq=False)
class Opening:
    """One door opening: centre, width, the pathlet's direction there and its two sides.

    Examples
    --------
    >>> o = Opening(0, np.array([1.0, 0.0]), 0.8, np.array([0.0, 1.0]),
    ...             np.array([[1.0, -1.0], [1.0, 1.0]]))
    >>> o.label, o.width
    ('door 0', 0.8)
    """

    index: int
    xy: np.ndarray
    width: float
    axis: np.ndarray
    sides: np.ndarray

    @property
    def label(self) -> str:
        """The entity label the grounding graph uses: ``"door N"``.

        Examples
        --------
        >>> Opening(3, np.zeros(2), 0.8, np.array([1.0, 0]), np.zeros((2, 2))).label
        'door 3'
        """
        return f"door {self.index}"


def _resample(polyline: np.ndarray) -> np.ndarray:
    seg = np.linalg.norm(np.diff(polyline, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    if cum[-1] <= 0:
        return polyline[:1]
    query = np.arange(0.0, cum[-1] + 1e-9, _STEP)
    return np.stack([np.interp(query, cum, polyline[:, d]) for d in (0, 1)], axis=1)


def _clearance(roadmap, points: np.ndarray) -> np.ndarray:
    cells = roadmap.map.world_to_cell(points)
    rows = np.clip(cells[:, 0], 0, roadmap.clearance_map.shape[0] - 1)
    cols = np.clip(cells[:, 1], 0, roadmap.clearance_map.shape[1] - 1)
    return roadmap.clearance_map[rows, cols]


def find_openings(roadmap) -> list[Opening]:
    """The door openings along ``roadmap``'s pathlets (cached on the roadmap).

    Examples
    --------
    >>> import numpy as np
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> from factorgraph_nl.world.roadmap import build_roadmap
    >>> grid = np.full((20, 100), 100, dtype=np.int8)
    >>> grid[2:18, 2:98] = 0   # one wide hall: no narrowing, no door
    >>> find_openings(build_roadmap(OccupancyMap.from_array(grid, resolution=0.1)))
    []
    """
    cache = getattr(roadmap, "_cache", None)
    if cache is not None and "openings" in cache:
        return cache["openings"]
    look = round(LOOK / _STEP)
    found: list[tuple[np.ndarray, float, np.ndarray, np.ndarray]] = []
    for pathlet in roadmap.pathlets:
        points = _resample(np.asarray(pathlet.polyline, float))
        if len(points) < 3:
            continue
        gap = _clearance(roadmap, points)
        for i in range(1, len(points) - 1):
            c = gap[i]
            if 2 * c > DOOR_WIDTH or c > gap[i - 1] or c > gap[i + 1]:
                continue
            before, after = gap[max(0, i - look) : i], gap[i + 1 : i + 1 + look]
            if not len(before) or not len(after):
                continue
            if before.max() < c + WIDENING or after.max() < c + WIDENING:
                continue
            a, b = points[max(0, i - look // 2)], points[min(len(points) - 1, i + look // 2)]
            axis = (b - a) / max(float(np.linalg.norm(b - a)), 1e-9)
            found.append((points[i], float(2 * c), axis, np.stack([a, b])))
    found.sort(key=lambda item: item[1])  # the narrowest of a cluster stands for it
    kept: list[tuple[np.ndarray, float, np.ndarray, np.ndarray]] = []
    for item in found:
        if all(np.linalg.norm(item[0] - other[0]) >= MERGE for other in kept):
            kept.append(item)
    kept.sort(key=lambda item: (round(float(item[0][0]), 1), round(float(item[0][1]), 1)))
    openings = [
        Opening(k, xy.copy(), width, axis, sides) for k, (xy, width, axis, sides) in enumerate(kept)
    ]
    if cache is not None:
        cache["openings"] = openings
    return openings


def junctions(roadmap) -> np.ndarray:
    """The (x, y) of every roadmap node where three or more pathlets meet, (J, 2).

    Examples
    --------
    >>> import numpy as np
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> from factorgraph_nl.world.roadmap import build_roadmap
    >>> grid = np.full((50, 50), 100, dtype=np.int8)
    >>> grid[20:30, 2:48] = 0
    >>> grid[2:48, 20:30] = 0  # a plus-shaped corridor
    >>> found = junctions(build_roadmap(OccupancyMap.from_array(grid, resolution=0.1)))
    >>> len(found), bool(np.abs(found - 2.5).max() < 0.2)
    (1, True)
    """
    nodes = [n for n, d in roadmap.graph.degree() if d >= 3]
    if not nodes:
        return np.zeros((0, 2))
    return np.array([roadmap.node_xy(n) for n in nodes], float)


#: The smallest cosine between the way so far and the pathlet it goes on along.
STRAIGHT_ON = 0.8


def _direction(line: np.ndarray, run: float = 1.5) -> np.ndarray:
    arc = arc_lengths(line)
    j = min(int(np.searchsorted(arc, run)), len(line) - 1)
    step = line[j] - line[0]
    return step / max(float(np.linalg.norm(step)), 1e-9)


def way_ahead(roadmap, origin, heading, length: float = 40.0) -> np.ndarray:
    """The roadmap's way on from ``origin`` along ``heading``: a polyline (P, 2).

    From the nearest pathlet, in the direction nearer ``heading``, it goes on at each node
    along the pathlet that turns least, while that one turns by less than about 37 degrees
    (cosine :data:`STRAIGHT_ON`), for at most ``length`` metres: the corridor ahead.

    Examples
    --------
    >>> import numpy as np
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> from factorgraph_nl.world.roadmap import build_roadmap
    >>> grid = np.full((50, 50), 100, dtype=np.int8)
    >>> grid[20:30, 2:48] = 0
    >>> grid[2:48, 20:30] = 0  # a plus-shaped corridor
    >>> way = way_ahead(build_roadmap(OccupancyMap.from_array(grid, resolution=0.1)),
    ...                 [1.0, 2.5], [1.0, 0.0])
    >>> bool(way[-1][0] > 4.0 and abs(way[-1][1] - 2.5) < 0.3)  # straight on, east
    True
    """
    origin = np.asarray(origin, float)
    heading = np.asarray(heading, float) / max(float(np.linalg.norm(heading)), 1e-9)
    pid, _, position = roadmap.nearest_pathlet(origin)
    pathlet = next(p for p in roadmap.pathlets if p.id == pid)
    line = np.asarray(pathlet.polyline, float)
    arc = arc_lengths(line)
    cut = int(np.searchsorted(arc, position))
    point = np.array([np.interp(position, arc, line[:, d]) for d in (0, 1)])
    forward = np.vstack([point, line[cut:]])
    backward = np.vstack([point, line[:cut][::-1]])
    if _direction(forward) @ heading >= _direction(backward) @ heading:
        piece, node = forward, pathlet.v
    else:
        piece, node = backward, pathlet.u
    way = [origin, *piece]
    used = {pathlet.id}
    while float(arc_lengths(np.array(way))[-1]) < length:
        here = np.array(way[-1])
        direction = -_direction(np.array(way)[::-1])  # the way's last stretch
        best = None
        for _, other, key, data in roadmap.graph.edges(node, keys=True, data=True):
            if key in used:
                continue
            nxt = np.asarray(data["pathlet"].polyline, float)
            if np.linalg.norm(nxt[0] - here) > np.linalg.norm(nxt[-1] - here):
                nxt = nxt[::-1]
            cosine = float(_direction(nxt) @ direction)
            if cosine >= STRAIGHT_ON and (best is None or cosine > best[0]):
                best = (cosine, key, nxt, other)
        if best is None:
            break
        _, key, nxt, node = best
        used.add(key)
        way.extend(nxt[1:])
    return np.array(way, float)


def straight_on_to_wall(
    is_free: Callable[[np.ndarray], np.ndarray],
    way: np.ndarray,
    backoff: float = 0.8,
    run: float = 10.0,
    fan: float = 20.0,
    reach: float = 30.0,
) -> np.ndarray:
    """``way`` carried on past the roadmap's last node to ``backoff`` metres short of the
    farthest wall straight ahead: the longest free ray within ``fan`` degrees of the way's
    direction over its last ``run`` metres (at most ``reach`` metres).

    The roadmap's skeleton stops short of a corridor's far wall, and where pathlets fork
    round clutter at the end no single one goes straight on: the free space says where the
    hall ends. ``is_free`` maps points (N, 2) to booleans (``Roadmap.is_free``: where the
    robot's disc fits, so that a sliver of free cells beyond the wall does not count).

    Examples
    --------
    >>> import numpy as np
    >>> def free(xy):  # a corridor 2 m wide, its far wall at x = 10
    ...     xy = np.asarray(xy)
    ...     return (xy[:, 0] < 10.0) & (np.abs(xy[:, 1]) < 1.0)
    >>> straight_on_to_wall(free, np.array([[0.0, 0.0], [4.0, 0.0]]))[-1].round(1).tolist()
    [9.2, 0.0]
    """
    way = np.asarray(way, float)
    chord = -_direction(way[::-1], run)
    steps = np.arange(0.1, reach, 0.1)
    best, longest = None, backoff + 0.1
    for degrees in np.linspace(-fan, fan, 9):
        turn = np.radians(degrees)
        direction = np.array(
            [
                chord[0] * np.cos(turn) - chord[1] * np.sin(turn),
                chord[0] * np.sin(turn) + chord[1] * np.cos(turn),
            ]
        )
        blocked = np.flatnonzero(~np.asarray(is_free(way[-1] + steps[:, None] * direction)))
        length = steps[blocked[0]] if len(blocked) else steps[-1] + backoff
        # nearest the way's own direction among rays as long (to within a step)
        if length > longest + 0.1 or (abs(length - longest) <= 0.1 and degrees == 0.0):
            best, longest = way[-1] + (length - backoff) * direction, length
    return way if best is None else np.vstack([way, best])
