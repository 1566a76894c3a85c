"""The "trail" candidate of a robot that follows someone: their own footsteps, then behind them.

Breadth-first candidates run along the roadmap's skeleton, which in open areas and round
obstacles differs from where people walk, and a follower that guesses the person's next
turn commits to it: at a junction the robot set off north while the person turned west,
and round a block of desks it took the skeleton's long way. A follower should go where the
person went. For the person a ``follow`` clause follows (:data:`FOLLOWING_VERBS`), the
robot gets one more candidate, labelled ``trail@<name>`` (:func:`trail_candidate`):

- it joins the person's observed track at the point nearest the robot that a straight free
  segment reaches (when none does, say the person came out of a door or round a corner
  past the robot, it goes through the roadmap to the nearest point: without that the robot
  had no trail just as the person passed it, went round a loop ahead of its guess of where
  they would go, and fell behind), walks the track to where the person is now and then
  their most likely continuation, never within :data:`TRAIL_GAP` behind them, at up to the
  robot's speed;
- against each of the person's continuations the factors score it as trailing *that* one
  (:class:`TrailCoupling`): the plan is "keep following", re-planned every second from what
  the person really does. The robot drives it up to :data:`TRAIL_GAP` behind where the
  person will be at the next re-plan (the footsteps, while it is behind them).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.candidates.prediction import align_track
from factorgraph_nl.models.verb_roles import FOLLOWING_VERBS
from factorgraph_nl.world.paths import (
    PathSet,
    arc_lengths,
    build_path_set,
    resample_polylines,
    with_future,
)
from factorgraph_nl.world.personal_space import PERSONAL

__all__ = [
    "FOLLOWING_VERBS",
    "TRAIL_GAP",
    "TRAIL_PREFIX",
    "TrailCoupling",
    "follow_states",
    "trail_candidate",
    "trail_walk",
]

#: Metres the trail keeps behind the person: just outside their personal zone (Hall's
#: 1.2 m), close enough to be with them, not so close as to crowd them.
TRAIL_GAP = PERSONAL
TRAIL_PREFIX = "trail@"
_TRACK_SECONDS = 30.0  # how far back along the person's track the robot may join it


def _join(robot: np.ndarray, track: np.ndarray, segment_is_free: Any, route: Any = None):
    """Where and how the robot joins the track: (segment index, the way there (W, 2) from
    the robot to the point), or None. The point is the nearest on the track that a free
    straight segment reaches; a point on a segment, not a vertex, so the robot never drives
    back to a footstep it has already passed. When no straight segment is free (the person
    came round a corner or out of a door past the robot) and ``route`` is given, the way
    is ``route(robot, point)`` through the roadmap to the nearest point on the track."""
    start, end = track[:-1], track[1:]
    along = end - start
    length2 = np.maximum(np.einsum("ij,ij->i", along, along), 1e-12)
    t = np.clip(np.einsum("ij,ij->i", robot - start, along) / length2, 0.0, 1.0)
    feet = start + t[:, None] * along
    distance = np.linalg.norm(feet - robot, axis=-1)
    order = np.argsort(distance, kind="stable")
    for index in order[:12].tolist():
        if distance[index] < 1e-6 or segment_is_free(robot, feet[index]):
            return int(index), np.vstack([robot, feet[index]])
    if route is None:
        return None
    from factorgraph_nl.errors import FgnlError

    index = int(order[0])
    try:
        way = np.asarray(route(robot, feet[index]), dtype=float).reshape(-1, 2)
    except FgnlError:  # the point is off the roadmap (a room behind a narrow door)
        return None
    return index, np.vstack([robot, way[1:-1], feet[index]])


def trail_walk(
    here: np.ndarray,
    person_track: np.ndarray,
    *,
    dt: float,
    segment_is_free: Any,
    route: Any = None,
) -> np.ndarray | None:
    """The robot's walk (P, 2) to the person along their footsteps, or None.

    From ``here`` a straight free segment to the nearest point on the person's track (the
    last :data:`_TRACK_SECONDS` of it, at ``dt``), then the track to where they are now.
    When no straight segment is free and ``route(a, b)`` (a roadmap's ``route``) is given,
    the way to the nearest point on the track goes through the roadmap instead: a person
    who walks out of a side corridor past the robot is followed back round the corner.
    None when the person has not moved (nothing to follow), or no way joins.

    Examples
    --------
    >>> track = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    >>> trail_walk(np.array([0.4, 0.5]), track, dt=1.0, segment_is_free=lambda a, b: True
    ...            ).tolist()
    [[0.4, 0.5], [0.4, 0.0], [1.0, 0.0], [2.0, 0.0]]
    >>> blocked = lambda a, b: False  # a wall between: round it through the "roadmap"
    >>> round_it = lambda a, b: np.array([a, [0.4, 1.0], [1.5, 1.0], b])
    >>> trail_walk(np.array([0.4, 0.5]), track, dt=1.0, segment_is_free=blocked,
    ...            route=round_it).tolist()
    [[0.4, 0.5], [0.4, 1.0], [1.5, 1.0], [0.4, 0.0], [1.0, 0.0], [2.0, 0.0]]
    """
    here = np.asarray(here, dtype=float).reshape(2)
    track = np.asarray(person_track, dtype=float).reshape(-1, 2)
    track = track[-max(2, round(_TRACK_SECONDS / dt)) :]
    moving = np.linalg.norm(np.diff(track, axis=0), axis=-1) > 1e-6
    if not moving.any():
        return None
    track = np.vstack([track[:1], track[1:][moving]])  # no repeated points
    joined = _join(here, track, segment_is_free, route)
    if joined is None:
        return None
    index, way = joined
    return np.vstack([way, track[index + 1 :]])


def follow_states(
    walk: np.ndarray, continuations: np.ndarray, *, dt: float, robot_speed: float
) -> np.ndarray:
    """The robot's future (K, F, 2) that trails each of the person's continuations (K, F, 2).

    The robot drives ``walk`` (which ends where the person is) and then the person's own
    continuation, at up to ``robot_speed``, never within :data:`TRAIL_GAP` behind them
    along that way nor in a straight line (where the way doubles back it waits), and
    never back.

    Examples
    --------
    >>> walk = np.array([[0.0, 0.0], [3.0, 0.0]])
    >>> ahead = np.array([[[3.5, 0.0], [4.0, 0.0], [4.5, 0.0]], [[3.0, 0.0]] * 3])
    >>> follow_states(walk, ahead, dt=1.0, robot_speed=1.2)[:, :, 0].round(1).tolist()
    [[1.2, 2.4, 3.3], [1.2, 1.8, 1.8]]
    >>> hairpin = np.array([[[3.0, 1.0], [2.0, 1.0], [1.0, 1.0]]])  # they turn back
    >>> follow_states(walk, hairpin, dt=1.0, robot_speed=1.2).round(1).tolist()
    [[[1.2, 0.0], [1.2, 0.0], [2.4, 0.0]]]
    """
    walk = np.asarray(walk, dtype=float).reshape(-1, 2)
    ahead = np.asarray(continuations, dtype=float)
    count, steps, _ = ahead.shape
    rollout = np.concatenate([np.broadcast_to(walk, (count, *walk.shape)), ahead], axis=1)
    cum = arc_lengths(rollout)
    person_arc = cum[:, len(walk) :]  # where the person is along it at each future step
    step_length = robot_speed * dt
    # Step by step, so that a robot held back (by the gap, or waiting at a hairpin) catches
    # up at its own speed, not in one jump. The gap along the way is not the gap between
    # them where the way doubles back (round a desk): there it waits where it is until the
    # person is TRAIL_GAP away in a straight line too.
    robot_arc = np.zeros((count, steps))
    arc = np.zeros(count)
    for step in range(steps):
        limit = np.minimum(arc + step_length, person_arc[:, step] - TRAIL_GAP)
        trial = np.maximum(arc, limit)  # never back along the trail
        point = resample_polylines(rollout, cum, trial[:, None])[:, 0]
        close = np.linalg.norm(point - ahead[:, step], axis=-1) < TRAIL_GAP - 1e-9
        arc = np.where(close & (trial > arc), arc, trial)
        robot_arc[:, step] = arc
    return resample_polylines(rollout, cum, robot_arc)


def trail_candidate(
    robot_history: np.ndarray,
    person_track: np.ndarray,
    continuation: np.ndarray,
    *,
    name: str,
    dt: float,
    robot_speed: float,
    future_steps: int,
    depth: int,
    segment_points: int,
    segment_is_free: Any,
    route: Any = None,
) -> PathSet | None:
    """One robot candidate that follows the person's footsteps, or None when it cannot.

    ``robot_history`` (H, 2) ends at the robot's position; ``person_track`` (H', 2) is the
    person's observed track at ``dt``, ending where they are; ``continuation`` (F, 2) their
    most likely future states after that (F = ``future_steps``). Its states are
    :func:`follow_states` on ``continuation`` (the grounding graph scores it against each
    continuation with the states that trail that one: :class:`TrailCoupling`); its route,
    what the robot drives, runs the same way to :data:`TRAIL_GAP` behind the person's next
    state. None as for :func:`trail_walk`.

    Examples
    --------
    >>> track = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]])
    >>> ahead = np.array([[4.8, 0.0], [5.6, 0.0], [6.4, 0.0], [7.2, 0.0]])
    >>> ps = trail_candidate(np.array([[0.0, 0.5]]), track, ahead, name="bob", dt=1.0,
    ...     robot_speed=1.2, future_steps=4, depth=2, segment_points=3,
    ...     segment_is_free=lambda a, b: True)
    >>> ps.labels, ps.future[0, :, 0].round(1).tolist()
    (('trail@bob',), [0.7, 1.9, 3.1, 4.3])
    >>> ps.segments[0, 0, -1].round(1).tolist()  # 1.2 m behind where the person will be
    [3.6, 0.0]
    """
    robot = np.asarray(robot_history, dtype=float).reshape(-1, 2)
    here = robot[-1]
    walk = trail_walk(here, person_track, dt=dt, segment_is_free=segment_is_free, route=route)
    if walk is None:
        return None
    ahead = np.asarray(continuation, dtype=float).reshape(1, -1, 2)[:, :future_steps]
    if ahead.shape[1] < future_steps:  # pad with the last state (the person stops)
        pad = np.repeat(ahead[:, -1:], future_steps - ahead.shape[1], axis=1)
        ahead = np.concatenate([ahead, pad], axis=1)
    future = follow_states(walk, ahead, dt=dt, robot_speed=robot_speed)
    # The route (driven at full speed until the next re-plan) ends TRAIL_GAP behind where
    # the person will be a step from now: ending behind where they are now, the robot would
    # brake at its end every second and never close up; ending where the timed states end,
    # it would drive past them.
    rollout = np.vstack([walk, ahead[0]])
    cum = arc_lengths(rollout[None])[0]
    route_end = max(float(cum[len(walk)]) - TRAIL_GAP, 0.0)
    inside = cum < route_end - 1e-9
    cut = resample_polylines(rollout[None], cum[None], np.array([[route_end]]))[0]
    route = np.vstack([rollout[inside], cut]) if inside.any() else np.vstack([here, here])
    built = build_path_set(
        [f"{TRAIL_PREFIX}{name}"],
        [route],
        [[route_end]],
        [[-1]],
        history=robot,
        dt=dt,
        speed=robot_speed,
        future_steps=future_steps,
        depth=depth,
        segment_points=segment_points,
    )
    return with_future(built, future)  # "whole" is the timed path


@dataclass(frozen=True, eq=False)
class TrailCoupling:
    """How the robot's trail candidate behind a person runs against each of their futures.

    ``observed`` is the person's track at the graph's ``dt``; the robot joins it as
    :func:`trail_walk` does and then keeps behind each continuation (:func:`follow_states`).

    Examples
    --------
    >>> from factorgraph_nl.world.paths import PathSet
    >>> track = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    >>> coupling = TrailCoupling("trail@bob", track, segment_is_free=lambda a, b: True,
    ...                          robot_speed=1.2)
    >>> robot = PathSet.from_states(np.array([[0.0, 0.5]] * 3), np.ones((1, 2, 2)), dt=1.0)
    >>> person = PathSet.from_states(track, np.array([[[3.0, 0.0], [4.0, 0.0]]]), dt=1.0)
    >>> coupling.states(robot, person).shape
    (1, 5, 2)
    """

    label: str
    observed: np.ndarray
    segment_is_free: Any
    robot_speed: float
    route: Any = None

    def states(self, robot: PathSet, person: PathSet) -> np.ndarray | None:
        """The trail's states (N_person, T, 2) behind each continuation, or None.

        Examples
        --------
        >>> from factorgraph_nl.world.paths import PathSet
        >>> track = np.array([[5.0, 0.0]])
        >>> robot = PathSet.from_states(np.array([[0.0, 0.0]]), np.ones((1, 2, 2)), dt=1.0)
        >>> person = PathSet.from_states(track, np.ones((1, 2, 2)), dt=1.0)
        >>> TrailCoupling("trail@bob", track, lambda a, b: False, 1.2).states(robot, person)
        """
        history = robot.states[0, : robot.history_steps]
        track = align_track(self.observed, len(history))
        walk = trail_walk(
            history[-1], track, dt=robot.dt, segment_is_free=self.segment_is_free, route=self.route
        )
        if walk is None:
            return None
        future = follow_states(walk, person.future, dt=robot.dt, robot_speed=self.robot_speed)
        return np.concatenate(
            [np.broadcast_to(history, (len(future), *history.shape)), future], axis=1
        )
