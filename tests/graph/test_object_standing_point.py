"""An object on an occupied cell is grounded where the robot can stand next to it."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from factorgraph_nl.graph.structure import world_entities
from factorgraph_nl.world.maps import OccupancyMap
from factorgraph_nl.world.places import Places, SceneObject


def test_an_object_inside_a_block_is_approached_from_free_space() -> None:
    grid = np.zeros((40, 60), dtype=np.int8)
    grid[:, 30:] = 100  # a block from x = 3 m on (0.1 m cells): the rack is 0.6 m inside
    occupancy = OccupancyMap.from_array(grid, resolution=0.1)
    rack = SceneObject("rack 1", "rack", np.array([3.6, 2.0]))
    world = SimpleNamespace(map=occupancy, places=Places((), (rack,), ""))
    (entity,) = world_entities(world)
    centre = entity.region.centroid
    assert bool(occupancy.is_free(centre))  # the robot can stand there
    assert np.hypot(*(centre - rack.xy)) <= 1.0  # within arm's reach of the rack
    # the 0.5 m disc around the rack itself holds no free cell: the robot could never be "at" it
    ring = rack.xy + 0.5 * np.stack([np.cos(a := np.linspace(0, 6.3, 24)), np.sin(a)], 1)
    assert not occupancy.is_free(ring).any()


def test_an_object_on_a_free_cell_keeps_its_own_position() -> None:
    occupancy = OccupancyMap.from_array(np.zeros((40, 40), dtype=np.int8), resolution=0.1)
    sink = SceneObject("sink 1", "sink", np.array([2.0, 2.0]))
    world = SimpleNamespace(map=occupancy, places=Places((), (sink,), ""))
    (entity,) = world_entities(world)
    assert entity.region.centroid.tolist() == [2.0, 2.0]


def test_an_object_deeper_in_than_a_robot_fits_is_approached_from_the_nearest_pose() -> None:
    grid = np.zeros((40, 60), dtype=np.int8)
    grid[:, 30:] = 100
    occupancy = OccupancyMap.from_array(grid, resolution=0.1)
    rack = SceneObject("rack 1", "rack", np.array([3.9, 2.0]))  # 0.9 m in: centre >= 1.2 m
    world = SimpleNamespace(map=occupancy, places=Places((), (rack,), ""))
    (entity,) = world_entities(world)
    assert bool(occupancy.is_free(entity.region.centroid))
    assert np.hypot(*(entity.region.centroid - rack.xy)) <= 1.6
