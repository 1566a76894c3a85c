"""Execution safety: between re-plans the robot never drives into anyone.

The plan keeps clear of people as they were predicted a second ago
(:mod:`factorgraph_nl.graph.clearance`); people do not always do what was predicted. So at
every observation step, before the robot moves, :class:`KeepClear` checks the route it is
about to drive against every person it sees now, or lost from view a moment ago
(:func:`person_velocities`), each assumed to keep the velocity they were last seen walking
at:

1. **drive** at the highest of a few speeds (top speed down to a crawl) at which, over the
   next :attr:`~KeepClear.brake_seconds`, the robot stays at least
   :attr:`~KeepClear.keep_out` from everyone (or, from someone already closer, does not
   come closer still). It slows down behind someone slower, and stops short of someone
   standing in its way.
2. **wait** where it is when no speed is safe, unless someone is about to walk into it.
3. **step aside or back off** when even standing still someone would come within
   :attr:`~KeepClear.dodge_distance` in the next :attr:`~KeepClear.dodge_seconds`: of a
   ring of moves at top speed over free space, the one that keeps the most room.

Every margin is the controller's own (see the "Margins" docs page): contact is the
robot's radius plus a person's body, and both ``keep_out`` and the dodge rule add to it
the distance a brisk walker and the robot close in one observation step.

Examples
--------
A person stands on the route 2 m ahead: the robot stops short of them.

>>> import numpy as np
>>> clear = KeepClear(lambda points: np.ones(len(points), bool))
>>> route = np.array([[0.0, 0.0], [5.0, 0.0]])
>>> here = np.array([1.35, 0.0])
>>> people = {"kim": (np.array([2.0, 0.0]), np.zeros(2))}
>>> clear.route(route, here, people, dt=0.1)[-1].round(2).tolist(), clear.last
([1.35, 0.0], 'wait')
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.world.personal_space import CONTACT_DISTANCE

__all__ = [
    "EXACT_TRACK",
    "LOST_DRIFT",
    "LOST_SECONDS",
    "KeepClear",
    "person_velocities",
    "track_jitter",
]

#: The robot's top speed (m/s): the fastest the controller ever asks it to drive.
TOP_SPEED = 1.2
#: Seconds of track a person's velocity is estimated from.
VELOCITY_SECONDS = 0.5


def _along(route: np.ndarray, here: np.ndarray) -> np.ndarray:
    """The rest of ``route`` from the point nearest ``here`` (starting at ``here``)."""
    route = np.asarray(route, dtype=float).reshape(-1, 2)
    if len(route) == 1:
        return np.vstack([here, route])
    a, b = route[:-1], route[1:]
    ab = b - a
    length2 = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", here - a, ab) / np.where(length2 > 0, length2, 1.0), 0, 1)
    feet = a + t[:, None] * ab
    best = int(np.argmin(np.linalg.norm(feet - here, axis=1)))
    return np.vstack([here, feet[best], route[best + 1 :]])


def _walk(path: np.ndarray, distances: np.ndarray) -> np.ndarray:
    """Points at arc lengths ``distances`` along ``path`` (held at its end)."""
    steps = np.linalg.norm(np.diff(path, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(steps)])
    if arc[-1] <= 1e-9:
        return np.repeat(path[:1], len(distances), axis=0)
    d = np.clip(distances, 0.0, arc[-1])
    return np.column_stack([np.interp(d, arc, path[:, 0]), np.interp(d, arc, path[:, 1])])


#: Seconds a person lost from view is still kept clear of, carried on from where last seen.
LOST_SECONDS = 2.0
#: Metres per second by which a lost person's position error grows: how far a walker can
#: have drifted from straight on (about half a walking speed).
LOST_DRIFT = 0.5


def person_velocities(
    tracks: Mapping[str, np.ndarray],
    dt: float,
    seconds: float = VELOCITY_SECONDS,
    lost_seconds: float = LOST_SECONDS,
) -> dict[str, tuple[np.ndarray, np.ndarray, float]]:
    """Each person seen now, or lost from view in the last ``lost_seconds``: (position,
    velocity from their last ``seconds`` of track, position error).

    ``tracks`` are (T, 2) positions at ``dt``, NaN where the person was not seen; someone
    seen only now stands still. The position error is twice the track's jitter
    (:func:`track_jitter`): a sensor's noise, which the robot must keep clear of too. A
    smooth track has none. Someone lost from view a moment ago (a track drops out, a
    bystander steps behind the robot) is still there: they are carried on at the velocity
    they were last seen walking at, and their error grows by :data:`LOST_DRIFT` for every
    second since. Someone lost for longer is left out.

    Examples
    --------
    >>> tracks = {"kim": np.array([[0.0, 0.0], [0.1, 0.0], [0.2, 0.0], [0.3, 0.0]]),
    ...           "lost": np.array([[1.0, 1.0], [1.1, 1.0], [np.nan, np.nan], [np.nan, np.nan]]),
    ...           "gone": np.full((4, 2), np.nan)}
    >>> seen = person_velocities(tracks, 0.1, seconds=0.1)
    >>> {k: (p.round(2).tolist(), v.round(2).tolist(), round(e, 2))
    ...  for k, (p, v, e) in seen.items()}
    {'kim': ([0.3, 0.0], [1.0, 0.0], 0.0), 'lost': ([1.3, 1.0], [1.0, 0.0], 0.1)}
    """
    back = max(1, round(seconds / dt))
    found = {}
    for name, track in tracks.items():
        track = np.asarray(track, dtype=float)
        seen_at = np.flatnonzero(~np.isnan(track[:, 0])) if len(track) else np.zeros(0, int)
        if not len(seen_at):
            continue
        last = int(seen_at[-1])
        lost = (len(track) - 1 - last) * dt
        if lost > lost_seconds + 1e-9:
            continue
        then = track[max(0, last - back) : last + 1]
        # From the first and last sightings in the window; a track that dropped out in it
        # is read over a longer one (up to the whole recent track).
        when = np.flatnonzero(~np.isnan(then[:, 0]))
        if len(when) < 2:
            then = track[: last + 1]
            when = np.flatnonzero(~np.isnan(then[:, 0]))
        span = (when[-1] - when[0]) * dt
        velocity = (then[when[-1]] - then[when[0]]) / span if span > 0 else np.zeros(2)
        error = 2.0 * track_jitter(then[-back - 1 :]) + LOST_DRIFT * lost
        found[name] = (track[last] + velocity * lost, velocity, error)
    return found


#: Jitter (m) below which a track counts as exact: what smooth walking leaves in second
#: differences over a 0.5 s window is a few millimetres.
EXACT_TRACK = 0.02


def track_jitter(track: np.ndarray) -> float:
    """The noise (m, one standard deviation per axis) in a short track, from its second
    differences: smooth walking barely bends a track in 0.1 s, a noisy sensor shakes it
    (white noise of deviation s gives second differences of deviation s * sqrt(6)). Zero
    below :data:`EXACT_TRACK`.

    Examples
    --------
    >>> line = np.column_stack([np.arange(6) * 0.1, np.zeros(6)])
    >>> track_jitter(line)
    0.0
    >>> shaken = line + np.random.default_rng(0).normal(0.0, 0.1, line.shape)
    >>> 0.05 < track_jitter(shaken) < 0.2
    True
    """
    seen = np.asarray(track, dtype=float)
    seen = seen[~np.isnan(seen[:, 0])]
    if len(seen) < 3:
        return 0.0
    bends = np.diff(seen, n=2, axis=0)
    jitter = float(np.sqrt(np.mean(bends**2)) / np.sqrt(6.0))
    return jitter if jitter >= EXACT_TRACK else 0.0


def _entry(person: tuple) -> tuple[np.ndarray, np.ndarray, float]:
    """(position, velocity, position error); a (position, velocity) pair has no error."""
    return (person[0], person[1], float(person[2]) if len(person) > 2 else 0.0)


@dataclass
class KeepClear:
    """The controller's execution rule: drive, wait, or get out of the way.

    ``is_free`` says which points the robot's centre may occupy (the roadmap's inflated
    free space).

    Examples
    --------
    Someone walks straight at a robot standing in open space: it moves away.

    >>> clear = KeepClear(lambda points: np.ones(len(points), bool))
    >>> here = np.zeros(2)
    >>> people = {"kim": (np.array([0.8, 0.0]), np.array([-0.8, 0.0]))}
    >>> step = clear.route(np.array([[0.0, 0.0]]), here, people, dt=0.1)
    >>> bool(np.linalg.norm(step[-1] - [0.8, 0.0]) > 0.8)
    True
    """

    is_free: Callable[[np.ndarray], np.ndarray]
    #: The robot never drives itself closer than this (m) to anyone: contact plus what a
    #: brisk walker and the robot close in one 0.1 s step. It lies inside the close phase
    #: of Hall's personal zone, where people pass one another in a corridor: a robot that
    #: kept 0.75 m could not pass the person it brings in a narrow house.
    keep_out: float = CONTACT_DISTANCE + 0.15
    #: A brisk walk (m/s): with a slower driver than 0.1 s a step, ``dodge_distance``
    #: grows by what such a walker covers in one step beyond 0.1 s.
    brisk_walk: float = 1.5
    #: Seconds ahead a drive must stay clear (time to notice and stop, with room to spare).
    brake_seconds: float = 1.0
    #: Speeds tried, as fractions of the top speed, fastest first.
    speeds: tuple[float, ...] = (1.0, 0.75, 0.5, 0.25, 0.1)
    #: Closer than this (m), even standing, is being walked into: contact plus what a
    #: brisk walker and the robot close in one 0.1 s step.
    dodge_distance: float = CONTACT_DISTANCE + 0.15
    #: Seconds ahead the dodge rule looks (a reaction, not a plan: a person who stops
    #: a metre away, as a follower does, is no threat).
    dodge_seconds: float = 0.3
    #: Headings tried when dodging.
    headings: int = 16
    top_speed: float = TOP_SPEED
    #: What the rule did at the last step: "drive", "slow", "wait" or "dodge".
    last: str = "drive"

    def _clearance(self, robot: np.ndarray, people, times: np.ndarray) -> np.ndarray:
        """(len(times),) smallest distance to anyone, robot at ``robot`` (K, 2) per time."""
        if not people:
            return np.full(len(times), np.inf)
        gaps = [
            np.linalg.norm(robot - (p[None] + times[:, None] * v[None]), axis=1) - error
            for p, v, error in (_entry(person) for person in people.values())
        ]
        return np.min(gaps, axis=0)

    def _safe(self, robot: np.ndarray, people, times: np.ndarray, limit: float) -> bool:
        now = self._clearance(robot[:1], people, times[:1])[0]
        if now < limit:  # already close: only not coming closer is allowed
            return bool(self._clearance(robot, people, times).min() >= now - 1e-6)
        return bool(self._clearance(robot, people, times).min() >= limit)

    def route(
        self,
        route: np.ndarray | None,
        here: np.ndarray,
        people: Mapping[str, tuple[np.ndarray, np.ndarray]],
        *,
        dt: float,
    ) -> np.ndarray | None:
        """The route to drive this step: ``route`` itself when it is safe at top speed, else
        a shorter one (slower, or stopping here), or a dodge.

        ``people`` maps a name to (position, velocity[, position error]) now
        (:func:`person_velocities`): the error is room kept on top of every margin.

        Examples
        --------
        Nobody near: the route is unchanged.

        >>> clear = KeepClear(lambda points: np.ones(len(points), bool))
        >>> route = np.array([[0.0, 0.0], [5.0, 0.0]])
        >>> clear.route(route, np.zeros(2), {}, dt=0.1) is route
        True
        """
        here = np.asarray(here, dtype=float)
        near = {
            k: person
            for k, person in people.items()
            if np.linalg.norm(person[0] - here) < self.keep_out + (self.top_speed + 2.0) * 2.0
        }
        if not near:
            self.last = "drive"
            return route
        times = np.linspace(0.0, self.brake_seconds, max(2, round(self.brake_seconds / dt) + 1))
        slower = self.brisk_walk * max(dt - 0.1, 0.0)  # a driver stepping less often
        ahead = _along(route, here) if route is not None else here.reshape(1, 2)
        for fraction in self.speeds:
            speed = fraction * self.top_speed
            robot = _walk(ahead, speed * times)
            if self._safe(robot, near, times, self.keep_out):
                self.last = "drive" if fraction == self.speeds[0] else "slow"
                if fraction == self.speeds[0]:
                    return route
                return np.vstack([here, _walk(ahead, np.array([speed * dt]))])
        soon = times[times <= max(self.dodge_seconds, dt) + 1e-9]
        standing = np.repeat(here.reshape(1, 2), len(soon), axis=0)
        if self._safe(standing, near, soon, self.dodge_distance + slower):
            self.last = "wait"
            return here.reshape(1, 2).copy()
        return self._dodge(here, near, times, dt)

    def _dodge(self, here: np.ndarray, people, times: np.ndarray, dt: float) -> np.ndarray:
        best, best_room = (
            here.reshape(1, 2).copy(),
            self._clearance(np.repeat(here.reshape(1, 2), len(times), axis=0), people, times).min(),
        )
        for k in range(self.headings):
            angle = 2 * np.pi * k / self.headings
            direction = np.array([np.cos(angle), np.sin(angle)])
            robot = here + np.minimum(times, 0.5)[:, None] * self.top_speed * direction
            if not bool(np.all(self.is_free(robot))):
                continue
            room = self._clearance(robot, people, times).min()
            if room > best_room + 1e-9:
                best, best_room = np.vstack([here, here + self.top_speed * dt * direction]), room
        self.last = "dodge" if len(best) > 1 else "wait"
        return best
