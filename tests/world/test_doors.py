"""Door openings, junctions and the way ahead, on a made-up hall with offices off it."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.testing.routes import NORTH_DOORS, SOUTH_DOORS, offices_world
from factorgraph_nl.world.doors import find_openings, junctions, way_ahead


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
