"""Candidate paths: the paper's generate_breadthfirst_paths (Alg. 1) over the roadmap.

From the mover's current position, a candidate first joins the nearest pathlet (a short
straight connector), travels part of it to one of its end nodes, then extends pathlet by
pathlet, each node branching over its incident pathlets (never straight back along the
pathlet it arrived on, except at a dead end). Every prefix ending at a node is itself a
candidate (the truncated variants), and "stay" is always candidate 0. Breadth-first
levels are kept whole while the budget lasts; the level that overflows it is thinned
evenly, so the kept paths spread over every direction. Everything is deterministic.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.world.path_config import CandidateConfig
from factorgraph_nl.world.paths import PathSet, build_path_set

__all__ = [
    "CandidateConfig",
    "PathPrefix",
    "extend_prefix",
    "person_candidates",
    "prefixes_to_path_set",
    "robot_candidates",
    "start_prefixes",
]

_MIN_PIECE = 0.3  # metres: shorter partial pathlets are skipped (the mover is at the node)


@dataclass(frozen=True, eq=False)
class PathPrefix:
    """A path under construction: the pathlets travelled so far and the node reached.

    Backends that grow their own paths (beam search) start from :func:`start_prefixes`,
    grow with :func:`extend_prefix` and time them with :func:`prefixes_to_path_set`.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> roots = start_prefixes(corridor_world().roadmap, np.array([2.0, 1.0]))
    >>> [(p.pieces, p.tip) for p in roots]
    [(((1, False),), 0), (((1, True),), 1)]
    """

    pieces: tuple[tuple[int, bool], ...]  # (pathlet id, forward)
    parts: tuple[np.ndarray, ...]  # polylines, each starting where the previous ends
    ends: tuple[float, ...]  # arc length at the end of each piece
    tip: int  # node reached
    last: int | None  # pathlet arrived on
    extended: bool = False


_ADJACENCY: weakref.WeakKeyDictionary[Any, dict[int, list[tuple[int, bool, int]]]] = (
    weakref.WeakKeyDictionary()
)


def _adjacency(roadmap: Any) -> dict[int, list[tuple[int, bool, int]]]:
    # node -> [(pathlet id, forward, other node)], sorted so the search is deterministic.
    if roadmap not in _ADJACENCY:
        table: dict[int, list[tuple[int, bool, int]]] = {int(n): [] for n in roadmap.graph.nodes}
        for pathlet in roadmap.pathlets:
            table.setdefault(int(pathlet.u), []).append((pathlet.id, True, int(pathlet.v)))
            table.setdefault(int(pathlet.v), []).append((pathlet.id, False, int(pathlet.u)))
        for moves in table.values():
            moves.sort()
        _ADJACENCY[roadmap] = table
    return _ADJACENCY[roadmap]


_PIECES: weakref.WeakKeyDictionary[Any, dict[tuple[int, bool], tuple[np.ndarray, float]]] = (
    weakref.WeakKeyDictionary()
)


def _piece_polyline(roadmap: Any, pathlet_id: int, forward: bool) -> np.ndarray:
    poly = np.asarray(roadmap.pathlets[pathlet_id].polyline, dtype=float)
    return poly if forward else poly[::-1]


def _piece(roadmap: Any, pathlet_id: int, forward: bool) -> tuple[np.ndarray, float]:
    # A pathlet travelled one way and its length, computed once per roadmap (the search
    # meets the same pathlets over and over, and every re-plan searches again).
    if roadmap not in _PIECES:
        _PIECES[roadmap] = {}
    known = _PIECES[roadmap]
    key = (pathlet_id, forward)
    if key not in known:
        poly = _piece_polyline(roadmap, pathlet_id, forward)
        poly.setflags(write=False)
        known[key] = (poly, _length(poly))
    return known[key]


def _split(poly: np.ndarray, arc: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    # (point at arc, polyline from the point back to the start, polyline from it to the end)
    step = np.linalg.norm(np.diff(poly, axis=0), axis=-1)
    cum = np.concatenate([[0.0], np.cumsum(step)])
    arc = float(np.clip(arc, 0.0, cum[-1]))
    i = int(np.clip(np.searchsorted(cum, arc, side="right") - 1, 0, len(poly) - 2))
    t = (arc - cum[i]) / step[i] if step[i] > 0 else 0.0
    point = poly[i] + t * (poly[i + 1] - poly[i])
    back = np.vstack([point, poly[: i + 1][::-1]])
    ahead = np.vstack([point, poly[i + 1 :]])
    return point, back, ahead


def _length(poly: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(poly, axis=0), axis=-1).sum())


def start_prefixes(roadmap: Any, xy: np.ndarray) -> list[PathPrefix]:
    """The roots of the search: the two ways along the nearest pathlet (see module doc).

    A root with no pieces means the mover is at that node already.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> len(start_prefixes(corridor_world().roadmap, np.array([10.0, 1.0])))
    2
    """
    pid, _, arc = roadmap.nearest_joinable_pathlet(xy)  # never a connector through a wall
    pathlet = roadmap.pathlets[int(pid)]
    point, back, ahead = _split(np.asarray(pathlet.polyline, dtype=float), float(arc))
    connector = np.vstack([xy, point])
    start = _length(connector)
    roots = []
    for part, node, forward in ((back, pathlet.u, False), (ahead, pathlet.v, True)):
        length = _length(part)
        if length >= _MIN_PIECE:
            roots.append(
                PathPrefix(
                    ((pathlet.id, forward),),
                    (connector, part),
                    (start + length,),
                    int(node),
                    pathlet.id,
                )
            )
        else:
            joined = np.vstack([connector, part])
            roots.append(PathPrefix((), (joined,), (), int(node), None))
    unique: dict[tuple, PathPrefix] = {}
    for root in roots:
        unique.setdefault((root.pieces, root.tip), root)
    return list(unique.values())


def extend_prefix(
    roadmap: Any, path: PathPrefix, turn_at_dead_ends: bool = True
) -> list[PathPrefix]:
    """Every one-pathlet extension of ``path`` (never straight back, except at dead ends).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> roadmap = corridor_world().roadmap
    >>> east = start_prefixes(roadmap, np.array([2.0, 1.0]))[0]  # to the junction
    >>> sorted(p.pieces[-1] for p in extend_prefix(roadmap, east))
    [(0, True), (2, True)]
    """
    moves = _adjacency(roadmap).get(path.tip, [])
    allowed = [m for m in moves if m[0] != path.last]
    if not allowed and turn_at_dead_ends:
        allowed = moves
    grown = []
    total = path.ends[-1] if path.ends else _length(np.vstack(path.parts))
    for pathlet_id, forward, other in allowed:
        poly, length = _piece(roadmap, pathlet_id, forward)
        grown.append(
            PathPrefix(
                (*path.pieces, (pathlet_id, forward)),
                (*path.parts, poly),
                (*path.ends, total + length),
                other,
                pathlet_id,
            )
        )
    return grown


def _thin(level: list[PathPrefix], budget: int) -> list[PathPrefix]:
    if len(level) <= budget:
        return level
    keep = np.unique(np.linspace(0, len(level) - 1, budget).round().astype(int))
    return [level[i] for i in keep]


def _search(
    roadmap: Any,
    xy: np.ndarray,
    *,
    depth: int,
    budget: int,
    reach: float,
    turn_at_dead_ends: bool = True,
) -> list:
    """Breadth-first paths (not counting "stay"), at most ``budget`` of them."""
    frontier = start_prefixes(roadmap, xy)
    found = [_thin([p for p in frontier if p.pieces], budget)]
    budget -= len(found[0])
    seen = {p.pieces for p in found[0]}
    frontier = [p for p in frontier if not p.pieces] + found[0]
    for _ in range(depth):
        if budget <= 0:
            break
        growing = [p for p in frontier if not p.ends or p.ends[-1] < reach]
        level = [child for p in growing for child in extend_prefix(roadmap, p, turn_at_dead_ends)]
        # Starting at a node, a full pathlet can repeat a partial one: keep the first.
        level = [p for p in level if p.pieces not in seen]
        level = _thin(level, budget)
        seen.update(p.pieces for p in level)
        if not level:
            break
        budget -= len(level)
        found.append(level)
        frontier = level
    paths = [p for lvl in found for p in lvl]
    prefixes = {p.pieces[:-1] for p in paths if len(p.pieces) > 1}
    return [
        PathPrefix(p.pieces, p.parts, p.ends, p.tip, p.last, p.pieces in prefixes) for p in paths
    ]


def _label(pieces: tuple[tuple[int, bool], ...]) -> str:
    return ",".join(f"{'+' if forward else '-'}{pid}" for pid, forward in pieces)


def prefixes_to_path_set(
    paths: list[PathPrefix],
    xy: np.ndarray,
    history: np.ndarray,
    speed: float,
    depth: int,
    config: CandidateConfig,
    *,
    goals: Sequence[Any] = (),
    segment_is_free: Any = None,
    route: Any = None,
    groups: Sequence[int] | None = None,
) -> PathSet:
    """Time prefixes (plus "stay", first) into a PathSet at ``speed`` after ``history``.

    With ``goals``, goal-directed variants follow
    (:func:`~factorgraph_nl.candidates.goals.goal_routes`;
    ``segment_is_free(a, b)`` checks their spurs, ``route(a, b)`` reaches the goals no
    spur reaches). ``groups`` (sizes of consecutive runs of ``paths``) gives each run its
    own variants, as if each were built alone; a variant already made is not repeated.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> roadmap = corridor_world().roadmap
    >>> roots = start_prefixes(roadmap, np.array([2.0, 1.0]))
    >>> ps = prefixes_to_path_set(roots, np.array([2.0, 1.0]), np.array([[2.0, 1.0]]), 1.2, 3,
    ...                           CandidateConfig(horizon_seconds=5))
    >>> ps.labels, ps.pathlets.shape
    (('stay', '-1', '+1'), (3, 3))
    """
    polylines = [np.asarray(xy, dtype=float).reshape(1, 2)]
    polylines += _join_parts([p.parts for p in paths])
    labels = ["stay"] + [_label(p.pieces) for p in paths]
    ends = [[]] + [list(p.ends) for p in paths]
    ids = [[]] + [[pid for pid, _ in p.pieces] for p in paths]
    if goals:
        extra = _goal_variants(
            (labels, polylines, ends, ids),
            list(goals),
            groups if groups is not None else [len(paths)],
            reach=speed * config.dt * config.future_steps,
            segment_is_free=segment_is_free or (lambda a, b: True),
            route=route,
        )
        labels, polylines, ends, ids = (
            a + b for a, b in zip((labels, polylines, ends, ids), extra, strict=True)
        )
    return build_path_set(
        labels,
        polylines,
        ends,
        ids,
        history=history,
        dt=config.dt,
        speed=speed,
        future_steps=config.future_steps,
        depth=depth,
        segment_points=config.segment_points,
    )


def _goal_variants(columns, goals, groups, **options) -> tuple[list, list, list, list]:
    # Each group is offered with "stay" first, exactly as a set of its own would be.
    from factorgraph_nl.candidates.goals import goal_routes

    out: tuple[list, list, list, list] = ([], [], [], [])
    made = set(columns[0])
    start = 1
    for size in groups:
        rows = [0, *range(start, start + size)]
        start += size
        extra = goal_routes(*([column[i] for i in rows] for column in columns), goals, **options)
        for row in zip(*extra, strict=True):
            if row[0] not in made:
                made.add(row[0])
                for column, value in zip(out, row, strict=True):
                    column.append(value)
    return out


def _join_parts(parts: list[tuple[np.ndarray, ...]]) -> list[np.ndarray]:
    """``[np.vstack(p) for p in parts]`` with one concatenation for all of them."""
    if not parts:
        return []
    joined = np.concatenate([piece for path in parts for piece in path])
    sizes = np.cumsum([sum(len(piece) for piece in path) for path in parts])
    return np.split(joined, sizes[:-1])


def robot_candidates(
    roadmap: Any, history_xy: np.ndarray, config: CandidateConfig, goals: Sequence[Any] = ()
) -> PathSet:
    """The robot's candidate paths from the last state of ``history_xy`` (H, 2).

    ``goals`` (:class:`~factorgraph_nl.candidates.goals.Goal`) add one goal-directed candidate each,
    after the breadth-first ones (:func:`~factorgraph_nl.candidates.goals.goal_routes`).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> world = corridor_world()
    >>> paths = robot_candidates(world.roadmap, np.array([[2.0, 1.0]]), CandidateConfig(
    ...     depth=2, max_paths=50, horizon_seconds=8))
    >>> paths.labels[0], paths.states.shape[1], paths.depth
    ('stay', 9, 3)
    """
    history = np.asarray(history_xy, dtype=float).reshape(-1, 2)
    reach = config.robot_speed * config.dt * config.future_steps
    found = _search(
        roadmap, history[-1], depth=config.depth, budget=config.max_paths - 1, reach=reach
    )
    return prefixes_to_path_set(
        found,
        history[-1],
        history,
        config.robot_speed,
        config.depth + 1,
        config,
        goals=goals,
        segment_is_free=roadmap.segment_is_free,
        route=roadmap.route,
    )


def person_candidates(roadmap: Any, observed_xy: np.ndarray, config: CandidateConfig) -> PathSet:
    """A person's candidate continuations: "stay" plus full-length walks along the roadmap.

    ``observed_xy`` (H, 2) is aligned with the robot's history (same length and ``dt``).
    Walks that head the way the person was last seen moving come first.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> world = corridor_world()
    >>> seen = np.array([[8.0, 1.0], [8.8, 1.0]])
    >>> people = person_candidates(world.roadmap, seen, CandidateConfig(horizon_seconds=8))
    >>> people.labels[0], len(people) <= 10
    ('stay', True)
    """
    observed = np.asarray(observed_xy, dtype=float).reshape(-1, 2)
    reach = config.person_speed * config.dt * config.future_steps
    found = _search(
        roadmap,
        observed[-1],
        depth=config.person_depth,
        budget=max(50, 20 * config.max_person_paths),
        reach=reach,
        turn_at_dead_ends=False,  # people walk to a dead end and stop there
    )
    leaves = [p for p in found if not p.extended]
    heading = observed[-1] - observed[max(0, len(observed) - 3)]
    if np.linalg.norm(heading) > 0.1 * config.person_speed * config.dt and leaves:

        def agreement(p: PathPrefix) -> float:
            poly = np.vstack(p.parts)
            step = poly[min(len(poly) - 1, 20)] - poly[0]
            return -float(step @ heading) / max(float(np.linalg.norm(step)), 1e-9)

        leaves = sorted(leaves, key=agreement)[: config.max_person_paths - 1]
    else:
        leaves = _thin(leaves, config.max_person_paths - 1)
    return prefixes_to_path_set(
        leaves, observed[-1], observed, config.person_speed, config.person_depth + 1, config
    )
