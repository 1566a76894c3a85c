"""The "reactive" demonstrators: a second hand that steers step by step at what it sees.

Where the steady hand (:mod:`.steady`) plans along a roadmap route and keeps a distance of
route behind the person, this hand re-aims every step at a point it picks from the person's
current or past positions, with a speed cap, a reaction delay and its own habits:

- *go*: walks a route with corners cut (it heads for a point about 1.5 m further along
  the route, not the next bend) and stops for 0.5-2 s at some junctions to look around;
- *follow*: treads in the person's footsteps a time lag of 1.5-4 s behind, offset 0-0.6 m
  to one side, never closer than its own comfort distance of 0.8-1.6 m; when the person
  turns it turns where they turned, when they stop it stops;
- *meet*: walks the route towards where the person was when it set off, then, once near,
  heads straight for where the person is now and stops at arm's length (0.6-1.4 m);
- *avoid*: stands until the person is within its comfort radius of 3-7 m, then backs off
  along the way out that points most directly away from the person, and keeps going;
- *bring*: walks to the person, waits 1-4 s, and walks to a destination; the person
  treads in its footsteps 1-3 s behind (a person who is brought follows the robot).

Each returns ``(figure, landmark)``: two (T, 2) paths sampled every ``dt`` seconds, or
``None`` when the random draw does not fit the map.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from factorgraph_nl.models.demonstrations.episode import (
    PERSON_SPEED,
    ROBOT_SPEED,
    Episode,
    _duration_for,
    _walk_route,
)
from factorgraph_nl.models.demonstrations.motion import arc_positions, at_arc, wobble

__all__ = ["REACTIVE_DEMONSTRATORS", "REACTIVE_NEAR_MISSES", "steer"]


def steer(start: np.ndarray, targets: np.ndarray, top: float, dt: float, stop_at: float = 0.0):
    """Positions of a mover that heads for ``targets[t]`` at up to ``top`` m/s each step.

    It stands still while within ``stop_at`` m of its target.

    Examples
    --------
    >>> targets = np.array([[3.0, 0.0]] * 5)
    >>> steer(np.zeros(2), targets, top=1.0, dt=1.0, stop_at=1.0)[:, 0].tolist()
    [0.0, 1.0, 2.0, 2.0, 2.0]
    """
    out = np.empty((len(targets), 2))
    out[0] = start
    for t in range(1, len(targets)):
        gap = targets[t] - out[t - 1]
        distance = float(np.hypot(*gap))
        step = min(top * dt, max(0.0, distance - stop_at))
        out[t] = out[t - 1] + (gap / distance * step if distance > 1e-9 else 0.0)
    return out


def _delayed(path: np.ndarray, steps: int) -> np.ndarray:
    """The path ``steps`` behind in time (its start repeated at first)."""
    if steps <= 0:
        return path
    return np.concatenate([np.repeat(path[:1], steps, axis=0), path[:-steps]])


def _side_normal(path: np.ndarray, smooth: int) -> np.ndarray:
    heading = np.gradient(path, axis=0)
    if smooth > 1:
        kernel = np.ones(smooth) / smooth
        heading = np.stack([np.convolve(heading[:, i], kernel, mode="same") for i in (0, 1)], 1)
    norm = np.maximum(np.linalg.norm(heading, axis=1, keepdims=True), 1e-9)
    return np.stack([-heading[:, 1], heading[:, 0]], 1) / norm


def _with_pauses(rng, episode: Episode, path: np.ndarray, route: np.ndarray) -> np.ndarray:
    """Insert 0.5-2 s stops where the path passes some of the route's interior points."""
    if len(route) < 3:
        return path
    out, last = [], 0
    for corner in route[1 : -1 : max(1, (len(route) - 2) // 3)]:
        if rng.random() > 0.5:
            continue
        t = int(np.argmin(np.linalg.norm(path - corner, axis=1)))
        if t <= last:
            continue
        out += [path[last:t], np.repeat(path[t : t + 1], episode.steps(rng.uniform(0.5, 2)), 0)]
        last = t
    out.append(path[last:])
    return np.concatenate(out)


def go(rng, episode: Episode):
    """Go to a goal cutting corners, pausing at some junctions; the landmark is the goal.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = go(np.random.default_rng(0), episode)
    >>> bool(np.linalg.norm(figure[-1] - landmark[-1]) < 1.5), figure.shape == landmark.shape
    (True, True)
    """
    picked = episode.pick_route(rng, 6.0, 40.0)
    if picked is None:
        return None
    route = picked[2]
    length = arc_positions(route)[-1]
    speed = rng.uniform(0.5, 1.2)
    steps = episode.steps(length / speed + 3.0)
    ahead = np.minimum(speed * episode.dt * np.arange(steps) + 1.5, length)
    figure = steer(route[0], at_arc(route, ahead), speed, episode.dt)
    figure = _with_pauses(rng, episode, figure, route)
    goal = route[-1] + rng.normal(0, 0.3, 2)
    return wobble(rng, figure, 0.05), np.repeat(goal[None], len(figure), axis=0)


def _person(rng, episode: Episode, lead: float, low: float = 12.0, high: float = 45.0):
    picked = episode.pick_route(rng, low, high)
    if picked is None:
        return None
    route = picked[2]
    steps = episode.steps(_duration_for(route, 0.6, extra=rng.uniform(2, 8)) - lead / 0.8)
    person, arc = _walk_route(rng, episode, route, steps, PERSON_SPEED, pauses=0.08, start_arc=lead)
    return route, person, arc


def follow(rng, episode: Episode):
    """Tread in the person's footsteps 1.5-4 s behind, to one side, keeping a comfort gap.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = follow(np.random.default_rng(1), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)
    >>> figure.shape == landmark.shape, bool(np.median(gap) < 5.0), bool(gap.min() > 0.5)
    (True, True, True)
    """
    walked = _person(rng, episode, lead=rng.uniform(1.5, 5.0))
    if walked is None:
        return None
    route, person, _arc = walked
    lag = episode.steps(rng.uniform(1.5, 4.0))
    side = rng.uniform(-0.6, 0.6)
    comfort = rng.uniform(0.8, 1.6)
    start_arc = 0.0
    trail = _delayed(person, lag) + side * _side_normal(person, episode.steps(1.0))
    figure = np.empty_like(person)
    figure[0] = at_arc(route, np.array([start_arc]))[0]
    top = rng.uniform(*ROBOT_SPEED)
    for t in range(1, len(person)):
        gap = trail[t] - figure[t - 1]
        distance = float(np.hypot(*gap))
        to_person = float(np.linalg.norm(person[t] - figure[t - 1]))
        step = min(top * episode.dt, distance) if to_person > comfort else 0.0
        figure[t] = figure[t - 1] + (gap / distance * step if distance > 1e-9 else 0.0)
    return wobble(rng, figure, 0.05), person


def meet(rng, episode: Episode, mode: str = "meet"):
    """Walk to the person (who may drift or come closer), then home in; stop at arm's length.

    ``mode="linger"`` is the near miss: it starts beside the person and mills about.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = meet(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)
    >>> bool(gap[0] > 4.0 and gap[-1] < 1.6)
    True
    """
    picked = episode.pick_route(rng, 5.0, 30.0)
    if picked is None:
        return None
    route = picked[2]
    length = arc_positions(route)[-1]
    speed = rng.uniform(*ROBOT_SPEED)
    reach = rng.uniform(0.6, 1.4)
    steps = episode.steps(length / speed + rng.uniform(3.0, 8.0))
    person = np.repeat((route[-1] + rng.normal(0, 0.2, 2))[None], steps, axis=0)
    if rng.random() < 0.4:  # the person comes a little way along the route too
        come = np.minimum(np.arange(steps) * episode.dt * rng.uniform(0.2, 0.6), length / 2)
        person = at_arc(route, length - come) + rng.normal(0, 0.1, 2)
    if mode == "linger":
        start = person[0] + rng.normal(0, 0.8, 2)
        targets = person + rng.normal(0, 0.6, (steps, 2)).cumsum(axis=0) * 0.05
        return steer(start, targets, 0.4, episode.dt, stop_at=0.3), person
    along = at_arc(route, np.minimum(speed * episode.dt * np.arange(steps) + 1.0, length))
    near = np.linalg.norm(along - person, axis=1) < rng.uniform(2.5, 5.0)
    targets = np.where(np.maximum.accumulate(near)[:, None], person, along)
    figure = steer(route[0], targets, speed, episode.dt, stop_at=reach)
    return wobble(rng, figure, 0.04), person


def avoid(rng, episode: Episode):
    """Stand until the person comes within 3-7 m, then back off the way most away from them.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = avoid(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)
    >>> figure.shape == landmark.shape, bool(gap.min() > 1.0)
    (True, True)
    """
    picked = episode.pick_route(rng, 8.0, 25.0)
    if picked is None:
        return None
    _, b, route = picked
    steps = episode.steps(rng.uniform(15, 40))
    person, _ = _walk_route(rng, episode, route, steps, PERSON_SPEED, pauses=0.03)
    here = episode.router.xy(b)
    comfort = rng.uniform(3.0, 7.0)
    ways = [episode.pick_route(rng, 6.0, 30.0, start=b) for _ in range(6)]
    ways = [w[2] for w in ways if w is not None and len(w[2]) >= 2]
    if not ways:
        return None
    close = np.flatnonzero(np.linalg.norm(person - here, axis=1) < comfort)
    start = int(close[0]) if len(close) else steps
    seen = person[min(start, steps - 1)]  # where the person is when it decides
    away = (here - seen) / max(float(np.hypot(*(here - seen))), 1e-9)

    def outward(way: np.ndarray) -> float:
        probe = at_arc(way, np.array([min(3.0, arc_positions(way)[-1])]))[0] - way[0]
        return float(probe @ away / max(float(np.hypot(*probe)), 1e-9))

    way = max(ways, key=outward)
    if outward(way) < 0.0:  # cornered: every way out leads at the person; not a scene to show
        return None
    length = arc_positions(way)[-1]
    speed = rng.uniform(*ROBOT_SPEED)
    arc = np.minimum(np.maximum(np.arange(steps) - start, 0) * speed * episode.dt, length)
    return wobble(rng, at_arc(way, arc), 0.05), person


def bring(rng, episode: Episode, mode: str = "bring"):
    """Walk to the person, wait, lead them to a destination; they tread 1-3 s behind.

    ``mode="leave"`` is the near miss: it reaches the person and walks on without them.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = bring(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)
    >>> bool(gap[0] > 4.0 and gap[-1] < 3.0)
    True
    """
    first = episode.pick_route(rng, 5.0, 25.0)
    if first is None:
        return None
    _, b, to_person = first
    second = episode.pick_route(rng, 6.0, 30.0, start=b)
    if second is None:
        return None
    speed = rng.uniform(*ROBOT_SPEED)
    reach = arc_positions(to_person)[-1] - rng.uniform(0.7, 1.4)
    wait = episode.steps(rng.uniform(1.0, 4.0))
    going = at_arc(to_person, np.arange(0.0, reach, speed * episode.dt))
    onward = second[2]
    leading = at_arc(onward, np.arange(0.0, arc_positions(onward)[-1], speed * episode.dt))
    figure = np.concatenate(
        [going, np.repeat(going[-1:], wait, axis=0), leading, np.repeat(leading[-1:], 30, 0)]
    )
    person_at = episode.router.xy(b) + rng.normal(0, 0.2, 2)
    person = np.repeat(person_at[None], len(figure), axis=0)
    if mode == "bring":
        lag = episode.steps(rng.uniform(1.0, 3.0))
        start = len(going) + wait
        trail = _delayed(figure, lag)
        trail[: start + lag] = person_at
        person = steer(person_at, trail, 1.0, episode.dt, stop_at=rng.uniform(0.8, 1.4))
    return wobble(rng, figure, 0.05), person


def fidget(rng, episode: Episode):
    """Near miss for go: looks about where it stands, stepping up to 0.8 m and back.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = fidget(np.random.default_rng(0), episode)
    >>> bool(np.linalg.norm(figure - figure[0], axis=1).max() < 1.0)
    True
    """
    here = episode.router.xy(int(rng.choice(episode.router.nodes)))
    steps = episode.steps(rng.uniform(10, 40))
    spots = here + rng.uniform(-0.4, 0.4, (max(2, steps // 40), 2))
    targets = np.repeat(spots, -(-steps // len(spots)), axis=0)[:steps]
    figure = steer(here, targets, rng.uniform(0.2, 0.5), episode.dt)
    goal = episode.router.xy(int(rng.choice(episode.router.nodes)))
    return figure, np.repeat(goal[None], steps, axis=0)


#: verb -> its positive demonstrator in this hand.
REACTIVE_DEMONSTRATORS: dict[str, Callable] = {
    "go": go,
    "follow": follow,
    "meet": meet,
    "avoid": avoid,
    "bring": bring,
}
#: near-miss kind -> (the verb it is a negative of, its demonstrator).
REACTIVE_NEAR_MISSES: dict[str, tuple[str, Callable]] = {
    "go/fidget": ("go", fidget),
    "meet/linger": ("meet", lambda rng, episode: meet(rng, episode, mode="linger")),
    "bring/leave": ("bring", lambda rng, episode: bring(rng, episode, mode="leave")),
}
