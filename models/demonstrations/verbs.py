"""Scripted verb demonstrators: go, follow, meet, avoid, bring, and their near misses.

Each demonstrator plays one episode on a real map and returns ``(figure, landmark)``, two
(T, 2) paths sampled every ``dt`` seconds (the figure is the robot, the landmark the person,
or a still goal for "go"), or ``None`` when the random draw does not fit the map (the corpus
generator then draws again). Motion comes from roadmap routes walked with human-like speed
changes, hesitations and sideways wobble (:mod:`.motion`); following distances, waiting
times, approach speeds and person behaviours vary from episode to episode.

Near misses (``NEAR_MISSES``) are the hard negatives: walking *ahead* of the person on the
same route, following from too far, meeting someone who was already close, stopping short,
passing an approaching person at about 1.5 m, going to the destination without the person.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from factorgraph_nl.models.demonstrations.motion import (
    Router,
    arc_positions,
    at_arc,
    speed_profile,
    walk,
    wobble,
)

__all__ = ["NEAR_MISSES", "VERB_DEMONSTRATORS", "Episode", "random_motion"]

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


def go(rng, episode: Episode, elsewhere: bool = False):
    """Go to a goal: the landmark is the (still) goal point; ``elsewhere`` goes to another.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
    >>> figure, landmark = go(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> still = bool((landmark == landmark[0]).all())  # the goal does not move
    >>> figure.shape == landmark.shape, figure.shape[1], still and bool(gap[-1] < 1)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 6.0, 40.0)
    if picked is None:
        return None
    a, b, route = picked
    goal = episode.router.xy(b)
    if elsewhere:
        other = episode.pick_route(rng, 6.0, 40.0, start=a)
        if other is None or np.linalg.norm(episode.router.xy(other[1]) - goal) < 6.0:
            return None
        route = other[2]
    steps = episode.steps(_duration_for(route, 0.8))
    figure, _ = _walk_route(rng, episode, route, steps, ROBOT_SPEED)
    return figure, np.repeat(goal[None] + rng.normal(0, 0.3, 2), steps, axis=0)


def stay(rng, episode: Episode):
    """Near miss for go: the figure stays (fidgeting), the landmark is a goal elsewhere.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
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


def follow(rng, episode: Episode, mode: str = "behind"):
    """Follow a walking person, catching up first if need be, then 1-2.5 m behind.

    Followers either track the gap smoothly or go in bursts (drive, wait for the gap to
    open, drive again), from 1-5 m behind. Near misses: ``"ahead"`` walks 1-3 m in front
    of the person on the same route, ``"far"`` trails 5.5-14 m behind throughout.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
    >>> figure, landmark = follow(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap[-1] < 2.5)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 15.0, 50.0)
    if picked is None:
        return None
    route = picked[2]
    lead = {
        "behind": rng.uniform(1.0, 5.0),
        "ahead": rng.uniform(0.5, 2.0),
        "far": rng.uniform(5.5, 14.0),
    }[mode]
    steps = episode.steps(_duration_for(route, 0.6, extra=rng.uniform(2, 8)) - lead / 0.8)
    person, arc = _walk_route(rng, episode, route, steps, PERSON_SPEED, 0.06, start_arc=lead)
    if mode == "behind" and rng.random() < 0.4:
        own = _stop_and_go(rng, episode, arc, 0.0)
    else:
        gap = {"behind": rng.uniform(1.0, 2.5), "ahead": rng.uniform(1.5, 3.5), "far": lead}[mode]
        start = lead + rng.uniform(1.0, 3.0) if mode == "ahead" else 0.0
        own = _lag_follower(rng, episode, route, arc, gap, ROBOT_SPEED, mode == "ahead", start)
    own = np.clip(own, 0.0, arc_positions(route)[-1])
    figure = wobble(rng, at_arc(route, own), 0.15)
    gap = np.linalg.norm(figure - person, axis=1)
    if mode == "behind" and not (np.mean(gap <= 4.0) >= 0.75 and gap[-1] <= 3.0):
        return None  # a demonstrator that lost the person is not a positive (the judge's rules)
    return figure, person


def walk_away(rng, episode: Episode):
    """Near miss for follow and meet: start near the person, then walk somewhere else.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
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


def meet(rng, episode: Episode, mode: str = "meet"):
    """Meet a person: start 5-30 m away, end within ~1.3 m; the person waits or comes too.

    Near misses: ``"short"`` stops 4-8 m before the person, ``"pass"`` walks past them and
    on, ``"close"`` starts next to them and lingers.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
    >>> figure, landmark = meet(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap[0] >= 5 and gap[-1] < 1.3)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 5.0, 30.0)
    if picked is None:
        return None
    _, b, route = picked
    length = arc_positions(route)[-1]
    person_comes = rng.random() < 0.35 and mode == "meet"
    if mode == "pass":
        onward = episode.pick_route(rng, 5.0, 20.0, start=b)
        if onward is None:
            return None
        full = np.concatenate([route, onward[2][1:]])
    else:
        full = route
    stop = {
        "meet": length - rng.uniform(0.5, 1.3),
        "short": length - rng.uniform(4.0, 8.0),
        "pass": arc_positions(full)[-1],
        "close": rng.uniform(0.0, 1.0),
    }[mode]
    if mode == "close":
        full = route[::-1]  # start beside the person at b, drift a little
        stop = rng.uniform(0.3, 1.2)
    if stop <= 0.5:
        return None
    steps = episode.steps(_duration_for(full, 0.7, extra=rng.uniform(2, 6)))
    figure, arc = walk(full, _speeds(rng, episode, steps, ROBOT_SPEED), dt=episode.dt)
    figure = at_arc(full, np.minimum(arc, stop))
    person_at = episode.router.xy(b) + rng.normal(0, 0.2, 2)
    person = np.repeat(person_at[None], steps, axis=0)
    if person_comes:  # the person walks back along the route to meet halfway
        person_arc = np.minimum(
            np.cumsum(np.full(steps, rng.uniform(0.3, 0.7) * episode.dt)), length
        )
        person_pos = length - person_arc
        robot_arc = np.minimum(arc, length)
        met = np.flatnonzero(person_pos - robot_arc <= rng.uniform(0.6, 1.3))
        if len(met) == 0:
            return None
        t = int(met[0])
        robot_arc[t:], person_pos[t:] = robot_arc[t], person_pos[t]
        steps = min(steps, t + episode.steps(rng.uniform(1, 4)))
        figure, person = at_arc(route, robot_arc)[:steps], at_arc(route, person_pos)[:steps]
    else:
        person = person + np.cumsum(rng.normal(0, 0.01, (steps, 2)), axis=0)
    return wobble(rng, figure, 0.1), person


def avoid(rng, episode: Episode, min_gap: tuple[float, float] = (2.7, 99.0)):
    """A person walks towards the robot, which moves off so the gap stays over 2.5 m.

    With ``min_gap=(0.8, 1.8)`` it is the near miss: passing the person at about 1.5 m.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
    >>> figure, landmark = avoid(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap.min() > 2.5)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 7.0, 25.0)
    if picked is None:
        return None
    _, b, route = picked  # the person walks from a to the robot's start b
    steps = episode.steps(rng.uniform(15, 40))
    person, _ = _walk_route(rng, episode, route, steps, PERSON_SPEED, pauses=0.02)
    passing = min_gap[1] < 5.0
    for _ in range(8):
        if passing:  # walk towards the person along their route, a little to the side
            sideways = rng.uniform(*min_gap)
            line = route[::-1]
            xy, _ = walk(
                line, _speeds(rng, episode, steps, ROBOT_SPEED), dt=episode.dt, start_arc=0.0
            )
            tangent = np.gradient(xy, axis=0)
            norm = np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-9)
            figure = xy + sideways * np.stack([-tangent[:, 1], tangent[:, 0]], 1) / norm
        else:
            escape = episode.pick_route(rng, 5.0, 30.0, start=b)
            if escape is None:
                return None
            delay = episode.steps(rng.uniform(0.0, 2.0))
            xy, _ = walk(
                escape[2], _speeds(rng, episode, steps - delay, ROBOT_SPEED, 0.01), dt=episode.dt
            )
            figure = np.concatenate([np.repeat(xy[:1], delay, axis=0), xy])
        figure = wobble(rng, figure, 0.08)
        gap = np.linalg.norm(figure - person, axis=1).min()
        if min_gap[0] <= gap <= min_gap[1]:
            return figure, person
    return None


def approached(rng, episode: Episode):
    """Near miss for avoid: the robot stays put (or walks at the person) and is reached.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
    >>> figure, landmark = approached(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap[-1] < 1)  # reached
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 6.0, 20.0)
    if picked is None:
        return None
    _, b, route = picked
    line = route[: max(2, len(route))]
    length = arc_positions(line)[-1]
    steps = episode.steps(rng.uniform(12, 35))
    person, arc = walk(line, _speeds(rng, episode, steps, PERSON_SPEED), dt=episode.dt)
    person = at_arc(line, np.minimum(arc, length - rng.uniform(0.4, 1.0)))
    figure = np.repeat(episode.router.xy(b)[None], steps, axis=0)
    if rng.random() < 0.4:  # walk towards the person instead of waiting
        figure = at_arc(
            line,
            np.maximum(
                length - np.cumsum(np.full(steps, 0.3 * episode.dt)), np.minimum(arc, length) + 0.6
            ),
        )
    return wobble(rng, figure, 0.05), person


def bring(rng, episode: Episode, mode: str = "bring"):
    """Go to a person, collect them, and walk to a destination with them 1-2 m behind.

    Near misses: ``"alone"`` goes to the destination without going for the person,
    ``"abandon"`` reaches the person and leaves without them.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
    >>> figure, landmark = bring(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap[0] > 5 and gap[-1] < 2)
    (True, 2, True)
    """
    first = episode.pick_route(rng, 5.0, 25.0)
    if first is None:
        return None
    a, b, to_person = first
    second = episode.pick_route(rng, 6.0, 30.0, start=b)
    if second is None:
        return None
    destination = second[2]
    reach = arc_positions(to_person)[-1] - rng.uniform(0.6, 1.2)
    if mode == "alone":
        other = episode.pick_route(rng, 6.0, 30.0, start=a)
        if other is None:
            return None
        robot_route, wait = other[2], 0.0
    else:
        robot_route = np.concatenate([to_person, destination[1:]])
        wait = rng.uniform(1.0, 4.0)
    total = arc_positions(robot_route)[-1]
    steps = episode.steps(min(60.0, total / 0.7 + wait + 4.0))
    speeds = _speeds(rng, episode, steps, ROBOT_SPEED, 0.03)
    robot_arc = np.minimum(np.concatenate([[0.0], np.cumsum(speeds[:-1] * episode.dt)]), total)
    if mode != "alone":  # pause at the person
        at = np.flatnonzero(robot_arc >= reach)
        if len(at) == 0:
            return None
        t = int(at[0])
        hold_steps = episode.steps(wait)
        robot_arc = np.concatenate(
            [robot_arc[:t], np.full(hold_steps, robot_arc[t]), robot_arc[t:]]
        )[:steps]
    robot_arc = np.concatenate([robot_arc, np.full(episode.steps(3.0), robot_arc[-1])])
    steps = len(robot_arc)  # the last 3 s stand still, so a follower catches up
    figure = at_arc(robot_route, robot_arc)
    person_at = episode.router.xy(b)
    if mode == "bring":  # the person falls in 1-2 m behind once the robot arrives
        start = arc_positions(to_person)[-1]
        behind = _lag_follower(
            rng, episode, robot_route, robot_arc, rng.uniform(1.0, 2.0), PERSON_SPEED
        )
        person_arc = np.maximum(behind, start)
        started = robot_arc >= reach
        person_arc = np.where(np.maximum.accumulate(started), person_arc, start)
        person = at_arc(robot_route, np.maximum.accumulate(person_arc))
    else:
        person = np.repeat(person_at[None], steps, axis=0)
    person = person + np.cumsum(rng.normal(0, 0.005, person.shape), axis=0)
    return wobble(rng, figure, 0.1), person


def random_motion(rng, episode: Episode):
    """Negative for every verb: robot and person on unrelated routes, with random pauses.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> episode = Episode(Router(load_world("willow-2010").roadmap), 0.1)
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


#: verb -> its positive demonstrator.
VERB_DEMONSTRATORS: dict[str, Callable] = {
    "go": go,
    "follow": follow,
    "meet": meet,
    "avoid": avoid,
    "bring": bring,
}
#: near-miss kind -> (the verb it is a hard negative of, its demonstrator).
NEAR_MISSES: dict[str, tuple[str, Callable]] = {
    "go/elsewhere": ("go", _with(go, elsewhere=True)),
    "go/stay": ("go", stay),
    "follow/ahead": ("follow", _with(follow, mode="ahead")),
    "follow/far": ("follow", _with(follow, mode="far")),
    "follow/walk-away": ("follow", walk_away),
    "meet/short": ("meet", _with(meet, mode="short")),
    "meet/pass": ("meet", _with(meet, mode="pass")),
    "meet/close": ("meet", _with(meet, mode="close")),
    "avoid/pass-close": ("avoid", _with(avoid, min_gap=(0.8, 1.8))),
    "avoid/reached": ("avoid", approached),
    "bring/alone": ("bring", _with(bring, mode="alone")),
    "bring/abandon": ("bring", _with(bring, mode="abandon")),
}
