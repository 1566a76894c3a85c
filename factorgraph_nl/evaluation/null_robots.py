"""Null robots: scripted robots that misread the command, run through the same simulator and
judge as the planner, as rows of Table 3 beside it.

A corpus scenario is *fair* only if the null robots that misread its command fail it: a
judge that passes a robot doing the obvious wrong thing says nothing about the planner.

- *stay* never moves; it must fail every scenario.
- *straight* drives the shortest roadmap route to the command's last destination at top
  speed, ignoring people; it must fail follow, avoid and bring.
- *lead* drives the named person's own route ahead of them (where they will be 2 s later),
  at their speed; it must fail follow.
- *chase* drives to the named person's current position and stops 1 m short, to the end;
  it must fail avoid, bring and go.
- *at once* obeys the clauses in order as the scripted demonstrators do, but ignores their
  conditions ("until Tom arrives", "when you see the nurse"): it starts every clause at
  once. It must fail every scenario with a condition that holds a clause back (its corpus
  entry lists ``condition`` among its verbs).

(*straight* may rightly meet a person who walks to the meeting place, and *chase* may rightly
meet or follow, so those are not asked of them.) A compound scenario must be failed by every
null robot that must fail any of its verbs.

The robots drive :class:`~factorgraph_nl.sim.simulation.Simulation` directly (no planner, no
controller). A run lasts until the robot's script is done and everyone has stood still for
10 s (after at least 15 s; for a command with a condition, also at least 10 s after the last
person's scripted delay), or the scenario's time limit. Null robots are registered with
:func:`null_robot`, like the judge rules and the factor families.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import numpy as np

from factorgraph_nl.errors import UnknownNameError

__all__ = [
    "NULL_ROBOTS",
    "NullRobot",
    "NullRun",
    "must_fail",
    "null_robot",
    "null_robot_names",
    "run_null_robot",
]

_STILL_SECONDS = 10.0
_MIN_SECONDS = 15.0
LEAD_SECONDS = 2.0  # the lead robot drives where the person will be this much later
CHASE_GAP = 1.0  # m short of the person


@dataclass(frozen=True)
class NullRobot:
    """One registered null robot: its name, the verbs whose scenarios it must fail, what it
    does (in words) and the function that drives it.

    Examples
    --------
    >>> NULL_ROBOTS["stay"].must_fail
    frozenset({'*'})
    """

    name: str
    must_fail: frozenset[str]
    description: str
    drive: Callable[[NullRun], None]


#: Every registered null robot by name (``"*"`` in ``must_fail``: every scenario).
NULL_ROBOTS: dict[str, NullRobot] = {}


def null_robot(
    name: str, *, must_fail: Sequence[str], description: str
) -> Callable[[Callable[[NullRun], None]], Callable[[NullRun], None]]:
    """Register a null robot (a decorator on its driving function, which steps ``run.sim``).

    Examples
    --------
    >>> @null_robot("spin", must_fail=("*",), description="turns on the spot")
    ... def spin(run):
    ...     run.finish()
    >>> "spin" in null_robot_names()
    True
    >>> del NULL_ROBOTS["spin"]
    """

    def register(function: Callable[[NullRun], None]) -> Callable[[NullRun], None]:
        NULL_ROBOTS[name] = NullRobot(name, frozenset(must_fail), description, function)
        return function

    return register


def null_robot_names() -> tuple[str, ...]:
    """The registered null robots, in the order they were declared.

    Examples
    --------
    >>> null_robot_names()[:4]
    ('stay', 'straight', 'lead', 'chase')
    """
    return tuple(NULL_ROBOTS)


def must_fail(robot: str, verbs: Sequence[str]) -> bool:
    """Whether null robot ``robot`` must fail a scenario whose command has ``verbs``.

    Examples
    --------
    >>> must_fail("chase", ["follow"]), must_fail("chase", ["follow", "go"])
    (False, True)
    >>> must_fail("stay", ["meet"])
    True
    """
    wanted = NULL_ROBOTS[robot].must_fail
    return "*" in wanted or any(v in wanted for v in verbs)


_PERSON_VERBS = ("follow", "meet", "avoid", "bring", "wait")


class NullRun:
    """One null robot's run of a scenario: the simulation and what the script needs.

    Parameters
    ----------
    scenario : Scenario
    world : World
    expected : sequence of dict
        The gold SDCs (``verb``, ``relation``, ``landmark``).

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = default_scenario("Follow the person.")
    >>> run = NullRun(scenario, scenario.load_world(),
    ...               [{"verb": "follow", "relation": None, "landmark": "the person"}])
    >>> run.person.name
    'person'
    """

    def __init__(self, scenario: Any, world: Any, expected: Sequence[Mapping[str, Any]]) -> None:
        from factorgraph_nl.sim.simulation import Simulation

        self.scenario, self.world, self.expected = scenario, world, list(expected)
        self.sim = Simulation.from_scenario(scenario, world)
        self.person = self._named_person()
        self._route: np.ndarray | None = None
        self._route_goal: np.ndarray | None = None
        self._since = 0

    def _landmarks(self) -> Any:
        from factorgraph_nl.sim.landmarks import Landmarks

        people = {name: p.xy[None] for name, p in self.sim.people.items()}
        return Landmarks(SimpleNamespace(people=people), self.world, (), self.scenario.speaker)

    def _named_person(self) -> Any:
        found = self._landmarks()
        for k, sdc in enumerate(self.expected):
            if sdc.get("verb") in _PERSON_VERBS:
                name = found.person(k, sdc.get("landmark")) or found.sole_person()
                if name is not None:
                    return self.sim.people[name]
        return None

    def last_destination(self) -> np.ndarray | None:
        """The goal point of the command's last place (or person) landmark; else the named
        person's position now; else ``None``.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> scenario = default_scenario("Go to the kitchen.")
        >>> run = NullRun(scenario, scenario.load_world(),
        ...               [{"verb": "go", "relation": "to", "landmark": "the kitchen"}])
        >>> bool(scenario.load_world().places.place("kitchen").contains(
        ...     run.last_destination()[None])[0])
        True
        """
        found = self._landmarks()
        for k in reversed(range(len(self.expected))):
            text = self.expected[k].get("landmark")
            if not text:
                continue
            person = found.person(k, text)
            if person is not None:
                return self.sim.people[person].xy.copy()
            region = found.region(k, text, self.scenario.judge)
            if region is not None:
                place = region.place if getattr(region, "place", None) is not None else None
                if place is not None:
                    return np.asarray(self.world.roadmap.free_point_in(place), float)
                return np.asarray(region.centre(self.sim.robot.xy[None])[0], float)
        return None if self.person is None else self.person.xy.copy()

    # --- driving ----------------------------------------------------------------------------
    def drive_to(self, goal: np.ndarray | None, stop_short: float = 0.0) -> None:
        """One step towards ``goal`` along the roadmap (None: stand still), re-routing every
        second or when the goal moves more than 0.5 m.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> scenario = default_scenario("Go to the kitchen.")
        >>> run = NullRun(scenario, scenario.load_world(), [])
        >>> run.drive_to(None); run.sim.step_count
        1
        """
        from factorgraph_nl.evaluation.demonstrators import step_towards

        step_towards(self, goal, stop_short)

    def everyone_still(self) -> bool:
        """Whether every person has moved less than 0.2 m over the last 10 s (and 15 s have
        passed).

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> scenario = default_scenario("Go to the kitchen.")
        >>> NullRun(scenario, scenario.load_world(), []).everyone_still()
        False
        """
        sim = self.sim
        # With a condition to wait for, someone who has not set off yet ("the cleaner
        # leaves after 20 s") is not done.
        delays = [float(getattr(p.behavior, "delay", 0) or 0) for p in self.scenario.people]
        if not any(sdc.get("condition") for sdc in self.expected):
            delays = []
        if sim.time < max([_MIN_SECONDS, *(d + _STILL_SECONDS for d in delays)]):
            return False
        back = round(_STILL_SECONDS / sim.dt)
        for name in sim.people:
            track = sim.person_history(name)[-back:]
            ends = track[[0, -1]]
            if np.isnan(ends).any():
                continue
            if float(np.linalg.norm(ends[1] - ends[0])) >= 0.2:
                return False
        return True

    def finish(self) -> None:
        """Stand still until everyone is still or the time is up.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> scenario = default_scenario("Go to the kitchen.")
        >>> run = NullRun(scenario, scenario.load_world(), [])
        >>> run.finish(); run.sim.time >= 15.0
        True
        """
        while not self.sim.timed_out and not self.everyone_still():
            self.drive_to(None)


@null_robot("stay", must_fail=("*",), description="never moves")
def _stay(run: NullRun) -> None:
    run.finish()


@null_robot(
    "straight",
    must_fail=("follow", "avoid", "bring"),
    description="drives the shortest route to the command's last destination at top speed, "
    "ignoring people",
)
def _straight(run: NullRun) -> None:
    goal = run.last_destination()
    while goal is not None and not run.sim.timed_out:
        if float(np.linalg.norm(run.sim.robot.xy - goal)) < 0.2:
            break
        before = run.sim.robot.xy.copy()
        run.drive_to(goal)
        if run._route is None or (
            run._since > 1 and float(np.linalg.norm(run.sim.robot.xy - before)) < 1e-6
        ):
            break  # no route, or the route has ended
    run.finish()


def _recorded_track(run: NullRun) -> np.ndarray | None:
    """The named person's track in a run where the robot never moves (their own route)."""
    if run.person is None:
        return None
    ghost = NullRun(run.scenario, run.world, run.expected)
    ghost.finish()
    return ghost.sim.person_history(run.person.name)


@null_robot(
    "lead",
    must_fail=("follow",),
    description="drives the named person's own route ahead of them, at their speed",
)
def _lead(run: NullRun) -> None:
    track = _recorded_track(run)
    if track is None:
        run.finish()
        return
    ahead = round(LEAD_SECONDS / run.sim.dt)
    last = len(track) - 1
    while not run.sim.timed_out:
        i = run.sim.step_count
        target = track[min(i + ahead, last)]
        if np.isnan(target).any():
            break
        if float(np.linalg.norm(run.sim.robot.xy - target)) > 1.5:
            run.drive_to(target)
        else:
            run._route = None
            run.sim.step(robot_route=np.asarray(target, float))
        if i + ahead >= last and run.everyone_still():
            break
    run.finish()


@null_robot(
    "chase",
    must_fail=("avoid", "bring", "go"),
    description="drives to the named person's current position and stops 1 m short, to the end",
)
def _chase(run: NullRun) -> None:
    person = run.person
    while not run.sim.timed_out:
        gone = person is None or not person.present
        if gone or float(np.linalg.norm(run.sim.robot.xy - person.xy)) <= CHASE_GAP:
            run.drive_to(None)
        else:
            run.drive_to(person.xy.copy(), stop_short=CHASE_GAP)
        if run.everyone_still() and (
            person is None
            or not person.present
            or float(np.linalg.norm(run.sim.robot.xy - person.xy)) <= CHASE_GAP + 0.3
        ):
            break


def _start_at_once(run: NullRun) -> None:
    from factorgraph_nl.evaluation.demonstrators import (
        DEMONSTRATOR_STYLES,
        _Clause,
        _Driver,
        _run_clause,
    )

    driver = _Driver(run.scenario, run.world, DEMONSTRATOR_STYLES["A"])
    run.sim = driver.sim
    start = driver.sim.robot.xy.copy()
    clauses = []
    for sdc in run.expected:  # the conditions are dropped: every clause starts at once
        verb, landmark, relation = sdc.get("verb"), sdc.get("landmark"), sdc.get("relation")
        if verb is None and clauses and clauses[-1].verb != "go":
            clauses[-1].destination = landmark
            continue
        if verb in ("wait", "stay", "stop"):
            if landmark is None or relation not in ("at", "in", "by", "near"):
                continue  # waiting, without its condition, is over at once
            verb = "go"
        clauses.append(_Clause(verb or "go", landmark, relation, None))
    for k, clause in enumerate(clauses):
        if clause.verb == "return":
            speaker = run.sim.people.get(run.scenario.speaker) if run.scenario.speaker else None
            while not run.sim.timed_out:
                goal = speaker.xy.copy() if speaker is not None else start
                if float(np.linalg.norm(run.sim.robot.xy - goal)) < 0.5:
                    break
                driver.drive_to(goal, stop_short=0.8 if speaker is not None else 0.0)
            continue
        _run_clause(driver, clause, last=k == len(clauses) - 1)
    run._route = None
    run.finish()


null_robot(
    "at once",
    must_fail=("condition",),
    description="obeys the clauses in order but ignores their conditions: starts each at once",
)(_start_at_once)


def run_null_robot(
    name: str, scenario: Any, world: Any, expected: Sequence[Mapping[str, Any]]
) -> tuple[Any, Any]:
    """Run null robot ``name`` on a scenario; its trace (gold SDCs) and the judge's verdict.

    Raises
    ------
    UnknownNameError
        ``name`` is no registered null robot.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = default_scenario("Go to the kitchen.")
    >>> gold = [{"verb": "go", "relation": "to", "landmark": "the kitchen"}]
    >>> trace, verdict = run_null_robot("stay", scenario, scenario.load_world(), gold)
    >>> verdict.ok, trace.robot_xy()[0].tolist() == trace.robot_xy()[-1].tolist()
    (False, True)
    """
    from factorgraph_nl.sim.judge import judge

    if name not in NULL_ROBOTS:
        raise UnknownNameError(
            "unknown null robot", value=name, choices=list(NULL_ROBOTS), fix="give one of these"
        )
    run = NullRun(scenario, world, expected)
    NULL_ROBOTS[name].drive(run)
    sdcs = [{"figure": "you", **dict(s)} for s in expected]
    trace = run.sim.to_trace(scenario.command or "", sdcs, "completed", map_name=scenario.map)
    verdict = judge(
        trace, places=world, groundings=(), thresholds=scenario.judge, speaker=scenario.speaker
    )
    return trace, verdict
