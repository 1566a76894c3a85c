"""Joining the roadmap: never by a straight line through a wall."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import start_prefixes
from factorgraph_nl.world.maps import OccupancyMap
from factorgraph_nl.world.roadmap import build_roadmap

# A 4 m wide corridor (y 0.2-4.2 m) and, behind a 0.2 m wall, a 1 m wide one (y 4.4-5.4 m),
# joined at the east end. At (3, 3.8) the narrow corridor's centre line (y 4.9) is 1.1 m
# away through the wall; the wide one's (y 2.2) is 1.6 m away in the open.
START = np.array([3.0, 3.8])


@pytest.fixture(scope="module")
def roadmap():
    grid = np.full((60, 120), 100, dtype=np.int8)
    grid[2:42, 2:118] = 0
    grid[44:54, 2:118] = 0
    grid[2:54, 108:118] = 0
    return build_roadmap(OccupancyMap.from_array(grid, resolution=0.1, name="two corridors"))


def _point(roadmap, pathlet: int, arc: float) -> np.ndarray:
    polyline = np.asarray(roadmap.pathlets[pathlet].polyline, dtype=float)
    lengths = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(polyline, axis=0), axis=1))])
    return np.array([np.interp(arc, lengths, polyline[:, d]) for d in range(2)])


def test_the_nearest_point_is_behind_the_wall(roadmap) -> None:
    pathlet, distance, arc = roadmap.nearest_pathlet(START)
    assert distance == pytest.approx(1.1, abs=0.1)
    assert not roadmap.segment_is_free(START, _point(roadmap, pathlet, arc))


def test_the_join_is_the_nearest_point_in_the_open(roadmap) -> None:
    pathlet, distance, arc = roadmap.nearest_joinable_pathlet(START)
    point = _point(roadmap, pathlet, arc)
    assert roadmap.segment_is_free(START, point)
    assert point[1] == pytest.approx(2.2, abs=0.15)  # the wide corridor's centre line
    assert distance == pytest.approx(np.linalg.norm(point - START), abs=0.05)


def test_start_prefixes_join_through_free_space(roadmap) -> None:
    for root in start_prefixes(roadmap, START):
        connector = root.parts[0]
        assert np.array_equal(connector[0], START)
        assert roadmap.segment_is_free(connector[0], connector[-1])


def test_in_the_open_the_join_is_the_nearest_point(roadmap) -> None:
    xy = np.array([6.0, 2.0])
    assert roadmap.nearest_joinable_pathlet(xy) == roadmap.nearest_pathlet(xy)
