"""The robot's achieve_state and the people's behaviours, on a small synthetic room.

Room (_sim_helpers.room_map): 20 x 10 m, a wall at x = 10 for y < 7, a closed box
x 15..19, y 1..4. Expected times are route length / speed, with the route length taken from
the roadmap (not from the code under test) and a tolerance of one step per route corner.
"""

from __future__ import annotations

import numpy as np
import pytest
from _sim_helpers import room_map, room_roadmap

from factorgraph_nl.sim.geometry import polyline_length
from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
from factorgraph_nl.sim.robot import Robot
from factorgraph_nl.sim.simulation import Simulation

DT = 0.1


@pytest.fixture(scope="module")
def roadmap():
    return room_roadmap()


@pytest.fixture(scope="module")
def navigator(roadmap):
    return Navigator.from_roadmap(roadmap)


def run(sim: Simulation, steps: int, route=None) -> Simulation:
    for _ in range(steps):
        sim.step(robot_route=route)
    return sim


# -- robot -------------------------------------------------------------------------------------
def test_robot_drives_a_route_at_top_speed_and_arrives(roadmap) -> None:
    route = roadmap.route(np.array([3.0, 3.0]), np.array([17.0, 8.0]))
    length = polyline_length(route)
    robot = Robot(route[0], roadmap.is_free)
    steps = 0
    while not robot.achieve_state(route, DT).arrived:
        steps += 1
        assert steps < 1000
    # arrives after length / (1.2 m/s) seconds, to within one step
    assert abs((steps + 1) * DT - length / 1.2) <= DT + 1e-9
    assert np.allclose(robot.xy, [17.0, 8.0])


def test_robot_never_exceeds_top_speed_nor_enters_occupied_space(roadmap) -> None:
    route = roadmap.route(np.array([3.0, 3.0]), np.array([17.0, 8.0]))
    robot = Robot(route[0], roadmap.is_free)
    sim = run(Simulation(robot, dt=DT), 200, route)
    track = sim.robot_history()
    hops = np.linalg.norm(np.diff(track, axis=0), axis=1)
    assert hops.max() <= 1.2 * DT + 1e-9
    assert roadmap.is_free(track).all()


def test_robot_stops_at_a_wall_and_reports_blocked(roadmap) -> None:
    robot = Robot((8.0, 3.0), roadmap.is_free)
    through_wall = np.array([[8.0, 3.0], [12.0, 3.0]])
    moves = [robot.achieve_state(through_wall, DT) for _ in range(40)]
    assert moves[-1].blocked and not moves[-1].arrived and robot.blocked
    # the wall starts at x = 9.9; inflated by 0.3 m (to cell precision, 0.1 m) it stops the
    # robot's centre short of 9.6-9.7
    assert 9.3 < robot.xy[0] < 9.7
    assert roadmap.is_free(robot.xy[None])[0]


def test_same_route_continues_and_a_new_route_is_joined_nearby() -> None:
    free = lambda p: np.ones(len(p), dtype=bool)  # noqa: E731
    robot = Robot((0.0, 0.0), free, top_speed=1.0)
    route = np.array([[0.0, 0.0], [10.0, 0.0]])
    for _ in range(3):
        robot.achieve_state(route, 1.0)
    assert robot.xy.tolist() == [3.0, 0.0]  # passing the same route again continued it
    detour = np.array([[0.0, 1.0], [10.0, 1.0]])  # joins at (3, 1), then along
    robot.achieve_state(detour, 1.0)
    assert robot.xy.tolist() == [3.0, 1.0]
    robot.achieve_state(detour, 1.0)
    assert robot.xy.tolist() == [4.0, 1.0]


# -- people ------------------------------------------------------------------------------------
def person_sim(person: Person, robot_xy=(3.0, 9.0), seed: int = 0) -> Simulation:
    return Simulation(Robot(robot_xy, room_roadmap().is_free), [person], dt=DT, seed=seed)


def test_walk_to_reaches_the_goal_at_its_speed(navigator, roadmap) -> None:
    start, goal = np.array([3.0, 3.0]), np.array([17.0, 8.0])
    walker = Person("bob", start, BehaviorSpec("walk_to", speed=0.8), navigator, goals=[goal])
    sim = person_sim(walker)
    steps = 0
    while not walker.done:
        sim.step()
        steps += 1
        assert steps < 2000
    length = polyline_length(roadmap.route(start, goal))
    # expected time = route length / speed; one step of slack for the final partial step
    assert abs(steps * DT - length / 0.8) <= DT + 1e-9
    assert length > np.linalg.norm(goal - start)  # it went round the wall, not through it
    track = sim.person_history("bob")
    assert np.allclose(track[-1], goal) and not walker.blocked
    assert room_map().is_free(track).all()
    assert np.linalg.norm(np.diff(track, axis=0), axis=1).max() <= 0.8 * DT + 1e-9


def test_walk_to_waits_for_its_delay(navigator) -> None:
    walker = Person(
        "bob", (3.0, 3.0), BehaviorSpec("walk_to", speed=0.8, delay=2.0), navigator,
        goals=[np.array([5.0, 3.0])],
    )  # fmt: skip
    track = run(person_sim(walker), 30).person_history("bob")
    assert np.allclose(track[:20], [3.0, 3.0])  # 2 s = 20 steps
    assert track[21, 0] > 3.0


def test_waypoints_visit_every_point_in_order(navigator) -> None:
    via = [np.array([5.0, 3.0]), np.array([5.0, 8.0]), np.array([3.0, 8.0])]
    walker = Person("bob", (3.0, 3.0), BehaviorSpec("waypoints", speed=1.0), navigator, goals=via)
    track = run(person_sim(walker), 200).person_history("bob")
    first_visit = [int(np.argmax(np.linalg.norm(track - v, axis=1) < 1e-6)) for v in via]
    assert all(np.linalg.norm(track[i] - v) < 1e-6 for i, v in zip(first_visit, via, strict=True))
    assert first_visit == sorted(first_visit) and walker.done


def test_unreachable_goal_ends_with_the_person_stuck_and_flagged(navigator) -> None:
    inside_box = np.array([17.0, 2.5])  # free, but walled in
    walker = Person("bob", (3.0, 3.0), BehaviorSpec("walk_to"), navigator, goals=[inside_box])
    sim = person_sim(walker)
    steps = 0
    while not walker.done:  # must end, not hang
        sim.step()
        steps += 1
        assert steps < 3000
    assert walker.blocked and walker.note
    track = run(sim, 50).person_history("bob")
    assert np.allclose(track[-50:], track[-1])  # stays put
    assert room_map().is_free(track).all()


def test_follow_robot_keeps_about_a_metre_behind(navigator, roadmap) -> None:
    route = np.array([[2.0, 8.5], [18.0, 8.5]])
    follower = Person("bob", (1.0, 8.5), BehaviorSpec("follow_robot"), navigator)
    sim = Simulation(Robot((2.0, 8.5), roadmap.is_free), [follower], dt=DT)
    run(sim, 200, route)  # 16 m at 1.2 m/s: 13.3 s, then the robot waits
    gaps = np.linalg.norm(sim.robot_history() - sim.person_history("bob"), axis=1)
    assert np.all(np.abs(gaps[20:] - 1.0) <= 0.15), gaps[20:].round(2)
    assert abs(gaps[-1] - 1.0) < 0.05


def test_when_reached_switches_to_following_within_one_and_a_half_metres(navigator, roadmap):
    spec = BehaviorSpec("stay", when_reached="follow_robot")
    person = Person("bob", (8.0, 8.5), spec, navigator)
    sim = Simulation(Robot((2.0, 8.5), roadmap.is_free), [person], dt=DT)
    route = np.array([[2.0, 8.5], [18.0, 8.5]])
    kinds = []
    for _ in range(150):
        sim.step(robot_route=route)
        kinds.append(person.kind)
    gaps = np.linalg.norm(sim.robot_history() - sim.person_history("bob"), axis=1)[1:]
    switch = kinds.index("follow_robot")
    # the first step at which the robot (at 1.2 m/s from 6 m away) is within 1.5 m
    assert switch == int(np.argmax(gaps <= 1.5)) == 37  # 2 + 1.2 t >= 6.5 -> t = 3.75 s
    assert np.allclose(sim.person_history("bob")[: switch + 1], [8.0, 8.5])
    assert sim.person_history("bob")[-1, 0] > 15.0  # came along


def test_wander_is_deterministic_per_seed(navigator) -> None:
    def wander(seed: int) -> np.ndarray:
        person = Person("bob", (3.0, 3.0), BehaviorSpec("wander"), navigator)
        return run(person_sim(person, seed=seed), 300).person_history("bob")

    first, again, other = wander(3), wander(3), wander(4)
    assert np.array_equal(first, again)
    assert not np.array_equal(first, other)
    assert np.linalg.norm(first[-1] - first[0]) > 0.5  # it does move
    assert room_map().is_free(first).all()


def test_approach_robot_comes_and_stops_a_metre_away(navigator, roadmap) -> None:
    person = Person("bob", (3.0, 8.5), BehaviorSpec("approach_robot", speed=1.0), navigator)
    sim = Simulation(Robot((9.0, 8.5), roadmap.is_free), [person], dt=DT)
    run(sim, 100)
    gap = np.linalg.norm(sim.person_history("bob")[-1] - [9.0, 8.5])
    assert abs(gap - 1.0) < 0.05


def test_vanish_at_removes_the_person() -> None:
    person = Person("bob", (3.0, 3.0), BehaviorSpec("stay"), Navigator.open_floor(), vanish_at=1.0)
    sim = Simulation(Robot((0.0, 0.0), lambda p: np.ones(len(p), bool)), [person], dt=DT)
    track = run(sim, 20).person_history("bob")
    assert not np.isnan(track[9]).any() and np.isnan(track[10:]).all()
    trace = sim.to_trace("x", [], "completed", map_name="testroom")
    assert "bob" in trace.steps[9].people and "bob" not in trace.steps[10].people
