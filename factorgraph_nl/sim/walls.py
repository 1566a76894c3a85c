"""The map's walls as polygons, for the people's local collision avoidance.

People walk the floor that the roadmap reaches: the map's free cells (with the small
unknown specks the roadmap counts as floor) in the connected pieces that hold a roadmap
node. Everything else is wall. Its outline is traced with
:func:`skimage.measure.find_contours` on a grid padded with wall (so every outline is
closed) and simplified with :func:`skimage.measure.approximate_polygon`.

The outline runs a little inside the wall cells (``_INTO_WALL``), not on their edges, so
that a door the robot fits through is wide enough for people too; a body may therefore reach
up to about half a cell (plus the simplification) into a wall cell, never its centre.

The winding matters: ORCA (:mod:`factorgraph_nl.sim.local_motion`) takes an obstacle as
its vertices counter-clockwise around the solid side. ``find_contours`` winds
counter-clockwise around the *low* cells (the floor) in (row, col) image coordinates, and
the map's rows grow with y, so in (x, y) the outline runs counter-clockwise around the walls
exactly as ``find_contours`` gives it. (Reversed, people are pushed into the walls and stick
to them.)
"""

from __future__ import annotations

import functools

import numpy as np
from scipy import ndimage

__all__ = ["signed_area", "walkable_floor", "wall_polygons"]

_TOLERANCE_CELLS = 1.0  # how far (in cells) a simplified outline may stray from the traced one
# The outline runs through wall cells this far from their floor-side edge towards their
# centre (0: on the edge; 0.5: through the centre). The roadmap lets the robot through a gap
# whose wall cells' centres are 2 x 0.3 m apart, which is only 0.5 m between their edges at
# 0.1 m cells; outlines on the cells' edges would close such doors to people (2 x 0.25 m plus
# the simplification).
_INTO_WALL = 0.4


def walkable_floor(occupancy_map: object, roadmap: object) -> np.ndarray:
    """Boolean grid: the floor people walk on (free cells connected to the roadmap).

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow")
    >>> floor = walkable_floor(world.map, world.roadmap)
    >>> floor.shape == world.map.shape, bool(floor.sum() <= world.map.free.sum() + 2000)
    (True, True)
    """
    from factorgraph_nl.world.skeleton import _fill_unknown_specks

    occupancy = occupancy_map
    speck_cells = max(1, round(0.1 / occupancy.resolution**2))
    free = _fill_unknown_specks(occupancy.grid, speck_cells)  # type: ignore[attr-defined]
    labels, _ = ndimage.label(free, structure=np.ones((3, 3), dtype=bool))
    nodes = np.asarray(roadmap.nodes_xy(), dtype=float)  # type: ignore[attr-defined]
    cells = occupancy.world_to_cell(nodes)  # type: ignore[attr-defined]
    rows, cols = free.shape
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < rows) & (cells[:, 1] >= 0) & (cells[:, 1] < cols)
    keep = np.unique(labels[cells[inside, 0], cells[inside, 1]])
    return np.isin(labels, keep[keep > 0])


def signed_area(polygon: np.ndarray) -> float:
    """Shoelace area of a closed polygon (m^2): positive when counter-clockwise.

    Examples
    --------
    >>> signed_area(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]))
    1.0
    """
    x, y = np.asarray(polygon, dtype=float).T
    return float(0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def wall_polygons(
    occupancy_map: object, roadmap: object, *, tolerance_cells: float = _TOLERANCE_CELLS
) -> tuple[np.ndarray, ...]:
    """The outlines of everything people cannot walk on, in metres, ORCA's winding.

    Each polygon is a read-only (K, 2) array without the closing vertex repeated; the tuple
    is cached per map and roadmap (the same object each time). The outline around
    a solid piece of wall runs counter-clockwise (positive :func:`signed_area`); the outer
    boundary of the floor (the wall that encloses it) comes out clockwise, which is what
    ORCA expects for an obstacle that agents are inside of.

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> from factorgraph_nl.world.roadmap import build_roadmap
    >>> grid = np.full((40, 60), 100, dtype=np.int8)
    >>> grid[2:38, 2:58] = 0                       # a 5.6 m x 3.6 m room ...
    >>> grid[15:25, 25:35] = 100                   # ... with a 1 m pillar in the middle
    >>> occupancy = OccupancyMap.from_array(grid, resolution=0.1)
    >>> walls = wall_polygons(occupancy, build_roadmap(occupancy))
    >>> [(len(p), round(signed_area(p), 1)) for p in walls]   # the room's wall, the pillar
    [(4, -20.1), (4, 0.8)]
    """
    return _cached_polygons(occupancy_map, roadmap, float(tolerance_cells))


@functools.lru_cache(maxsize=8)
def _cached_polygons(
    occupancy: object, roadmap: object, tolerance_cells: float
) -> tuple[np.ndarray, ...]:
    from skimage.measure import approximate_polygon, find_contours

    wall = np.pad(~walkable_floor(occupancy, roadmap), 1, constant_values=True).astype(float)
    polygons = []
    for contour in find_contours(wall, 0.5 + _INTO_WALL):
        outline = approximate_polygon(contour, tolerance=tolerance_cells)
        if len(outline) > 1 and np.allclose(outline[0], outline[-1]):
            outline = outline[:-1]
        if len(outline) < 2:
            continue
        # contour coordinates are (row, col) of the padded grid with cell centres on
        # integers: undo the padding and map cell coordinates to metres
        xy = occupancy.cell_to_world(outline - 1.0)  # type: ignore[attr-defined]
        xy.setflags(write=False)
        polygons.append(xy)
    return tuple(polygons)
