"""People steered by ORCA (sim/local_motion.py) among each other, the robot and the walls.

The synthetic room of _sim_helpers (20 x 10 m, a wall at x = 10 up to y = 7, a closed box
x 15..19, y 1..4) keeps these fast; distances asserted are physical: people are discs of
0.25 m (two touch at 0.5 m), the judge's contact is a centre distance of 0.45 m.
"""

from __future__ import annotations

import numpy as np
import pytest
from _sim_helpers import room_roadmap
from scipy import ndimage

from factorgraph_nl.sim.local_motion import LocalMotion
from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
from factorgraph_nl.sim.robot import Robot
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.sim.walls import signed_area, walkable_floor, wall_polygons

DT = 0.1
BODY = 0.25  # a person's radius (m), the scenario format's fact


@pytest.fixture(scope="module")
def roadmap():
    return room_roadmap()


@pytest.fixture(scope="module")
def walls(roadmap):
    return wall_polygons(roadmap.map, roadmap)


def steered(robot_xy, people, roadmap, walls, seed=0) -> Simulation:
    motion = LocalMotion(walls, dt=DT, pooled=True)
    return Simulation(
        Robot(robot_xy, roadmap.is_free), people, dt=DT, seed=seed, local_motion=motion
    )


def test_wall_outlines_wind_counter_clockwise_round_solid_walls(roadmap, walls) -> None:
    # Two outlines: the floor's edge (the outer wall with the x = 10 wall joined to it) and
    # the closed box (its inside is unreachable, so all of it is wall). Areas from the grid:
    # the floor's edge encloses 19.6 x 9.6 m less the x = 10 wall (6.8 x 0.2 m); the box is
    # 4.1 x 3.1 m; the outlines cut cell corners, so allow a little less.
    areas = sorted(signed_area(p) for p in walls)
    assert len(walls) == 2
    floor_edge = 19.6 * 9.6 - 6.8 * 0.2
    assert -(floor_edge + 60 * 0.05) <= areas[0] <= -floor_edge + 2.0  # clockwise
    assert 4.1 * 3.1 - 1.0 <= areas[1] <= 4.1 * 3.1  # counter-clockwise round the solid box


def test_a_crowd_never_overlaps_nor_enters_walls(roadmap, walls) -> None:
    navigator = Navigator.from_roadmap(roadmap)
    starts = [(3.0 + 1.5 * (i % 4), 2.0 + 2.0 * (i // 4)) for i in range(8)]
    starts += [(12.0 + 1.5 * (i % 4), 5.5 + 1.5 * (i // 4)) for i in range(4)]
    people = [
        Person(f"b{i}", xy, BehaviorSpec("wander", speed=0.6 + 0.05 * i), navigator)
        for i, xy in enumerate(starts)
    ]
    sim = steered((12.0, 8.8), people, roadmap, walls, seed=4)
    floor = walkable_floor(roadmap.map, roadmap)
    # distance from a floor cell's centre to the nearest wall cell's edge
    to_wall = ndimage.distance_transform_edt(floor) * 0.1 - 0.05
    for _ in range(600):
        sim.step(robot_route=(12.0, 8.8))
    tracks = np.stack([sim.person_history(p.name) for p in people], axis=1)  # (T, N, 2)
    gaps = np.linalg.norm(tracks[:, :, None] - tracks[:, None], axis=-1)
    gaps[:, np.arange(len(people)), np.arange(len(people))] = np.inf
    assert gaps.min() >= 2 * BODY  # bodies never overlap
    cells = roadmap.map.world_to_cell(tracks.reshape(-1, 2))
    assert floor[cells[:, 0], cells[:, 1]].all()  # centres always on the floor
    # a body may reach into a wall cell by at most the outline's simplification (one cell)
    # plus how far inside the wall cells the outline runs (0.04 m)
    assert to_wall[cells[:, 0], cells[:, 1]].min() >= BODY - 0.15
    walked = np.linalg.norm(np.diff(tracks, axis=0), axis=-1).sum(axis=0)
    assert walked.min() > 10.0  # everyone kept wandering (nobody got stuck for the run)


def test_a_person_walking_at_a_standing_robot_steps_round_it(roadmap, walls) -> None:
    walker = Person(
        "bob",
        (3.0, 8.55),
        BehaviorSpec("walk_to", speed=1.0),
        Navigator.from_roadmap(roadmap),
        goals=[np.array([9.0, 8.5])],
    )
    robot_xy = np.array([6.0, 8.5])  # in the walker's way, in the 3 m wide top passage
    sim = steered(robot_xy, [walker], roadmap, walls)
    for _ in range(150):
        sim.step(robot_route=robot_xy)
    track = sim.person_history("bob")
    distance = np.linalg.norm(track - robot_xy, axis=1)
    assert distance.min() > 0.45  # never walks into it (the judge's contact)
    assert distance.min() > 0.5  # nor even touches it
    assert walker.done and np.linalg.norm(walker.xy - [9.0, 8.5]) < 0.3  # and gets there
    assert np.abs(track[:, 1] - 8.5).max() > 0.4  # by stepping aside


def test_a_walker_whose_spot_the_robot_stands_on_stops_next_to_it(roadmap, walls) -> None:
    # ORCA slides someone whose goal is taken round it; counted by speed, they circled the
    # robot for the rest of the run. Counted by getting nearer, they stop beside it.
    goal = np.array([6.0, 8.5])
    walker = Person(
        "bob",
        (3.0, 8.5),
        BehaviorSpec("walk_to", speed=0.8),
        Navigator.from_roadmap(roadmap),
        goals=[goal.copy()],
    )
    sim = steered(goal, [walker], roadmap, walls)  # the robot stands on the walker's goal
    for _ in range(200):
        sim.step(robot_route=goal)
    track = sim.person_history("bob")
    distance = np.linalg.norm(track - goal, axis=1)
    assert walker.done  # counts as arrived
    assert distance.min() > 0.45 and distance[-1] < 1.0  # next to the robot, not on it
    assert np.linalg.norm(track[-1] - track[-40]) < 0.05  # and stands there (last 4 s)


def test_the_same_seed_gives_the_same_run(roadmap, walls) -> None:
    def run(seed):
        navigator = Navigator.from_roadmap(roadmap)
        people = [
            Person(f"b{i}", (3.0 + 2 * i, 3.0), BehaviorSpec("wander"), navigator) for i in range(3)
        ]
        sim = steered((12.0, 8.5), people, roadmap, walls, seed=seed)
        for _ in range(300):
            sim.step(robot_route=(14.0, 8.5))
        return sim.people_history()

    first, again, other = run(1), run(1), run(2)
    assert all(np.array_equal(first[name], again[name]) for name in first)
    assert not all(np.array_equal(first[name], other[name]) for name in first)


def test_approach_robot_still_stops_at_a_conversational_distance(roadmap, walls) -> None:
    person = Person(
        "bob", (3.0, 8.5), BehaviorSpec("approach_robot", speed=1.0), Navigator.open_floor()
    )
    sim = steered((9.0, 8.5), [person], roadmap, walls)
    for _ in range(150):
        sim.step()
    distance = np.linalg.norm(sim.person_history("bob") - [9.0, 8.5], axis=1)
    assert 0.9 <= distance[-1] <= 1.2  # came up to about a metre and stopped there
    assert np.ptp(distance[-20:]) < 0.05


def test_follow_robot_still_follows_a_metre_behind(roadmap, walls) -> None:
    follower = Person("bob", (1.5, 8.5), BehaviorSpec("follow_robot"), Navigator.open_floor())
    sim = steered((2.5, 8.5), [follower], roadmap, walls)
    route = np.array([[2.5, 8.5], [9.0, 8.5]])
    for _ in range(100):
        sim.step(robot_route=route)
    robot, bob = sim.robot_history(), sim.person_history("bob")
    assert bob[-1, 0] > 7.0  # came along
    assert (bob[:, 0] < robot[:, 0]).all()  # always behind
    assert np.linalg.norm(bob - robot, axis=1).min() > 0.45


def test_when_reached_a_walker_comes_along(roadmap, walls) -> None:
    spec = BehaviorSpec("stay", when_reached="follow_robot")
    person = Person("bob", (8.0, 8.5), spec, Navigator.open_floor())
    sim = steered((2.0, 8.5), [person], roadmap, walls)
    route = np.array([[2.0, 8.5], [7.0, 8.5], [7.0, 8.0], [3.0, 8.0]])
    for _ in range(200):
        sim.step(robot_route=route)
    assert person.kind == "follow_robot"
    assert person.xy[0] < 6.0  # walked back with the robot
