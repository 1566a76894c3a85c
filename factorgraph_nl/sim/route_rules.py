"""The judge's rules for route directions: turns, ordinal doors, the hall.

A route clause ("turn left", "take the second door on your right", "go down the hall"; the
shapes of :mod:`factorgraph_nl.language.routes`) is judged on the robot's own path and the
run's map, with the judge's numbers below (not the planner's):

- The robot's **heading** when the clause begins is the direction of its last
  :data:`HEADING_RUN` metres of motion before it; when it has not moved that far yet, the
  direction of its first :data:`HEADING_RUN` metres after.
- **turn left/right** holds once the robot's heading has changed by between
  :data:`TURN_MIN` and :data:`TURN_MAX` to that side (directions over :data:`TURN_RUN`
  metres before and after the turning point) at a point within :data:`JUNCTION_NEAR` of a
  roadmap junction, and the robot has gone on :data:`TURN_RUN` metres in the new direction.
  "| at L" (or "at the end of the hall"): that junction lies within :data:`AT_NEAR` of L
  (of the far end of the corridor). "at the Nth junction": it is the Nth junction the
  robot's path has passed within :data:`JUNCTION_NEAR` since the clause began.
- **take the Nth door/room on your left/right** holds once the robot has gone through an
  opening of the map (:func:`~factorgraph_nl.world.doors.find_openings`: it crossed the
  opening's line within :data:`DOOR_SLACK` of its edges and is at least
  :data:`DOOR_BEYOND` beyond it) whose centre was on that side of the robot's path, and
  exactly N-1 openings on that side that lead off the robot's way (an opening whose passage
  makes at least :data:`DOOR_ANGLE` with the robot's direction), within
  :data:`DOOR_LATERAL` of its path and ahead of where the clause began, were passed before
  it. The robot's way at an opening
  is its direction over the stretch from :data:`WAY_BACK` to :data:`WAY_NEAR` before its
  nearest point.
- **go down the hall / go straight** holds once the robot has got :data:`HALL_PROGRESS`
  metres along its heading from where the clause began, never more than
  :data:`HALL_DRIFT` to the side of that line (a clause that runs *until* a condition holds
  may then follow the hall round its bends: from there on it keeps within
  :data:`HALL_DRIFT` of the map's shortest way to where the condition held); **to the end
  of the hall** once it is within :data:`HALL_END_NEAR` of the far end of the free space
  straight ahead (points at least :data:`HALL_BODY` from every wall: space a robot fits in).
- the place clause of a turn ("turn left | at the kitchen") is judged with the turn; it
  holds once the turn has.

Examples
--------
>>> sorted(n for n in ("turn", "take door", "hall", "turn place") if lookup_rule(n))
['hall', 'take door', 'turn', 'turn place']
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from functools import lru_cache
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.language.routes import RouteStep, route_steps
from factorgraph_nl.sdc import SDC, Phrase
from factorgraph_nl.sim.geometry import distance_to_polyline
from factorgraph_nl.sim.judge_rules import ClauseContext, judge_rule, lookup_rule
from factorgraph_nl.sim.rules import Check
from factorgraph_nl.world.paths import arc_lengths

__all__ = ["clause_routes", "route_rule"]

#: Metres of motion whose direction is the robot's heading.
HEADING_RUN = 1.5
#: The heading change (degrees) a turn must make, and the metres it is measured over.
TURN_MIN, TURN_MAX, TURN_RUN = 45.0, 135.0, 2.0
#: Metres from a roadmap junction the turning point may be.
JUNCTION_NEAR = 2.0
#: Metres from the named place a turn "at" it may be.
AT_NEAR = 4.0
#: Metres beyond an opening's edges the robot may cross its line; metres beyond it after.
DOOR_SLACK, DOOR_BEYOND = 0.4, 0.8
#: Metres from the robot's path within which openings on its side are counted.
DOOR_LATERAL = 3.5
#: The smallest angle (degrees) between an opening's passage and the robot's way for the
#: opening to lead off it (narrowings along the corridor are not doors).
DOOR_ANGLE = 40.0
#: The stretch of path before an opening (metres before its nearest point) whose direction
#: is the way the robot came up to it: not the last metres, where it may be turning in.
WAY_BACK, WAY_NEAR = 5.0, 2.0
#: Metres along the heading "down the hall" asks for, and the largest sideways drift.
HALL_PROGRESS, HALL_DRIFT = 4.0, 3.0
#: Metres from the far end of the free space ahead that count as its end.
HALL_END_NEAR = 3.0
#: Metres from the nearest wall a point straight ahead needs to count as free space: the
#: simulated robot's radius (a gap it cannot pass does not lengthen the hall).
HALL_BODY = 0.3


def _sdc(row: Mapping[str, Any]) -> SDC:
    def phrase(text: Any) -> Phrase | None:
        return None if text is None else Phrase(str(text), 0, len(str(text)))

    lemma = row.get("verb")
    return SDC(
        verb=phrase(lemma),
        relation=phrase(row.get("relation")),
        landmark=phrase(row.get("landmark")),
        verb_lemma=lemma,
        relation_name=row.get("relation"),
    )


def clause_routes(
    sdcs: Sequence[Mapping[str, Any]],
    clauses: Sequence[Any],
    landmarks: Any = None,
    thresholds: Any = None,
    map_known: bool = True,
) -> list:
    """Per judged clause, its route step (or None), read from the SDCs as parse prints them.

    "Down the hall" is the corridor the robot is in, judged on the run's map; a run judged
    without a map (plain arrays, ``map_known`` false) reads a hall its places name ("the
    hall" with a place ``hall``) as that place, by the verb's own rule: pass ``landmarks``
    (and the ``thresholds``) to look it up.

    Examples
    --------
    >>> from factorgraph_nl.sim.clauses import group_clauses
    >>> rows = [{"verb": "turn", "relation": "left", "landmark": None},
    ...         {"verb": None, "relation": "at", "landmark": "the kitchen"}]
    >>> [step.kind for step in clause_routes(rows, group_clauses(rows))]
    ['turn', 'turn place']
    """
    steps = route_steps([_sdc(row) for row in sdcs])
    found = []
    for clause in clauses:
        step = steps[clause.sdcs[0]]
        if (
            step is not None
            and step.kind in ("hall", "hall end")
            and not map_known
            and landmarks is not None
            and clause.landmark
            and landmarks.region(clause.sdcs[0], clause.landmark, thresholds) is not None
        ):
            step = None  # no map to find the corridor on: the place of that name
        found.append(step)
    return found


def route_rule(step: RouteStep | None):
    """The judge rule of a route step (None: not a route clause).

    Examples
    --------
    >>> route_rule(RouteStep("door", "right", 2, "door")).name, route_rule(None)
    ('take door', None)
    """
    if step is None:
        return None
    name = {"turn": "turn", "turn place": "turn place", "door": "take door"}.get(step.kind, "hall")
    return lookup_rule(name)


@lru_cache(maxsize=4)
def _map(map_name: str) -> Any:
    from factorgraph_nl.world import load_world

    return load_world(map_name)


def _route(clause: ClauseContext) -> tuple[RouteStep, Any, np.ndarray, int] | str:
    extra = clause.extra or {}
    step, name = extra.get("route"), extra.get("map")
    if step is None or not name or extra.get("robot") is None:
        return "a route clause is judged on the run's map, which this run does not name"
    world = name if hasattr(name, "roadmap") else _map(str(name))  # a World, or a map's name
    return step, world, np.asarray(extra["robot"], float), int(extra.get("begin", 0))


def _heading(robot: np.ndarray, begin: int) -> np.ndarray | None:
    here = robot[begin]
    before = np.linalg.norm(robot[: begin + 1] - here, axis=1)
    far = np.flatnonzero(before >= HEADING_RUN)
    if len(far):
        step = here - robot[far[-1]]
        return step / np.linalg.norm(step)
    after = np.flatnonzero(np.linalg.norm(robot[begin:] - here, axis=1) >= HEADING_RUN)
    if not len(after):
        return None
    step = robot[begin + after[0]] - here
    return step / np.linalg.norm(step)


def _at(arc: np.ndarray, points: np.ndarray, s: float) -> np.ndarray:
    return np.array([np.interp(s, arc, points[:, d]) for d in (0, 1)])


@judge_rule("turn")
def turn(clause: ClauseContext) -> Check:
    """A turn to the given side at a junction (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
    >>> turn(ClauseContext("turn", "turn", "left", None, seg)).explain(1)[:24]
    'a route clause is judged'
    """
    found = _route(clause)
    if isinstance(found, str):
        return clause.fail(found)
    step, world, robot, begin = found
    from factorgraph_nl.world.doors import junctions

    points = junctions(world.roadmap)
    size = clause.segment.size
    start = max(0, begin - 200)
    path = robot[start:]
    arc = arc_lengths(path)
    local0 = begin - start
    sign = 1.0 if step.side == "left" else -1.0
    place = (clause.extra or {}).get("at_region") or clause.destination
    heading = _heading(robot, begin)
    passed: list[int] = []  # junctions passed since the clause began, in order
    holds = np.zeros(size, dtype=bool)
    best = ""
    for j in range(local0, len(path)):
        gap = np.linalg.norm(points - path[j], axis=1) if len(points) else np.zeros(0)
        near = np.flatnonzero(gap <= JUNCTION_NEAR)
        for n in near[np.argsort(gap[near])][:1]:
            if n not in passed:
                passed.append(int(n))
        if not len(near) or arc[-1] - arc[j] < TURN_RUN:
            continue
        incoming = path[j] - _at(arc, path, arc[j] - TURN_RUN)
        if arc[j] - arc[0] < TURN_RUN and heading is not None:
            incoming = heading  # no way behind it to read: the heading it began with
        outgoing = _at(arc, path, arc[j] + TURN_RUN) - path[j]
        if np.linalg.norm(incoming) < 1e-6 or np.linalg.norm(outgoing) < 1e-6:
            continue
        angle = np.degrees(
            np.arctan2(incoming[0] * outgoing[1] - incoming[1] * outgoing[0], incoming @ outgoing)
        )
        if not TURN_MIN <= sign * angle <= TURN_MAX:
            continue
        junction = int(near[np.argmin(gap[near])])
        if step.ordinal is not None and (
            junction not in passed or passed.index(junction) + 1 != step.ordinal
        ):
            best = f"turned {step.side} at junction {passed.index(junction) + 1} passed"
            continue
        away = None if place is None else float(place.distance(points[junction][None])[0])
        if away is not None and away > AT_NEAR:
            best = f"turned {step.side} {away:.1f} m from it"
            continue
        done = int(np.searchsorted(arc, arc[j] + TURN_RUN)) + start - begin
        holds[min(max(done, 0), size - 1) :] = True
        best = f"turned {step.side} by {abs(angle):.0f} degrees at a junction"
        break
    reason = best or f"no turn {step.side} at a junction"
    return Check(holds, lambda j: reason)


@judge_rule("turn place")
def turn_place(clause: ClauseContext) -> Check:
    """The place of the turn before it: judged with that turn, so it holds.

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
    >>> turn_place(ClauseContext("turn place", None, "at", "the kitchen", seg)).holds.tolist()
    [True, True]
    """
    return Check(np.ones(clause.segment.size, dtype=bool), lambda j: "judged with its turn")


def _crossings(path: np.ndarray, door: Any) -> list[tuple[int, np.ndarray]]:
    """Steps at which the path crosses the opening's line within its edges, and the
    direction it crossed in (unit, along the opening's passage)."""
    across = np.array([-door.axis[1], door.axis[0]])  # along the opening's line
    rel = path - door.xy
    side = rel @ door.axis
    found = []
    for i in range(len(path) - 1):
        if not (side[i] <= 0 < side[i + 1] or side[i] >= 0 > side[i + 1]):
            continue  # not across the line here
        f = side[i] / (side[i] - side[i + 1])
        where = (rel[i] + f * (rel[i + 1] - rel[i])) @ across
        if abs(where) <= door.width / 2 + DOOR_SLACK:
            found.append((i + 1, np.sign(side[i + 1]) * door.axis))
    return found


@judge_rule("take door")
def take_door(clause: ClauseContext) -> Check:
    """Through the Nth opening on the given side (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
    >>> take_door(ClauseContext("take door", "take", "on your right", None, seg)).holds.tolist()
    [False, False]
    """
    found = _route(clause)
    if isinstance(found, str):
        return clause.fail(found)
    step, world, robot, begin = found
    from factorgraph_nl.world.doors import find_openings

    openings = find_openings(world.roadmap)
    path = robot[begin:]
    size = clause.segment.size
    sign = 1.0 if step.side == "left" else -1.0
    heading = _heading(robot, begin)
    holds = np.zeros(size, dtype=bool)
    if heading is None or not openings:
        return clause.fail("the robot did not move" if heading is None else "no openings")
    # Where the robot was going as it came up to each opening: its direction over the
    # stretch WAY_BACK .. WAY_NEAR before its nearest point (not the last metres, where it
    # may already be turning in), and the side of that line the opening lies on.
    arc = arc_lengths(path)
    cos_limit = np.cos(np.radians(DOOR_ANGLE))
    side_doors = []  # (step nearest it, opening) for openings that lead off on that side
    for door in openings:
        gap = np.linalg.norm(path - door.xy, axis=1)
        i = int(np.flatnonzero(gap <= gap.min() + 0.3)[0])  # first came up to it
        if gap[i] > DOOR_LATERAL or (door.xy - path[0]) @ heading <= 0:
            continue  # too far aside, or behind where the clause began
        near = _at(arc, path, max(arc[i] - WAY_NEAR, 0.0))
        back = _at(arc, path, max(arc[i] - WAY_BACK, 0.0))
        d = near - back
        d = d / np.linalg.norm(d) if np.linalg.norm(d) > 0.5 else heading
        rel = door.xy - near
        offset = d[0] * rel[1] - d[1] * rel[0]
        if sign * offset > 0 and abs(float(door.axis @ d)) <= cos_limit:
            side_doors.append((i, door))
    side_doors.sort(key=lambda item: item[0])
    reason = f"went through no opening on the {step.side}"
    for rank, (_, door) in enumerate(side_doors, start=1):
        for at, inward in _crossings(path, door):
            beyond = (path[at:] - door.xy) @ inward
            ok = np.flatnonzero(beyond >= DOOR_BEYOND)
            if not len(ok):
                continue
            if step.ordinal is not None and step.ordinal > 0 and rank != step.ordinal:
                reason = f"went through opening {rank} on the {step.side}, not {step.ordinal}"
                continue
            holds[at + int(ok[0]) :] = True
            words = f"went through opening {rank} on the {step.side} ({door.label})"
            return Check(holds, lambda j, w=words: w if holds[j] else f"not yet: {w}")
    return Check(holds, lambda j: reason)


def _ray_end(world: Any, start: np.ndarray, heading: np.ndarray) -> np.ndarray:
    best = start
    for degrees in np.linspace(-10.0, 10.0, 9):
        t = np.radians(degrees)
        d = np.array(
            [
                heading[0] * np.cos(t) - heading[1] * np.sin(t),
                heading[0] * np.sin(t) + heading[1] * np.cos(t),
            ]
        )
        steps = np.arange(0.1, 60.0, 0.1)
        # free for the robot's body: a sliver of free cells past a wall is not hall
        free = world.roadmap.clearance_at(start + steps[:, None] * d) >= HALL_BODY
        blocked = np.flatnonzero(~free)
        end = start + (steps[blocked[0]] if len(blocked) else steps[-1]) * d
        if np.linalg.norm(end - start) > np.linalg.norm(best - start):
            best = end
    return best


@judge_rule("hall")
def hall(clause: ClauseContext) -> Check:
    """Down the hall, straight on, or to its end (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.sim.rules import Segment, Thresholds
    >>> seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
    >>> hall(ClauseContext("hall", "go", "down", "the hall", seg)).holds.tolist()
    [False, False]
    """
    found = _route(clause)
    if isinstance(found, str):
        return clause.fail(found)
    step, world, robot, begin = found
    heading = _heading(robot, begin)
    if heading is None:
        return clause.fail("the robot did not move")
    rel = robot[begin:] - robot[begin]
    along = rel @ heading
    drift = np.abs(heading[0] * rel[:, 1] - heading[1] * rel[:, 0])
    strayed = np.maximum.accumulate(drift) > HALL_DRIFT
    holds = (along >= HALL_PROGRESS) & ~strayed
    words = f"{along.max():.1f} m along the hall"
    if step.kind == "hall" and (clause.extra or {}).get("ends_at_event"):
        return _hall_to_event(world, robot, begin, along, strayed)
    if step.kind == "hall end":
        end = _ray_end(world, robot[begin], heading)
        near = np.linalg.norm(robot[begin:] - end, axis=1) <= HALL_END_NEAR
        holds = near & ~strayed
        words = f"ended {np.linalg.norm(robot[-1] - end):.1f} m from the end of the hall"
    return Check(holds, lambda j: words)


def _hall_to_event(
    world: Any, robot: np.ndarray, begin: int, along: np.ndarray, strayed: np.ndarray
) -> Check:
    """Down the hall until an event: a hall that bends is followed round its bend.

    The robot first goes :data:`HALL_PROGRESS` metres straight down the hall (as for a
    plain "down the hall"); after that it never strays more than :data:`HALL_DRIFT` from the
    map's shortest way between where the clause began and where its condition held. The
    straight line alone would fail every robot on a hall that bends: on willow-2010 no
    space the robot fits in leads from the lobby to the kitchen within 7 m of the line of
    the hall's first metres.
    """
    went = np.flatnonzero((along >= HALL_PROGRESS) & ~strayed)
    holds = np.zeros(len(along), dtype=bool)
    if not len(went):
        return Check(holds, lambda j: f"{along.max():.1f} m along the hall, not straight down it")
    try:
        way = world.roadmap.route(robot[begin], robot[-1])
    except FgnlError:  # an end the roadmap cannot reach: the straight way between them
        way = np.stack([robot[begin], robot[-1]])
    off = np.maximum.accumulate(distance_to_polyline(robot[begin:], way))
    holds[went[0] :] = off[went[0] :] <= HALL_DRIFT
    worst = float(off[-1])

    def words(j: int) -> str:
        if holds[j]:
            return f"down the hall, at most {off[j]:.1f} m from its way to where it ended"
        return f"strayed {worst:.1f} m from the hall's way to where the clause ended"

    return Check(holds, words)


def route_context(
    context: Any,
    routes: Sequence[Any],
    number: int,
    clauses: Sequence[Any],
    trace: Any,
    landmarks: Any,
    begin: int,
    ends_at_event: bool = False,
) -> Any:
    """``context`` with what a route rule needs (its step, the map, the robot's whole path,
    where the clause began, the place of a turn); unchanged for other clauses.

    Examples
    --------
    >>> route_context("no person", [None], 0, [], None, None, 0)
    'no person'
    """
    step = routes[number] if number < len(routes) else None
    if step is None or isinstance(context, str):
        return context
    from dataclasses import replace

    from factorgraph_nl.sim.trace import Trace
    from factorgraph_nl.sim.verdict import Motion

    motion = Motion.from_trace(trace) if isinstance(trace, Trace) else trace
    at_region = None
    following = clauses[number + 1] if number + 1 < len(clauses) else None
    if step.kind == "turn" and step.at is not None and following is not None:
        found = landmarks.region(following.sdcs[0], following.landmark, context.thresholds)
        at_region = None if found is None else found.from_step(begin)
    extra = {
        "route": step,
        "map": getattr(trace, "map", None),
        # up to where the clause's segment ends ("down the hall until you reach L")
        "robot": motion.robot[: begin + context.segment.size],
        "begin": begin,
        "at_region": at_region,
        "ends_at_event": ends_at_event,  # "until": judged where its condition held
    }
    return replace(context, extra=extra)
