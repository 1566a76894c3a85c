"""Letting someone pass: "avoid X | on the way to L" when X walks down the robot's way.

Two pieces, both only for a person the robot keeps away from (:data:`EVADING_VERBS`) while a
destination clause of the same task takes it somewhere ("avoid Kim while going to the
lounge"):

- **The oncoming future** (:func:`oncoming_walk`). A person who walks along the robot's
  reference route (the roadmap route from where the task began to the destination) against
  its direction is predicted to keep walking, by their own roadmap route to the reference
  route's start (where the robot came from), at the speed they have been seen walking, and
  to stop there. Their ordinary
  continuations end after a few pathlets (standing in the middle of the corridor), and the
  pursuer future (:mod:`factorgraph_nl.candidates.pursuit`) would walk them into any side room the
  robot steps into; someone coming down a corridor keeps coming down it. The candidate is
  labelled :data:`ONCOMING`, and expected futures keep it alone.
- **Yield candidates** (:func:`yield_candidates`). For roadmap nodes ``s`` near the way, a
  robot path: the route to ``s``, a wait there, then the route on to the destination, the
  wait the shortest that keeps the whole path :data:`SAFE_DISTANCE` from the oncoming
  person's predicted states at every step. A wait of zero is simply another way round. The
  wait ends when the person's predicted walk has passed the spot, so as time goes on and
  the person walks as predicted, the plan stays the same plan. The factors score these like
  any other candidate (the avoid verb against the oncoming future, the destination
  relation on the whole timed path); nothing here decides that one wins.

The controller drives a yield candidate's route only up to the spot (it waits there until
a re-plan sends it on), never more than :data:`DRIVE_AHEAD` metres of it per plan. Its side
(finding the task in a graph, adding the candidates, a longer horizon when a wait ends
beyond it) is :class:`factorgraph_nl.control.yield_to_oncoming.Yielder`.
"""

from __future__ import annotations

import contextlib
import weakref
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.world.paths import (
    PathSet,
    arc_lengths,
    build_path_set,
    resample_polylines,
    with_future,
)
from factorgraph_nl.world.personal_space import PERSONAL, SOCIAL

__all__ = [
    "DRIVE_AHEAD",
    "ONCOMING",
    "SAFE_DISTANCE",
    "YIELD_PREFIX",
    "Yields",
    "oncoming_walk",
    "project",
    "timed_wait",
    "yield_candidates",
]

ONCOMING = "oncoming"
YIELD_PREFIX = "yield@"
#: Metres kept from the oncoming person's predicted states: outside their social zone
#: (Hall's 3.6 m), beyond which people are not dealing with each other at all.
SAFE_DISTANCE = SOCIAL
#: Metres: how far from the reference route an oncoming person may walk and still be on
#: it: within the personal zone (Hall's 1.2 m) of someone driving it.
ON_ROUTE = PERSONAL
#: Metres of a yield candidate's route the robot drives per plan (re-plans come first).
DRIVE_AHEAD = 8.0
#: Seconds of the person's track that show them walking against the route.
_SEEN = 3.0
_MIN_SPEED = 0.3  # m/s along the route, against it
_SPOTS = 12  # nearest nodes (by the roadmap) whose routes are worked out per re-plan


def project(polyline: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """(arc length, distance) of the point of ``polyline`` (P, 2) nearest to ``xy``.

    Examples
    --------
    >>> project(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 5.0]]), np.array([10.5, 3.0]))
    (13.0, 0.5)
    """
    poly = np.asarray(polyline, dtype=float).reshape(-1, 2)
    xy = np.asarray(xy, dtype=float).reshape(2)
    if len(poly) < 2:
        return 0.0, float(np.linalg.norm(poly[0] - xy))
    a, b = poly[:-1], poly[1:]
    step = b - a
    length2 = np.einsum("ij,ij->i", step, step)
    t = np.clip(np.einsum("ij,ij->i", xy - a, step) / np.maximum(length2, 1e-12), 0.0, 1.0)
    foot = a + t[:, None] * step
    distance = np.linalg.norm(foot - xy, axis=-1)
    best = int(np.argmin(distance))
    cum = arc_lengths(poly[None])[0]
    return float(cum[best] + t[best] * np.sqrt(length2[best])), float(distance[best])


def _along(polyline: np.ndarray, at: np.ndarray) -> np.ndarray:
    poly = np.asarray(polyline, dtype=float)
    cum = arc_lengths(poly[None])
    return resample_polylines(poly[None], cum, np.asarray(at, dtype=float)[None])[0]


def oncoming_walk(
    reference: np.ndarray,
    track: np.ndarray,
    *,
    dt: float,
    future_steps: int,
    route: Any = None,
) -> np.ndarray | None:
    """The oncoming person's future states (F, 2), or None when they are not oncoming.

    ``reference`` (P, 2) is the robot's reference route, from where its task began to the
    destination; ``track`` (H, 2) the person's observed states at ``dt``, ending now. Over
    the last :data:`_SEEN` seconds they must have stayed within :data:`ON_ROUTE` of the
    route and walked back along it at :data:`_MIN_SPEED` or more; they go on at that speed
    and stop at the route's start.

    Examples
    --------
    >>> route = np.array([[0.0, 0.0], [20.0, 0.0]])
    >>> coming = np.array([[18.0, 0.2], [17.2, 0.2], [16.4, 0.2], [15.6, 0.2]])
    >>> oncoming_walk(route, coming, dt=1.0, future_steps=3)[:, 0].round(1).tolist()
    [15.0, 14.2, 13.4]
    >>> oncoming_walk(route, coming[::-1], dt=1.0, future_steps=3) is None  # walking along
    True
    """
    track = np.asarray(track, dtype=float).reshape(-1, 2)
    window = max(1, round(_SEEN / dt))
    if len(track) <= window or np.isnan(track[-window - 1 :]).any():
        return None
    then, now = project(reference, track[-window - 1]), project(reference, track[-1])
    if max(then[1], now[1]) > ON_ROUTE:
        return None
    speed = (then[0] - now[0]) / (window * dt)
    if speed < _MIN_SPEED:
        return None
    way = np.vstack([track[-1], *_reversed_to_start(reference, now[0])])
    if route is not None:  # their own way there (in open space it differs from ours)
        with contextlib.suppress(FgnlError):
            way = np.asarray(route(track[-1], reference[0]), dtype=float)
    length = float(arc_lengths(way[None])[0, -1])
    return _along(way, np.minimum(speed * dt * np.arange(1, future_steps + 1), length))


def _reversed_to_start(reference: np.ndarray, arc: float) -> np.ndarray:
    """The route from arc length ``arc`` back to its start (reversed)."""
    poly = np.asarray(reference, dtype=float)
    cum = arc_lengths(poly[None])[0]
    inside = cum < arc
    point = _along(poly, np.array([arc]))
    return np.vstack([point, poly[inside][::-1]])


def timed_wait(
    to_spot: np.ndarray,
    onward: np.ndarray,
    person: np.ndarray,
    *,
    speed: float,
    dt: float,
    future_steps: int,
    safe: float = SAFE_DISTANCE,
) -> tuple[np.ndarray, int] | None:
    """The future states (F, 2) of "drive ``to_spot``, wait, drive ``onward``", and the wait.

    The wait (in steps) is the shortest that keeps every state at least ``safe`` from the
    person's predicted states ``person`` (F, 2) at the same step; None when the drive to the
    spot is not safe itself, or no wait within the horizon is.

    Examples
    --------
    >>> spot = np.array([[0.0, 0.0], [0.0, 3.0]])  # a side room 3 m off the corridor
    >>> on = np.array([[0.0, 3.0], [0.0, 0.0], [6.0, 0.0]])
    >>> walker = np.stack([np.linspace(8.0, -6.0, 15)[1:], np.zeros(14)], -1)  # 1 m/s
    >>> states, wait = timed_wait(spot, on, walker, speed=1.0, dt=1.0, future_steps=14, safe=2.5)
    >>> wait, states[:, 1].round(6).tolist(), states[-2:, 0].round(6).tolist()
    (6, [1.0, 2.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 2.0, 1.0, 0.0, 0.0, 0.0], [1.0, 2.0])
    """
    step = speed * dt
    drive = _timed(to_spot, step)
    then = _timed(onward, step)
    person = np.asarray(person, dtype=float)[:future_steps]
    for wait in range(future_steps + 1):
        waited = np.repeat(drive[-1:], wait, axis=0)
        states = np.vstack([drive, waited, then])[:future_steps]
        if len(states) < future_steps:
            states = np.vstack([states, np.repeat(states[-1:], future_steps - len(states), 0)])
        gap = np.linalg.norm(states - person, axis=-1)
        if (gap[: len(drive)] < safe).any():
            return None  # the person is met on the way to the spot: no wait mends that
        if (gap >= safe).all():
            return states, wait
    return None


def _timed(polyline: np.ndarray, step: float) -> np.ndarray:
    """States every ``step`` metres along ``polyline``, after its start, ending at its end."""
    poly = np.asarray(polyline, dtype=float).reshape(-1, 2)
    length = float(arc_lengths(poly[None])[0, -1])
    count = max(1, int(np.ceil(length / step - 1e-9)))
    return _along(poly, np.minimum(np.arange(1, count + 1) * step, length))


_GRAPHS: weakref.WeakKeyDictionary[Any, Any] = weakref.WeakKeyDictionary()
_ONWARD: weakref.WeakKeyDictionary[Any, dict] = weakref.WeakKeyDictionary()


def _onward(roadmap: Any, node: int, spot: np.ndarray, goal: np.ndarray) -> np.ndarray:
    # Spots and the destination do not move: each spot's route on is worked out once.
    known = _ONWARD.setdefault(roadmap, {})
    key = (node, round(float(goal[0]), 3), round(float(goal[1]), 3))
    if key not in known:
        if len(known) > 4096:
            known.clear()
        known[key] = roadmap.route(spot, goal)
    return known[key]


def _node_graph(roadmap: Any):
    if roadmap not in _GRAPHS:
        nodes = sorted(int(n) for n in roadmap.graph.nodes)
        index = {n: i for i, n in enumerate(nodes)}
        rows, cols, weights = [], [], []
        for p in roadmap.pathlets:
            if p.u != p.v:
                length = max(float(arc_lengths(np.asarray(p.polyline)[None])[0, -1]), 1e-9)
                rows += [index[int(p.u)], index[int(p.v)]]
                cols += [index[int(p.v)], index[int(p.u)]]
                weights += [length, length]
        matrix = csr_matrix((weights, (rows, cols)), shape=(len(nodes), len(nodes)))
        xy = np.array([roadmap.node_xy(n) for n in nodes], dtype=float)
        _GRAPHS[roadmap] = (nodes, index, matrix, xy)
    return _GRAPHS[roadmap]


def _spots(
    roadmap: Any, here: np.ndarray, goal: np.ndarray, person: np.ndarray, reach: float, keep: tuple
) -> list:
    """Roadmap nodes off the person's predicted walk (at least :data:`SAFE_DISTANCE` from
    every predicted state) whose way round (here, node, goal) fits ``reach``, shortest first."""
    nodes, index, matrix, xy = _node_graph(roadmap)
    ends = [index[int(roadmap.nearest_node(p))] for p in (here, goal)]
    hops = dijkstra(matrix, directed=False, indices=ends)
    total = hops[0] + hops[1]
    clear = np.linalg.norm(xy[:, None] - person[None], axis=-1).min(axis=1) >= SAFE_DISTANCE
    order = [i for i in np.argsort(total, kind="stable") if total[i] <= reach and clear[i]]
    chosen = [nodes[i] for i in order[:_SPOTS]]
    return [*[n for n in keep if n in index and n not in chosen], *chosen]


@dataclass(frozen=True)
class Yields:
    """What :func:`yield_candidates` found: the candidates (or None) and the soonest arrival.

    ``arrival`` is the number of steps after which the soonest safe plan reaches the goal
    (None when none does within the person's predicted states).

    Examples
    --------
    >>> Yields(None, 42).arrival
    42
    """

    paths: PathSet | None
    arrival: int | None


def yield_candidates(
    roadmap: Any,
    history: np.ndarray,
    goal: np.ndarray,
    person: np.ndarray,
    *,
    dt: float,
    speed: float,
    future_steps: int,
    depth: int,
    segment_points: int,
    keep: tuple[int, ...] = (),
    limit: int = 3,
) -> Yields:
    """Up to ``limit`` yield candidates (labels ``yield@<node>``), soonest arrival first.

    ``history`` (H, 2) ends at the robot; ``goal`` is the destination point; ``person``
    (M, 2) the oncoming person's predicted states, M >= ``future_steps``: plans are timed
    and checked over all M steps (so a wait that ends beyond the horizon is found, and
    :attr:`Yields.arrival` says how long the horizon should be) and cut to ``future_steps``.
    Nodes in ``keep`` (the spot of the plan being driven) are tried first and kept whenever
    they are still safe, so the plan does not hop between equally good spots.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> world = corridor_world()
    >>> walker = np.stack([np.linspace(14.0, 2.0, 13)[1:], np.ones(12)], -1)
    >>> found = yield_candidates(world.roadmap, np.array([[2.0, 1.0]]), np.array([14.0, 1.0]),
    ...     walker, dt=1.0, speed=1.2, future_steps=12, depth=3, segment_points=4)
    >>> found.paths is None or all(label.startswith("yield@") for label in found.paths.labels)
    True
    """
    history = np.asarray(history, dtype=float).reshape(-1, 2)
    here = history[-1]
    person = np.asarray(person, dtype=float)
    steps = max(future_steps, len(person))
    reach = speed * dt * steps
    found = []
    for node in _spots(roadmap, here, np.asarray(goal, float), person, reach, keep):
        spot = np.asarray(roadmap.node_xy(node), dtype=float)
        try:
            to_spot = roadmap.route(here, spot)
            onward = _onward(roadmap, node, spot, np.asarray(goal, dtype=float))
        except FgnlError:
            continue
        timed = timed_wait(to_spot, onward, person, speed=speed, dt=dt, future_steps=steps)
        if timed is None:
            continue
        states, wait = timed
        arrival = np.flatnonzero(np.linalg.norm(states - goal, axis=-1) < 0.5)
        soon = int(arrival[0]) + 1 if len(arrival) else steps + 1
        found.append((node not in keep, soon, node, states[:future_steps], to_spot, onward, wait))
    if not found:
        return Yields(None, None)
    arrives = min(item[1] for item in found)
    found.sort(key=lambda item: item[:3])
    chosen = found[:limit]
    labels, drives, ends, states = [], [], [], []
    for _, _, node, timed_states, to_spot, onward, wait in chosen:
        drive = to_spot if wait > 0 else np.vstack([to_spot, onward[1:]])
        length = float(arc_lengths(drive[None])[0, -1])
        cut = min(length, DRIVE_AHEAD)
        drive = _along(drive, np.linspace(0.0, cut, max(2, segment_points)))
        labels.append(f"{YIELD_PREFIX}{node}")
        drives.append(drive)
        ends.append([cut])
        states.append(timed_states)
    built = build_path_set(
        labels,
        drives,
        ends,
        [[-1]] * len(labels),
        history=history,
        dt=dt,
        speed=speed,
        future_steps=future_steps,
        depth=depth,
        segment_points=segment_points,
    )
    paths = with_future(built, np.stack(states))  # "whole" is the timed path
    return Yields(paths, arrives if arrives <= steps else None)
