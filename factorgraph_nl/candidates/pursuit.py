"""The "pursues" future of a person who chases the robot ("avoid the person", a chase).

A person's ordinary candidate continuations never depend on the robot, so against someone
who walks at the robot wherever it goes, every plan looks safe until it is too late: a
dead-end corridor is a trap the plan cannot see. A person the robot is to keep away from
(the landmark of an :data:`EVADING_VERBS` verb) who has been walking at it
(:func:`approaches_robot`) gets one more candidate, labelled :data:`PURSUES`. Its states
depend on the robot's path (:func:`pursuit_states`): the person walks, at their own
speed, the roadmap route to where the robot is now and then along the robot's planned
path, never closer than :data:`~factorgraph_nl.candidates.comes_along.FOLLOW_GAP` behind it. A robot
that keeps moving (faster than a person) keeps its lead; one that stops at the end of a
dead end is caught.

The candidate is scored like a :data:`~factorgraph_nl.candidates.comes_along.COMES_ALONG` one
(row-wise against ``robot_path``; :func:`~factorgraph_nl.graph.couplings.robot_dependent_column`),
and expected futures keep it alone.
"""

from __future__ import annotations

import contextlib
import weakref
from typing import Any

import numpy as np

from factorgraph_nl.candidates.cornered import escape_room
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.models.verb_roles import EVADING_VERBS
from factorgraph_nl.world.personal_space import SOCIAL

__all__ = ["EVADING_VERBS", "PURSUES", "approaches_robot", "pursuit_states", "straight_at"]

PURSUES = "pursues"
#: Verbs whose landmark is planned against as a pursuer once seen walking at the robot.


def approaches_robot(
    robot: np.ndarray,
    person: np.ndarray,
    *,
    dt: float,
    seconds: float = 5.0,
    memory: float = 15.0,
) -> bool:
    """Whether the person walked at the robot for ``seconds`` at some time in the last ``memory``.

    Over such a stretch the person moved faster than 0.3 m/s at every step, never away from
    the robot, and on average headed within about 45 degrees of it. The distance need not
    shrink (a robot that flees keeps it), and a pursuer rounding a corner, or pausing,
    still counts for ``memory`` seconds. ``robot`` and ``person`` are aligned (T, 2)
    tracks at ``dt``.

    Examples
    --------
    >>> t = np.arange(8.0)[:, None]
    >>> robot = np.hstack([t * 0.8 + 5.0, np.zeros((8, 1))])  # fleeing east
    >>> person = np.hstack([t * 0.8, np.zeros((8, 1))])  # walking after it
    >>> passer = np.hstack([np.full((8, 1), 11.0), t * 0.8 - 3.0])  # crossing its way
    >>> approaches_robot(robot, person, dt=1.0), approaches_robot(robot, passer, dt=1.0)
    (True, False)
    """
    robot = np.asarray(robot, dtype=float).reshape(-1, 2)
    person = np.asarray(person, dtype=float).reshape(-1, 2)
    n = min(len(robot), len(person))
    window = max(1, round(seconds / dt))
    span = min(n - 1, window + max(0, round(memory / dt)))
    if span < window:
        return False
    robot, person = robot[n - span - 1 : n], person[n - span - 1 : n]
    step = np.diff(person, axis=0)
    speed = np.linalg.norm(step, axis=-1)
    towards = robot[:-1] - person[:-1]
    distance = np.linalg.norm(towards, axis=-1)
    moving = (speed > 0.3 * dt) & (distance > 1e-9)
    heading = np.einsum("ij,ij->i", step, towards) / np.maximum(speed * distance, 1e-9)
    heading = np.where(moving, heading, -1.0)
    for end in range(window, span + 1):
        stretch = slice(end - window, end)
        if (heading[stretch] >= 0.0).all() and heading[stretch].mean() >= 0.7:
            return True
    return False


def _arc(points: np.ndarray) -> np.ndarray:
    """Cumulative arc length along the last-but-one axis of (..., K, 2) points."""
    steps = np.linalg.norm(np.diff(points, axis=-2), axis=-1)
    return np.concatenate([np.zeros((*steps.shape[:-1], 1)), np.cumsum(steps, axis=-1)], axis=-1)


def _along(points: np.ndarray, arc: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Points (len(at), 2) at arc lengths ``at`` along one polyline."""
    return np.stack([np.interp(at, arc, points[:, 0]), np.interp(at, arc, points[:, 1])], -1)


_ROUTES: weakref.WeakKeyDictionary[Any, dict[bytes, np.ndarray]] = weakref.WeakKeyDictionary()


def _route(roadmap: Any, here: np.ndarray, there: np.ndarray) -> np.ndarray:
    """The roadmap route from ``here`` to ``there`` (straight where it has none), kept per
    roadmap: one re-plan asks for the same one for every graph it builds."""
    known = _ROUTES.setdefault(roadmap, {})
    key = np.concatenate([here, there]).astype(float).tobytes()
    if key not in known:
        if len(known) > 64:
            known.clear()
        route = np.vstack([here, there])
        with contextlib.suppress(FgnlError):  # no route: walk straight at the robot
            route = np.asarray(roadmap.route(here, there), dtype=float)
        known[key] = route
    return known[key]


def pursuit_states(
    robot: np.ndarray,
    own: np.ndarray,
    *,
    history_steps: int,
    dt: float,
    speed: float,
    gap: float,
    roadmap: Any = None,
) -> np.ndarray:
    """The pursuer's states (N, T, 2) for each robot path (N, T, 2), given their own (T, 2).

    Up to now (``history_steps``) they are ``own`` (what was observed). Then they walk at
    ``speed`` the roadmap route from where they are to where the robot is now (a straight
    line without ``roadmap``, or when it has no route), then along the robot's planned
    path, never closer than ``gap`` behind the robot along it. With a ``roadmap``, a robot
    path that the same walker, heading straight at the robot at each step
    (:func:`straight_at`), comes nearer is planned against that walker instead.

    Examples
    --------
    >>> robot = np.array([[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 0.0], [2.0, 0.0]]])
    >>> own = np.full((5, 2), [-2.0, 0.0])
    >>> pursuit_states(robot, own, history_steps=1, dt=1.0, speed=1.0, gap=0.5)[
    ...     0, :, 0].tolist()
    [-2.0, -1.0, 0.0, 1.0, 1.5]
    """
    robot = np.asarray(robot, dtype=float)
    own = np.asarray(own, dtype=float)
    n, steps, _ = robot.shape
    now = history_steps - 1
    states = np.broadcast_to(own, (n, steps, 2)).copy()
    here, there = own[now], robot[0, now]
    route = np.vstack([here, there]) if roadmap is None else _route(roadmap, here, there)
    route_arc = _arc(route)
    walked = speed * dt * np.arange(1, steps - now)  # arc walked after each future step
    on_route = walked < route_arc[-1]
    future = robot[:, now:]  # the robot's path from now, (N, F, 2)
    future_arc = _arc(future)
    if future.shape[1] < 2:
        return states
    # Along the robot's path, never past the point ``gap`` behind where it has got to.
    ahead = np.maximum(future_arc[:, 1:] - gap, 0.0)
    at = np.clip(np.minimum(walked - route_arc[-1], ahead), 0.0, None)  # (N, F - 1)
    # Each row's polyline at its own arc lengths (np.interp, one row at a time, vectorised).
    last = future.shape[1] - 2
    index = np.clip((future_arc[:, None, :] <= at[:, :, None]).sum(-1) - 1, 0, last)
    start = np.take_along_axis(future_arc, index, axis=1)
    span = np.take_along_axis(future_arc, index + 1, axis=1) - start
    frac = np.clip(np.where(span > 0, (at - start) / np.where(span > 0, span, 1.0), 0.0), 0, 1)
    rows = np.arange(len(future))[:, None]
    points = future[rows, index] + frac[..., None] * (future[rows, index + 1] - future[rows, index])
    if on_route.any():
        points[:, on_route] = _along(route, route_arc, walked[on_route])
    states[:, now + 1 :] = points
    if roadmap is None:
        return states
    # The other way a person walks at someone: straight at where they are, sliding along a
    # wall in the way. Across a thin wall that person stays beside the robot while the
    # route above sends them the long way round. Each robot path is planned against the
    # one of the two that comes nearer it.
    straight = straight_at(future, own[now], dt=dt, speed=speed, gap=gap, roadmap=roadmap)
    nearer = np.linalg.norm(straight[:, 1:] - future[:, 1:], axis=-1).min(axis=1) < (
        np.linalg.norm(points - future[:, 1:], axis=-1).min(axis=1)
    )
    states[nearer, now + 1 :] = straight[nearer, 1:]
    return _caught_when_cornered(states, future, speed * dt * (steps - 1 - now), gap, roadmap)


def _caught_when_cornered(
    states: np.ndarray, future: np.ndarray, reach: float, gap: float, roadmap: Any
) -> np.ndarray:
    """Plans that end where the robot could not run on are caught at their last state.

    A plan ends with the horizon; the chase does not. Where the robot's last state leaves it
    less escape room (:func:`~factorgraph_nl.candidates.cornered.escape_room`, with the
    pursuer's own social zone closed to it: none when that zone takes in the robot already)
    than the pursuer walks in one more horizon (``reach``) plus that zone, the pursuer
    would reach it soon after: their last state is put ``gap`` from the robot's (back along
    the robot's own way), and the plan is scored as caught. A part of the roadmap that runs
    round the pursuer (a loop) is never a dead end.
    """
    robot_end, pursuer_end = future[:, -1], states[:, -1]
    room = escape_room(roadmap, robot_end, pursuer_end, block=SOCIAL)
    cornered = np.flatnonzero(room < SOCIAL + reach)
    for row in cornered:
        # ``gap`` back along the robot's own way in (free space), else towards the pursuer
        back = np.linalg.norm(future[row] - robot_end[row], axis=1) >= gap
        came_from = future[row, np.flatnonzero(back)[-1]] if back.any() else pursuer_end[row]
        towards = came_from - robot_end[row]
        length = max(float(np.linalg.norm(towards)), 1e-9)
        states[row, -1] = robot_end[row] + gap * towards / length
    return states


#: Metres from the nearest wall a walker's centre keeps (about a person's radius).
WALKER_CLEARANCE = 0.25


def straight_at(
    robot: np.ndarray, start: np.ndarray, *, dt: float, speed: float, gap: float, roadmap: Any
) -> np.ndarray:
    """A walker's states (N, F, 2) heading straight at the robot at each step of its paths.

    ``robot`` is (N, F, 2) from now (its first state is the robot's now); the walker starts
    at ``start`` and moves ``speed * dt`` a step towards where the robot is then, never
    nearer than ``gap``. Where a wall (less than :data:`WALKER_CLEARANCE` of clearance) is
    in the way it slides along one axis, or stands.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> robot = np.array([[[6.0, 1.0], [6.0, 1.0], [6.0, 1.0], [6.0, 1.0]]])
    >>> walker = straight_at(robot, np.array([2.0, 1.0]), dt=1.0, speed=1.5, gap=1.0,
    ...                      roadmap=corridor_world().roadmap)
    >>> walker[0, :, 0].tolist()  # 1.5 m a step, and stops 1 m short
    [2.0, 3.5, 5.0, 5.0]
    """
    robot = np.asarray(robot, dtype=float)
    n, steps, _ = robot.shape
    states = np.empty_like(robot)
    here = np.broadcast_to(np.asarray(start, dtype=float), (n, 2)).copy()
    states[:, 0] = here
    for k in range(1, steps):
        towards = robot[:, k] - here
        distance = np.linalg.norm(towards, axis=1)
        move = np.minimum(speed * dt, np.maximum(distance - gap, 0.0))
        step = towards * (move / np.maximum(distance, 1e-9))[:, None]
        stuck = np.flatnonzero(np.abs(step).sum(axis=1) > 0)
        for slide in (np.array([1.0, 1.0]), np.array([1.0, 0.0]), np.array([0.0, 1.0])):
            if not len(stuck):
                break
            tried = here[stuck] + step[stuck] * slide
            free = roadmap.clearance_at(tried) >= WALKER_CLEARANCE
            here[stuck[free]] = tried[free]
            stuck = stuck[~free]
        states[:, k] = here
    return states
