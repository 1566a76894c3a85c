"""Looking for someone the robot was told of but cannot see: a search of the building.

"Bring Maria to the kitchen", said to a robot that sees 10 m in line of sight, with Maria
somewhere else on the floor: nothing in view matches "Maria", and standing still until she
turns up may take for ever. :class:`PersonSearch` keeps, for points of the free floor
(:data:`SAMPLE_SPACING` apart), when the robot last had them in sight, and sends it to the
lookout that would bring the most of the floor not seen lately into view per metre of the
way there: next-best-view exploration, with a memory that fades (a person walks, so what
was looked at ``forget_seconds`` ago may hide them again).

- The lookouts are the roadmap's nodes and the places' free points; what each one sees
  (within ``sensor_range``, in line of sight on the occupancy grid) is computed once per
  map and kept.
- The way to each lookout is measured along the roadmap
  (:mod:`~factorgraph_nl.world.roadmap_points`).
- The robot keeps its lookout until it is there or most of what it would show has been
  seen on the way, so it does not dither between two equal ones.

This is the robot's own search: it uses its own sensor's range and the map, and knows
nothing of where the person is.

Examples
--------
On the corridor map, a robot in the office with nothing seen yet goes to look along the
corridor; once it has looked from everywhere, no lookout shows anything new.

>>> from factorgraph_nl.testing import corridor_world
>>> search = PersonSearch(corridor_world(), sensor_range=6.0)
>>> search.look(0.0, np.array([2.0, 1.0]))
>>> goal = search.next_goal(0.0, np.array([2.0, 1.0]))
>>> bool(np.linalg.norm(goal - [2.0, 1.0]) > 3.0)
True
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.world.roadmap_points import roadmap_points

__all__ = ["SAMPLE_SPACING", "PersonSearch"]

#: Metres between the floor points whose last sighting the search keeps.
SAMPLE_SPACING = 1.0
#: Metres added to every way's length: a lookout next to the robot is not worth infinitely
#: much, and a far one that shows a lot beats a near one that shows a little.
WAY_OFFSET = 5.0
#: The robot is at its lookout within this distance (m).
THERE = 1.0
#: A lookout is given up once what it would show has shrunk below this share of what it
#: showed when chosen (seen on the way there).
SPENT = 0.25

_LOOKOUTS: weakref.WeakKeyDictionary[Any, dict[float, Any]] = weakref.WeakKeyDictionary()


def _floor(world: Any) -> np.ndarray:
    """Free, reachable points of the floor on a :data:`SAMPLE_SPACING` lattice."""
    xmin, xmax, ymin, ymax = world.map.extent()
    xs = np.arange(xmin + SAMPLE_SPACING / 2, xmax, SAMPLE_SPACING)
    ys = np.arange(ymin + SAMPLE_SPACING / 2, ymax, SAMPLE_SPACING)
    grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    roadmap = world.roadmap
    cells = world.map.world_to_cell(grid)
    rows, cols = roadmap.reachable.shape
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < rows) & (cells[:, 1] >= 0) & (cells[:, 1] < cols)
    ok = inside.copy()
    ok[inside] = roadmap.reachable[cells[inside, 0], cells[inside, 1]]
    return grid[ok]


def _lookouts(world: Any, sensor_range: float) -> dict[str, Any]:
    """The floor points, the lookouts and which floor points each lookout sees (kept)."""
    kept = _LOOKOUTS.setdefault(world, {})
    if sensor_range in kept:
        return kept[sensor_range]
    floor = _floor(world)
    points = [np.asarray(world.roadmap.nodes_xy(), dtype=float).reshape(-1, 2)]
    for place in world.places.places:
        try:
            points.append(np.asarray(world.roadmap.free_point_in(place), float).reshape(1, 2))
        except FgnlError:
            continue  # a place the robot cannot enter is looked into from outside
    lookouts = np.concatenate(points)
    tree = cKDTree(floor)
    pairs = tree.query_ball_point(lookouts, sensor_range)
    owners = np.repeat(np.arange(len(lookouts)), [len(p) for p in pairs])
    seen = np.concatenate([np.asarray(p, dtype=int) for p in pairs]) if len(owners) else owners
    visible = world.visibility.is_visible(floor[seen], lookouts[owners]) if len(seen) else []
    shows = [seen[(owners == k) & visible] for k in range(len(lookouts))]
    found = {"floor": floor, "tree": tree, "lookouts": lookouts, "shows": shows}
    kept[sensor_range] = found
    return found


@dataclass
class PersonSearch:
    """Where to look next for someone not in view (see the module's docstring).

    Parameters
    ----------
    world : World
        The map, roadmap, places and line of sight.
    sensor_range : float
        How far (m) the robot's people sensor sees.
    forget_seconds : float
        How long (s) a floor point looked at counts as searched: long enough to cross a
        floor, short enough that someone walking about is looked for again.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> PersonSearch(corridor_world()).sensor_range
    10.0
    """

    world: Any
    sensor_range: float = 10.0
    forget_seconds: float = 60.0
    goal_: np.ndarray | None = field(default=None, init=False)
    _seen_at: np.ndarray | None = field(default=None, init=False, repr=False)
    _chosen_gain: float = field(default=0.0, init=False, repr=False)

    def _state(self) -> dict[str, Any]:
        found = _lookouts(self.world, float(self.sensor_range))
        if self._seen_at is None:
            self._seen_at = np.full(len(found["floor"]), -np.inf)
        return found

    def look(self, time: float, robot_xy: np.ndarray) -> None:
        """Mark what the robot at ``robot_xy`` has in sight at ``time`` as searched.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> search = PersonSearch(corridor_world(), sensor_range=3.0)
        >>> search.look(0.0, np.array([2.0, 1.0]))
        >>> bool(search.unseen(0.0).sum() < search.unseen(-100.0).sum())
        True
        """
        found = self._state()
        here = np.asarray(robot_xy, dtype=float).reshape(2)
        near = np.asarray(found["tree"].query_ball_point(here, self.sensor_range), dtype=int)
        if len(near) == 0:
            return
        pairs = np.broadcast_to(here, (len(near), 2))
        visible = self.world.visibility.is_visible(found["floor"][near], pairs)
        self._seen_at[near[visible]] = float(time)

    def unseen(self, time: float) -> np.ndarray:
        """Per floor point: whether it has not been in sight within ``forget_seconds``.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> bool(PersonSearch(corridor_world()).unseen(0.0).all())
        True
        """
        self._state()
        return float(time) - self._seen_at > self.forget_seconds

    def _gains(self, time: float) -> np.ndarray:
        found, unseen = self._state(), self.unseen(time)
        return np.array([float(unseen[shows].sum()) for shows in found["shows"]])

    def next_goal(self, time: float, robot_xy: np.ndarray) -> np.ndarray | None:
        """The lookout to drive to now (None: nothing unseen is in view from any lookout).

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> search = PersonSearch(corridor_world(), sensor_range=50.0)
        >>> search.look(0.0, np.array([10.0, 1.0]))
        >>> search.next_goal(1.0, np.array([10.0, 1.0])) is None  # it all lies in sight
        True
        """
        found = self._state()
        gains = self._gains(time)
        here = np.asarray(robot_xy, dtype=float).reshape(2)
        if self.goal_ is not None:
            k = int(np.argmin(np.linalg.norm(found["lookouts"] - self.goal_, axis=1)))
            there = np.linalg.norm(here - self.goal_) <= THERE
            if not there and gains[k] > max(SPENT * self._chosen_gain, 0.0):
                return self.goal_
        if not gains.any():
            self.goal_ = None
            return None
        points = roadmap_points(self.world.roadmap)
        start, ends = points.nearest(here)[0], points.nearest(found["lookouts"])
        ways = dijkstra(points.matrix, indices=int(start))[ends]
        ways = np.where(np.isfinite(ways), ways, np.inf)
        value = gains / (ways + WAY_OFFSET)
        best = int(np.argmax(value))
        if not np.isfinite(ways[best]) or gains[best] <= 0:
            self.goal_ = None
            return None
        self.goal_, self._chosen_gain = found["lookouts"][best].copy(), float(gains[best])
        return self.goal_
