"""Scripted spatial-relation demonstrators: one path per call against a landmark region.

Each demonstrator takes a :class:`~.regions.LandmarkRegion` and returns a (T, 2) path that
a person would describe with its relation ("to the kitchen", "past the desk", "down the
hall"), or ``None`` when that region does not suit it (the generator draws again). Paths
are roadmap routes cut where the relation is satisfied, walked with varied speeds and
wobble, or, where the geometry matters more than the map (around, across, in), smooth
hand-shaped curves with noise.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from factorgraph_nl.models.demonstrations.relation_paths import (
    _approach,
    _cut_where,
    _distance,
    _finish,
    _inside_points,
    _leave,
    _well_inside,
)

__all__ = ["RELATION_DEMONSTRATORS"]


def to(rng, episode, landmark):
    """Start outside (at least 1 m), end inside (at least 0.35 m).

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = to(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[0] >= 1 and distance[-1] == 0)
    (2, True)
    """
    line = _approach(rng, episode, landmark)
    if line is None:
        return None
    inside = _well_inside(landmark, line)
    cut = _cut_where(line, inside, rng)
    return None if cut is None else _finish(rng, cut, 0.08)


def towards(rng, episode, landmark):
    """Head for the region and stop outside it, having closed 58-75% of the distance.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = towards(np.random.default_rng(1), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(0 < distance[-1] < distance[0])
    (2, True)
    """
    line = _approach(rng, episode, landmark, 8.0, 35.0)
    if line is None:
        return None
    centre = np.linalg.norm(line - landmark.region.centroid, axis=1)
    ok = (centre <= rng.uniform(0.25, 0.42) * centre[0]) & (_distance(landmark, line) >= 1.0)
    cut = _cut_where(line, ok, rng)
    return None if cut is None else _finish(rng, cut)


def near(rng, episode, landmark):
    """End 0.3-2 m outside the region (coming from afar, or pottering nearby).

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = near(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(0.3 <= distance[-1] <= 2)
    (2, True)
    """
    line = _approach(rng, episode, landmark, 3.0, 30.0)
    if line is None:
        return None
    gap = _distance(landmark, line)
    cut = _cut_where(line, (gap > 0.3) & (gap < 2.0), rng)
    if cut is None:
        return None
    if rng.random() < 0.3:
        cut = cut[-min(len(cut), int(rng.integers(8, 20))) :]
    return _finish(rng, cut, 0.08)


def in_(rng, episode, landmark):
    """Move about inside the region and end there (sometimes entering from just outside).

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = in_(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[-1] == 0)
    (2, True)
    """
    points = _inside_points(rng, landmark, int(rng.integers(2, 5)))
    if points is None:
        return None
    if rng.random() < 0.3:
        centroid = landmark.region.centroid
        outward = points[0] - centroid
        outward /= max(np.linalg.norm(outward), 1e-9)
        start = points[0] + outward * (np.abs(_distance(landmark, points[:1])[0]) + 0.5)
        points = np.concatenate([start[None], points])
    return _finish(rng, points, 0.05)


def into(rng, episode, landmark):
    """Like "to", entering a little further.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = into(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[0] > 1 and distance[-1] == 0)
    (2, True)
    """
    line = to(rng, episode, landmark)
    if line is None:
        return None
    extra = _inside_points(rng, landmark, 1)
    return line if extra is None else _finish(rng, np.concatenate([line, extra]), 0.03)


def through(rng, episode, landmark):
    """Enter the region and leave it on the far side: a route through its node.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = through(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[0] > 0 and distance.min() == 0 and distance[-1] > 0)
    (2, True)
    """
    line = _approach(rng, episode, landmark, 4.0, 25.0)
    onward = _leave(rng, episode, landmark, 4.0, 25.0)
    if line is None or onward is None:
        return None
    full = np.concatenate([line, onward[1:]])
    inside = landmark.region.contains(full)
    if not inside.any() or inside[-1] or inside[0] or np.linalg.norm(full[0] - full[-1]) < 4.0:
        return None
    return _finish(rng, full)


def _chord_across(rng, landmark, axis):
    centre = landmark.region.centroid + rng.normal(0, 0.2, 2)
    extent = np.abs((landmark.region.polygon - centre) @ axis).max()
    margin = rng.uniform(0.5, 2.0, 2)
    line = np.array([centre - axis * (extent + margin[0]), centre + axis * (extent + margin[1])])
    return line


def across(rng, episode, landmark):
    """Cross the region from one side to the opposite side, roughly straight.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = across(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance.min() == 0)  # it crosses the room
    (2, True)
    """
    if landmark.kind == "corridor":
        axis = np.array([-landmark.axis[1], landmark.axis[0]])
    else:
        angle = rng.uniform(0, 2 * np.pi)
        axis = np.array([np.cos(angle), np.sin(angle)])
    return _finish(rng, _chord_across(rng, landmark, axis), 0.08)


def _corridor_run(rng, landmark, offset: float):
    polygon, axis = landmark.region.polygon, landmark.axis
    normal = np.array([-axis[1], axis[0]])
    centre = landmark.region.centroid + normal * offset
    half = np.abs((polygon - landmark.region.centroid) @ axis).max()
    start, end = -half * rng.uniform(0.7, 1.2), half * rng.uniform(0.7, 1.2)
    line = np.array([centre + axis * start, centre + axis * end])
    return line if rng.random() < 0.5 else line[::-1]


def down(rng, episode, landmark):
    """Walk the length of a corridor, inside it.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = down(np.random.default_rng(0), Episode(router, 0.1), regions[5])  # a corridor
    >>> distance = regions[5].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance.max() == 0)
    (2, True)
    """
    if landmark.kind != "corridor":
        return None
    return _finish(rng, _corridor_run(rng, landmark, rng.normal(0, 0.2)), 0.08)


def along(rng, episode, landmark):
    """Walk beside or in an elongated region, parallel to it, most of its length.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = along(np.random.default_rng(0), Episode(router, 0.1), regions[5])  # a corridor
    >>> distance = regions[5].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance.max() == 0)  # in the corridor all the way
    (2, True)
    """
    if landmark.kind != "corridor":
        return None
    width = np.abs(
        (landmark.region.polygon - landmark.region.centroid)
        @ np.array([-landmark.axis[1], landmark.axis[0]])
    ).max()
    offset = rng.choice([-1, 1]) * rng.uniform(0.0, width + 1.0)
    return _finish(rng, _corridor_run(rng, landmark, offset), 0.08)


def around(rng, episode, landmark):
    """Circle the region at 0.5-2 m from its edge, sweeping 200-360 degrees.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = around(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance.min() > 0)  # never enters
    (2, True)
    """
    centre = landmark.region.centroid
    reach = np.linalg.norm(landmark.region.polygon - centre, axis=1).max()
    radius = reach + rng.uniform(0.5, 2.0)
    start = rng.uniform(0, 2 * np.pi)
    sweep = np.deg2rad(rng.uniform(200, 360)) * rng.choice([-1, 1])
    angle = start + np.linspace(0, sweep, 60)
    wobbly = radius * (1 + rng.normal(0, 0.03, 60).cumsum() / 10)
    line = centre + wobbly[:, None] * np.stack([np.cos(angle), np.sin(angle)], 1)
    if rng.random() < 0.5:  # arrive from a little way off
        line = np.concatenate([line[:1] * 1.0 + (line[0] - centre) * 0.5, line])
    return _finish(rng, line, 0.05)


def _roadside_pass(rng, episode, landmark, ends_beyond=3.0):
    if landmark.kind != "roadside":
        return None
    axis, anchor = landmark.axis, landmark.anchor
    before, after = rng.uniform(4.0, 15.0), rng.uniform(ends_beyond, 15.0)
    line = np.array([anchor - axis * before, anchor, anchor + axis * after])
    return line if rng.random() < 0.5 else line[::-1]


def past(rng, episode, landmark):
    """Go by the region (within 3 m) and end at least 3 m beyond it.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = past(np.random.default_rng(0), Episode(router, 0.1), regions[10])  # roadside
    >>> distance = regions[10].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance.min() < 3 and distance[-1] > 3)
    (2, True)
    """
    line = _roadside_pass(rng, episode, landmark)
    return None if line is None else _finish(rng, line)


def by(rng, episode, landmark):
    """Pass close by the region (within about 1.5 m) without entering it.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = by(np.random.default_rng(0), Episode(router, 0.1), regions[10])  # roadside
    >>> distance = regions[10].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(0 < distance.min() < 1.5)
    (2, True)
    """
    if landmark.kind != "roadside" or _distance(landmark, landmark.anchor[None])[0] > 1.6:
        return None
    line = _roadside_pass(rng, episode, landmark, ends_beyond=1.0)
    return None if line is None else _finish(rng, line, 0.08)


def from_(rng, episode, landmark):
    """Start in or next to the region, end well away from it.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = from_(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[0] == 0 and distance[-1] > 5)
    (2, True)
    """
    line = _leave(rng, episode, landmark, 5.0, 30.0)
    if line is None or _distance(landmark, line[:1])[0] > 1.0:
        return None
    if rng.random() < 0.5:
        inside = _inside_points(rng, landmark, 1)
        if inside is not None:
            line = np.concatenate([inside, line])
    return _finish(rng, line)


def away_from(rng, episode, landmark):
    """Start within 4 m of the region; end at least 5 m further from its centre.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = away_from(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[0] < 4 and distance[-1] > 5)
    (2, True)
    """
    line = _leave(rng, episode, landmark, 8.0, 35.0)
    if line is None:
        return None
    centre = np.linalg.norm(line - landmark.region.centroid, axis=1)
    begin = int(rng.integers(0, max(1, min(len(line) // 4, 12))))
    line, centre = line[begin:], centre[begin:]
    if centre[-1] < centre[0] + 5.0 or _distance(landmark, line[:1])[0] > 4.0:
        return None
    return _finish(rng, line)


def out_of(rng, episode, landmark):
    """Start inside, end 1-5 m outside.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.motion import Router
    >>> from factorgraph_nl.models.demonstrations.episode import Episode
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010"); router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0), 5)  # 5 of each kind
    >>> path = out_of(np.random.default_rng(0), Episode(router, 0.1), regions[0])  # a room
    >>> distance = regions[0].region.distance(path)  # m to the region, 0 inside
    >>> path.shape[1], bool(distance[0] == 0 and 1 <= distance[-1] <= 5)
    (2, True)
    """
    line = _leave(rng, episode, landmark, 5.0, 30.0)
    if line is None:
        return None
    gap = _distance(landmark, line)
    ends = np.flatnonzero((gap > 1.0) & (gap < 5.0))
    if len(ends) == 0:
        return None
    line = line[: int(rng.choice(ends)) + 1]
    inside = _inside_points(rng, landmark, 1)
    if inside is not None:
        line = np.concatenate([inside, line])
    return _finish(rng, line, 0.08)


#: relation -> its demonstrator.
RELATION_DEMONSTRATORS: dict[str, Callable] = {
    "to": to,
    "towards": towards,
    "from": from_,
    "away from": away_from,
    "past": past,
    "through": through,
    "across": across,
    "along": along,
    "around": around,
    "into": into,
    "out of": out_of,
    "in": in_,
    "near": near,
    "by": by,
    "down": down,
}
