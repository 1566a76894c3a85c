"""Goal-directed candidates: breadth-first paths cut short where they pass a landmark.

Breadth-first candidates (Alg. 1) end only at roadmap nodes, so no candidate ends *at* a
person standing in the middle of a pathlet, or deep inside a room whose pathlet runs on
through it: the end states the verbs care about most (meet, bring, go to) are missing from
the search. For every entity a landmark may ground to, one more candidate is added: the
candidate path that gets nearest to the entity's goal point soonest, cut at its closest
approach and finished with a short straight spur to the goal (when that spur is free). The
factors score these like any other candidate; nothing here decides which one wins.

Goal points: a place's free point (:meth:`Roadmap.free_point_in`, its centroid when free)
and, given where the robot is, the nearest reachable point at least :data:`INSIDE_DEPTH`
inside the place (the shortest way in; the free point may be taken, by a person standing
there); an object's nearest reachable point; a person's last observed position, stopping
:data:`PERSON_STANDOFF` short of them.
"""

from __future__ import annotations

import weakref
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError

__all__ = ["MAX_SPUR", "PERSON_STANDOFF", "Goal", "goal_routes", "landmark_goals"]

#: Metres: the longest straight spur from a candidate path to a goal point.
MAX_SPUR = 3.0

#: Metres: how far short of a person a goal-directed path stops (not walking into them).
PERSON_STANDOFF = 0.8

#: Metres: how far inside a place its near-side goal point lies.
INSIDE_DEPTH = 0.6

_PLACE_POINTS: weakref.WeakKeyDictionary[Any, dict[str, np.ndarray | None]] = (
    weakref.WeakKeyDictionary()
)
_INNER_POINTS: weakref.WeakKeyDictionary[Any, dict[str, np.ndarray]] = weakref.WeakKeyDictionary()


@dataclass(frozen=True)
class Goal:
    """Where a goal-directed candidate ends: a point, and how far short of it to stop.

    Examples
    --------
    >>> Goal("kitchen", (1.0, 2.0)).standoff
    0.0
    """

    label: str
    point: tuple[float, float]
    standoff: float = 0.0


def _place_point(roadmap: Any, place: Any) -> np.ndarray | None:
    # Places do not move: their free point is computed once per roadmap.
    known = _PLACE_POINTS.setdefault(roadmap, {})
    name = getattr(place, "name", str(id(place)))
    if name not in known:
        try:
            known[name] = np.asarray(roadmap.free_point_in(place), dtype=float)
        except FgnlError:
            known[name] = None  # an unreachable place simply gets no goal candidate
    return known[name]


def _inner_points(roadmap: Any, place: Any, region: Any) -> np.ndarray:
    # Reachable grid points at least INSIDE_DEPTH inside the place, once per roadmap.
    known = _INNER_POINTS.setdefault(roadmap, {})
    name = getattr(place, "name", str(id(place)))
    if name not in known:
        cells = roadmap._candidate_cells(place)
        points = roadmap.map.cell_to_world(cells)
        ok = np.asarray(region.contains(points), dtype=bool)
        ok &= roadmap.reachable[cells[:, 0], cells[:, 1]]
        ok[ok] = region.boundary_distance(points[ok]) >= INSIDE_DEPTH
        known[name] = points[ok]
    return known[name]


def landmark_goals(
    entities: Mapping[str, Any],
    labels: list[str],
    world: Any,
    people: Mapping[str, Any],
    here: Any = None,
) -> list[Goal]:
    """The goal points of each entity in ``labels`` (those without one are left out).

    ``people`` maps a person's name to their observation (with ``.position``); ``here``
    (the robot's position) adds each place's near-side point, labelled ``"<place>|in"``.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> from factorgraph_nl.graph.structure import world_entities
    >>> world = corridor_world()
    >>> entities = {e.label: e for e in world_entities(world)}
    >>> [g.label for g in landmark_goals(entities, ["kitchen"], world, {})]
    ['kitchen']
    """
    goals = []
    for label in labels:
        entity = entities.get(label)
        if entity is None:
            continue
        if entity.kind == "person":
            seen = people.get(entity.name)
            if seen is None or getattr(seen, "position", None) is None:
                continue
            point, standoff = np.asarray(seen.position, dtype=float), PERSON_STANDOFF
        elif entity.kind == "place":
            place = world.places.place(entity.name)
            point, standoff = _place_point(world.roadmap, place), 0.0
            inner = _inner_points(world.roadmap, place, entity.region) if here is not None else ()
            if len(inner):
                near = inner[int(np.argmin(np.linalg.norm(inner - np.asarray(here), axis=-1)))]
                goals.append(Goal(f"{label}|in", (float(near[0]), float(near[1]))))
        elif entity.kind == "object" and entity.region is not None:
            point = world.roadmap.nearest_reachable(entity.region.centroid)
            standoff = 0.0
        else:
            continue
        if point is not None:
            goals.append(Goal(label, (float(point[0]), float(point[1])), standoff))
    return goals


def _closest_approach(polylines: np.ndarray, goal: np.ndarray):
    """Per padded polyline (N, P, 2): (arc length, point, distance) of its nearest point."""
    a, b = polylines[:, :-1], polylines[:, 1:]
    step = b - a
    length2 = np.einsum("npi,npi->np", step, step)
    t = np.einsum("npi,npi->np", goal - a, step) / np.where(length2 > 0, length2, 1.0)
    t = np.clip(t, 0.0, 1.0)
    foot = a + t[..., None] * step
    distance = np.linalg.norm(foot - goal, axis=-1)
    seg_len = np.sqrt(length2)
    cum = np.concatenate([np.zeros((len(a), 1)), np.cumsum(seg_len, axis=1)], axis=1)
    arc = cum[:, :-1] + t * seg_len
    best = np.argmin(distance + 1e-6 * arc, axis=1)  # the first of equally close points
    rows = np.arange(len(a))
    return arc[rows, best], foot[rows, best], distance[rows, best], best


def goal_routes(
    labels: list[str],
    polylines: list[np.ndarray],
    piece_ends: list[list[float]],
    pieces: list[list[int]],
    goals: list[Goal],
    *,
    reach: float,
    segment_is_free: Any,
    route: Any = None,
) -> tuple[list[str], list[np.ndarray], list[list[float]], list[list[int]]]:
    """One candidate per goal: the path nearest to it soonest, cut there, plus a spur.

    The inputs describe the breadth-first candidates as :func:`build_path_set` takes them
    (each polyline starts at the mover's position, the first is "stay"); the outputs
    describe the new ones, in the same form. A goal that no path passes within
    :data:`MAX_SPUR` of (within ``reach`` metres) with a free spur is reached by
    ``route(start, goal)`` instead (a room the pathlets do not enter, through a door the
    route links through), labelled ``~@goal``, when that route is no longer than ``reach``
    plus the spur; without ``route`` (or with no such route) it gets no candidate.

    Examples
    --------
    >>> line = [np.array([[0.0, 0.0], [10.0, 0.0]])]
    >>> out = goal_routes(["+1"], line, [[10.0]], [[1]], [Goal("door", (4.0, 1.0))],
    ...                   reach=20.0, segment_is_free=lambda a, b: True)
    >>> out[0], out[1][0].tolist(), out[2]
    (['+1@door'], [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0]], [[5.0]])
    """
    new: tuple[list, list, list, list] = ([], [], [], [])
    if not goals or not polylines:
        return new
    longest = max(len(p) for p in polylines)
    padded = np.empty((len(polylines), max(longest, 2), 2))
    for i, poly in enumerate(polylines):
        padded[i, : len(poly)] = poly
        padded[i, len(poly) :] = poly[-1]
    seen = set(labels)
    for goal in goals:
        target = np.asarray(goal.point, dtype=float)
        arc, foot, distance, index = _closest_approach(padded, target)
        ok = (arc <= reach) & (distance <= MAX_SPUR)
        order = np.flatnonzero(ok)[np.argsort((arc + distance)[ok], kind="stable")]
        found = False
        for n in order[:3]:  # the spur of the soonest may be blocked: try a few
            if distance[n] > 1e-6 and not segment_is_free(foot[n], target):
                continue
            end = target
            spur = float(distance[n])
            if goal.standoff > 0:
                keep = max(spur - goal.standoff, 0.0)
                end = foot[n] + (target - foot[n]) * (keep / spur) if spur > 0 else foot[n]
                spur = keep
            poly = np.vstack([padded[n, : index[n] + 1], foot[n], end])
            length = float(arc[n]) + spur
            if goal.standoff > 0 and np.linalg.norm(end - target) < goal.standoff - 1e-6:
                # The roadmap runs (nearly) through the person: stop short along the path.
                poly, length = _short_of(poly, target, goal.standoff)
            kept = [e for e in piece_ends[n] if e < min(arc[n], length)]
            ids = list(pieces[n][: len(kept) + 1])
            ends = [*kept, length][: len(ids) or 1]
            base = ",".join(labels[n].split(",")[: len(ids)]) if ids else ""
            label = f"{base}@{goal.label.replace(',', ';')}"
            if label in seen:
                break
            seen.add(label)
            new[0].append(label)
            new[1].append(poly)
            new[2].append(ends if ids else [])
            new[3].append(ids)
            found = True
            break
        if not found and route is not None:
            _add_route(new, seen, goal, target, padded[0, 0], reach, route)
    return new


def _add_route(new, seen, goal: Goal, target, start, reach: float, route: Any) -> None:
    label = f"~@{goal.label.replace(',', ';')}"
    if label in seen:
        return
    try:
        poly = np.asarray(route(start, target), dtype=float)
    except FgnlError:
        return
    length = float(np.linalg.norm(np.diff(poly, axis=0), axis=-1).sum())
    if length > reach + MAX_SPUR:
        return
    if goal.standoff > 0:
        poly = _stop_short(poly, goal.standoff)
        length = float(np.linalg.norm(np.diff(poly, axis=0), axis=-1).sum())
    seen.add(label)
    new[0].append(label)
    new[1].append(poly)
    new[2].append([length])
    new[3].append([-1])  # no roadmap pathlet: one piece of its own


def _short_of(poly: np.ndarray, target: np.ndarray, standoff: float) -> tuple[np.ndarray, float]:
    """``poly`` up to where it first comes within ``standoff`` of ``target``, and its length."""
    step = np.linalg.norm(np.diff(poly, axis=0), axis=-1)
    cum = np.concatenate([[0.0], np.cumsum(step)])
    samples = np.linspace(0.0, cum[-1], max(2, int(cum[-1] / 0.05) + 1))
    xy = np.column_stack([np.interp(samples, cum, poly[:, 0]), np.interp(samples, cum, poly[:, 1])])
    inside = np.flatnonzero(np.linalg.norm(xy - target, axis=-1) < standoff)
    stop = float(samples[max(int(inside[0]) - 1, 0)]) if len(inside) else float(cum[-1])
    return _stop_short(poly, float(cum[-1]) - stop), stop


def _stop_short(poly: np.ndarray, standoff: float) -> np.ndarray:
    """The polyline without its last ``standoff`` metres (at least its first point)."""
    step = np.linalg.norm(np.diff(poly, axis=0), axis=-1)
    cum = np.concatenate([[0.0], np.cumsum(step)])
    stop = max(cum[-1] - standoff, 0.0)
    i = int(np.clip(np.searchsorted(cum, stop, side="right") - 1, 0, len(poly) - 2))
    t = (stop - cum[i]) / step[i] if step[i] > 0 else 0.0
    return np.vstack([poly[: i + 1], poly[i] + t * (poly[i + 1] - poly[i])])
