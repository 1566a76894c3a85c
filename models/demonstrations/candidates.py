"""Planner-like verb examples: the planner's own candidate paths, labelled by the judge's rules.

The scripted demonstrators (:mod:`factorgraph_nl.models.demonstrations.verbs`) move like
people: smooth speed changes, wobble, pauses, whole episodes. The planner scores something
else: a history of up to 30 s, then one of its candidates
(:func:`factorgraph_nl.candidates.breadth_first.robot_candidates`), which drive at the robot's
constant top
speed along roadmap pathlets and stop at a node, at a goal point or not at all ("stay").
Classifiers fitted on demonstrations alone rank such candidates badly where the demonstrations
teach nothing (an avoid path passing at 2 m, a bring path that never reaches the person), which
is what the closed loop showed.

:func:`candidate_examples` builds planner situations on a map (a robot history ending
mid-pathlet, a person who stands, approaches or walks ahead), generates the robot's
candidates exactly as the grounding graph does (with a goal-directed candidate to the
person), pairs each with the person's path (a "bring" person comes along once reached,
:func:`factorgraph_nl.candidates.comes_along.comes_along_states`), and labels every pair with the
rule of the judge (docs/judge.md) for the verb (:data:`OBEYS`).
A balanced sample of each situation's
candidates is kept. Everything is drawn from the given seeded generator.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from factorgraph_nl.models.demonstrations.motion import Router, arc_positions, at_arc

__all__ = ["CANDIDATE_DT", "CANDIDATE_VERBS", "OBEYS", "candidate_examples", "situation"]

#: Seconds between the states of a candidate (the grounding graph's step).
CANDIDATE_DT = 1.0
#: The verbs whose candidates are labelled. Go is judged as a going (its destination is the
#: relation's part of the judge). Not follow: the judge's rule over a 30 s horizon prefers
#: constant-speed candidates that overtake the person and wait at a node ahead of them, which
#: is not following (the closed loop fell from 10/10 to 3/10 follow scenarios with them).
CANDIDATE_VERBS: tuple[str, ...] = ("go", "meet", "avoid", "bring")


def _gap(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    return np.linalg.norm(figure - landmark, axis=-1)


def obeys_go(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    """A going happened: the last state is at least 1 m from the first (landmark unused).

    Where to is the relation's part of the judge ("to", "past", "away from" L).

    Examples
    --------
    >>> still = np.zeros((1, 3, 2))
    >>> went = still + [[0.0, 0], [2, 0], [2, 0]]
    >>> obeys_go(went, still).tolist(), obeys_go(still, still).tolist()
    ([True], [False])
    """
    return np.linalg.norm(figure[:, -1] - figure[:, 0], axis=-1) >= 1.0


def obeys_avoid(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    """At least 2.5 m apart at every step.

    Examples
    --------
    >>> person = np.zeros((1, 3, 2))
    >>> obeys_avoid(person + [3.0, 0], person).tolist(), obeys_avoid(person + 2.0, person).tolist()
    ([True], [True])
    >>> obeys_avoid(person + [2.4, 0], person).tolist()
    [False]
    """
    return _gap(figure, landmark).min(axis=1) >= 2.5


def obeys_meet(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    """More than 3 m apart at the first step, at most 1.5 m at the last.

    Examples
    --------
    >>> person = np.zeros((1, 3, 2))
    >>> robot = np.array([[[5.0, 0], [3, 0], [1, 0]]])
    >>> obeys_meet(robot, person).tolist(), obeys_meet(robot[:, :2], person[:, :2]).tolist()
    ([True], [False])
    """
    d = _gap(figure, landmark)
    return (d[:, 0] > 3.0) & (d[:, -1] <= 1.5)


def obeys_bring(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    """Within 1.5 m at some step; from then on within 2.5 m on 75% of the steps and at the end.

    Where they are brought is the relation's part of the judge.

    Examples
    --------
    >>> person = np.zeros((2, 4, 2))
    >>> robot = np.array([[[4.0, 0], [1, 0], [2, 0], [2, 0]], [[4.0, 0], [3, 0], [2, 0], [5, 0]]])
    >>> obeys_bring(robot, person).tolist()
    [True, False]
    """
    d = _gap(figure, landmark)
    reached = d <= 1.5
    first = np.where(reached.any(axis=1), reached.argmax(axis=1), d.shape[1])
    after = np.arange(d.shape[1])[None, :] >= first[:, None]
    kept = ((d <= 2.5) & after).sum(axis=1) >= 0.75 * after.sum(axis=1)
    return reached.any(axis=1) & kept & (d[:, -1] <= 2.5)


#: verb -> its judge rule on (N, T, 2) figure and landmark paths -> (N,) bool.
OBEYS: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    "go": obeys_go,
    "meet": obeys_meet,
    "avoid": obeys_avoid,
    "bring": obeys_bring,
}


def _walk(route: np.ndarray, start_arc: float, speed: float, steps: int) -> np.ndarray:
    """``steps`` states 1 s apart along ``route`` at constant ``speed``, stopping at its end."""
    return at_arc(route, start_arc + speed * CANDIDATE_DT * np.arange(steps))


def _node_pair(rng, router: Router, low: float, high: float, start: int | None = None):
    for _ in range(20):
        a = int(rng.choice(router.nodes)) if start is None else start
        reach = [b for b in router.reachable(a) if low <= router.distance(a, b) <= high]
        if reach:
            return a, int(rng.choice(reach))
        if start is not None:
            return None
    return None


def _robot_history(rng, router: Router, steps: int):
    """A history of ``steps`` states ending mid-route (the robot drove a pathlet or stood)."""
    pair = _node_pair(rng, router, 4.0, 30.0)
    if pair is None:
        return None
    route = router.route(*pair)
    length = arc_positions(route)[-1]
    speed = rng.uniform(0.8, 1.2)
    end = rng.uniform(0.2, 1.0) * length
    if steps == 1 or rng.random() < 0.2:  # stood still
        return np.repeat(at_arc(route, np.array([end])), steps, axis=0), pair[1]
    arcs = np.maximum(end - speed * CANDIDATE_DT * np.arange(steps)[::-1], 0.0)
    return at_arc(route, arcs), pair[1]


def _nearest_node(router: Router, xy: np.ndarray) -> int:
    return min(router.nodes, key=lambda n: float(np.linalg.norm(router.xy(n) - xy)))


def situation(rng, router: Router, verb: str, history_steps: int, future_steps: int):
    """One planner situation: the robot's history (H, 2) and the person's path (H + F, 2).

    Returns ``None`` when the draw does not fit the map. The person (by verb): *avoid*
    walks at the robot's current position from 6-25 m away (then stops or walks on);
    *bring* and *meet* stand 3-25 m away (for meet sometimes walking towards the robot);
    for *go* there is no person (the path returned is the robot's current position).

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> router = Router(load_world("willow-2010").roadmap)
    >>> found = situation(np.random.default_rng(3), router, "avoid", 5, 30)
    >>> found[0].shape, found[1].shape
    ((5, 2), (35, 2))
    """
    total = history_steps + future_steps
    drawn = _robot_history(rng, router, history_steps)
    if drawn is None:
        return None
    history, near = drawn
    here = history[-1]
    if verb == "go":  # no person: the landmark is the figure's own end (see OBEYS["go"])
        return history, np.repeat(here[None], total, axis=0)
    if verb == "avoid":
        pair = _node_pair(rng, router, 6.0, 25.0, start=near)
        if pair is None:
            return None
        route = np.concatenate([router.route(pair[1], near), here[None]])
        if rng.random() < 0.5:  # walks on past where the robot was
            onward = _node_pair(rng, router, 5.0, 30.0, start=near)
            if onward is not None:
                route = np.concatenate([route, router.route(near, onward[1])])
        start = rng.uniform(0.0, 0.4) * arc_positions(route)[-1]
        person = _walk(route, start, rng.uniform(0.5, 1.0), total)
        return history, person
    pair = _node_pair(rng, router, 3.0, 25.0, start=near)
    if pair is None:
        return None
    at = router.xy(pair[1]) + rng.normal(0.0, 0.3, 2)
    person = np.repeat(at[None], total, axis=0)
    if verb == "meet" and rng.random() < 0.35:  # comes towards the robot too
        route = router.route(pair[1], near)
        person = _walk(route, 0.0, rng.uniform(0.3, 0.7), total)
    return history, person


def candidate_examples(
    world, router: Router, rng: np.random.Generator, verb: str, count: int, per_situation: int
) -> list[tuple[np.ndarray, np.ndarray, int]]:
    """``count`` situations' balanced samples of labelled (robot, person, label) candidates.

    Each returned path pair is (T, 2) at :data:`CANDIDATE_DT`: the history kept by the graph
    followed by the candidate's future, as the verb factor sees it. ``per_situation`` rows are
    kept per situation, half positive and half negative where both exist ("stay" and the
    goal-directed candidates first).

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010")
    >>> rows = candidate_examples(world, Router(world.roadmap), np.random.default_rng(0),
    ...                           "bring", 2, 6)
    >>> len(rows) > 0, rows[0][0].shape == rows[0][1].shape, {r[2] for r in rows} <= {0, 1}
    (True, True, True)
    """
    from factorgraph_nl.candidates.breadth_first import CandidateConfig, robot_candidates
    from factorgraph_nl.candidates.comes_along import comes_along_states
    from factorgraph_nl.candidates.goals import PERSON_STANDOFF, Goal

    config = CandidateConfig()
    kept = config.history_steps_kept or 31
    rows: list[tuple[np.ndarray, np.ndarray, int]] = []
    for _ in range(count * 4):
        if count <= 0:
            break
        history_steps = 1 if rng.random() < 0.3 else int(rng.integers(2, kept + 1))
        found = situation(rng, router, verb, history_steps, config.future_steps)
        if found is None:
            continue
        history, person_path = found
        person_now = person_path[history_steps - 1]
        goal = Goal("person", (float(person_now[0]), float(person_now[1])), PERSON_STANDOFF)
        goals = [] if verb == "go" else [goal]
        paths = robot_candidates(world.roadmap, history, config, goals=goals)
        robot = paths.states
        person = np.broadcast_to(person_path, robot.shape)
        if verb == "go":
            person = np.broadcast_to(robot[:, -1:], robot.shape)
        if verb == "bring":
            person = comes_along_states(
                robot, person_path, history_steps=history_steps, dt=config.dt, speed=0.8
            )
        labels = OBEYS[verb](robot, person)
        rows += [
            (robot[i], np.array(person[i]), int(labels[i]))
            for i in _sample(rng, paths, labels, per_situation)
        ]
        count -= 1
    return rows


def _sample(rng, paths, labels: np.ndarray, size: int) -> list[int]:
    """Up to ``size`` candidate indices, balanced by label, special candidates first."""
    special = [i for i, label in enumerate(paths.labels) if label == "stay" or "@" in label]
    chosen: list[int] = []
    for value in (1, 0):
        pool = np.flatnonzero(labels == value)
        first = [i for i in special if labels[i] == value]
        rest = np.setdiff1d(pool, first)
        take = max(0, size // 2 - len(first))
        picked = rng.choice(rest, size=min(take, len(rest)), replace=False) if len(rest) else []
        chosen += first[: size // 2] + [int(i) for i in np.sort(picked)]
    return chosen
