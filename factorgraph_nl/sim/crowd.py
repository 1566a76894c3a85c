"""Crowds: bystanders who wander between the map's places.

A scenario's ``crowd: {count: N, seed: S, speed: [lo, hi]}`` adds N people whom no command
names. Crowd person k (from 1) is called ``bystander_k`` and has ``crowd=True`` on its
:class:`~factorgraph_nl.sim.scenario.PersonSpec`; each starts at a random free point of a
random place (at least :data:`START_GAP` m from the robot and from everyone else) and wanders
from place to place for ever (a ``wander`` behaviour whose ``via`` are the places), at a speed
drawn from ``speed``. Everything is drawn from ``numpy.random.default_rng(S)`` (``S``
defaults to the scenario's seed), so the same scenario gives the same crowd.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["CROWD_PREFIX", "START_GAP", "CrowdSpec", "crowd_starts"]

#: Crowd people are called ``bystander_1``, ``bystander_2``, ...
CROWD_PREFIX = "bystander_"
#: m: a crowd person starts at least this far from the robot and from every other person.
START_GAP = 1.0
_DRAWS = 64  # candidate points per place and attempt


@dataclass(frozen=True)
class CrowdSpec:
    """How many bystanders, their seed (None: the scenario's) and speed range (m/s).

    Examples
    --------
    >>> CrowdSpec(count=5).speed
    (0.6, 1.0)
    """

    count: int
    seed: int | None = None
    speed: tuple[float, float] = (0.6, 1.0)


def _free_points(world: Any, place: Any, rng: np.random.Generator) -> np.ndarray:
    """Random free, reachable points inside ``place`` (perhaps none)."""
    polygon = np.asarray(place.polygon, dtype=float)
    low, high = polygon.min(axis=0), polygon.max(axis=0)
    points = rng.uniform(low, high, size=(_DRAWS, 2))
    roadmap = world.roadmap
    ok = np.asarray(place.contains(points), bool) & np.asarray(roadmap.is_free(points), bool)
    return points[ok & roadmap.is_reachable(points)]


def crowd_starts(
    spec: CrowdSpec, seed: int, world: Any, taken: list[np.ndarray]
) -> list[tuple[tuple[float, float], float]]:
    """Each bystander's start (x, y) and walking speed, drawn from ``spec``'s generator.

    ``seed`` is used when ``spec.seed`` is None; ``taken`` are the starts (robot, people)
    to keep :data:`START_GAP` from. Fewer than ``spec.count`` when the map has no room.
    :meth:`~factorgraph_nl.sim.scenario.Scenario.crowd_people` makes the people.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("aws-small-house")
    >>> starts = crowd_starts(CrowdSpec(count=3, seed=1), 0, world, [np.array([2.0, 0.0])])
    >>> len(starts), all(0.6 <= speed <= 1.0 for _, speed in starts)
    (3, True)
    >>> starts == crowd_starts(CrowdSpec(count=3, seed=1), 0, world, [np.array([2.0, 0.0])])
    True
    """
    places = list(world.places.places)
    if spec.count == 0 or not places:
        return []
    rng = np.random.default_rng(seed if spec.seed is None else spec.seed)
    taken = [np.asarray(t, dtype=float) for t in taken]
    out = []
    for _ in range(spec.count):
        start = None
        for _ in range(20):
            points = _free_points(world, places[int(rng.integers(len(places)))], rng)
            if not len(points):
                continue
            gaps = np.min(np.linalg.norm(points[:, None] - np.array(taken)[None], axis=2), axis=1)
            if (gaps >= START_GAP).any():
                start = points[int(np.flatnonzero(gaps >= START_GAP)[0])]
                break
        if start is None:  # the map is full: leave the rest out rather than overlap
            break
        taken.append(start)
        speed = round(float(rng.uniform(*spec.speed)), 3)
        out.append(((round(float(start[0]), 3), round(float(start[1]), 3)), speed))
    return out
