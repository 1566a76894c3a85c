"""The "pursues" future of a person who chases the robot (factorgraph_nl.candidates.pursuit)."""

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.candidates.comes_along import COMES_ALONG, FOLLOW_GAP
from factorgraph_nl.candidates.pursuit import PURSUES, approaches_robot, pursuit_states
from factorgraph_nl.control import build_graph
from factorgraph_nl.control.expected_futures import future_weights
from factorgraph_nl.graph.couplings import robot_dependent_column
from factorgraph_nl.testing import corridor_world, sdc

CONFIG = CandidateConfig(depth=4, max_paths=60, horizon_seconds=15, max_person_paths=4)


def _line(xs, y=1.0):
    xs = np.asarray(xs, dtype=float)
    return np.stack([xs, np.full_like(xs, y)], axis=-1)


def test_the_pursuer_walks_to_the_robot_then_along_its_path_and_stops_short():
    # Robot drives east 1 m/s for 4 s then stands; the pursuer, 3 m behind, walks 0.8 m/s.
    robot = _line([5, 6, 7, 8, 9, 9, 9, 9, 9, 9, 9, 9])[None]
    own = np.broadcast_to(_line([2.0]), (12, 2))
    states = pursuit_states(robot, own, history_steps=1, dt=1.0, speed=0.8, gap=FOLLOW_GAP)[0]
    # By hand: 0.8 m a step east from x = 2, until 1 m short of where the robot stands.
    np.testing.assert_allclose(
        states[:, 0], [2, 2.8, 3.6, 4.4, 5.2, 6.0, 6.8, 7.6, 8.0, 8.0, 8.0, 8.0]
    )
    np.testing.assert_allclose(states[:, 1], 1.0)


def test_a_robot_that_stops_is_caught_and_one_that_keeps_going_keeps_its_lead():
    stops = _line([5, 6, 7, 7, 7, 7, 7, 7, 7, 7])
    keeps_going = _line([5, 6, 7, 8, 9, 10, 11, 12, 13, 14])
    robot = np.stack([stops, keeps_going])
    own = np.broadcast_to(_line([1.0]), (10, 2))
    states = pursuit_states(robot, own, history_steps=1, dt=1.0, speed=0.8, gap=FOLLOW_GAP)
    gap = np.linalg.norm(robot - states, axis=-1)[:, -1]
    assert gap[0] == pytest.approx(FOLLOW_GAP)
    assert gap[1] > 4.0 + 1e-9  # the lead grows: 1 m/s against 0.8 m/s


def test_the_pursuer_takes_the_roadmap_route_round_the_walls():
    # The person stands at the top of the corridor's north branch, the robot down the
    # corridor: straight at it would cross a wall; the route goes down the branch.
    world = corridor_world()
    robot = _line([15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 19.5, 19.5, 19.5, 19.5])[None]
    own = np.broadcast_to(np.array([10.0, 5.5]), (14, 2))
    states = pursuit_states(
        robot, own, history_steps=1, dt=1.0, speed=0.8, gap=1.0, roadmap=world.roadmap
    )[0]
    walked = states[:-1]  # the last state: caught at the corridor's dead end (below)
    assert world.roadmap.is_free(walked).all()  # never through a wall
    # Down the branch first (x stays near 10 while y falls), east only once in the corridor.
    in_branch = walked[:, 1] > 2.2
    assert in_branch[:3].all() and np.abs(walked[in_branch, 0] - 10.0).max() < 1.2
    steps = np.linalg.norm(np.diff(walked, axis=0), axis=-1)
    assert steps.max() <= 0.8 + 1e-9
    # The robot stands at the corridor's east end, a dead end the pursuer closes: the plan
    # is scored as caught, 1 m from the robot.
    assert abs(np.linalg.norm(states[-1] - robot[0, -1]) - 1.0) < 1e-6


def test_walking_at_the_robot_is_told_from_walking_past_it():
    t = np.arange(12.0)
    robot = _line(15.0 + 0.5 * t)  # the robot drives away east
    chaser = _line(3.0 + 0.8 * t)
    crosser = np.stack([np.full_like(t, 28.0), -4.0 + 0.8 * t], axis=-1)  # across, ahead
    standing = _line(np.full_like(t, 3.0))
    assert approaches_robot(robot, chaser, dt=1.0)
    assert not approaches_robot(robot, crosser, dt=1.0)
    assert not approaches_robot(robot, standing, dt=1.0)
    # A chase that ended within the memory still counts; one that ended long ago does not.
    stopped = np.concatenate([chaser[:8], np.repeat(chaser[7:8], 10, axis=0)])
    robot_long = _line(15.0 + 0.5 * np.arange(18.0))
    assert approaches_robot(robot_long, stopped, dt=1.0, memory=15.0)
    assert not approaches_robot(robot_long, stopped, dt=1.0, memory=5.0)


def _graph(verb, person_track):
    history = _line(np.linspace(12.0, 13.0, len(person_track)))
    return build_graph(
        [sdc(verb, None, "the person")],
        corridor_world(),
        history=history,
        people={"person": person_track},
        candidates=CONFIG,
    )


def test_only_a_person_to_avoid_who_walks_at_the_robot_is_a_pursuer():
    coming = _line(np.linspace(4.0, 9.6, 8))  # 0.8 m/s towards the robot
    leaving = _line(np.linspace(9.6, 4.0, 8))
    labels = _graph("avoid", coming).variables["person_path[person]"].labels
    assert labels[-1] == PURSUES
    assert PURSUES not in _graph("avoid", leaving).variables["person_path[person]"].labels
    assert PURSUES not in _graph("meet", coming).variables["person_path[person]"].labels
    assert COMES_ALONG not in labels  # one robot-dependent future at most


def test_the_pursuers_column_is_paired_row_wise_and_planned_alone():
    graph = _graph("avoid", _line(np.linspace(4.0, 9.6, 8)))
    variable = "person_path[person]"
    column, states = robot_dependent_column(graph, variable)
    robot = graph.paths("robot_path")
    assert states.shape == robot.states.shape
    assert graph.variables[variable].labels[column] == PURSUES
    kept, weights = future_weights(graph, margin=10.0)[variable]
    assert kept.tolist() == [column] and weights.tolist() == [1.0]
    # The avoid table's pursuer column is each robot path scored against its own pursuit.
    avoid = next(f for f in graph.factors if f.kind == "verb")
    table = graph.log_table(avoid)
    stay = robot.labels.index("stay")
    moving = int(np.argmax(np.linalg.norm(robot.states[:, -1] - robot.states[:, 0], axis=-1)))
    per_row = np.moveaxis(table, [avoid.variables.index("robot_path")], [0]).reshape(
        len(robot.labels), -1, len(graph.variables[variable].labels)
    )
    assert per_row[stay, :, column].max() < per_row[moving, :, column].max()


def _two_halls_with_a_thin_wall():
    """Two halls 1.5 m wide (y 0.5-2 and 2.2-3.7) split by a 0.2 m wall from x = 2 to 18,
    joined at both ends."""
    from factorgraph_nl.world import world_from_map
    from factorgraph_nl.world.maps import OccupancyMap

    grid = np.full((42, 200), 100, dtype=np.int8)
    grid[5:37, 5:195] = 0
    grid[20:22, 20:180] = 100  # the thin wall
    return world_from_map(OccupancyMap.from_array(grid, resolution=0.1, name="two halls"))


def test_a_pursuer_across_a_thin_wall_is_planned_beside_the_robot_not_round_the_wall():
    # The robot drives west along the north hall; the pursuer stands in the south hall
    # across the wall. The route to where the robot is goes east, round the wall's nearer
    # end; walking straight at the robot keeps them across the wall from each other.
    world = _two_halls_with_a_thin_wall()
    xs = 12.0 - 0.6 * np.arange(12)  # 0.6 m/s: slower than the pursuer
    robot = _line(xs, y=2.95)[None]
    own = np.broadcast_to(np.array([13.0, 1.25]), (len(xs), 2))
    states = pursuit_states(
        robot, own, history_steps=1, dt=1.0, speed=0.8, gap=1.0, roadmap=world.roadmap
    )[0]
    walked = states[:-1]  # the last state: the plan ends inside the pursuer's zone, caught
    assert (world.roadmap.clearance_at(walked) >= 0.25).all()  # never in the wall
    assert (walked[1:, 1] < 2.0).all()  # stays in the south hall
    gaps = np.linalg.norm(walked - robot[0, :-1], axis=1)
    assert gaps.max() < 2.5  # keeps up across the wall
