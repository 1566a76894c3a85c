"""Planner-like relation examples: the pieces of the planner's candidates, labelled by the judge.

The relation demonstrators (:mod:`factorgraph_nl.models.demonstrations.relations`) draw paths
a person would describe with a relation. The grounding graph scores something else: every
piece of every robot candidate (each pathlet it travels, resampled, and the whole history
plus future; :class:`factorgraph_nl.world.paths.PathSet`), most of which start mid-corridor and end
anywhere, many a step inside or outside a room's door. A classifier fitted on demonstrations
alone cannot tell "ends 0.2 m inside the copy room" from "ends at its door", or "closed half
the distance" from "closed a fifth of it": nothing it saw differed that way.

:func:`relation_candidate_examples` builds planner situations on a map (a robot history that
ends inside a landmark region, on its edge, near it or far from it), generates the robot's
candidates exactly as the grounding graph does (with the goal-directed candidates a place
gets: to its free point and to its nearest point well inside), and labels every piece with
the judge's rule of each relation (:data:`PIECE_RULES`, the judge's rules (docs/judge.md) and
:mod:`factorgraph_nl.sim.rules`) with the margins of :data:`MARGINS`, the same margins the
geometric families use (``to`` wants the end 0.25 m inside, ``towards`` a little past
halfway): a piece the judge would pass by a hair is a negative. A balanced sample per
relation is kept, half of each class from the pieces closest to the rule's boundary (where
the planner must choose) and half at random.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.models.demonstrations.motion import Router, arc_positions, at_arc
from factorgraph_nl.models.demonstrations.regions import LandmarkRegion

__all__ = [
    "CANDIDATE_RELATIONS",
    "MARGINS",
    "PIECE_RULES",
    "Margins",
    "PieceGeometry",
    "piece_geometry",
    "relation_candidate_examples",
]


@dataclass(frozen=True)
class Margins:
    """The judge's thresholds (sim.rules.Thresholds), tightened where the planner needs room.

    Examples
    --------
    >>> Margins().inside_depth, Margins(inside_depth=0.0).towards_fraction
    (0.35, 0.42)
    """

    # m inside the boundary to count as in: the geometric INSIDE_MARGIN (0.25 m) and 0.1 m
    # more, as the fitted classifier's 50 % point sits nearer the edge than its labels.
    inside_depth: float = 0.35
    outside_gap: float = 0.25  # m outside the boundary to count as out (out of, through, from)
    # Judge: 0.5. The geometric towards is at 50 % near 0.46; labels at 0.42 put the fitted
    # classifier's 50 % point there too.
    towards_fraction: float = 0.42
    away_distance: float = 5.5  # judge: 5 m farther at the end
    past_distance: float = 3.0  # comes this close, ends this far beyond (judge: 3)
    near_distance: float = 2.0  # m (judge: 2)
    along_distance: float = 0.5  # m from the region a step counts as along it (judge: 0.5)
    along_length: float = 5.5  # m of path along it (judge: 5)


#: The margins the candidate examples are labelled with.
MARGINS = Margins()


@dataclass(frozen=True)
class PieceGeometry:
    """What the judge's relation rules read of M pieces (M, K, 2) against one region.

    ``depth`` (M, K) is the signed depth inside the boundary (negative outside),
    ``centre`` (M, K) the distance to the region's centroid, ``side_start`` / ``side_end``
    (M,) the judge's "beyond" products ``(p - centroid) . (end - start)``, ``hops``
    (M, K - 1) the step lengths.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Region
    >>> square = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))  # centroid (5, 0)
    >>> g = piece_geometry(np.array([[[0.0, 0.0], [3.0, 0.0], [5.0, 0.0]]]), square)
    >>> g.depth.tolist(), g.hops.tolist()  # ends 1 m inside
    ([[-4.0, -1.0, 1.0]], [[3.0, 2.0]])
    >>> g.side_start.tolist(), g.side_end.tolist()  # (-5, 0) . (5, 0), (0, 0) . (5, 0)
    ([-25.0], [0.0])
    """

    depth: np.ndarray
    centre: np.ndarray
    side_start: np.ndarray
    side_end: np.ndarray
    hops: np.ndarray

    @property
    def outside(self) -> np.ndarray:
        """(M, K) distance to the region, 0 inside.

        Examples
        --------
        >>> g = PieceGeometry(np.array([[1.0, -2.0]]), np.ones((1, 2)), np.zeros(1), np.zeros(1),
        ...                   np.ones((1, 1)))
        >>> g.outside.tolist()
        [[0.0, 2.0]]
        """
        return np.maximum(-self.depth, 0.0)


def piece_geometry(pieces: np.ndarray, region) -> PieceGeometry:
    """The :class:`PieceGeometry` of pieces (M, K, 2) against an ``entities.Region``.

    Examples
    --------
    >>> from factorgraph_nl.world.entities import Region
    >>> square = Region(np.array([[0.0, 0], [2, 0], [2, 2], [0, 2]]))
    >>> g = piece_geometry(np.array([[[-3.0, 1.0], [1.0, 1.0]]]), square)
    >>> g.depth.tolist(), g.centre.tolist(), float(g.side_start[0]) < 0 < float(g.side_end[0])
    ([[-3.0, 1.0]], [[4.0, 0.0]], False)
    """
    m, k, _ = pieces.shape
    flat = pieces.reshape(-1, 2)
    depth = np.asarray(region.boundary_distance(flat), dtype=float).reshape(m, k)
    inside = np.asarray(region.contains(flat), dtype=bool).reshape(m, k)
    depth = np.where(inside, np.abs(depth), -np.abs(depth))
    rel = pieces - np.asarray(region.centroid, dtype=float)
    travel = rel[:, -1] - rel[:, 0]
    return PieceGeometry(
        depth,
        np.linalg.norm(rel, axis=-1),
        (rel[:, 0] * travel).sum(axis=1),
        (rel[:, -1] * travel).sum(axis=1),
        np.linalg.norm(np.diff(pieces, axis=1), axis=-1),
    )


def _to(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    end = g.depth[:, -1]
    return end >= margins.inside_depth, np.abs(end - margins.inside_depth)


def _towards(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    limit = margins.towards_fraction * g.centre[:, 0]
    holds = (g.depth[:, -1] >= margins.inside_depth) | (g.centre[:, -1] <= limit)
    return holds, np.abs(g.centre[:, -1] - limit)


def _away(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    gain = g.outside[:, -1] - g.outside[:, 0]
    return gain >= margins.away_distance, np.abs(gain - margins.away_distance)


def _past(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    limit = margins.past_distance
    closest, end = g.outside.min(axis=1), g.outside[:, -1]
    beyond = (g.side_start < 0) & (g.side_end > 0)
    holds = (closest <= limit) & (end >= limit) & beyond
    return holds, np.abs(end - limit) + np.maximum(closest - limit, 0.0)


def _ends_out(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    # Signed: an end inside is never out, whatever the gap (0 is the judge's own rule).
    gap = -g.depth[:, -1]
    return (gap >= margins.outside_gap) & (gap > 0), np.abs(gap - margins.outside_gap)


def _through(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    out, boundary = _ends_out(g, margins)
    return (g.depth > 0).any(axis=1) & out, boundary


def _out_of(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    out, boundary = _ends_out(g, margins)
    return (g.depth[:, 0] > 0) & out, boundary


def _from(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    out, boundary = _ends_out(g, margins)
    return (g.outside[:, 0] <= margins.near_distance) & out, boundary


def _near(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    end = g.outside[:, -1]
    return end <= margins.near_distance, np.abs(end - margins.near_distance)


def _along(g: PieceGeometry, margins: Margins) -> tuple[np.ndarray, np.ndarray]:
    close = g.outside <= margins.along_distance
    length = (g.hops * (close[:, 1:] & close[:, :-1])).sum(axis=1)
    return length >= margins.along_length, np.abs(length - margins.along_length)


#: relation -> (geometry, margins) -> (holds (M,), distance to the rule's boundary (M,)).
PIECE_RULES: dict[str, Callable[[PieceGeometry, Margins], tuple[np.ndarray, np.ndarray]]] = {
    "to": _to,
    "into": _to,
    "in": _to,
    "towards": _towards,
    "away from": _away,
    "past": _past,
    "through": _through,
    "out of": _out_of,
    "from": _from,
    "near": _near,
    "down": _along,
    "along": _along,
}
#: The relations whose candidate pieces are labelled (the judge's rule for each is above).
CANDIDATE_RELATIONS: tuple[str, ...] = tuple(PIECE_RULES)

#: Where a situation's robot stands, relative to its landmark region: (name, low, high) in
#: metres of signed distance outside the region (negative: inside).
_PLACEMENTS: tuple[tuple[str, float, float], ...] = (
    ("inside", -50.0, -0.3),
    ("edge", -1.5, 1.5),
    ("near", 1.5, 6.0),
    ("far", 6.0, 30.0),
)


def _history(rng, router: Router, landmark: LandmarkRegion, steps: int):
    """A robot history of ``steps`` states ending at a node placed by one of _PLACEMENTS."""
    _placement, low, high = _PLACEMENTS[int(rng.integers(len(_PLACEMENTS)))]
    region = landmark.region
    xy = np.array([router.xy(n) for n in router.nodes])
    gap = np.asarray(region.distance(xy), dtype=float)
    gap = np.where(
        np.asarray(region.contains(xy), dtype=bool),
        -np.abs(np.asarray(region.boundary_distance(xy), dtype=float)),
        gap,
    )
    ends = [n for n, g in zip(router.nodes, gap, strict=True) if low <= g <= high]
    if not ends:
        return None
    end = int(rng.choice(ends))
    starts = [a for a in router.reachable(end) if 3.0 <= router.distance(a, end) <= 30.0]
    if not starts:
        return None
    route = router.route(int(rng.choice(starts)), end)
    length = arc_positions(route)[-1]
    stop = rng.uniform(0.7, 1.0) * length
    if steps == 1 or rng.random() < 0.2:  # stood still
        return np.repeat(at_arc(route, np.array([stop])), steps, axis=0)
    speed = rng.uniform(0.8, 1.2)
    return at_arc(route, np.maximum(stop - speed * np.arange(steps)[::-1], 0.0))


def _goals(world, landmark: LandmarkRegion, here: np.ndarray) -> list:
    """The goal candidates a place gets (goals.landmark_goals): its free point, and the
    reachable grid point at least INSIDE_DEPTH inside it that is nearest to the robot."""
    from factorgraph_nl.candidates.goals import INSIDE_DEPTH, Goal
    from factorgraph_nl.errors import FgnlError

    roadmap, region = world.roadmap, landmark.region
    goals = []
    cells = roadmap._candidate_cells(region)
    points = roadmap.map.cell_to_world(cells)
    ok = (
        np.asarray(region.contains(points), dtype=bool)
        & roadmap.reachable[cells[:, 0], cells[:, 1]]
    )
    ok[ok] = np.asarray(region.boundary_distance(points[ok])) >= INSIDE_DEPTH
    if ok.any():
        inner = points[ok]
        near = inner[int(np.argmin(np.linalg.norm(inner - here, axis=-1)))]
        goals.append(Goal(f"{landmark.name}|in", (float(near[0]), float(near[1]))))
    try:
        point = roadmap.free_point_in(region)
        goals.append(Goal(landmark.name, (float(point[0]), float(point[1]))))
    except FgnlError:
        pass
    return goals


def relation_candidate_examples(
    world,
    router: Router,
    regions: list[LandmarkRegion],
    rng: np.random.Generator,
    count: int,
    per_situation: int,
    *,
    margins: Margins = MARGINS,
) -> list[tuple[str, np.ndarray, LandmarkRegion, int]]:
    """``count`` situations' balanced samples of labelled (relation, piece, landmark, label).

    Each piece is (K, 2) as the relation factor sees it (K = the graph's segment points).
    ``per_situation`` pieces are kept per situation and relation, half positive and half
    negative where both exist.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> from factorgraph_nl.models.demonstrations.regions import derive_regions
    >>> world = load_world("willow-2010")
    >>> router = Router(world.roadmap)
    >>> regions = derive_regions(world, router, np.random.default_rng(0))
    >>> rows = relation_candidate_examples(world, router, regions, np.random.default_rng(1), 1, 4)
    >>> {r[0] for r in rows} <= set(CANDIDATE_RELATIONS), {r[3] for r in rows} <= {0, 1}
    (True, True)
    >>> rows[0][1].shape
    (16, 2)
    """
    from factorgraph_nl.candidates.breadth_first import CandidateConfig, robot_candidates

    config = CandidateConfig()
    kept = config.history_steps_kept or 31
    rows: list[tuple[str, np.ndarray, LandmarkRegion, int]] = []
    for _ in range(count * 4):
        if count <= 0 or not regions:
            break
        landmark = regions[int(rng.integers(len(regions)))]
        steps = 1 if rng.random() < 0.3 else int(rng.integers(2, kept + 1))
        history = _history(rng, router, landmark, steps)
        if history is None:
            continue
        paths = robot_candidates(
            world.roadmap, history, config, goals=_goals(world, landmark, history[-1])
        )
        pieces = paths.segments[paths.segment_valid]
        special = np.repeat(
            np.array([label == "stay" or "@" in label for label in paths.labels]),
            paths.segment_valid.sum(axis=1),
        )
        pieces, first = np.unique(pieces.round(6), axis=0, return_index=True)
        special = special[first]
        geometry = piece_geometry(pieces, landmark.region)
        for relation, rule in PIECE_RULES.items():
            holds, boundary = rule(geometry, margins)
            for i in _sample(rng, holds, boundary, special, per_situation):
                rows.append((relation, pieces[i], landmark, int(holds[i])))
        count -= 1
    return rows


def _sample(rng, holds: np.ndarray, boundary: np.ndarray, special: np.ndarray, size: int):
    """Up to ``size`` indices balanced by label: the special pieces, the ones nearest the
    rule's boundary, then random ones (in that order of priority, half of each class)."""
    chosen: list[int] = []
    half = size // 2
    for value in (True, False):
        pool = np.flatnonzero(holds == value)
        if not len(pool):
            continue
        first = [int(i) for i in pool[special[pool]]][: max(1, half // 4)]
        rest = np.setdiff1d(pool, first)
        closest = rest[np.argsort(boundary[rest], kind="stable")][: max(0, half // 2 - len(first))]
        rest = np.setdiff1d(rest, closest)
        take = min(max(0, half - len(first) - len(closest)), len(rest))
        picked = rng.choice(rest, size=take, replace=False) if take else []
        chosen += first + [int(i) for i in closest] + [int(i) for i in np.sort(picked)]
    return chosen
