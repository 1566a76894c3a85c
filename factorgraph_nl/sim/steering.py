"""One step of the people under local motion: aims, who stands in whose way, ORCA, walls.

:func:`steer_people` is the people's half of
:meth:`~factorgraph_nl.sim.simulation.Simulation.step` when the simulation has a
:class:`~factorgraph_nl.sim.local_motion.LocalMotion` (see there for how people steer).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from factorgraph_nl.sim.local_motion import side_step
from factorgraph_nl.sim.people import PERSON_RADIUS, Person
from factorgraph_nl.sim.robot import ROBOT_RADIUS

__all__ = ["steer_people"]

_STILL_SPEED = 0.05  # m/s: slower than this, the robot or a person counts as standing still
_WALK_UP_TO_ROBOT = ("follow_robot", "approach_robot")
_WEDGED_SECONDS = 1.0  # s held fast by walls before a walker steps on regardless
_WEDGED_CLEAR = 1.2  # m: ... as long as nobody else is this close


def steer_people(sim: Any, robot_before: np.ndarray) -> None:
    """The people's step under local motion (the robot has already moved).

    Examples
    --------
    >>> from factorgraph_nl.sim.local_motion import LocalMotion
    >>> from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
    >>> from factorgraph_nl.sim.robot import Robot
    >>> from factorgraph_nl.sim.simulation import Simulation
    >>> bob = Person("bob", (0.0, 0.0), BehaviorSpec("walk_to", speed=1.0),
    ...              Navigator.open_floor(), goals=[np.array([4.0, 0.0])])
    >>> sim = Simulation(Robot((2.0, 0.0), lambda p: np.ones(len(p), bool)), [bob],
    ...                  local_motion=LocalMotion([], dt=0.1))
    >>> for _ in range(60):   # Simulation.step calls steer_people after the robot moved
    ...     _ = sim.step(robot_route=(2.0, 0.0))
    >>> gaps = np.linalg.norm(sim.person_history("bob") - [2.0, 0.0], axis=1)
    >>> bool(bob.done), bool(gaps.min() > 0.5)       # got there, round the robot
    (True, True)
    """
    motion = sim.local_motion
    assert motion is not None and motion.robot is not None
    robot_velocity = (sim.robot.xy - robot_before) / sim.dt
    motion.place(motion.robot, sim.robot.xy, robot_velocity)
    for name, person in sim.people.items():
        person.intend(sim.dt, sim.robot.xy, sim._rngs[name])
        if not person.present:
            motion.place(sim._agents[name], None)
    aiming = [p for p in sim.people.values() if p.present and p.target is not None]
    for person, free in zip(aiming, _free(aiming, [p.target for p in aiming]), strict=True):
        if not free:
            person.aim_blocked()
    wishes = {
        name: np.zeros(2) if person.target is None else (person.target - person.xy) / sim.dt
        for name, person in sim.people.items()
        if person.present
    }
    steer = motion.steering
    # who stands still this step (the robot, when it does): walkers aim past them
    still = {
        name: (person.xy, PERSON_RADIUS * 2 + steer.person_margin * 2 + steer.passing_gap)
        for name, person in sim.people.items()
        if name in wishes and np.linalg.norm(wishes[name]) < _STILL_SPEED
    }
    if np.linalg.norm(robot_velocity) < _STILL_SPEED:
        reach = ROBOT_RADIUS + steer.robot_margin + PERSON_RADIUS + steer.person_margin
        still[""] = (sim.robot.xy, reach + steer.passing_gap)  # "": the robot
    for name, wish in wishes.items():
        keys = [key for key in still if key != name]
        centres = np.array([still[key][0] for key in keys]).reshape(-1, 2)
        reaches = np.array([still[key][1] for key in keys])
        passing = sim._passing.get(name)
        side = {keys.index(passing[0]): passing[1]} if passing and passing[0] in keys else {}
        wish, index, chosen = side_step(
            sim.people[name].xy, wish, centres, reaches, steer.look_ahead, side
        )
        if index >= 0:
            sim._passing[name] = (keys[index], chosen)
        # people standing, and people who mean to walk up to the robot (a follower, one
        # who approaches it), heed others only just ahead: they do not hang back
        close = name in still or sim.people[name].kind in _WALK_UP_TO_ROBOT
        horizon = steer.time_horizon_standing if close else steer.time_horizon
        motion.prefer(sim._agents[name], wish, sim.people[name].speed, horizon)
    motion.advance()
    present = [name for name, person in sim.people.items() if person.present]
    places = [motion.position(sim._agents[name]) for name in present]
    walkers = [sim.people[name] for name in present]
    everyone = np.array([sim.robot.xy, *(p.xy for p in walkers)])
    for name, xy, free in zip(present, places, _free(walkers, places), strict=True):
        person = sim.people[name]
        if not free:
            xy = person.xy.copy()  # never into a wall: stay put this step
            motion.place(sim._agents[name], xy)
        xy = _unwedge(sim, name, xy, everyone)
        person.moved(xy, sim.dt)


def _unwedge(sim: Any, name: str, xy: np.ndarray, everyone: np.ndarray) -> np.ndarray:
    """A walker held fast by walls alone (a door the wall outlines make a little too
    narrow for steering) for :data:`_WEDGED_SECONDS` steps on to their aim."""
    person, motion = sim.people[name], sim.local_motion
    assert motion is not None
    wants = person.target is not None and np.linalg.norm(person.target - person.xy) > 1e-3
    if not wants or np.linalg.norm(xy - person.xy) > _STILL_SPEED * sim.dt:
        sim._wedged.pop(name, None)
        return xy
    nearby = np.linalg.norm(everyone - person.xy, axis=1)
    if np.sum(nearby < _WEDGED_CLEAR) > 1:  # (one is the person): someone is in the way
        sim._wedged.pop(name, None)
        return xy
    sim._wedged[name] = sim._wedged.get(name, 0.0) + sim.dt
    if sim._wedged[name] < _WEDGED_SECONDS - 1e-9:
        return xy
    target = np.asarray(person.target, dtype=float)
    motion.place(sim._agents[name], target)
    return target


def _free(people: list[Person], points: list[np.ndarray]) -> np.ndarray:
    """Whether each person's point is floor they may stand on (one query when they share
    a navigator, as a scenario's people do)."""
    if not points:
        return np.zeros(0, dtype=bool)
    navigators = {id(person.navigator): person.navigator for person in people}
    if len(navigators) == 1:
        return np.asarray(next(iter(navigators.values())).is_free(np.array(points)), bool)
    return np.array(
        [
            bool(p.navigator.is_free(np.asarray(x)[None])[0])
            for p, x in zip(people, points, strict=True)
        ]
    )
