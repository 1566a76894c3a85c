"""The topological roadmap (paper Fig. 4): hand-made maps of known topology, and real maps."""

from __future__ import annotations

import itertools

import networkx as nx
import numpy as np
import pytest

from factorgraph_nl.errors import MapError, PlacesError
from factorgraph_nl.fileio.shared_data import shared_data_dir
from factorgraph_nl.world.maps import OccupancyMap, load_map
from factorgraph_nl.world.roadmap import Roadmap, build_roadmap

_DATA = shared_data_dir()
SHARED = _DATA.parent if _DATA is not None else None
needs_shared = pytest.mark.skipif(SHARED is None, reason="../shared (or $FGNL_SHARED) is absent")


def grid_from_boxes(
    size: tuple[float, float], resolution: float, boxes: list[tuple[float, float, float, float]]
) -> OccupancyMap:
    """Occupied everywhere except the given (xmin, xmax, ymin, ymax) boxes, by cell centre."""
    cols, rows = round(size[0] / resolution), round(size[1] / resolution)
    x = (np.arange(cols) + 0.5) * resolution
    y = (np.arange(rows) + 0.5) * resolution
    grid = np.full((rows, cols), 100, dtype=np.int8)
    for xmin, xmax, ymin, ymax in boxes:
        inside_x = (x > xmin) & (x < xmax)
        inside_y = (y > ymin) & (y < ymax)
        grid[np.ix_(inside_y, inside_x)] = 0
    return OccupancyMap.from_array(grid, resolution=resolution)


def two_rooms(resolution: float, door: float) -> OccupancyMap:
    """Rooms x in (0.5, 5.9) and (6.1, 11.5), y in (0.5, 5.5); a door of the given width at y=3."""
    half = door / 2
    return grid_from_boxes(
        (12.0, 6.0),
        resolution,
        [(0.5, 5.9, 0.5, 5.5), (6.1, 11.5, 0.5, 5.5), (5.8, 6.2, 3.0 - half, 3.0 + half)],
    )


def assert_polyline_free(roadmap: Roadmap, polyline: np.ndarray) -> None:
    for a, b in itertools.pairwise(polyline):
        t = np.linspace(0.0, 1.0, max(2, int(np.linalg.norm(b - a) / 0.01) + 2))
        samples = a + t[:, None] * (b - a)
        assert roadmap.is_free(samples).all(), f"segment {a} -> {b} leaves free space"


@pytest.mark.parametrize("resolution", [0.1, 0.05])
def test_a_0_8_m_door_connects_two_rooms(resolution: float) -> None:
    roadmap = build_roadmap(two_rooms(resolution, door=0.8))
    assert nx.is_connected(roadmap.graph)
    assert roadmap.dropped == ()
    xs = np.vstack([p.polyline for p in roadmap.pathlets])[:, 0]
    assert xs.min() < 4.0 and xs.max() > 8.0  # the roadmap reaches into both rooms
    path = roadmap.route([2.0, 2.0], [10.0, 4.5])
    assert path[0].tolist() == [2.0, 2.0] and path[-1].tolist() == [10.0, 4.5]
    assert_polyline_free(roadmap, path)
    # it must pass through the door: where it crosses x = 6, y lies inside the opening
    crossing = np.flatnonzero(np.diff(np.sign(path[:, 0] - 6.0)) != 0)
    assert len(crossing) == 1
    a, b = path[crossing[0]], path[crossing[0] + 1]
    y_at_wall = a[1] + (6.0 - a[0]) * (b[1] - a[1]) / (b[0] - a[0])
    assert 2.6 < y_at_wall < 3.4


def test_a_0_5_m_door_is_too_narrow_and_the_smaller_part_is_reported() -> None:
    occupancy_map = grid_from_boxes(
        (12.0, 6.0), 0.1, [(0.5, 7.9, 0.5, 5.5), (8.1, 11.5, 0.5, 5.5), (7.8, 8.2, 2.75, 3.25)]
    )
    roadmap = build_roadmap(occupancy_map)
    assert nx.is_connected(roadmap.graph)
    xs = np.vstack([p.polyline for p in roadmap.pathlets])[:, 0]
    assert xs.max() < 7.9  # only the bigger room is kept
    assert len(roadmap.dropped) == 1
    assert 8.1 < roadmap.dropped[0].xy[0] < 11.5
    assert "dropped 1 roadmap component" in roadmap.summary()
    assert not roadmap.reachable[30, 100] and roadmap.free_mask[30, 100]


def test_inflation_is_centre_to_centre_euclidean() -> None:
    # a 0.8 m gap at 0.1 m/px has free cell centres 0.05 .. 0.75 m from its left edge; cells
    # whose centre is >= 0.3 m from both walls' cell centres are 0.35, 0.45 m... -> 4 cells
    roadmap = build_roadmap(two_rooms(0.1, door=0.8))
    door_column = 60  # x = 6.05, inside the wall
    assert roadmap.free_mask[:, door_column].sum() == 4
    assert roadmap.is_free(np.array([6.0, 3.0])) and not roadmap.is_free(np.array([6.0, 2.7]))


def test_plus_corridor_has_one_junction_and_four_ends() -> None:
    occupancy_map = grid_from_boxes((5.0, 5.0), 0.1, [(0.2, 4.8, 2.0, 3.0), (2.0, 3.0, 0.2, 4.8)])
    roadmap = build_roadmap(occupancy_map)
    degrees = sorted(d for _, d in roadmap.graph.degree())
    assert degrees == [1, 1, 1, 1, 4]
    kinds = nx.get_node_attributes(roadmap.graph, "kind")
    centre = max(roadmap.graph.nodes, key=roadmap.graph.degree)
    assert kinds[centre] == "junction"
    assert np.linalg.norm(roadmap.node_xy(centre) - [2.5, 2.5]) < 0.15
    # each arm runs from the centre to about 0.5 m (0.2 m wall + 0.3 m robot) from the tip
    for pathlet in roadmap.pathlets:
        assert 1.5 < pathlet.length <= 2.05
        assert pathlet.clearance >= 0.3 - 1e-9
    assert roadmap.nearest_node(np.array([0.3, 2.5])) != centre
    assert roadmap.graph.degree(roadmap.nearest_node(np.array([2.6, 2.4]))) == 4


def test_ring_corridor_is_one_self_loop() -> None:
    # a square ring corridor 1 m wide whose centre line is the square (1, 1)-(5, 5)
    occupancy_map = grid_from_boxes(
        (6.0, 6.0),
        0.1,
        [(0.5, 5.5, 0.5, 1.5), (0.5, 5.5, 4.5, 5.5), (0.5, 1.5, 0.5, 5.5), (4.5, 5.5, 0.5, 5.5)],
    )
    roadmap = build_roadmap(occupancy_map)
    assert roadmap.graph.number_of_nodes() == 1
    (pathlet,) = roadmap.pathlets
    assert pathlet.u == pathlet.v
    assert 14.0 < pathlet.length < 16.5  # the centre line is 16 m; corners are cut
    assert_polyline_free(roadmap, pathlet.polyline)


def test_pillar_in_a_hall_makes_a_cycle() -> None:
    hall = grid_from_boxes((8.0, 6.0), 0.1, [(0.5, 7.5, 0.5, 5.5)])
    grid = hall.grid.copy()
    grid[27:33, 37:43] = 100  # a 0.6 m pillar in the middle
    roadmap = build_roadmap(OccupancyMap.from_array(grid, resolution=0.1))
    assert nx.is_connected(roadmap.graph)
    cycles = roadmap.graph.number_of_edges() - roadmap.graph.number_of_nodes() + 1
    assert cycles == 1


def test_short_alcove_is_pruned_long_side_corridor_is_kept() -> None:
    corridor = (0.2, 9.8, 2.0, 3.0)
    alcove = grid_from_boxes((10.0, 6.0), 0.1, [corridor, (3.0, 4.0, 2.5, 3.6)])
    side = grid_from_boxes((10.0, 6.0), 0.1, [corridor, (6.0, 7.0, 2.5, 5.8)])
    assert sorted(d for _, d in build_roadmap(alcove).graph.degree()) == [1, 1]
    assert sorted(d for _, d in build_roadmap(side).graph.degree()) == [1, 1, 1, 3]
    # a shorter threshold keeps even a 0.6 m alcove as a spur
    assert len(build_roadmap(side, min_spur_length=0.2).pathlets) == 3


def test_no_free_space_after_inflation_is_a_map_error() -> None:
    narrow = grid_from_boxes((5.0, 2.0), 0.1, [(0.2, 4.8, 0.8, 1.2)])  # 0.4 m wide
    with pytest.raises(MapError, match="no free space is left after inflating") as info:
        build_roadmap(narrow)
    assert "fix: use a smaller robot radius" in str(info.value)
    assert len(build_roadmap(narrow, robot_radius=0.1).pathlets) >= 1


def test_pathlets_and_graph_agree() -> None:
    roadmap = build_roadmap(two_rooms(0.1, door=0.8))
    for pathlet in roadmap.pathlets:
        assert roadmap.graph.edges[pathlet.u, pathlet.v, pathlet.id]["pathlet"] is pathlet
        np.testing.assert_allclose(pathlet.polyline[0], roadmap.node_xy(pathlet.u))
        np.testing.assert_allclose(pathlet.polyline[-1], roadmap.node_xy(pathlet.v))
        steps = np.linalg.norm(np.diff(pathlet.polyline, axis=0), axis=1)
        assert pathlet.length == pytest.approx(steps.sum())
        assert len(pathlet.polyline) >= 2
        assert_polyline_free(roadmap, pathlet.polyline)
    assert [p.id for p in roadmap.pathlets] == list(range(len(roadmap.pathlets)))
    for node, kind in nx.get_node_attributes(roadmap.graph, "kind").items():
        assert (kind == "end") == (roadmap.graph.degree(node) == 1)
    assert roadmap.nodes_xy().shape == (roadmap.graph.number_of_nodes(), 2)


def test_nearest_pathlet_distance_and_position() -> None:
    occupancy_map = grid_from_boxes((10.0, 4.0), 0.1, [(0.2, 9.8, 1.5, 2.5)])
    roadmap = build_roadmap(occupancy_map)
    (pathlet,) = roadmap.pathlets
    y_line = pathlet.polyline[:, 1].mean()
    pathlet_id, distance, position = roadmap.nearest_pathlet(np.array([5.0, y_line + 0.4]))
    assert pathlet_id == 0
    assert distance == pytest.approx(0.4, abs=0.03)
    # the point at that arc position lies on the line next to x = 5
    cumulative = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(pathlet.polyline, axis=0), axis=1))]
    )
    at = [np.interp(position, cumulative, pathlet.polyline[:, k]) for k in (0, 1)]
    assert at[0] == pytest.approx(5.0, abs=0.05)
    assert abs(at[1] - y_line) < 0.1


def test_route_straight_when_visible_and_around_corners_otherwise() -> None:
    occupancy_map = grid_from_boxes((5.0, 5.0), 0.1, [(0.2, 4.8, 2.0, 3.0), (2.0, 3.0, 0.2, 4.8)])
    roadmap = build_roadmap(occupancy_map)
    assert roadmap.route([0.6, 2.5], [4.4, 2.5]).tolist() == [[0.6, 2.5], [4.4, 2.5]]
    path = roadmap.route([0.6, 2.5], [2.5, 4.4])
    assert len(path) >= 3
    assert_polyline_free(roadmap, path)
    length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
    assert 1.9 * np.sqrt(2) < length < 1.9 * 2 + 0.1  # between the diagonal and the L


def test_route_from_a_point_touching_a_wall_and_outside_the_map() -> None:
    roadmap = build_roadmap(two_rooms(0.1, door=0.8))
    path = roadmap.route([0.6, 0.6], [10.0, 3.0])  # 0.1 m from the walls: not free
    assert path[0].tolist() == [0.6, 0.6]
    assert roadmap.reachable[
        roadmap.map.world_to_cell(path[1])[0], roadmap.map.world_to_cell(path[1])[1]
    ]
    assert_polyline_free(roadmap, path[1:])
    with pytest.raises(MapError, match="route goal is outside the map"):
        roadmap.route([2.0, 2.0], [20.0, 3.0])


class Box:
    """A duck-typed place: an axis-aligned rectangle."""

    def __init__(self, xmin: float, xmax: float, ymin: float, ymax: float, centroid=None) -> None:
        self.bounds = (xmin, xmax, ymin, ymax)
        self.polygon = np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]])
        self.centroid = np.array(centroid) if centroid is not None else self.polygon.mean(axis=0)
        self.name = "box"

    def contains(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=float)
        xmin, xmax, ymin, ymax = self.bounds
        return (
            (xy[..., 0] >= xmin)
            & (xy[..., 0] <= xmax)
            & (xy[..., 1] >= ymin)
            & (xy[..., 1] <= ymax)
        )


def test_free_point_in_a_place() -> None:
    roadmap = build_roadmap(two_rooms(0.1, door=0.8))
    room = Box(6.1, 11.5, 0.5, 5.5)
    assert roadmap.free_point_in(room).tolist() == [8.8, 3.0]  # the centroid fits
    # centroid (6.0, 1.5) in the dividing wall: the best-clearance free point inside is chosen;
    # by hand, cells at x = 5.05 or 6.95 are 0.9 m (9 cells) from the wall's cell centres at
    # x = 5.95 / 6.05 and more than that from the outer walls
    straddling = Box(5.0, 7.0, 1.0, 2.0)
    point = roadmap.free_point_in(straddling)
    assert straddling.contains(point) and roadmap.is_free(point)
    assert abs(point[0] - 6.0) == pytest.approx(0.95)
    assert roadmap.clearance_at(point) == pytest.approx(0.9)
    with pytest.raises(PlacesError, match="no free point the robot can reach"):
        roadmap.free_point_in(Box(5.85, 6.15, 0.6, 1.0))


def test_robot_radius_is_recorded_and_bad_radius_rejected() -> None:
    occupancy_map = two_rooms(0.1, door=0.8)
    assert build_roadmap(occupancy_map, robot_radius=0.2).robot_radius == 0.2
    with pytest.raises(MapError, match="robot radius"):
        build_roadmap(occupancy_map, robot_radius=-1.0)


@pytest.fixture(scope="module")
def willow() -> Roadmap:
    return build_roadmap(load_map("willow"))


def test_willow_looks_like_an_office(willow: Roadmap) -> None:
    assert nx.is_connected(willow.graph)
    kinds = list(nx.get_node_attributes(willow.graph, "kind").values())
    assert kinds.count("junction") >= 80 and kinds.count("end") >= 50  # corridors and rooms
    assert len(willow.pathlets) >= 150
    # the long west corridor runs north-south near x = 7 m: a route along it is nearly straight
    path = willow.route([7.2, 21.0], [7.2, 44.0])
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).sum() < 1.1 * 23.0
    for pathlet in willow.pathlets:
        assert_polyline_free(willow, pathlet.polyline)


REAL_MAPS = {
    "willow-full-stage": ("willow-full.DERIVED.yaml", 150),
    "willow-2010-turtlebot": ("willow-2010-02-18-0.10.yaml", 120),
    "tuw-freihaus-eg": ("map.yaml", 150),
    "aws-small-house": ("map.yaml", 15),
    "aws-bookstore": ("map.yaml", 30),
    "nav2-tb3-sandbox": ("tb3_sandbox.yaml", 8),
}


@needs_shared
@pytest.mark.parametrize("folder", sorted(REAL_MAPS))
def test_real_map_roadmaps(folder: str) -> None:
    yaml_name, min_pathlets = REAL_MAPS[folder]
    roadmap = build_roadmap(load_map(SHARED / "data" / folder / yaml_name))
    assert nx.is_connected(roadmap.graph)
    assert len(roadmap.pathlets) >= min_pathlets
    for pathlet in roadmap.pathlets:
        samples = np.vstack(
            [
                a + np.linspace(0, 1, 20)[:, None] * (b - a)
                for a, b in itertools.pairwise(pathlet.polyline)
            ]
        )
        assert roadmap.is_free(samples).all()


def test_a_rotated_map_gives_the_same_roadmap_rotated() -> None:
    plain = two_rooms(0.1, door=0.8)
    yaw = 0.5
    rotated = OccupancyMap.from_array(plain.grid, resolution=0.1, origin=(3.0, -1.0, yaw))
    flat, turned = build_roadmap(plain), build_roadmap(rotated)
    assert len(flat.pathlets) == len(turned.pathlets)
    # rotate the plain map's node positions by hand: R(yaw) @ xy + origin
    c, s = np.cos(yaw), np.sin(yaw)
    expected = flat.nodes_xy() @ np.array([[c, s], [-s, c]]) + [3.0, -1.0]
    np.testing.assert_allclose(turned.nodes_xy(), expected, atol=1e-9)
    start = rotated.cell_to_world(np.array([20, 20]))
    goal = rotated.cell_to_world(np.array([40, 100]))
    path = turned.route(start, goal)
    assert_polyline_free(turned, path)


def test_route_to_the_same_point_has_two_points() -> None:
    roadmap = build_roadmap(two_rooms(0.1, door=0.8))
    assert roadmap.route([2.0, 2.0], [2.0, 2.0]).tolist() == [[2.0, 2.0], [2.0, 2.0]]


def test_a_room_too_small_for_any_pathlet_is_a_map_error() -> None:
    square = grid_from_boxes((2.5, 2.5), 0.1, [(0.5, 2.0, 0.5, 2.0)])
    with pytest.raises(MapError, match="too small for a roadmap"):
        build_roadmap(square)


def test_route_refuses_points_the_roadmap_cannot_reach() -> None:
    occupancy_map = grid_from_boxes(
        (12.0, 6.0), 0.1, [(0.5, 7.9, 0.5, 5.5), (8.1, 11.5, 0.5, 5.5), (7.8, 8.2, 2.75, 3.25)]
    )
    roadmap = build_roadmap(occupancy_map)  # the 0.5 m door is too narrow: right room dropped
    with pytest.raises(MapError, match="route goal is in free space the roadmap does not reach"):
        roadmap.route([2.0, 2.0], [10.0, 3.0])
    # in the plus-shaped corridor, the robot's centre fits only within x, y in [2.35, 2.65]
    # on the arms (by hand: 0.3 m from the 1 m wide walls); (0.5, 0.5) is 1.85 m from that
    plus = build_roadmap(
        grid_from_boxes((5.0, 5.0), 0.1, [(0.2, 4.8, 2.0, 3.0), (2.0, 3.0, 0.2, 4.8)])
    )
    with pytest.raises(MapError, match="route start is in an obstacle"):
        plus.route([0.5, 0.5], [2.5, 2.5])
    path = plus.route([0.5, 2.05], [4.0, 2.5])  # 0.3 m off the reachable band: snapped onto it
    assert path[0].tolist() == [0.5, 2.05] and plus.is_free(path[1])
