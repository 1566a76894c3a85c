"""The "comes along" continuation of a person the robot is to collect (bring, Sec. 7-8).

The paper's bring fails because its cost is non-Markov: the robot must first collect the
person, then take them along. A person's ordinary candidate continuations never depend on
the robot, so no plan can have them come along. A person who is the landmark of a
collecting verb (``bring``, or a user verb family whose function has
``collects_landmark = True``) gets one more candidate, labelled :data:`COMES_ALONG`: they
keep to their own most likely continuation (stored as that candidate's states) until the
robot's path first comes within :data:`CATCH_RADIUS` of them, then follow the robot's
trail about :data:`FOLLOW_GAP` behind it at up to the robot's speed.

Its states are a function of the robot's candidate, (N_robot, T, 2):
:func:`comes_along_states`. The factors pair that column row-wise with ``robot_path``
(factors.py); the person prior scores the stored states (the own continuation), a
constant that does not depend on the robot's path. A pursuer's candidate
(:mod:`factorgraph_nl.candidates.pursuit`) is the other robot-dependent kind;
:class:`ComesAlongCoupling`
serves both.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.candidates.pursuit import PURSUES, pursuit_states
from factorgraph_nl.models.prior import person_path_log_prior
from factorgraph_nl.models.verb_roles import COLLECTING_VERBS, collects_landmark, evades_landmark
from factorgraph_nl.world.paths import PathSet
from factorgraph_nl.world.personal_space import PERSONAL

__all__ = [
    "CATCH_RADIUS",
    "COLLECTING_VERBS",
    "COMES_ALONG",
    "FOLLOW_GAP",
    "ROBOT_DEPENDENT",
    "ComesAlongCoupling",
    "collects_landmark",
    "comes_along_states",
    "evades_landmark",
    "follows_robot",
    "most_likely",
    "with_comes_along",
]

COMES_ALONG = "comes along"
#: The labels of the candidates whose states depend on the robot's path (one per person).
ROBOT_DEPENDENT = (COMES_ALONG, PURSUES)
#: Metres: the robot collects the person when it first comes this close: within their
#: personal zone (Hall's 1.2 m), the distance at which people are together.
CATCH_RADIUS = PERSONAL
#: Metres the person keeps behind the robot once collected.
FOLLOW_GAP = 1.0


def follows_robot(
    robot: np.ndarray, person: np.ndarray, *, dt: float, seconds: float = 3.0
) -> bool:
    """Whether the person has been walking the robot's track over the last ``seconds``.

    At every one of those steps the person moved (faster than 0.3 m/s) towards the robot's
    side (it is ahead of them) and stood within :data:`FOLLOW_GAP` of where the robot had
    been 1-10 s earlier, while the robot was no longer there (it leads). Someone the robot
    follows fails this: the robot walks *their* track, they do not walk the robot's. So
    does someone walking on along where the robot went and came back from: the robot is
    behind them. ``robot`` and ``person`` are aligned (T, 2)
    tracks at ``dt``. Such a person gets a :data:`COMES_ALONG` future too: they will keep
    following (a person already brought, or one who tags along).

    Examples
    --------
    >>> t = np.arange(8.0)[:, None]
    >>> robot = np.hstack([t + 2.0, np.zeros((8, 1))])   # 1 m/s east, 2 m ahead
    >>> person = np.hstack([t, np.zeros((8, 1))])
    >>> follows_robot(robot, person, dt=1.0), follows_robot(person, robot, dt=1.0)
    (True, False)

    The robot went 9 m east and is coming back; a person walks east along its way out:

    >>> east = np.r_[np.arange(10.0), 9.0 - 2 * np.arange(1, 4)]   # 0, 1, ..., 9, 7, 5, 3
    >>> back = np.stack([east, np.zeros(13)], axis=1)
    >>> walker = np.stack([0.6 * np.arange(13.0), np.zeros(13)], axis=1)
    >>> follows_robot(back[:9], walker[:9], dt=1.0), follows_robot(back, walker, dt=1.0)
    (True, False)
    """
    robot = np.asarray(robot, dtype=float).reshape(-1, 2)
    person = np.asarray(person, dtype=float).reshape(-1, 2)
    n = min(len(robot), len(person))
    robot, person = robot[-n:], person[-n:]
    window = max(1, round(seconds / dt))
    earliest, latest = max(1, round(1.0 / dt)), max(1, round(10.0 / dt))
    if n < window + earliest + 1:
        return False
    for t in range(n - window, n):
        step = person[t] - person[t - 1]
        if np.linalg.norm(step) <= 0.3 * dt:
            return False
        if np.dot(robot[t] - person[t], step) <= 0.0:
            return False  # the robot is behind them: they walk its old track, not after it
        trail = robot[max(0, t - latest) : t - earliest + 1]
        if np.min(np.linalg.norm(trail - person[t], axis=-1)) > FOLLOW_GAP:
            return False
        if np.linalg.norm(robot[t] - person[t]) <= FOLLOW_GAP * 0.5:
            return False  # side by side: nobody leads
    return True


def with_comes_along(
    people: PathSet,
    *,
    speed: float,
    log_free: np.ndarray | None = None,
    label: str = COMES_ALONG,
) -> PathSet:
    """``people`` plus a :data:`COMES_ALONG` candidate (or ``label``, e.g. a pursuer's)
    holding their most likely continuation.

    The most likely continuation is the one the person prior ranks first (``log_free``,
    one per candidate, adds the map's occupancy term: 0 or -inf). A person gets one
    robot-dependent candidate at most (:data:`ROBOT_DEPENDENT`): one they have is kept.

    Examples
    --------
    >>> ps = PathSet.from_states(np.zeros((1, 2)), np.zeros((2, 3, 2)), dt=1.0)
    >>> with_comes_along(ps, speed=0.8).labels
    ('path 0', 'path 1', 'comes along')
    >>> with_comes_along(with_comes_along(ps, speed=0.8), speed=0.8).labels[-1]
    'comes along'
    """
    if any(known in people.labels for known in ROBOT_DEPENDENT):
        return people
    best = most_likely(people, speed=speed, log_free=log_free)
    return people.concat(people.select([best]), labels=(label,))


def most_likely(people: PathSet, *, speed: float, log_free: np.ndarray | None = None) -> int:
    """Index of the continuation the person prior ranks first (``log_free``, one per
    candidate, adds the map's occupancy term: 0 or -inf).

    Examples
    --------
    >>> still = np.zeros((1, 3, 2))
    >>> walk = np.array([[[0.0, 0], [0.8, 0], [1.6, 0]]])
    >>> ps = PathSet.from_states(np.zeros((1, 2)), np.concatenate([still, walk])[:, 1:], dt=1.0)
    >>> most_likely(ps, speed=0.8, log_free=np.array([-np.inf, 0.0]))
    1
    """
    prior = person_path_log_prior(
        people.states, history_steps=people.history_steps, dt=people.dt, speed=speed
    )
    if log_free is not None:
        prior = prior + np.asarray(log_free, dtype=float)
    return int(np.argmax(prior))


def comes_along_states(
    robot: np.ndarray, own: np.ndarray, *, history_steps: int, dt: float, speed: float
) -> np.ndarray:
    """The person's states (N, T, 2) for each robot path (N, T, 2), given their own (T, 2).

    Until the robot first comes within :data:`CATCH_RADIUS` (in the history or the future)
    the person keeps to ``own``; from then on each step moves them towards the robot's
    previous state by at most ``speed * dt``, never closer than :data:`FOLLOW_GAP` to it.

    Examples
    --------
    >>> robot = np.array([[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]]])
    >>> own = np.full((5, 2), [2.5, 0.0])
    >>> comes_along_states(robot, own, history_steps=1, dt=1.0, speed=1.0)[0, :, 0].tolist()
    [2.5, 2.5, 2.5, 2.5, 3.0]

    Collected in the history (the robot passed them at step 0), they follow at once:

    >>> own = np.full((5, 2), [0.5, 0.0])
    >>> comes_along_states(robot, own, history_steps=2, dt=1.0, speed=1.0)[0, :, 0].tolist()
    [0.5, 0.5, 1.0, 2.0, 3.0]
    """
    robot = np.asarray(robot, dtype=float)
    own = np.asarray(own, dtype=float)
    n, steps, _ = robot.shape
    states = np.broadcast_to(own, (n, steps, 2)).copy()
    now = history_steps - 1
    # Collected already: the history (shared by every row) came within reach of them.
    past = np.linalg.norm(robot[:, :now] - states[:, :now], axis=-1)
    caught = (past <= CATCH_RADIUS).any(axis=1) if now > 0 else np.zeros(n, dtype=bool)
    for t in range(now, steps):
        if t > now:
            position = states[:, t - 1]
            target = robot[:, t - 1]
            offset = target - position
            gap = np.linalg.norm(offset, axis=-1)
            room = np.linalg.norm(robot[:, t] - position, axis=-1) - FOLLOW_GAP
            step = np.clip(np.minimum(np.minimum(gap, speed * dt), room), 0.0, None)
            moved = position + offset * (step / np.maximum(gap, 1e-9))[:, None]
            states[caught, t] = moved[caught]
        near = np.linalg.norm(robot[:, t] - states[:, t], axis=-1) <= CATCH_RADIUS
        caught |= near
    return states


@dataclass(frozen=True)
class ComesAlongCoupling:
    """How a person's robot-dependent candidate moves with each robot candidate.

    ``label`` is :data:`COMES_ALONG` (collected people keep up with the robot, at
    ``speed``, the robot's) or :data:`~factorgraph_nl.candidates.pursuit.PURSUES` (a
    pursuer walks after it at ``speed``, a person's, round the walls of ``roadmap``). The
    candidate's own states are the person's most likely continuation until then.

    Examples
    --------
    >>> from factorgraph_nl.world.paths import PathSet
    >>> robot = PathSet.from_states(np.zeros((1, 2)), np.array([[[1.0, 0], [2, 0]]]), dt=1.0)
    >>> person = PathSet.from_states(np.array([[0.5, 0.0]]), np.full((1, 2, 2), 0.5), dt=1.0,
    ...                              labels=[COMES_ALONG])
    >>> ComesAlongCoupling(COMES_ALONG, speed=1.0).states(robot, person)[0, :, 0].tolist()
    [0.5, 0.5, 1.0]
    """

    label: str
    speed: float
    roadmap: Any = None

    @property
    def replaces_forecast(self) -> bool:
        """Whether the person's states follow the robot's instead of their own forecast
        (someone brought comes along), rather than only if they choose to (a pursuer).

        Examples
        --------
        >>> ComesAlongCoupling(COMES_ALONG, 1.2).replaces_forecast
        True
        """
        return self.label == COMES_ALONG

    def states(self, robot: PathSet, person: PathSet) -> np.ndarray:
        """The person's states (N_robot, T, 2), one row per robot candidate.

        Examples
        --------
        >>> from factorgraph_nl.world.paths import PathSet
        >>> robot = PathSet.from_states(np.zeros((1, 2)), np.ones((3, 2, 2)), dt=1.0)
        >>> person = PathSet.from_states(np.zeros((1, 2)), np.ones((1, 2, 2)), dt=1.0,
        ...                              labels=[COMES_ALONG])
        >>> ComesAlongCoupling(COMES_ALONG, speed=1.0).states(robot, person).shape
        (3, 3, 2)
        """
        column = person.labels.index(self.label)
        own = person.states[column]
        steps = {"history_steps": person.history_steps, "dt": person.dt}
        if self.label == PURSUES:  # at a person's pace, round the walls, from now
            return pursuit_states(
                robot.states, own, speed=self.speed, gap=FOLLOW_GAP, roadmap=self.roadmap, **steps
            )
        return comes_along_states(robot.states, own, speed=self.speed, **steps)
