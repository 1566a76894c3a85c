"""Line of sight: checked against a plain-Python exact cell traversal (integer arithmetic).

The reference walks the cells that the segment between two cell centres passes through
(Amanatides-Woo), comparing crossing parameters exactly as integer cross-products; at an exact
corner it passes between the two side cells unless both block. Endpoint cells never block.
"""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.world.maps import FREE, OCCUPIED, UNKNOWN, OccupancyMap, load_map
from factorgraph_nl.world.visibility import Visibility


def reference_visible(
    blocked: list[list[bool]], a_rc: tuple[int, int], b_rc: tuple[int, int]
) -> bool:
    (ar, ac), (br, bc) = (int(v) for v in a_rc), (int(v) for v in b_rc)
    dx, dy = bc - ac, br - ar
    step_x, step_y = (dx > 0) - (dx < 0), (dy > 0) - (dy < 0)
    # In half-cell units the segment starts at a centre, so the first boundary is 1 away in
    # each axis and the next ones 2 further; compare n_x / |2dx| with n_y / |2dy| exactly.
    next_x, next_y = 1, 1
    col, row = ac, ar
    while (row, col) != (br, bc):
        if dy == 0:
            x_first, y_first = True, False
        elif dx == 0:
            x_first, y_first = False, True
        else:
            left, right = next_x * abs(dy), next_y * abs(dx)
            x_first, y_first = left <= right, right <= left
        if x_first and y_first:  # exactly through a corner
            if blocked[row][col + step_x] and blocked[row + step_y][col]:
                return False
            col, row = col + step_x, row + step_y
            next_x, next_y = next_x + 2, next_y + 2
        elif x_first:
            col, next_x = col + step_x, next_x + 2
        else:
            row, next_y = row + step_y, next_y + 2
        if (row, col) != (br, bc) and blocked[row][col]:
            return False
    return True


def _synthetic_grid() -> np.ndarray:
    """60 x 80 cells: walls with doors, an 8-connected diagonal wall, unknown blobs, pillars."""
    grid = np.full((60, 80), FREE, dtype=np.int8)
    grid[0, :] = grid[-1, :] = OCCUPIED
    grid[:, 0] = grid[:, -1] = OCCUPIED
    grid[30, 5:70] = OCCUPIED
    grid[30, 20:23] = FREE  # a door
    grid[5:55, 40] = OCCUPIED
    grid[12:15, 40] = FREE
    for i in range(25):  # a diagonal wall of cells touching only at corners
        grid[33 + i, 50 + i] = OCCUPIED
    grid[8:12, 8:12] = UNKNOWN
    rng = np.random.default_rng(7)
    pillars = rng.integers(1, [59, 79], size=(40, 2))
    grid[pillars[:, 0], pillars[:, 1]] = OCCUPIED
    return grid


@pytest.fixture(scope="module")
def synthetic() -> tuple[OccupancyMap, Visibility, list[list[bool]]]:
    occupancy_map = OccupancyMap.from_array(
        _synthetic_grid(), resolution=0.1, origin=(1.0, -2.0, 0)
    )
    return occupancy_map, Visibility(occupancy_map), (occupancy_map.grid != FREE).tolist()


@pytest.fixture(scope="module")
def willow() -> tuple[OccupancyMap, Visibility, list[list[bool]]]:
    occupancy_map = load_map("willow")
    return occupancy_map, Visibility(occupancy_map), (occupancy_map.grid != FREE).tolist()


def _random_cells(occupancy_map: OccupancyMap, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    rows, cols = occupancy_map.shape
    return np.stack([rng.integers(0, rows, n), rng.integers(0, cols, n)], axis=1)


def _near(cells: np.ndarray, occupancy_map: OccupancyMap, spread: int, seed: int) -> np.ndarray:
    # short pairs: most long random pairs are trivially blocked
    rng = np.random.default_rng(seed)
    moved = cells + rng.integers(-spread, spread + 1, cells.shape)
    return np.clip(moved, 0, np.array(occupancy_map.shape) - 1)


def _agreement(occupancy_map, visibility, blocked, a_cells, b_cells) -> tuple[float, np.ndarray]:
    got = visibility.is_visible(
        occupancy_map.cell_to_world(a_cells), occupancy_map.cell_to_world(b_cells)
    )
    want = np.array(
        [reference_visible(blocked, a, b) for a, b in zip(a_cells, b_cells, strict=True)]
    )
    return float(np.mean(got == want)), want


@pytest.mark.parametrize("name", ["synthetic", "willow"])
def test_pair_walk_agrees_with_the_exact_reference(name, request) -> None:
    occupancy_map, visibility, blocked = request.getfixturevalue(name)
    a = _random_cells(occupancy_map, 1500, seed=1)
    b = np.vstack([_random_cells(occupancy_map, 750, seed=2), _near(a[750:], occupancy_map, 30, 3)])
    agreement, want = _agreement(occupancy_map, visibility, blocked, a, b)
    assert agreement >= 0.99
    assert 0.05 < want.mean() < 0.95  # the sample holds both answers


@pytest.mark.parametrize("name", ["synthetic", "willow"])
def test_visibility_maps_agree_with_the_exact_reference(name, request) -> None:
    occupancy_map, visibility, blocked = request.getfixturevalue(name)
    free = np.argwhere(occupancy_map.free)
    rng = np.random.default_rng(11)
    targets = free[rng.choice(len(free), 3, replace=False)]
    checked = agreed = 0
    for target in targets:
        seen = visibility.visible_from(occupancy_map.cell_to_world(target))
        cells = np.vstack(
            [
                _random_cells(occupancy_map, 300, seed=int(target[0])),
                _near(np.tile(target, (300, 1)), occupancy_map, 40, 5),
            ]
        )
        for cell in cells:
            checked += 1
            agreed += bool(seen[cell[0], cell[1]]) == reference_visible(blocked, cell, target)
    assert agreed / checked >= 0.99


def test_one_target_and_per_row_targets_agree(willow) -> None:
    occupancy_map, visibility, _ = willow
    free = np.argwhere(occupancy_map.free)
    rng = np.random.default_rng(3)
    target = occupancy_map.cell_to_world(free[rng.integers(len(free))])
    points = occupancy_map.cell_to_world(free[rng.choice(len(free), 4000)])
    one = visibility.is_visible(points, target)
    per_row = visibility.is_visible(points, np.tile(target, (len(points), 1)))
    assert np.mean(one == per_row) >= 0.99


def test_hand_cases_on_a_tiny_grid() -> None:
    grid = np.zeros((5, 5), dtype=np.int8)
    grid[1, 2] = OCCUPIED
    grid[2, 1] = OCCUPIED  # with (1, 2): a closed diagonal corner between (1,1) and (2,2)
    grid[3, 3] = UNKNOWN
    vis = Visibility(OccupancyMap.from_array(grid, resolution=1.0))

    def sees(a_rc, b_rc) -> bool:
        a = np.array([[a_rc[1] + 0.5, a_rc[0] + 0.5]])
        b = np.array([[b_rc[1] + 0.5, b_rc[0] + 0.5]])
        return bool(vis.is_visible(a, b)[0])

    assert not sees((1, 1), (2, 2))  # through the closed corner
    assert not sees((0, 0), (4, 4))  # the diagonal also meets the unknown cell (3, 3)
    assert sees((0, 4), (4, 0))  # the other diagonal touches nothing
    assert sees((1, 2), (0, 2))  # an occupied endpoint cell does not block itself
    assert not sees((0, 2), (2, 2))  # (1, 2) is in between
    assert sees((3, 3), (4, 4))  # unknown endpoint, neighbours


def test_a_lone_corner_does_not_block() -> None:
    grid = np.zeros((3, 3), dtype=np.int8)
    grid[1, 0] = OCCUPIED  # only one of the two cells beside the (0,0)-(1,1) corner
    vis = Visibility(OccupancyMap.from_array(grid, resolution=1.0))
    assert vis.is_visible(np.array([[0.5, 0.5]]), np.array([[1.5, 1.5]])).tolist() == [True]
    assert bool(vis.visible_from(np.array([1.5, 1.5]))[0, 0])


def test_off_map_points_see_nothing_and_bad_shapes_are_refused() -> None:
    vis = Visibility(OccupancyMap.from_array(np.zeros((4, 4), dtype=np.int8), resolution=1.0))
    points = np.array([[0.5, 0.5], [-1.0, 0.5], [9.0, 9.0]])
    assert vis.is_visible(points, np.array([3.5, 3.5])).tolist() == [True, False, False]
    assert vis.is_visible(points, np.array([40.0, 3.5])).tolist() == [False, False, False]
    with pytest.raises(ValueError, match="off the map"):
        vis.visible_from(np.array([-0.5, 0.0]))
    with pytest.raises(ValueError, match="give"):
        vis.is_visible(points, np.zeros((2, 2)))


def test_maps_are_cached_per_target_cell_and_read_only() -> None:
    vis = Visibility(
        OccupancyMap.from_array(np.zeros((6, 6), dtype=np.int8), resolution=0.5), max_cached_maps=2
    )
    first = vis.visible_from(np.array([1.1, 1.1]))
    assert vis.visible_from(np.array([1.4, 1.2])) is first  # same cell (2, 2)
    assert not first.flags.writeable
    vis.visible_from(np.array([0.1, 0.1]))
    vis.visible_from(np.array([2.9, 2.9]))  # evicts the least recently used, (2, 2)
    assert vis.visible_from(np.array([1.1, 1.1])) is not first
    assert first.all()  # an empty room: everything is visible


def test_cached_pair_answers_equal_fresh_walks(synthetic) -> None:
    occupancy_map, _, blocked = synthetic
    a = _random_cells(occupancy_map, 600, seed=11)
    b = _near(a, occupancy_map, 25, seed=12)
    a_xy, b_xy = occupancy_map.cell_to_world(a), occupancy_map.cell_to_world(b)
    cached = Visibility(occupancy_map)
    first = cached.is_visible(a_xy[:400], b_xy[:400])  # fills the cache with 400 pairs
    # a batch mixing cached pairs, repeats and new pairs, in another order
    order = np.random.default_rng(13).permutation(np.r_[np.arange(600), np.arange(200)])
    mixed = cached.is_visible(a_xy[order], b_xy[order])
    want = np.array([reference_visible(blocked, p, q) for p, q in zip(a, b, strict=True)])
    fresh = Visibility(occupancy_map, max_cached_pairs=0).is_visible(a_xy, b_xy)
    assert np.array_equal(mixed, fresh[order])
    assert np.array_equal(first, fresh[:400])
    assert np.mean(fresh == want) >= 0.99


@pytest.mark.parametrize("name", ["synthetic", "willow"])
def test_skipping_through_free_rings_gives_the_full_walk(name, request) -> None:
    from factorgraph_nl.world.visibility import _free_rings, _segments_clear

    occupancy_map, visibility, _ = request.getfixturevalue(name)
    padded = visibility._blocked
    a = _random_cells(occupancy_map, 3000, seed=21)
    b = np.vstack(
        [_random_cells(occupancy_map, 1500, seed=22), _near(a[1500:], occupancy_map, 30, 23)]
    )
    # padded (x=col, y=row) cell-centre coordinates, as the pair walk uses them
    start, end = a[:, ::-1] + 1.5, b[:, ::-1] + 1.5
    full = _segments_clear(padded, start, end)
    skipping = _segments_clear(padded, start, end, _free_rings(padded))
    np.testing.assert_array_equal(skipping, full)
    assert 0.05 < full.mean() < 0.95


def test_free_rings_count_the_free_cells_around() -> None:
    from factorgraph_nl.world.visibility import _free_rings

    blocked = np.zeros((7, 7), dtype=bool)
    blocked[0, 0] = True
    rings = _free_rings(blocked).reshape(7, 7)
    # Chebyshev distance to the blocker, minus one: the blocker -1, its neighbours 0, ...
    assert rings[0, 0] == -1 and rings[1, 1] == 0 and rings[0, 3] == 2 and rings[6, 6] == 5
