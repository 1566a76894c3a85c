"""Route clauses as data for the graph: which turn, which door, how far down the hall.

A route clause (:func:`~factorgraph_nl.language.routes.route_steps`: "turn left", "take the
second door on your right", "go down the hall") is grounded here, from the robot's history
and the map, into a :class:`RouteScore`: the junctions it may turn at or the opening it must
go through, and a log-score for every robot candidate path. The grounding graph receives the
scores as data (its ``route`` factors, :mod:`factorgraph_nl.graph.routes`); the goal points
(:func:`route_goals`) add goal-directed candidates that make the turn or go through the door.

The robot's *heading* is the direction of the first :data:`HEADING_RUN` metres it moved since
the clause began; before it has moved, the direction of the longest free run from where it
stands (in a corridor: along it, towards its far end). Ordinals count along that heading,
from where the clause began: the Nth opening (or junction) ahead, on the given side.

Every number below is the planner's own margin (docs/margins.md).

Examples
--------
>>> from factorgraph_nl.testing import corridor_world
>>> world = corridor_world()
>>> score = route_score(RouteStep("hall"), np.array([[2.0, 1.0]]), world)
>>> score.kind, score.heading.round(1).tolist() == [1.0, 0.0]
('hall', True)
"""

from __future__ import annotations

import contextlib
import weakref
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from factorgraph_nl.candidates.goals import Goal
from factorgraph_nl.language.routes import RouteStep, route_steps
from factorgraph_nl.models.relations.sides import SIDE_MARGIN, side_offset
from factorgraph_nl.world.doors import (
    Opening,
    find_openings,
    junctions,
    straight_on_to_wall,
    way_ahead,
)
from factorgraph_nl.world.paths import PathSet, arc_lengths
from factorgraph_nl.world.places import place_named_in

__all__ = [
    "HEADING_RUN",
    "RouteScore",
    "facing",
    "route_goals",
    "route_score",
    "route_scores",
]

#: Metres of motion whose direction is the robot's heading.
HEADING_RUN = 1.0
#: The turn a "left"/"right" asks for (radians), and how far off it may be for free.
TURN_ANGLE = np.pi / 2
TURN_TOLERANCE = np.deg2rad(35.0)
#: Metres from a junction the path must pass to turn there.
JUNCTION_REACH = 1.2
#: Metres of path before and after the junction whose directions make the turn.
TURN_RUN = 1.5
#: Metres the path must go on after the junction in the new direction.
TURN_EXIT = 2.5
#: Metres from a named place ("turn left at the kitchen") a junction may be.
AT_REACH = 3.0
#: Metres of corridor ahead in which junctions and doors are counted.
WAY_LENGTH = 40.0
#: Metres from the corridor ahead within which doors are counted.
DOOR_LATERAL = 3.0
#: Metres behind the robot a door's centre may be and still count as ahead (about a body
#: length: the robot is beside it).
DOOR_ABREAST = 0.6
#: The largest cosine between a door's passage and the corridor (it leaves the corridor).
DOOR_ACROSS = 0.7
#: Metres ahead within which a plain "turn left" may turn.
TURN_AHEAD = 15.0
#: Metres beyond a door (into the room) the path must end, and the goal point lies.
DOOR_BEYOND = 1.2
#: Metres to either side of a door's centre line the path may end, beyond it, and how deep.
DOOR_FRONT = 2.0
DOOR_DEPTH = 4.0
#: Metres along the hall "go down the hall" covers; the largest sideways drift allowed.
HALL_PROGRESS = 5.0
HALL_DRIFT = 1.5
#: Metres short of the far wall the end of a hall is; how near it the path must end.
HALL_END_BACKOFF = 0.8
HALL_END_REACH = 1.5
#: Log-score of standing still at the start of "to the end of the hall" (it falls linearly to
#: 0 at the end), and per metre of the last HALL_END_CLOSE metres besides (so that a long
#: hall's last metres are worth driving, not within the controller's "arrived" margin).
HALL_END_SLOPE = 8.0
HALL_END_CLOSE, HALL_END_CLOSE_SLOPE = 3.0, 1.0
#: Log-score of a path that does not do what the route asks.
MISSED = -12.0


def facing(history: np.ndarray, roadmap: Any) -> np.ndarray:
    """The robot's heading (unit vector): the direction of its last :data:`HEADING_RUN`
    metres of motion in ``history``.

    Before it has moved :data:`HEADING_RUN` metres: along the nearest pathlet, the way on
    which the corridor ahead (:func:`~factorgraph_nl.world.doors.way_ahead`) gets farther
    from where the robot stands: down the hall, not towards its near end.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> roadmap = corridor_world().roadmap
    >>> facing(np.array([[3.0, 1.0], [3.0, 3.0], [4.0, 3.0], [5.0, 3.0]]), roadmap).tolist()
    [1.0, 0.0]
    >>> facing(np.array([[2.0, 1.0]]), roadmap).round(1).tolist() == [1.0, 0.0]  # east
    True
    """
    history = np.asarray(history, float).reshape(-1, 2)
    here = history[-1]
    moved = np.linalg.norm(history - here, axis=1)
    if moved.max() >= HEADING_RUN:
        last = len(moved) - 1 - int(np.argmax(moved[::-1] >= HEADING_RUN))
        step = here - history[last]
        return step / np.linalg.norm(step)
    pid, _, position = roadmap.nearest_pathlet(here)
    line = next(p for p in roadmap.pathlets if p.id == pid).polyline
    arc = arc_lengths(line)
    a = np.array([np.interp(position - 0.5, arc, line[:, d]) for d in (0, 1)])
    b = np.array([np.interp(position + 0.5, arc, line[:, d]) for d in (0, 1)])
    tangent = (b - a) / max(float(np.linalg.norm(b - a)), 1e-9)
    runs = [_way_reach(way_ahead(roadmap, here, sign * tangent), here) for sign in (1.0, -1.0)]
    return tangent if runs[0] >= runs[1] else -tangent


def _way_reach(way: np.ndarray, here: np.ndarray) -> float:
    """How far from ``here`` the way ahead gets: the farthest of its points."""
    return float(np.linalg.norm(way - here, axis=1).max())


def _on_way(points: np.ndarray, way: np.ndarray):
    """Per point: arc position of its nearest point on ``way``, distance to it, and the
    signed offset (positive: left of the way's local direction), via the side relation."""
    dense = _dense(way)
    arc = arc_lengths(dense)
    points = np.asarray(points, float).reshape(-1, 2)
    gap = np.linalg.norm(points[:, None] - dense[None], axis=-1)
    nearest = np.argmin(gap, axis=1)
    ahead = np.minimum(nearest + 10, len(dense) - 1)
    behind = np.maximum(nearest - 10, 0)
    direction = dense[ahead] - dense[behind]  # the way's local direction
    direction /= np.maximum(np.linalg.norm(direction, axis=1, keepdims=True), 1e-9)
    # The side test is the "on your left/right" relation's (models/relations/sides.py).
    lines = np.stack([dense[nearest], dense[nearest] + 2.0 * direction], axis=1)
    offsets = side_offset(lines, points)
    return arc[nearest], gap[np.arange(len(points)), nearest], offsets, direction


def _dense(way: np.ndarray, step: float = 0.1) -> np.ndarray:
    arc = arc_lengths(way)
    if arc[-1] <= 0:
        return way[:1]
    query = np.arange(0.0, arc[-1] + 1e-9, step)
    return np.stack([np.interp(query, arc, way[:, d]) for d in (0, 1)], axis=1)


def _nth(order: np.ndarray, ordinal: int | None) -> np.ndarray:
    if not len(order):
        return order
    if ordinal is None:
        return order
    if ordinal == -1:
        return order[-1:]
    return order[ordinal - 1 : ordinal]


@dataclass(frozen=True, eq=False)
class RouteScore:
    """One route clause grounded for one planning step: what counts, and the scores.

    ``junctions`` (J, 2) are where a turn may happen; ``door`` the opening to go through and
    ``room`` the unit direction from it into the room; ``end`` the point a hall clause
    reaches; ``way`` the corridor ahead (:func:`~factorgraph_nl.world.doors.way_ahead`),
    along which a hall clause's progress is measured (the heading line without one).
    :meth:`scores` gives each robot candidate's log-score (0: does it).

    Examples
    --------
    >>> s = RouteScore("hall", np.zeros(2), np.array([1.0, 0.0]), end=np.array([8.0, 0.0]))
    >>> paths = PathSet.from_states(np.zeros((1, 2)), np.array([[[0.0, 0], [6.0, 0]],
    ...                             [[0.0, 0], [1.0, 0]]]), dt=1.0)
    >>> (s.scores(paths) > -1).tolist()
    [True, False]
    """

    kind: str
    origin: np.ndarray
    heading: np.ndarray
    side: str | None = None
    junctions: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    door: Opening | None = None
    room: np.ndarray | None = None
    end: np.ndarray | None = None
    way: np.ndarray | None = None
    reason: str = ""
    #: ``sees(a, b)``: whether the straight line from a to b crosses no wall (for a door).
    sees: Any = None

    def scores(self, robot: PathSet) -> np.ndarray:
        """Log-score of each of ``robot``'s whole paths (history and future), (N,).

        Examples
        --------
        >>> s = RouteScore("turn", np.zeros(2), np.array([1.0, 0.0]), side="left",
        ...                junctions=np.array([[3.0, 0.0]]))
        >>> left = [[0.0, 0], [3.0, 0], [3.0, 3.0]]
        >>> right = [[0.0, 0], [3.0, 0], [3.0, -3.0]]
        >>> paths = PathSet.from_states(np.zeros((1, 2)), np.array([left, right]), dt=1.0)
        >>> (s.scores(paths) > -1).tolist()
        [True, False]
        """
        states = np.asarray(robot.states, float)
        return np.array([self._score(path) for path in states])

    def _score(self, path: np.ndarray) -> float:
        keep = np.concatenate([[True], np.linalg.norm(np.diff(path, axis=0), axis=1) > 1e-6])
        path = path[keep]
        if self.kind in ("turn", "turn place"):
            return self._turn(path)
        if self.kind == "door":
            return self._door(path)
        return self._hall(path)

    def _turn(self, path: np.ndarray) -> float:
        if len(path) < 2 or not len(self.junctions):
            return MISSED
        arc = arc_lengths(path)
        sign = 1.0 if self.side == "left" else -1.0
        best = MISSED
        for junction in self.junctions:
            gap = np.linalg.norm(path - junction, axis=1)
            i = int(np.argmin(gap))
            if gap[i] > JUNCTION_REACH or arc[-1] - arc[i] < TURN_EXIT:
                continue
            before = int(np.searchsorted(arc, arc[i] - TURN_RUN))
            after = min(int(np.searchsorted(arc, arc[i] + TURN_RUN)), len(path) - 1)
            incoming = path[i] - path[before] if arc[i] - arc[before] > 0.5 else self.heading
            outgoing = path[after] - path[i]
            angle = np.arctan2(
                incoming[0] * outgoing[1] - incoming[1] * outgoing[0], incoming @ outgoing
            )
            miss = max(0.0, abs(sign * angle - TURN_ANGLE) - TURN_TOLERANCE)
            best = max(best, -0.5 * (miss / np.deg2rad(10.0)) ** 2)
        return max(best, MISSED)

    def _door(self, path: np.ndarray) -> float:
        # Where the path ends says it all: in the room, seen through the opening (the walls
        # make the opening the way there), not too deep in and in front of it; the history
        # may no longer hold the moment it went through.
        if self.door is None or self.room is None:
            return MISSED
        rel = path[-1] - self.door.xy
        beyond = float(rel @ self.room)
        aside = abs(float(self.room[0] * rel[1] - self.room[1] * rel[0]))
        short = max(0.0, DOOR_BEYOND - 0.2 - beyond)
        wide = max(0.0, aside - DOOR_FRONT) + max(0.0, beyond - DOOR_DEPTH)
        if self.sees is not None and beyond > 0 and not self.sees(self.door.xy, path[-1]):
            return MISSED  # beyond the door's line, but behind a wall: another room
        return max(MISSED, -0.5 * (short / 0.3) ** 2 - 0.5 * (wide / 0.3) ** 2)

    def _hall(self, path: np.ndarray) -> float:
        way = (
            self.way
            if self.way is not None
            else np.stack([self.origin, self.origin + self.heading * 50.0])
        )
        along, drift, _, _ = _on_way(path, way)
        off = max(0.0, float(drift.max()) - HALL_DRIFT)
        if self.kind == "hall end" and self.end is not None:
            # Linear in the distance still to go, so that a path part of the way there (the
            # end may lie beyond the planning horizon) beats standing still.
            miss = max(0.0, float(np.linalg.norm(path[-1] - self.end)) - HALL_END_REACH)
            far = max(float(np.linalg.norm(self.end - self.origin)), 1.0)
            close = HALL_END_CLOSE_SLOPE * min(miss, HALL_END_CLOSE)
            return max(MISSED, -HALL_END_SLOPE * miss / far - close - 0.5 * (off / 0.5) ** 2)
        miss = max(0.0, HALL_PROGRESS - float(along[-1] - along[0]))
        return max(MISSED, -0.5 * (miss / 0.5) ** 2 - 0.5 * (off / 0.5) ** 2)

    def describe(self) -> str:
        """In words, what was grounded (for explanations and warnings).

        Examples
        --------
        >>> RouteScore("hall", np.zeros(2), np.array([0.0, 1.0]), end=np.array([0.0, 9.0])
        ...            ).describe()
        'hall heading (0.0, 1.0) to (0.0, 9.0)'
        """
        h = f"heading ({self.heading[0]:.1f}, {self.heading[1]:.1f})"
        if self.kind == "door" and self.door is not None:
            return f"door {self.door.label} at ({self.door.xy[0]:.1f}, {self.door.xy[1]:.1f}), {h}"
        if self.kind in ("turn", "turn place"):
            return f"{self.kind} {self.side} at {len(self.junctions)} junction(s), {h}"
        end = "" if self.end is None else f" to ({self.end[0]:.1f}, {self.end[1]:.1f})"
        return f"{self.kind} {h}{end}{self.reason}"


def route_score(step: RouteStep, history: np.ndarray, world: Any) -> RouteScore:
    """Ground one route step where the robot is now (the end of ``history``), or where
    ``history`` begins when the robot has moved less than :data:`HEADING_RUN` since.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> s = route_score(RouteStep("hall end"), np.array([[2.0, 1.0]]), corridor_world())
    >>> bool(s.end[0] > 15.0)  # the far end of the corridor, east
    True
    """
    roadmap = world.roadmap
    history = np.asarray(history, float).reshape(-1, 2)
    if float(np.linalg.norm(history - history[0], axis=1).max()) < HEADING_RUN:
        # Only stepped aside since the window began (out of someone's way, say): the route
        # is grounded where the robot stood, in the corridor it was in, facing as it did.
        history = history[:1]
    origin = history[-1]
    heading = facing(history, roadmap)
    way = way_ahead(roadmap, origin, heading, WAY_LENGTH)
    if step.kind == "hall end":
        way = straight_on_to_wall(roadmap.is_free, way, HALL_END_BACKOFF)
    if step.kind in ("hall", "straight", "hall end"):
        return RouteScore(step.kind, origin, heading, end=way[-1], way=way)
    if step.kind == "door":
        return _door_score(step, origin, heading, way, roadmap)
    points = junctions(roadmap)
    along, gap, _, _ = _on_way(points, way) if len(points) else (np.zeros(0),) * 4
    on_way = np.flatnonzero((gap <= JUNCTION_REACH) & (along > JUNCTION_REACH))
    on_way = on_way[np.argsort(along[on_way], kind="stable")]
    here = np.flatnonzero(np.linalg.norm(points - history[-1], axis=1) <= AT_REACH)
    if step.ordinal is not None:
        chosen = points[_nth(on_way, step.ordinal)]
    elif step.at is not None:
        place = place_named_in(world, step.at)
        if place is not None:
            chosen = np.array([p for p in points if float(place.distance(p)) <= AT_REACH])
        else:  # "at the end of the hall", or a place the map does not name: the hall's end
            chosen = points[np.linalg.norm(points - way[-1], axis=1) <= AT_REACH]
    else:  # the junctions on the way ahead, and one the robot stands at
        near = on_way[along[on_way] <= TURN_AHEAD]
        chosen = points[np.unique(np.concatenate([near, here]).astype(int))]
    return RouteScore(
        step.kind, origin, heading, side=step.side, junctions=chosen.reshape(-1, 2), way=way
    )


def _door_score(step: RouteStep, origin, heading, way: np.ndarray, roadmap) -> RouteScore:
    openings = find_openings(roadmap)
    if not openings:
        return RouteScore("door", origin, heading, side=step.side, way=way, reason=": no openings")
    centres = np.array([o.xy for o in openings])
    along, gap, offset, direction = _on_way(centres, way)
    sign = 1.0 if step.side == "left" else -1.0
    # A door the robot is beside (its centre up to DOOR_ABREAST behind it) is still ahead:
    # a clause that ended just past it ("go down the hall | and take the first door") has
    # not passed it for someone told to take it.
    beside = (along <= 0.5) & ((centres - origin) @ heading > -DOOR_ABREAST)
    kept = [
        i
        for i in np.argsort(along, kind="stable")
        if (along[i] > 0.5 or beside[i])
        and gap[i] <= DOOR_LATERAL
        and sign * offset[i] > SIDE_MARGIN
        and abs(float(openings[i].axis @ direction[i])) <= DOOR_ACROSS  # leaves the hall
    ]
    chosen = _nth(np.array(kept, dtype=int), step.ordinal if step.ordinal is not None else 1)
    if not len(chosen):
        return RouteScore("door", origin, heading, side=step.side, way=way, reason=": no such door")
    door = openings[int(chosen[0])]
    _, _, sides, _ = _on_way(door.sides, way)
    inner = door.sides[int(np.argmax(sign * sides))]
    room = inner - door.xy
    room = room / max(float(np.linalg.norm(room)), 1e-9)
    return RouteScore(
        "door", origin, heading, side=step.side, door=door, room=room, way=way, sees=_sees(roadmap)
    )


def _sees(roadmap: Any):
    """Whether the straight line between two points crosses no wall of the map."""

    def sees(a: np.ndarray, b: np.ndarray) -> bool:
        steps = max(2, int(np.linalg.norm(b - a) / 0.05) + 1)
        points = np.linspace(a, b, steps)[1:]
        return bool(np.all(roadmap.map.is_free(points)))

    return sees


def route_scores(structure: Any, history: np.ndarray, world: Any) -> dict[int, RouteScore]:
    """The :class:`RouteScore` of every route clause of ``structure``, by SDC index.

    Only the clauses the structure gives a route factor are grounded. A route clause is
    grounded once, where the robot is when its grounded command is first
    planned (the clause's start: the controller grounds a command anew for each phase), and
    kept for the later planning steps of the same grounded command: the second door on the
    right is counted from where the clause began, not from wherever the robot has got to.

    Examples
    --------
    >>> from factorgraph_nl.graph.grounded_command import ground_command
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> world = corridor_world()
    >>> s = ground_command([sdc("go", "to", "kitchen"), sdc("go", "down", "the hall")], world)
    >>> found = route_scores(s, np.array([[2.0, 1.0]]), world)
    >>> sorted(found), found[1].kind
    ([1], 'hall')
    >>> route_scores(s, np.array([[2.0, 1.0], [5.0, 1.0]]), world)[1].origin.tolist()
    [2.0, 1.0]
    """
    try:
        known = _ANCHORS.get(structure)
    except TypeError:  # not weakly referable: ground afresh
        known = None
    if known is not None:
        return dict(known)
    planned = {f.sdc for f in getattr(structure, "factors", ()) if f.name.endswith(".route")}
    found = {
        k: route_score(step, history, world)
        for k, step in enumerate(route_steps(structure.sdcs))
        if step is not None and k in planned
    }
    with contextlib.suppress(TypeError):
        _ANCHORS[structure] = found
    return dict(found)


_ANCHORS: weakref.WeakKeyDictionary[Any, dict[int, RouteScore]] = weakref.WeakKeyDictionary()


def route_goals(scores: dict[int, RouteScore], roadmap: Any) -> list[Goal]:
    """Goal points for goal-directed candidates that do what each route clause asks.

    A door's point lies :data:`DOOR_BEYOND` into the room; a hall's at its end (or
    :data:`HALL_PROGRESS` along it, for "down the hall"); a turn's :data:`TURN_EXIT` along
    each pathlet that leaves a junction it may turn at to that side.

    Examples
    --------
    >>> s = RouteScore("hall", np.zeros(2), np.array([1.0, 0.0]), end=np.array([8.0, 0.0]))
    >>> [g.label for g in route_goals({0: s}, None)]
    ['route0|end', 'route0|along']
    """
    goals: list[Goal] = []
    for k, score in scores.items():
        if score.kind == "door" and score.door is not None and score.room is not None:
            point = score.door.xy + score.room * (DOOR_BEYOND + 0.3)
            goals.append(Goal(f"route{k}|door", tuple(point)))
        elif score.kind in ("hall", "straight", "hall end") and score.end is not None:
            goals.append(Goal(f"route{k}|end", tuple(score.end)))
            if score.kind != "hall end":
                along = score.origin + score.heading * (HALL_PROGRESS + 1.0)
                goals.append(Goal(f"route{k}|along", tuple(along)))
        elif score.kind == "turn" and roadmap is not None:
            goals.extend(_turn_goals(k, score, roadmap))
    return goals


def _turn_goals(k: int, score: RouteScore, roadmap: Any) -> list[Goal]:
    sign = 1.0 if score.side == "left" else -1.0
    here = score.origin
    found = []
    for j, junction in enumerate(score.junctions):
        incoming = junction - here
        if np.linalg.norm(incoming) < 1.0:
            incoming = score.heading
        incoming = incoming / np.linalg.norm(incoming)
        for pathlet in roadmap.pathlets:
            line = np.asarray(pathlet.polyline, float)
            for ends in (line, line[::-1]):
                if np.linalg.norm(ends[0] - junction) > 0.3:
                    continue
                arc = arc_lengths(ends)
                if arc[-1] < TURN_EXIT:
                    continue
                point = np.array([np.interp(TURN_EXIT + 0.5, arc, ends[:, d]) for d in (0, 1)])
                out = point - junction
                angle = np.arctan2(incoming[0] * out[1] - incoming[1] * out[0], incoming @ out)
                if abs(sign * angle - TURN_ANGLE) <= TURN_TOLERANCE + np.deg2rad(15):
                    found.append((float(np.linalg.norm(junction - here)), j, point))
    found.sort(key=lambda item: item[0])
    return [Goal(f"route{k}|turn{j}", tuple(p)) for _, j, p in found[:4]]
