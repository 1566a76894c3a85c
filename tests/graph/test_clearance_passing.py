"""Meeting someone where there is room to pass is a pass, not contact (graph/clearance.py)."""

import numpy as np

from factorgraph_nl.graph.clearance import CONTACT_COST, PASSING, clearance_costs
from factorgraph_nl.testing import corridor_world
from factorgraph_nl.world.personal_space import PersonalSpace

STEPS = 9  # one a second


def _east(y=0.0):
    """The robot drives east along the corridor's middle, 1 m/s: (1, F, 2)."""
    return np.stack([np.arange(STEPS, dtype=float), np.full(STEPS, y)], axis=1)[None]


def _walker_west():
    return PersonalSpace(np.stack([np.arange(STEPS, 0, -1.0), np.zeros(STEPS)], axis=1))


def _standing(x=4.0):
    return PersonalSpace(np.tile([x, 0.0], (STEPS, 1)))


def _walls(distance):
    return lambda xy: np.full(np.shape(xy)[:-1], float(distance))


def test_head_on_down_the_middle_is_contact_without_walls_to_go_by():
    cost = clearance_costs(_east(), {"kim": _walker_west()}, dt=1.0)
    assert cost[0] >= CONTACT_COST


def test_head_on_in_a_wide_corridor_is_a_pass_that_still_crowds():
    cost = clearance_costs(_east(), {"kim": _walker_west()}, dt=1.0, room=_walls(1.1))
    assert 0.0 < cost[0] < 5.0  # personal zone crowded a few nats' worth, nobody touched


def test_head_on_in_a_door_is_still_contact():
    # 0.6 m wide: a robot of radius 0.3 and a person cannot get past one another
    cost = clearance_costs(_east(), {"kim": _walker_west()}, dt=1.0, room=_walls(0.3))
    assert cost[0] >= CONTACT_COST


def test_someone_standing_in_the_way_is_not_passed():
    # They do not step aside, and the robot's route runs through them: still contact,
    # however wide the corridor.
    cost = clearance_costs(_east(), {"kim": _standing()}, dt=1.0, room=_walls(1.1))
    assert cost[0] >= CONTACT_COST


def test_a_pass_is_never_counted_closer_than_the_robot_really_plans_to_come():
    # A robot path that keeps 1 m to the side keeps its own (larger) distance.
    aside = clearance_costs(_east(y=1.0), {"kim": _walker_west()}, dt=1.0, room=_walls(5.0))
    alone = clearance_costs(_east(y=1.0), {"kim": _walker_west()}, dt=1.0)
    assert aside[0] == alone[0] and PASSING < 1.0


def test_the_corridor_map_gives_way_for_a_walker_in_its_corridor():
    # On the corridor map's 2.2 m corridor the passing room is the map's own.
    roadmap = corridor_world().roadmap
    robot = _east()[0] + [6.0, 1.1]
    walker = PersonalSpace(_walker_west().states + np.array([6.0, 1.1]))
    cost = clearance_costs(robot[None], {"kim": walker}, dt=1.0, room=roadmap.clearance_at)
    assert cost[0] < CONTACT_COST


def test_a_walker_the_robot_would_overtake_is_not_passed():
    # Kim walks east at half the robot's speed, 2 m ahead of it: overtaking her in the
    # corridor's middle is contact as before, whatever the walls.
    ahead = np.stack([2.0 + 0.5 * np.arange(STEPS), np.zeros(STEPS)], axis=1)
    cost = clearance_costs(_east(), {"kim": PersonalSpace(ahead)}, dt=1.0, room=_walls(1.1))
    assert cost[0] >= CONTACT_COST
