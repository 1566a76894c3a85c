"""What the relation demonstrators share: dense routes, approaches, cuts, still figures.

Also the figures that do not move (inside, near or far from a region) and the random paths
that are negatives of every relation.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from factorgraph_nl.models.demonstrations.episode import Episode
from factorgraph_nl.models.demonstrations.motion import arc_positions, at_arc, wobble
from factorgraph_nl.models.demonstrations.regions import LandmarkRegion

__all__ = [
    "INSIDE_DEPTH",
    "STILL_DEMONSTRATORS",
    "random_path",
    "still_far",
    "still_inside",
    "still_near",
]


def _dense(line: np.ndarray, spacing: float = 0.25) -> np.ndarray:
    cum = arc_positions(line)
    return at_arc(line, np.linspace(0.0, cum[-1], max(2, int(cum[-1] / spacing) + 1)))


def _finish(rng, line: np.ndarray, amplitude: float = 0.12):
    line = _dense(line)
    return wobble(rng, line, amplitude) if len(line) >= 3 else line


def _distance(landmark: LandmarkRegion, xy: np.ndarray) -> np.ndarray:
    return np.asarray(landmark.region.distance(xy), dtype=float)


def _approach(rng, episode: Episode, landmark: LandmarkRegion, low=5.0, high=30.0):
    """A dense route ending at the region's node, from a node ``low``-``high`` m away."""
    router = episode.router
    sources = [
        n
        for n in router.reachable(landmark.node)
        if low <= router.distance(landmark.node, n) <= high
    ]
    if not sources:
        return None
    line = _dense(router.route(int(rng.choice(sources)), landmark.node))
    if _distance(landmark, line[:1])[0] <= 1.0:
        return None
    return line


def _leave(rng, episode, landmark, low=5.0, high=30.0):
    line = _approach(rng, episode, landmark, low, high)
    return None if line is None else line[::-1]


def _cut_where(line: np.ndarray, mask: np.ndarray, rng) -> np.ndarray | None:
    hits = np.flatnonzero(mask)
    if len(hits) == 0:
        return None
    end = int(rng.choice(hits[: max(1, len(hits) // 2 + 1)]))
    return line[: end + 1] if end >= 1 else None


#: Metres inside the boundary a demonstration of "to", "into" or "in" ends (or an inside
#: point lies): a person who walks into a room takes a step or two past the doorway.
INSIDE_DEPTH = 0.5


def _well_inside(landmark: LandmarkRegion, xy: np.ndarray) -> np.ndarray:
    region = landmark.region
    return region.contains(xy) & (np.asarray(region.boundary_distance(xy)) >= INSIDE_DEPTH)


def _inside_points(rng, landmark, count):
    polygon = landmark.region.polygon
    low, high = polygon.min(axis=0), polygon.max(axis=0)
    points = rng.uniform(low, high, (count * 20, 2))
    points = points[_well_inside(landmark, points)]
    return points[:count] if len(points) >= count else None


def _still(rng, landmark: LandmarkRegion, where: str):
    """A figure that does not move (the planner's "stay"): inside, near or far from the region."""
    if where == "inside":
        points = _inside_points(rng, landmark, 1)
        if points is None:
            return None
        point = points[0]
    else:
        angle = rng.uniform(0, 2 * np.pi)
        direction = np.array([np.cos(angle), np.sin(angle)])
        reach = np.abs((landmark.region.polygon - landmark.region.centroid) @ direction).max()
        gap = rng.uniform(0.3, 1.8) if where == "near" else rng.uniform(3.0, 25.0)
        point = landmark.region.centroid + direction * (reach + gap)
        if (where == "near") != bool(_distance(landmark, point[None])[0] < 2.0):
            return None
        if landmark.region.contains(point[None])[0]:
            return None
    steps = int(rng.integers(2, 16))
    jitter = rng.normal(0, 0.02, (steps, 2)) if rng.random() < 0.5 else np.zeros((steps, 2))
    return point + jitter


def still_inside(rng, episode, landmark):
    """Stay inside the region ("in" it; left out of "to", "into", "near").

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = still_inside(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool((distance == 0).all())
    (2, True)
    """
    return _still(rng, landmark, "inside")


def still_near(rng, episode, landmark):
    """Stay 0.3-1.8 m outside it (left out of "near" and "by"; negative elsewhere).

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = still_near(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(((distance >= 0.3) & (distance <= 1.8)).all())
    (2, True)
    """
    return _still(rng, landmark, "near")


def still_far(rng, episode, landmark):
    """Stay 3-25 m away: negative for every relation.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = still_far(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool((distance >= 3).all())
    (2, True)
    """
    return _still(rng, landmark, "far")


#: still kind -> its demonstrator (negatives and edge cases every relation must see).
STILL_DEMONSTRATORS: dict[str, Callable] = {
    "still/inside": still_inside,
    "still/near": still_near,
    "still/far": still_far,
}


def random_path(rng, episode: Episode, landmark: LandmarkRegion):
    """Negative for every relation: a route between random nodes somewhere on the map.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = random_path(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], len(path) > 1
    (2, True)
    """
    picked = episode.pick_route(rng, 2.0, 40.0)
    return None if picked is None else _finish(rng, picked[2])
