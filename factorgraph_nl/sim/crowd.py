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

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

__all__ = ["CROWD_PREFIX", "START_GAP", "CrowdSpec", "crowd_people", "with_crowd"]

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
    cells = world.map.world_to_cell(points)
    rows, cols = roadmap.reachable.shape
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < rows) & (cells[:, 1] >= 0) & (cells[:, 1] < cols)
    ok &= inside
    ok[ok] &= roadmap.reachable[cells[ok, 0], cells[ok, 1]]
    return points[ok]


def crowd_people(scenario: Any, world: Any) -> tuple[Any, ...]:
    """The scenario's crowd as person specs (empty without ``crowd:``).

    Examples
    --------
    >>> from dataclasses import replace
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = replace(default_scenario(), crowd=CrowdSpec(count=3, seed=1))
    >>> crowd = crowd_people(scenario, scenario.load_world())
    >>> [(p.name, p.crowd, p.behavior.kind) for p in crowd][:2]
    [('bystander_1', True, 'wander'), ('bystander_2', True, 'wander')]
    >>> crowd == crowd_people(scenario, scenario.load_world())
    True
    """
    from factorgraph_nl.sim.people import BehaviorSpec
    from factorgraph_nl.sim.scenario import PersonSpec

    spec = scenario.crowd
    if spec is None or spec.count == 0:
        return ()
    places = list(world.places.places)
    if not places:
        return ()
    rng = np.random.default_rng(scenario.seed if spec.seed is None else spec.seed)
    taken = [scenario.resolve(scenario.robot_at, world)]
    taken += [scenario.resolve(person.at, world) for person in scenario.people]
    names = tuple(place.name for place in places)
    people = []
    for k in range(1, spec.count + 1):
        start = None
        for _ in range(20):
            points = _free_points(world, places[int(rng.integers(len(places)))], rng)
            gaps = np.min(np.linalg.norm(points[:, None] - np.array(taken)[None], axis=2), axis=1)
            if len(points) and (gaps >= START_GAP).any():
                start = points[int(np.flatnonzero(gaps >= START_GAP)[0])]
                break
        if start is None:  # the map is full: leave the rest out rather than overlap
            break
        taken.append(start)
        speed = float(rng.uniform(*spec.speed))
        # the wander goals: every place, in a random order (wander draws among them)
        behavior = BehaviorSpec("wander", via=names, speed=round(speed, 3))
        xy = (round(float(start[0]), 3), round(float(start[1]), 3))
        people.append(PersonSpec(f"{CROWD_PREFIX}{k}", xy, behavior, crowd=True))
    return tuple(people)


def with_crowd(scenario: Any, world: Any) -> Any:
    """The scenario with its crowd added to ``people`` (and ``crowd`` cleared).

    Examples
    --------
    >>> from dataclasses import replace
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = replace(default_scenario(), crowd=CrowdSpec(count=2))
    >>> full = with_crowd(scenario, scenario.load_world())
    >>> [p.name for p in full.people], full.crowd
    (['person', 'bystander_1', 'bystander_2'], None)
    """
    crowd = crowd_people(scenario, world)
    return replace(scenario, people=tuple(scenario.people) + crowd, crowd=None)
