"""Objects where real maps put them: on occupied cells, approached from free space."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.world.maps import load_map
from factorgraph_nl.world.places import SCHEMA
from factorgraph_nl.world.places_file import parse_places
from factorgraph_nl.world.reach import REACH, approach_point

# A real laser map (Willow Garage, BSD; read from ../shared, not copied into the repository).
WILLOW = Path(__file__).resolve().parents[3] / "shared" / "data" / "willow-2010-turtlebot"
WILLOW_YAML = WILLOW / "willow-2010-02-18-0.10.yaml"


def _objects_on_walls(occupancy_map, count: int) -> list[list[float]]:
    """Occupied cells with room for the robot 0.6 m away: where a laser sees a cabinet."""
    rng = np.random.default_rng(7)
    rows, cols = np.nonzero(~occupancy_map.free)
    picks: list[list[float]] = []
    for k in rng.permutation(len(rows)):
        xy = occupancy_map.cell_to_world(np.array([rows[k], cols[k]]))
        sides = xy + 0.6 * np.array([[1, 0], [-1, 0], [0, 1], [0, -1]])
        angles = np.linspace(0, 2 * np.pi, 16, endpoint=False)
        disc = 0.35 * np.stack([np.cos(angles), np.sin(angles)], axis=1)
        room = occupancy_map.is_free(sides[:, None, :] + disc[None]).all(axis=1)
        if room.any() and not occupancy_map.is_free(xy):
            picks.append([float(xy[0]), float(xy[1])])
        if len(picks) == count:
            break
    return picks


@pytest.mark.skipif(not WILLOW_YAML.exists(), reason="../shared/data is not present")
def test_objects_on_occupied_cells_of_a_real_laser_map_load_and_are_reachable() -> None:
    occupancy_map = load_map(WILLOW_YAML)
    spots = _objects_on_walls(occupancy_map, 18)
    assert len(spots) == 18
    assert not occupancy_map.is_free(np.array(spots)).any()  # every one on an occupied cell
    data = {
        "schema": SCHEMA,
        "places": [],
        "objects": [{"class": "cabinet", "xy": xy} for xy in spots],
    }
    places = parse_places(data, occupancy_map=occupancy_map)
    assert len(places.objects) == 18
    for thing in places.objects:
        point = approach_point(occupancy_map, thing.xy)
        assert point is not None, thing.name
        assert bool(occupancy_map.is_free(point))
        assert np.hypot(*(point - thing.xy)) <= REACH + 1e-9


def test_an_object_on_a_free_cell_is_its_own_approach_point() -> None:
    from factorgraph_nl.world.maps import OccupancyMap

    open_floor = OccupancyMap.from_array(np.zeros((30, 30)), resolution=0.1)
    point = approach_point(open_floor, np.array([1.5, 1.5]))
    assert np.allclose(point, [1.5, 1.5])
