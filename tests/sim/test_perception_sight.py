"""The people sensor sees through specks, not walls (sim/perception.py sight_of)."""

import numpy as np


def test_an_unmapped_speck_does_not_hide_a_person_but_a_wall_does():
    # On willow a 7-cell unknown speck in the robot lab lies on the line between a robot
    # and a bystander 2.7 m away: the map's line of sight is blocked, the sensor's is not
    # (a speck cannot hide someone standing behind it). A wall still hides them.
    from factorgraph_nl.sim.perception import sight_of
    from factorgraph_nl.world import load_world

    world = load_world("willow")
    robot, bystander = np.array([[29.0, 15.24]]), np.array([[26.38, 15.9]])
    assert not world.visibility.is_visible(robot, bystander)[0]
    assert sight_of(world.map).is_visible(robot, bystander)[0]
    lobby, corridor = np.array([[38.0, 6.0]]), np.array([[32.5, 25.0]])  # walls between
    assert not sight_of(world.map).is_visible(lobby, corridor)[0]
