"""Which points of a map a mover may occupy: inside the map and not in an OCCUPIED cell.

UNKNOWN cells count as passable, as they do for the roadmap (real maps have unknown patches
inside the building); a wall is what makes a state impossible. The priors
(:mod:`factorgraph_nl.models.prior`) and the candidate generators share this one test.
"""

from __future__ import annotations

import weakref

import numpy as np

__all__ = ["OCCUPIED_THRESHOLD", "axis_aligned_free", "not_occupied"]


def not_occupied(occupancy_map):
    """A test that points are inside the map and not in an OCCUPIED cell.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world
    >>> free = not_occupied(corridor_world().map)
    >>> free(np.array([[2.0, 1.0], [-50.0, 1.0]])).tolist()
    [True, False]

    UNKNOWN cells count as passable, as they do for the roadmap (real maps have unknown
    patches inside the building); a wall is what makes a state impossible.
    """
    grid = occupancy_map.grid
    origin = tuple(float(v) for v in occupancy_map.origin)
    if len(origin) == 3 and origin[2] == 0.0:
        return axis_aligned_free(grid, origin, float(occupancy_map.resolution))

    def free(xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=float)
        inside = np.asarray(occupancy_map.in_bounds(xy), dtype=bool)
        cells = occupancy_map.world_to_cell(xy)
        rows = np.clip(cells[..., 0], 0, grid.shape[0] - 1)
        cols = np.clip(cells[..., 1], 0, grid.shape[1] - 1)
        return inside & (grid[rows, cols] < OCCUPIED_THRESHOLD)

    return free


OCCUPIED_THRESHOLD = 65  # grid values at or above this are walls (OCCUPIED is 100)
_PASSABLE: dict[int, tuple[weakref.ref, np.ndarray]] = {}  # id(grid) -> (grid, bordered test)


def axis_aligned_free(grid: np.ndarray, origin: tuple, resolution: float):
    """The same test for a map without rotation, with no (..., 2) temporaries.

    Examples
    --------
    >>> grid = np.array([[0, 100]])  # one free cell, then a wall, 1 m each
    >>> free = axis_aligned_free(grid, (0.0, 0.0, 0.0), 1.0)
    >>> free(np.array([[0.5, 0.5], [1.5, 0.5], [9.0, 0.5]])).tolist()
    [True, False, False]

    ``world_to_cell`` computes ``floor((1 dx + 0 dy) / resolution)``, which is exactly
    ``floor(dx / resolution)``; cells off the grid land in a one-cell blocked border.
    """
    rows, cols = grid.shape
    known = _PASSABLE.get(id(grid))
    if known is not None and known[0]() is grid:
        passable = known[1]
    else:
        passable = np.zeros((rows + 2, cols + 2), dtype=bool)
        passable[1:-1, 1:-1] = grid < OCCUPIED_THRESHOLD
        for key in [k for k, (ref, _) in _PASSABLE.items() if ref() is None]:
            del _PASSABLE[key]
        _PASSABLE[id(grid)] = (weakref.ref(grid), passable)
    flat = passable.ravel()

    def free(xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=float)
        col = np.floor((xy[..., 0] - origin[0]) / resolution)
        row = np.floor((xy[..., 1] - origin[1]) / resolution)
        np.nan_to_num(col, copy=False, nan=-1.0)  # NaN is off the grid, as in world_to_cell
        np.nan_to_num(row, copy=False, nan=-1.0)
        np.clip(col, -1, cols, out=col)
        np.clip(row, -1, rows, out=row)
        index = (row.astype(np.int64) + 1) * (cols + 2) + (col.astype(np.int64) + 1)
        return flat[index]

    return free
