"""The "steady" demonstrators: route walkers that keep a distance, not a time, behind.

Each demonstrator plays one episode on a real map and returns ``(figure, landmark)``, two
(T, 2) paths sampled every ``dt`` seconds (the figure is the robot, the landmark the person,
or a still goal for "go"), or ``None`` when the random draw does not fit the map (the corpus
generator then draws again). This hand walks roadmap routes with smooth speed changes,
small pauses and sideways wobble, and:

- *go*: walks a route to its end at 0.6-1.2 m/s;
- *follow*: catches up, then keeps a chosen gap of 1-2.5 m of route behind the person,
  either smoothly (a speed that closes the gap) or in bursts (drive, wait for the gap to
  open, drive again); when the person turns, it turns where the route does;
- *meet*: walks the route to a person (who waits, or comes halfway) and stops 0.5-1.3 m
  short of them;
- *avoid*: a person walks at it; after a 0-2 s look it leaves by whichever way from its
  position keeps it farthest from the person's walk;
- *bring*: walks to the person, waits 1-4 s, and walks to a destination with the person
  falling in 1-2 m behind.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from factorgraph_nl.models.demonstrations.episode import (
    PERSON_SPEED,
    ROBOT_SPEED,
    Episode,
    _duration_for,
    _lag_follower,
    _speeds,
    _stop_and_go,
    _walk_route,
)
from factorgraph_nl.models.demonstrations.motion import (
    arc_positions,
    at_arc,
    walk,
    wobble,
)

__all__ = ["STEADY_DEMONSTRATORS", "STEADY_NEAR_MISSES"]


def go(rng, episode: Episode, elsewhere: bool = False):
    """Go to a goal: the landmark is the (still) goal point; ``elsewhere`` goes to another.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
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


def follow(rng, episode: Episode):
    """Follow a walking person: catch up from 1-5 m behind, then keep 1-2.5 m of route behind.

    Half of the followers track the gap smoothly, the others go in bursts (drive, wait for
    the gap to open, drive again).

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = follow(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(np.median(gap) < 4.0)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 15.0, 50.0)
    if picked is None:
        return None
    route = picked[2]
    lead = rng.uniform(1.0, 5.0)
    steps = episode.steps(_duration_for(route, 0.6, extra=rng.uniform(2, 8)) - lead / 0.8)
    person, arc = _walk_route(rng, episode, route, steps, PERSON_SPEED, 0.06, start_arc=lead)
    if rng.random() < 0.4:
        own = _stop_and_go(rng, episode, arc, 0.0)
    else:
        own = _lag_follower(rng, episode, route, arc, rng.uniform(1.0, 2.5), ROBOT_SPEED)
    own = np.clip(own, 0.0, arc_positions(route)[-1])
    return wobble(rng, at_arc(route, own), 0.15), person


def meet(rng, episode: Episode, mode: str = "meet"):
    """Meet a person: start 5-30 m away, end within ~1.3 m; the person waits or comes too.

    Near misses: ``"short"`` stops 4-8 m before the person, ``"pass"`` walks past them and
    on, ``"close"`` starts next to them and lingers.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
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


def avoid(rng, episode: Episode):
    """A person walks at the figure, which leaves by the way that keeps it farthest from them.

    The figure looks for 0-2 s, then compares up to six ways out of its position (roadmap
    routes of 5-30 m) against the person's walk and takes the one whose closest point to the
    person is largest, at its own speed.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
    >>> figure, landmark = avoid(np.random.default_rng(0), episode)
    >>> gap = np.linalg.norm(figure - landmark, axis=1)  # m between figure and landmark
    >>> figure.shape == landmark.shape, figure.shape[1], bool(gap.min() > gap[0] / 4)
    (True, 2, True)
    """
    picked = episode.pick_route(rng, 7.0, 25.0)
    if picked is None:
        return None
    _, b, route = picked  # the person walks from a to the robot's start b
    steps = episode.steps(rng.uniform(15, 40))
    person, _ = _walk_route(rng, episode, route, steps, PERSON_SPEED, pauses=0.02)
    delay = episode.steps(rng.uniform(0.0, 2.0))
    best, best_gap = None, -1.0
    for _ in range(6):
        escape = episode.pick_route(rng, 5.0, 30.0, start=b)
        if escape is None:
            return None
        xy, _ = walk(
            escape[2], _speeds(rng, episode, steps - delay, ROBOT_SPEED, 0.01), dt=episode.dt
        )
        figure = np.concatenate([np.repeat(xy[:1], delay, axis=0), xy])
        gap = float(np.linalg.norm(figure - person, axis=1).min())
        if gap > best_gap:
            best, best_gap = figure, gap
    return wobble(rng, best, 0.08), person


def approached(rng, episode: Episode):
    """Near miss for avoid: the robot stays put (or walks at the person) and is reached.

    Examples
    --------
    >>> episode = Episode.on("willow-2010")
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
    >>> episode = Episode.on("willow-2010")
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


def _with(function: Callable, **kwargs) -> Callable:
    return lambda rng, episode: function(rng, episode, **kwargs)


#: verb -> its positive demonstrator in this hand.
STEADY_DEMONSTRATORS: dict[str, Callable] = {
    "go": go,
    "follow": follow,
    "meet": meet,
    "avoid": avoid,
    "bring": bring,
}
#: near-miss kind -> (the verb it is a negative of, its demonstrator): things a person
#: shown the verb might do instead (go elsewhere, pass the person, arrive already beside
#: them, wait to be reached, go without the person, leave the person behind).
STEADY_NEAR_MISSES: dict[str, tuple[str, Callable]] = {
    "go/elsewhere": ("go", _with(go, elsewhere=True)),
    "meet/pass": ("meet", _with(meet, mode="pass")),
    "meet/close": ("meet", _with(meet, mode="close")),
    "avoid/reached": ("avoid", approached),
    "bring/alone": ("bring", _with(bring, mode="alone")),
    "bring/abandon": ("bring", _with(bring, mode="abandon")),
}
