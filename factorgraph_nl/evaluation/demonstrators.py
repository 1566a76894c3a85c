"""Two scripted demonstrators for the evaluation scenarios (the paper's two human annotators).

The paper had two people steer the simulated robot through every scenario; the distance
between their paths is the yardstick for the robot's (Fig. 7). Here two scripted
demonstrators obey the scenario's *expected* clauses (the corpus index's gold SDCs, not the
parser's) in the same :class:`~factorgraph_nl.sim.Simulation` the robot runs in, so people
react to them exactly as they react to the robot (a person with ``when_reached:
follow_robot`` follows a demonstrator who fetches them):

* **A** drives the shortest roadmap route at 1.0 m/s to each clause's goal point (the place's
  most open reachable point), follows 1.5 m behind, approaches to 1.0 m, and escapes from an
  approaching person to the reachable roadmap node farthest from them.
* **B** varies, seeded by the scenario's seed: top speed in [0.7, 1.15] m/s, goal points
  drawn among the place's open reachable cells, a following distance in [2.0, 2.8] m, and
  for avoid the escape node drawn among the three farthest.

Both replan their route every second. A demonstrator's trace is judged too: a scenario that
neither demonstrator obeys is unfair (``tests/evaluation`` checks every corpus scenario).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import numpy as np

__all__ = ["DEMONSTRATOR_STYLES", "Demonstration", "DemonstratorStyle", "demonstrate"]

_REPLAN_STEPS = 10  # one route every second at dt = 0.1 s


@dataclass(frozen=True)
class DemonstratorStyle:
    """How a demonstrator drives; ``varied`` draws its numbers from the scenario's seed.

    Examples
    --------
    >>> DEMONSTRATOR_STYLES["A"].speed, DEMONSTRATOR_STYLES["B"].varied
    (1.0, True)
    """

    name: str
    speed: float = 1.0
    follow_gap: float = 1.5
    meet_gap: float = 1.0
    varied: bool = False


#: The two annotators: A plain, B varied.
DEMONSTRATOR_STYLES: dict[str, DemonstratorStyle] = {
    "A": DemonstratorStyle("A"),
    "B": DemonstratorStyle("B", varied=True),
}


@dataclass(frozen=True, eq=False)
class Demonstration:
    """A demonstrator's run: the robot path (T, 2), the trace and the judge's verdict.

    Examples
    --------
    >>> Demonstration("A", np.zeros((1, 2)), None, None).robot_path.shape
    (1, 2)
    """

    style: str
    robot_path: np.ndarray
    trace: Any
    verdict: Any


@dataclass
class _Clause:
    verb: str
    landmark: str | None
    relation: str | None
    destination: str | None  # a place phrase


def _clauses(expected: Sequence[Mapping[str, Any]]) -> list[_Clause]:
    """Gold SDCs -> clauses: a verbless SDC after a person verb is its destination."""
    clauses: list[_Clause] = []
    for sdc in expected:
        verb = sdc.get("verb")
        if verb is None and clauses and clauses[-1].verb != "go":
            clauses[-1].destination = sdc.get("landmark")
            continue
        if verb is None and clauses:  # "go down the hall | to the elevators": go on to there
            clauses.append(_Clause("go", sdc.get("landmark"), sdc.get("relation"), None))
            continue
        clauses.append(_Clause(verb or "go", sdc.get("landmark"), sdc.get("relation"), None))
    return clauses


def step_towards(driver: Any, goal: np.ndarray | None, stop_short: float = 0.0) -> None:
    """One step of ``driver.sim`` towards ``goal`` (None: stay) along the roadmap.

    The route is worked out anew every second (:data:`_REPLAN_STEPS`) or when the goal moves
    by more than 0.5 m, and ends ``stop_short`` metres before the goal; an unreachable goal
    is a stand-still. ``driver`` keeps the route between steps (``_route``, ``_route_goal``,
    ``_since``); the scripted demonstrators and the null robots drive this way.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> from factorgraph_nl.sim.simulation import Simulation
    >>> scenario = default_scenario("Go to the kitchen.")
    >>> world = scenario.load_world()
    >>> sim = Simulation.from_scenario(scenario, world, steer_people=False)
    >>> driver = SimpleNamespace(sim=sim, world=world, _route=None, _route_goal=None, _since=0)
    >>> step_towards(driver, world.places.place("kitchen").centroid)
    >>> sim.step_count, driver._route is not None
    (1, True)
    """
    sim = driver.sim
    if goal is None:
        driver._route = None
        sim.step(robot_route=None)
        return
    goal = np.asarray(goal, float)
    stale = driver._route is None or driver._since >= _REPLAN_STEPS
    moved_goal = driver._route_goal is None or np.linalg.norm(goal - driver._route_goal) > 0.5
    if stale or moved_goal:
        try:
            route = driver.world.roadmap.route(sim.robot.xy, goal)
        except Exception:  # unreachable: stand still
            route = None
        if route is not None and stop_short > 0:
            route = _cut_short(route, stop_short)
        driver._route, driver._route_goal, driver._since = route, goal, 0
    driver._since += 1
    sim.step(robot_route=driver._route)


class _Driver:
    """Drives the simulation's robot for one demonstrator."""

    def __init__(self, scenario: Any, world: Any, style: DemonstratorStyle) -> None:
        from factorgraph_nl.sim.simulation import Simulation

        self.scenario, self.world, self.style = scenario, world, style
        self.sim = Simulation.from_scenario(scenario, world)
        self.rng = np.random.default_rng([int(scenario.seed), 7919, ord(style.name)])
        speed, self.gap = style.speed, style.follow_gap
        if style.varied:
            speed = float(self.rng.uniform(0.7, 1.15))
            self.gap = float(self.rng.uniform(2.0, 2.8))
        self.sim.robot.top_speed = min(speed, self.sim.robot.top_speed)
        self._goals: dict[str, np.ndarray] = {}
        self._route: np.ndarray | None = None
        self._route_goal: np.ndarray | None = None
        self._since = 0

    # --- lookups --------------------------------------------------------------------------
    def person(self, phrase: str | None) -> Any:
        people = self.sim.people
        words = (phrase or "").lower().replace("the ", "").split()
        if words and words[-1] in ("me", "myself"):
            return next(p for p in people.values() if p.speaker)
        for person in people.values():
            if words and words[-1] == person.name.lower():
                return person
        listeners = [p for p in people.values() if not p.speaker]
        return (listeners or list(people.values()))[0]

    def place(self, phrase: str) -> Any:
        return self.world.places.place(phrase)

    def goal_in(self, phrase: str) -> np.ndarray:
        if phrase not in self._goals:
            place = self.place(phrase)
            goal = np.asarray(self.world.roadmap.free_point_in(place), float)
            if self.style.varied:
                goal = self._varied_point(place, goal)
            self._goals[phrase] = goal
        return self._goals[phrase]

    def _varied_point(self, place: Any, fallback: np.ndarray) -> np.ndarray:
        # Open reachable cells inside the place, at least 0.6 m from its walls.
        roadmap = self.world.roadmap
        corners = np.asarray(getattr(place, "polygon", [fallback]), float)
        low, high = corners.min(axis=0), corners.max(axis=0)
        draws = self.rng.uniform(low, high, size=(200, 2))
        good = (
            np.asarray(place.contains(draws), bool)
            & np.asarray(roadmap.is_free(draws), bool)
            & (np.asarray(roadmap.clearance_at(draws), float) > 0.6)
        )
        for point in draws[good]:
            try:
                roadmap.route(fallback, point)
            except Exception:
                continue
            return point
        return fallback

    # --- motion ---------------------------------------------------------------------------
    def drive_to(self, goal: np.ndarray | None, stop_short: float = 0.0) -> None:
        """One simulation step towards ``goal`` (None: stay), re-routing every second."""
        step_towards(self, goal, stop_short)

    def distance_to(self, person: Any) -> float:
        return float(np.linalg.norm(self.sim.robot.xy - person.xy))

    def inside(self, phrase: str | None, xy: np.ndarray | None = None) -> bool:
        if phrase is None:
            return True
        where = self.sim.robot.xy if xy is None else xy
        return bool(np.asarray(self.place(phrase).contains(np.asarray(where)[None])).ravel()[0])

    def deeper_point(self, phrase: str, away_from: np.ndarray) -> np.ndarray:
        """The open reachable point of a place farthest from ``away_from``."""
        place, roadmap = self.place(phrase), self.world.roadmap
        corners = np.asarray(place.polygon, float)
        draws = self.rng.uniform(corners.min(axis=0), corners.max(axis=0), size=(300, 2))
        good = (
            np.asarray(place.contains(draws), bool)
            & np.asarray(roadmap.is_free(draws), bool)
            & (np.asarray(roadmap.clearance_at(draws), float) > 0.5)
        )
        if not good.any():
            return self.goal_in(phrase)
        draws = draws[good]
        return draws[int(np.argmax(np.linalg.norm(draws - away_from, axis=1)))]

    def escape_goal(self, person: Any) -> np.ndarray:
        roadmap, robot = self.world.roadmap, self.sim.robot.xy
        nodes = roadmap.nodes_xy()
        near = np.linalg.norm(nodes - robot, axis=1) < 15.0
        candidates = nodes[near] if near.any() else nodes
        away = np.linalg.norm(candidates - person.xy, axis=1) - 0.3 * np.linalg.norm(
            candidates - robot, axis=1
        )
        order = list(np.argsort(-away))
        if self.style.varied:
            order.insert(0, order.pop(int(self.rng.integers(0, min(3, len(order))))))
        for pick in order[:12]:  # the first escape whose route keeps 3 m from the person
            try:
                route = roadmap.route(robot, candidates[pick])
            except Exception:
                continue
            dense = _densify(route, 0.25)
            if np.min(np.linalg.norm(dense - person.xy, axis=1)) > 3.0:
                return candidates[pick]
        return candidates[order[0]]


def _densify(route: np.ndarray, spacing: float) -> np.ndarray:
    points = [route[:1]]
    for a, b in itertools.pairwise(route):
        count = max(1, int(np.ceil(np.linalg.norm(b - a) / spacing)))
        points.append(a + (b - a) * (np.arange(1, count + 1)[:, None] / count))
    return np.vstack(points)


def _cut_short(route: np.ndarray, short: float) -> np.ndarray:
    """The route without its last ``short`` metres (at least its first point)."""
    hops = np.linalg.norm(np.diff(route, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(hops)])
    keep = arc[-1] - short
    if keep <= 0:
        return route[:1].copy()
    i = int(np.searchsorted(arc, keep))
    t = (keep - arc[i - 1]) / max(hops[i - 1], 1e-9)
    end = route[i - 1] + t * (route[i] - route[i - 1])
    return np.vstack([route[:i], end])


def _still(track: list[np.ndarray], seconds_steps: int = 20) -> bool:
    if len(track) < seconds_steps:
        return False
    recent = np.asarray(track[-seconds_steps:])
    return float(np.linalg.norm(recent[-1] - recent[0])) < 0.2


def _run_clause(driver: _Driver, clause: _Clause, last: bool = True) -> None:
    """Step the simulation until the clause is done (or time is up)."""
    from factorgraph_nl.sim.route_rules import clause_routes

    row = {"verb": clause.verb, "relation": clause.relation, "landmark": clause.landmark}
    if clause_routes([row], [SimpleNamespace(sdcs=[0])])[0] is not None:
        return  # the scripted demonstrators read no route directions: they skip the clause
    sim, verb = driver.sim, clause.verb
    track: list[np.ndarray] = []
    started = sim.time
    person = driver.person(clause.landmark) if verb != "go" else None
    picked_up = False
    escape: np.ndarray | None = None
    while not sim.timed_out:
        if person is not None:
            track.append(person.xy.copy())
        if verb == "go":
            if clause.relation == "towards":
                goal = driver.goal_in(clause.landmark)
                first = driver._goals.setdefault("__start__", sim.robot.xy.copy())
                if np.linalg.norm(sim.robot.xy - goal) <= 0.4 * np.linalg.norm(first - goal):
                    return
            elif clause.relation in ("down", "along"):
                return  # the destination clause that follows does the driving
            else:
                goal = driver.goal_in(clause.landmark)
                if driver.inside(clause.landmark) and np.linalg.norm(sim.robot.xy - goal) < 0.3:
                    return
            driver.drive_to(goal)
        elif verb == "follow":
            arrived = _still(track) and sim.time - started > 8.0
            if arrived and driver.distance_to(person) < driver.gap + 0.7:
                if clause.destination is None or driver.inside(clause.destination):
                    return
                driver.drive_to(driver.goal_in(clause.destination))
                continue
            near = driver.distance_to(person) <= driver.gap
            driver.drive_to(None if near else person.xy, stop_short=driver.gap)
        elif verb == "meet":
            spot = clause.destination
            if spot is not None and not driver.inside(spot, person.xy):
                driver.drive_to(driver.goal_in(spot))  # wait for them where they are going
                continue
            gap = driver.style.meet_gap
            if driver.distance_to(person) <= gap + 0.2:
                if (_still(track, 10) or not last) and (spot is None or driver.inside(spot)):
                    return
                driver.drive_to(None)
                continue
            driver.drive_to(person.xy, stop_short=gap)
        elif verb == "bring":
            if not picked_up:
                picked_up = driver.distance_to(person) <= 1.0
                driver.drive_to(person.xy, stop_short=0.8)
                continue
            place = clause.destination
            if place is None:
                return
            goal = driver.goal_in(place)
            if driver.inside(place) and driver.inside(place, person.xy):
                if np.linalg.norm(sim.robot.xy - goal) < 0.5:
                    return
            elif np.linalg.norm(sim.robot.xy - goal) < 0.3 and _still(track, 20):
                # The person waits in the doorway behind: go deeper, away from them.
                driver._goals[place] = driver.deeper_point(place, person.xy)
            driver.drive_to(goal)
        elif verb == "avoid":
            if (
                not last
                and clause.destination is None
                and _still(track, 30)
                and driver.distance_to(person) > 3.0
            ):
                return  # "avoid X, then ...": X has stopped, well clear: on to the next clause
            if clause.destination is not None and sim.time - started > 5.0:
                goal = driver.goal_in(clause.destination)
                if driver.distance_to(person) > 3.0 or driver.inside(clause.destination):
                    if (
                        driver.inside(clause.destination)
                        and np.linalg.norm(sim.robot.xy - goal) < 0.3
                    ):
                        return
                    driver.drive_to(goal)
                    continue
            if escape is None or (
                driver.distance_to(person) < 5.0 and sim.step_count % _REPLAN_STEPS == 0
            ):
                escape = driver.escape_goal(person)
            driver.drive_to(escape)
        else:
            driver.drive_to(None)


def demonstrate(
    scenario: Any,
    world: Any,
    expected: Sequence[Mapping[str, Any]],
    style: str = "A",
) -> Demonstration:
    """Let demonstrator ``style`` ("A" or "B") obey the gold clauses ``expected``.

    Parameters
    ----------
    scenario : Scenario
    world : World
        The scenario's world (hand-labelled places).
    expected : sequence of dict
        Gold SDCs (``verb`` one of go/follow/meet/avoid/bring, ``relation``, ``landmark``).
    style : {"A", "B"}

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import Scenario
    >>> scenario = Scenario.from_dict({"schema": "factorgraph_nl/scenario@1",
    ...     "map": "aws-small-house", "robot": {"at": "kitchen"}, "limits": {"max_time": 30}})
    >>> demo = demonstrate(scenario, scenario.load_world(),
    ...                    [{"verb": "go", "relation": "to", "landmark": "the dining room"}])
    >>> demo.verdict.ok
    True
    """
    from factorgraph_nl.sim.judge import judge

    driver = _Driver(scenario, world, DEMONSTRATOR_STYLES[style])
    clauses = _clauses(expected)
    for k, clause in enumerate(clauses):
        _run_clause(driver, clause, last=k == len(clauses) - 1)
    # Standing orders (avoid without destination) hold until the time is up.
    if _clauses(expected)[-1].verb == "avoid" and _clauses(expected)[-1].destination is None:
        person = driver.person(_clauses(expected)[-1].landmark)
        while not driver.sim.timed_out:
            driver.drive_to(driver.escape_goal(person) if driver.distance_to(person) < 6 else None)
    status = "timeout" if driver.sim.timed_out else "completed"
    if _clauses(expected)[-1].verb == "avoid":
        status = "completed"
    sdcs = [dict(figure="you", **dict(s)) for s in expected]
    trace = driver.sim.to_trace(scenario.command or "", sdcs, status, map_name=scenario.map)
    verdict = judge(
        trace, places=world, groundings=(), thresholds=scenario.judge, speaker=scenario.speaker
    )
    return Demonstration(style, driver.sim.robot_history(), trace, verdict)
