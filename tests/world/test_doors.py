"""Door openings, junctions and the way ahead, on a made-up hall with offices off it."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.testing.routes import NORTH_DOORS, SOUTH_DOORS, offices_world
from factorgraph_nl.world.doors import find_openings, junctions, straight_on_to_wall, way_ahead


@pytest.fixture(scope="module")
def world():
    return offices_world()


def _matches(found, expected, tolerance=0.5):
    return len(found) == len(expected) and all(
        abs(f - e) <= tolerance for f, e in zip(sorted(found), sorted(expected), strict=True)
    )


def test_every_door_is_found_and_nothing_else(world):
    openings = find_openings(world.roadmap)
    north = [float(o.xy[0]) for o in openings if o.xy[1] > 6.0]
    south = [float(o.xy[0]) for o in openings if o.xy[1] < 6.0]
    assert _matches(north, NORTH_DOORS) and _matches(south, SOUTH_DOORS), (north, south)


def test_an_opening_is_about_as_wide_as_its_door(world):
    widths = [o.width for o in find_openings(world.roadmap)]
    assert all(0.5 <= w <= 1.1 for w in widths), widths


def test_the_way_ahead_runs_along_the_hall(world):
    way = way_ahead(world.roadmap, [2.0, 6.0], [1.0, 0.0])
    assert way[-1][0] > 18.0 and np.abs(way[:, 1] - 6.0).max() < 0.6
    back = way_ahead(world.roadmap, [10.0, 6.0], [-1.0, 0.0])
    assert back[-1][0] < 2.0


def test_junctions_are_where_the_doors_meet_the_hall(world):
    xs = [float(x) for x, y in junctions(world.roadmap) if 5.0 < y < 7.0]
    assert all(any(abs(x - door) <= 0.5 for x in xs) for door in (*NORTH_DOORS, *SOUTH_DOORS))


def _corridor(xy):
    """Free floor: a corridor 2 m wide along +x, its far wall at x = 20 (a made-up map)."""
    xy = np.asarray(xy, float)
    return (xy[:, 0] < 20.0) & (np.abs(xy[:, 1]) < 1.0)


def test_a_way_that_stops_short_is_carried_on_to_the_far_wall():
    end = straight_on_to_wall(_corridor, np.array([[0.0, 0.0], [12.0, 0.0]]), backoff=0.8)[-1]
    assert 18.9 <= end[0] <= 19.3 and abs(end[1]) < 0.2


def test_clutter_dead_ahead_gives_way_to_the_longest_free_ray():
    def cluttered(xy):
        xy = np.asarray(xy, float)
        blob = (np.abs(xy[:, 0] - 14.5) < 0.5) & (np.abs(xy[:, 1]) < 0.15)
        return _corridor(xy) & ~blob

    end = straight_on_to_wall(cluttered, np.array([[0.0, 0.0], [12.0, 0.0]]), backoff=0.8)[-1]
    assert end[0] > 15.5  # past the blob, not stopped in front of it


def test_a_way_already_at_the_wall_is_left_as_it_is():
    way = np.array([[0.0, 0.0], [19.5, 0.0]])
    assert np.array_equal(straight_on_to_wall(_corridor, way, backoff=0.8), way)
