"""Looking for someone the robot was told of but cannot see: a search of the building.

"Bring Maria to the kitchen", said to a robot that sees 10 m in line of sight, with Maria
somewhere else on the floor: nothing in view matches "Maria", and standing still until she
turns up may take for ever. :class:`PersonSearch` looks room by room, nearest first, as a
person sent to fetch someone does:

- It keeps, for points of the free floor (:data:`SAMPLE_SPACING` apart), when the robot
  last had them in sight (within ``sensor_range``, in line of sight on the occupancy
  grid). The memory fades: a person walks, so what was looked at ``forget_seconds`` ago may
  hide them again.
- A place (a room, a corridor: the map's places) has been searched once
  :data:`SEARCHED` of its floor points have been in sight lately, or the robot has been at
  its free point lately. The robot drives into the
  nearest place not yet searched, the way measured along the roadmap
  (:mod:`~factorgraph_nl.world.roadmap_points`) to the place's free point, and keeps it as
  its goal until it is there or the place has been searched on the way (so it does not
  dither between two alike). Corridors are searched on the way from room to room.

This is the robot's own search: it uses its own sensor's range and the map, and knows
nothing of where the person is.

Examples
--------
On the corridor map (office, corridor, lounge up a side branch, kitchen), a robot in the
office goes to look in the nearest place it has not searched; looking from each place it
is sent to, it has soon searched them all.

>>> from factorgraph_nl.testing import corridor_world
>>> search = PersonSearch(corridor_world(), sensor_range=6.0)
>>> here, names = np.array([2.0, 1.0]), []
>>> for t in range(10):
...     search.look(float(t), here)
...     goal = search.next_goal(float(t), here)
...     if goal is None:
...         break
...     names.append(search.place_); here = goal
>>> names[0], goal is None
('lounge', True)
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

__all__ = ["SAMPLE_SPACING", "SEARCHED", "PersonSearch"]

#: Metres between the floor points whose last sighting the search keeps.
SAMPLE_SPACING = 1.0
#: Share of a place's floor points in sight lately for it to count as searched (a room
#: seen from its door, with a corner out of view, has been looked into).
SEARCHED = 0.6
#: The robot is at a place's free point within this distance (m).
THERE = 1.0

_FLOORS: weakref.WeakKeyDictionary[Any, dict[str, Any]] = weakref.WeakKeyDictionary()


def _floor(world: Any) -> dict[str, Any]:
    """Free, reachable floor points on a :data:`SAMPLE_SPACING` lattice, which place each
    is in (-1: none), and each searchable place's free point (kept per world)."""
    found = _FLOORS.get(world)
    if found is not None:
        return found
    xmin, xmax, ymin, ymax = world.map.extent()
    xs = np.arange(xmin + SAMPLE_SPACING / 2, xmax, SAMPLE_SPACING)
    ys = np.arange(ymin + SAMPLE_SPACING / 2, ymax, SAMPLE_SPACING)
    grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    roadmap = world.roadmap
    floor = grid[roadmap.is_reachable(grid)]
    owner = np.full(len(floor), -1)
    names, goals = [], []
    for place in world.places.places:
        try:
            goal = np.asarray(roadmap.free_point_in(place), dtype=float).reshape(2)
        except FgnlError:
            continue  # a place the robot cannot enter is looked into from outside, or not
        inside = np.asarray(place.contains(floor), dtype=bool) & (owner < 0)
        if not inside.any():
            continue
        owner[inside] = len(names)
        names.append(place.name)
        goals.append(goal)
    found = {
        "floor": floor,
        "tree": cKDTree(floor),
        "owner": owner,
        "names": names,
        "goals": np.array(goals, dtype=float).reshape(-1, 2),
    }
    _FLOORS[world] = found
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

    Attributes
    ----------
    goal_ : ndarray or None
        The free point of the place the robot is sent to.
    place_ : str or None
        That place's name.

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
    place_: str | None = field(default=None, init=False)
    _seen_at: np.ndarray | None = field(default=None, init=False, repr=False)
    _visited: dict[str, float] = field(default_factory=dict, init=False, repr=False)

    def _state(self) -> dict[str, Any]:
        found = _floor(self.world)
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
        >>> bool(search.unseen(0.0).sum() < len(search.unseen(0.0)))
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

    def searched(self, time: float) -> dict[str, bool]:
        """Per place: whether :data:`SEARCHED` of its floor has been in sight lately.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> search = PersonSearch(corridor_world(), sensor_range=3.0)
        >>> search.look(0.0, np.array([2.0, 1.0]))
        >>> search.searched(0.0)["office"], search.searched(0.0)["kitchen"]
        (True, False)
        """
        found = self._state()
        owner, seen = found["owner"], ~self.unseen(time)
        counts = np.bincount(owner[owner >= 0], minlength=len(found["names"]))
        hits = np.bincount(owner[(owner >= 0) & seen], minlength=len(found["names"]))
        share = hits / np.maximum(counts, 1)
        # a place the robot has stood in lately is searched, though a corner hid some of it
        recent = {n for n, t in self._visited.items() if float(time) - t <= self.forget_seconds}
        return {
            name: bool(share[k] >= SEARCHED or name in recent)
            for k, name in enumerate(found["names"])
        }

    def next_goal(self, time: float, robot_xy: np.ndarray) -> np.ndarray | None:
        """The free point of the place to drive to now (None: every place searched lately).

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> search = PersonSearch(corridor_world(), sensor_range=50.0)
        >>> search.look(0.0, np.array([10.0, 1.0]))
        >>> search.next_goal(1.0, np.array([10.0, 1.0])) is None  # all of it is in sight
        True
        """
        found = self._state()
        done = self.searched(time)
        here = np.asarray(robot_xy, dtype=float).reshape(2)
        if self.goal_ is not None:
            if np.linalg.norm(here - self.goal_) > THERE:
                if not done.get(self.place_ or "", True):
                    return self.goal_
            else:
                self._visited[self.place_ or ""] = float(time)
                done[self.place_ or ""] = True
        open_ = [k for k, name in enumerate(found["names"]) if not done[name]]
        if not open_:
            self.goal_ = self.place_ = None
            return None
        points = roadmap_points(self.world.roadmap)
        start = int(points.nearest(here)[0])
        ends = points.nearest(found["goals"][open_])
        ways = dijkstra(points.matrix, indices=start)[ends]
        best = int(np.argmin(ways))
        if not np.isfinite(ways[best]):
            self.goal_ = self.place_ = None
            return None
        k = open_[best]
        self.goal_, self.place_ = found["goals"][k].copy(), found["names"][k]
        return self.goal_
