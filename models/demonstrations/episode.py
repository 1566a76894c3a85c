"""What every verb demonstrator shares: the episode (map router, time step) and the walkers.

:class:`Episode` picks routes on a map's roadmap; the helpers walk them with human-like
speed changes and wobble, or keep a mover a set distance behind (or ahead of) another on a
route. Also the demonstrations that belong to no verb: random motion, standing still, and
walking away from a person.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.models.demonstrations.motion import (
    Router,
    arc_positions,
    speed_profile,
    walk,
    wobble,
)

__all__ = [
    "PERSON_SPEED",
    "ROBOT_SPEED",
    "Episode",
    "random_motion",
    "stay",
    "walk_away",
]

ROBOT_SPEED = (0.6, 1.2)
PERSON_SPEED = (0.5, 1.0)


@dataclass(frozen=True, eq=False)
class Episode:
    """What a demonstrator may use: the map's router and the time step.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> Episode(Router(load_world("aws-small-house").roadmap), 0.1).dt
    0.1
    """

    router: Router
    dt: float

    @classmethod
    def on(cls, map_name: str, dt: float = 0.1) -> Episode:
        """An episode on a built-in map.

        Examples
        --------
        >>> Episode.on("aws-small-house").dt
        0.1
        """
        from factorgraph_nl.world import load_world

        return cls(Router(load_world(map_name).roadmap), dt)

    def pick_route(self, rng, low: float, high: float, start: int | None = None):
        """A random node pair whose route length is in [low, high] m, with the route.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
        >>> a, b, route = episode.pick_route(np.random.default_rng(0), 5.0, 20.0)
        >>> bool(5.0 <= episode.router.distance(a, b) <= 20.0), route.shape[1]
        (True, 2)
        """
        router = self.router
        for _ in range(20):
            a = int(rng.choice(router.nodes)) if start is None else start
            reach = [b for b in router.reachable(a) if low <= router.distance(a, b) <= high]
            if reach:
                b = int(rng.choice(reach))
                return a, b, router.route(a, b)
            if start is not None:
                return None
        return None

    def steps(self, seconds: float) -> int:
        """Number of steps in ``seconds``.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
        >>> episode.steps(3.0), episode.steps(0.05)  # at least 2
        (30, 2)
        """
        return max(2, round(seconds / self.dt))


def _speeds(rng, episode: Episode, steps: int, band: tuple[float, float], pauses=0.04):
    return speed_profile(rng, steps, dt=episode.dt, speed=rng.uniform(*band), pause_rate=pauses)


def _walk_route(rng, episode, route, steps, band, pauses=0.04, start_arc=0.0):
    xy, arc = walk(
        route, _speeds(rng, episode, steps, band, pauses), dt=episode.dt, start_arc=start_arc
    )
    return wobble(rng, xy, 0.12), arc


def _duration_for(route: np.ndarray, speed: float, extra: float = 4.0) -> float:
    return min(60.0, arc_positions(route)[-1] / speed + extra)


def _lag_follower(rng, episode, route, leader_arc, gap, band, ahead=False, start=None):
    """Arc positions of a mover keeping ``gap`` m behind (or ahead of) a leader on ``route``.

    ``start`` is the mover's first arc position (default: about ``gap`` from the leader).
    """
    steps = len(leader_arc)
    top = rng.uniform(*band) * 1.3
    gain = rng.uniform(0.6, 1.4) if not ahead else rng.uniform(1.5, 2.5)
    wiggle = np.interp(
        np.arange(steps),
        np.linspace(0, steps - 1, max(2, steps // 30)),
        rng.normal(0, 0.25 * gap, max(2, steps // 30)),
    )
    sign = 1.0 if ahead else -1.0
    own = np.empty(steps)
    own[0] = leader_arc[0] + sign * (gap + rng.uniform(-0.5, 1.5)) if start is None else start
    own[0] = max(0.0, own[0])
    for t in range(1, steps):
        target = leader_arc[t] + sign * (gap + wiggle[t])
        own[t] = own[t - 1] + np.clip(gain * (target - own[t - 1]), 0.0, top) * episode.dt
    return np.clip(own, 0.0, arc_positions(route)[-1])


def stay(rng, episode: Episode):
    """Near miss for go: the figure stays (fidgeting), the landmark is a goal elsewhere.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = stay(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> moved = np.linalg.norm(figure[-1] - figure[0])  # m: it fidgets in place
    >>> figure.shape == landmark.shape, figure.shape[1], bool(moved < 1)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 5.0, 40.0)
    if picked is None:
        return None
    a, b, _ = picked
    steps = episode.steps(rng.uniform(10, 40))
    here = episode.router.xy(a) + np.cumsum(rng.normal(0, 0.01, (steps, 2)), axis=0)
    return here, np.repeat(episode.router.xy(b)[None], steps, axis=0)


def _person_walk(rng, episode, low=8.0, high=40.0):
    picked = episode.pick_route(rng, low, high)
    if picked is None:
        return None
    route = picked[2]
    steps = episode.steps(_duration_for(route, 0.6, extra=rng.uniform(2, 8)))
    person, arc = _walk_route(rng, episode, route, steps, PERSON_SPEED, pauses=0.06)
    return route, person, arc


def _stop_and_go(rng, episode, leader_arc, start: float) -> np.ndarray:
    """A follower that drives at its own speed when the gap opens and waits when it closes."""
    top = rng.uniform(0.9, 1.2)
    low = rng.uniform(0.8, 1.6)
    high = low + rng.uniform(1.0, 2.5)
    own = np.empty(len(leader_arc))
    own[0], moving = start, True
    for t in range(1, len(leader_arc)):
        gap = leader_arc[t - 1] - own[t - 1]
        moving = gap > high or (moving and gap > low)
        own[t] = own[t - 1] + (top * episode.dt if moving else 0.0)
    return own


def walk_away(rng, episode: Episode):
    """Near miss for follow and meet: start near the person, then walk somewhere else.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = walk_away(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap[0] < 2 and gap[-1] > 10)
    (True, 2, True)
    """
    walked = _person_walk(rng, episode)
    if walked is None:
        return None
    route, person, _ = walked
    start = episode.router.nodes[
        int(
            np.argmin(
                [np.linalg.norm(episode.router.xy(n) - route[0]) for n in episode.router.nodes]
            )
        )
    ]
    other = episode.pick_route(rng, 8.0, 40.0, start=start)
    if other is None:
        return None
    figure, _ = _walk_route(rng, episode, other[2], len(person), ROBOT_SPEED)
    return figure, person


def random_motion(rng, episode: Episode):
    """Negative for every verb: robot and person on unrelated routes, with random pauses.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = random_motion(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], len(figure) > 1
    (True, 2, True)
    """
    one = episode.pick_route(rng, 3.0, 40.0)
    two = episode.pick_route(rng, 3.0, 40.0)
    if one is None or two is None:
        return None
    steps = episode.steps(rng.uniform(10, 50))
    figure, _ = _walk_route(rng, episode, one[2], steps, (0.2, 1.2), pauses=0.1)
    person, _ = _walk_route(rng, episode, two[2], steps, (0.0, 1.0), pauses=0.1)
    if rng.random() < 0.3:  # a person standing still
        person = np.repeat(person[:1], steps, axis=0)
    return figure, person


def _with(function: Callable, **kwargs) -> Callable:
    return lambda rng, episode: function(rng, episode, **kwargs)
