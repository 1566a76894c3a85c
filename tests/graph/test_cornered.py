"""Escape room from a pursuer, and plans that end in a dead end (candidates.cornered)."""

import numpy as np
import pytest

from factorgraph_nl.candidates.cornered import escape_room
from factorgraph_nl.candidates.pursuit import pursuit_states


@pytest.fixture(scope="module")
def loop_and_pocket():
    """A loop of halls 1.5 m wide round a 4 m block (x 1-19, y 0.5-9.5), with a pocket: a
    dead-end room (x 21-27, y 3-7) off the loop's east side through a door at y 4.5-5.5."""
    from factorgraph_nl.world import world_from_map
    from factorgraph_nl.world.maps import OccupancyMap

    grid = np.full((100, 280), 100, dtype=np.int8)
    grid[5:95, 10:190] = 0  # the outer box ...
    grid[20:80, 25:175] = 100  # ... less the block in the middle: a loop of halls
    grid[30:70, 210:270] = 0  # the pocket
    grid[45:55, 190:210] = 0  # its door
    return world_from_map(OccupancyMap.from_array(grid, resolution=0.1, name="loop"))


def test_a_robot_in_a_dead_end_has_only_the_room_up_to_its_end(loop_and_pocket):
    # The pursuer at the pocket's door: the robot deep in the pocket can get no farther
    # than the pocket's far end; one on the loop can run round it for ever.
    roadmap = loop_and_pocket.roadmap
    pursuer = np.array([[19.5, 5.0], [19.5, 5.0]])
    robot = np.array([[26.0, 5.0], [2.0, 5.0]])
    rooms = escape_room(roadmap, robot, pursuer, block=3.6)
    assert 4.0 < rooms[0] < 9.0  # the pocket's far end, 6-7 m along the roadmap
    assert np.isinf(rooms[1])  # the loop meets the pursuer's zone north and south of them


def test_within_the_pursuers_zone_there_is_no_room(loop_and_pocket):
    rooms = escape_room(
        loop_and_pocket.roadmap, np.array([[17.5, 5.0]]), np.array([[18.5, 5.0]]), block=3.6
    )
    assert rooms.tolist() == [0.0]


def test_a_plan_that_ends_in_the_pocket_is_caught_and_one_round_the_loop_is_not(
    loop_and_pocket,
):
    # Both plans start on the loop's east side, the pursuer 6 m west of them; one drives
    # into the pocket and stands, the other goes north and west round the loop. Over 15 s
    # the pursuer walks 12 m: into the pocket's door behind the first; not round the loop.
    roadmap = loop_and_pocket.roadmap
    into_pocket = np.array([[18.2, 2.0], [18.2, 5.0], [21.0, 5.0], [24.0, 5.0], [26.0, 5.0]])
    round_loop = np.array([[18.2, 2.0], [18.2, 5.0], [18.2, 8.8], [15.0, 8.8], [12.0, 8.8]])
    robot = np.stack([into_pocket, round_loop])[:, np.r_[0, 0, 1, 2, 3, 4, [4] * 11]]
    own = np.broadcast_to(np.array([12.0, 1.2]), (17, 2))
    states = pursuit_states(
        robot, own, history_steps=1, dt=1.0, speed=0.8, gap=1.0, roadmap=roadmap
    )
    last_gap = np.linalg.norm(states[:, -1] - robot[:, -1], axis=1)
    assert abs(last_gap[0] - 1.0) < 1e-6  # caught in the pocket
    assert last_gap[1] > 3.6  # on the loop: where the pursuer walked to
