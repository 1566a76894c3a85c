"""Hypothesis properties of the roadmap on the built-in map and on a synthetic two-room map."""

from __future__ import annotations

import itertools

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from factorgraph_nl.world.maps import OccupancyMap, load_map
from factorgraph_nl.world.roadmap import Roadmap, build_roadmap


def _two_rooms() -> OccupancyMap:
    """Two 5 x 5 m rooms joined by a 0.8 m door, at 0.05 m/px, with a pillar in one room."""
    resolution = 0.05
    x = (np.arange(240) + 0.5) * resolution
    y = (np.arange(120) + 0.5) * resolution
    grid = np.full((120, 240), 100, dtype=np.int8)
    for xmin, xmax, ymin, ymax in [
        (0.5, 5.9, 0.5, 5.5),
        (6.1, 11.5, 0.5, 5.5),
        (5.8, 6.2, 2.6, 3.4),
    ]:
        grid[np.ix_((y > ymin) & (y < ymax), (x > xmin) & (x < xmax))] = 0
    grid[np.ix_((y > 2.5) & (y < 3.5), (x > 8.5) & (x < 9.5))] = 100
    return OccupancyMap.from_array(grid, resolution=resolution, name="two-rooms")


ROADMAPS: dict[str, Roadmap] = {}


def roadmap_named(name: str) -> Roadmap:
    # built once per module: a willow build takes a fraction of a second, but not 40 times
    if name not in ROADMAPS:
        ROADMAPS[name] = build_roadmap(load_map("willow") if name == "willow" else _two_rooms())
    return ROADMAPS[name]


NAMES = st.sampled_from(["willow", "two-rooms"])


def _assert_segments_free(roadmap: Roadmap, polyline: np.ndarray) -> None:
    # an independent check: dense sampling every centimetre, against the inflated mask
    for a, b in itertools.pairwise(polyline):
        count = max(2, int(np.linalg.norm(b - a) / 0.01) + 2)
        samples = a + np.linspace(0.0, 1.0, count)[:, None] * (b - a)
        cells = roadmap.map.world_to_cell(samples)
        assert roadmap.free_mask[cells[:, 0], cells[:, 1]].all(), f"{a} -> {b} leaves free space"


@pytest.mark.parametrize("name", ["willow", "two-rooms"])
def test_roadmap_is_connected_and_every_pathlet_is_in_free_space(name: str) -> None:
    roadmap = roadmap_named(name)
    assert nx.is_connected(roadmap.graph)
    for pathlet in roadmap.pathlets:
        _assert_segments_free(roadmap, pathlet.polyline)


@settings(max_examples=60, deadline=None)
@given(name=NAMES, pathlet_pick=st.integers(0, 10**6), fraction=st.floats(0.0, 1.0))
def test_any_point_along_a_pathlet_is_free(name: str, pathlet_pick: int, fraction: float) -> None:
    roadmap = roadmap_named(name)
    pathlet = roadmap.pathlets[pathlet_pick % len(roadmap.pathlets)]
    steps = np.linalg.norm(np.diff(pathlet.polyline, axis=0), axis=1)
    cumulative = np.concatenate([[0.0], np.cumsum(steps)])
    at = fraction * cumulative[-1]
    point = np.array([np.interp(at, cumulative, pathlet.polyline[:, k]) for k in (0, 1)])
    assert roadmap.is_free(point)
    assert pathlet.clearance >= roadmap.robot_radius - roadmap.map.resolution


@settings(max_examples=40, deadline=None)
@given(name=NAMES, start_pick=st.integers(0, 10**9), goal_pick=st.integers(0, 10**9))
def test_routes_between_free_points_are_collision_free(
    name: str, start_pick: int, goal_pick: int
) -> None:
    roadmap = roadmap_named(name)
    cells = np.argwhere(roadmap.reachable)
    start = roadmap.map.cell_to_world(cells[start_pick % len(cells)])
    goal = roadmap.map.cell_to_world(cells[goal_pick % len(cells)])
    path = roadmap.route(start, goal)
    assert path.ndim == 2 and path.shape[1] == 2
    np.testing.assert_array_equal(path[0], start)
    np.testing.assert_array_equal(path[-1], goal)
    _assert_segments_free(roadmap, path)
    # a route is never shorter than the straight line
    length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
    assert length >= np.linalg.norm(goal - start) - 1e-9


@settings(max_examples=40, deadline=None)
@given(name=NAMES, x=st.floats(0.0, 1.0), y=st.floats(0.0, 1.0))
def test_nearest_pathlet_is_no_farther_than_any_pathlet_vertex(
    name: str, x: float, y: float
) -> None:
    roadmap = roadmap_named(name)
    xmin, xmax, ymin, ymax = roadmap.map.extent()
    point = np.array([xmin + x * (xmax - xmin), ymin + y * (ymax - ymin)])
    pathlet_id, distance, position = roadmap.nearest_pathlet(point)
    vertices = np.vstack([p.polyline for p in roadmap.pathlets])
    assert distance <= np.linalg.norm(vertices - point, axis=1).min() + 1e-9
    assert 0.0 <= position <= roadmap.pathlets[pathlet_id].length + 1e-9
    node = roadmap.nearest_node(point)
    node_distances = np.linalg.norm(roadmap.nodes_xy() - point, axis=1)
    assert np.linalg.norm(roadmap.node_xy(node) - point) == pytest.approx(node_distances.min())
