"""A made-up hall with offices off it, for the route tests and examples.

The hall is 2 m wide (y 5-7 m, x 0.5-20 m); offices 3 m deep open off it through 0.9 m
doors in a 0.4 m wall: north of it at x = :data:`NORTH_DOORS`, south at
:data:`SOUTH_DOORS`.

Examples
--------
>>> hall_with_offices().shape
(130, 210)
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["NORTH_DOORS", "SOUTH_DOORS", "hall_with_offices", "offices_world"]

#: x (m) of the doors on the north side of the hall, and on the south side.
NORTH_DOORS = (4.0, 9.0, 14.0)
SOUTH_DOORS = (6.5, 11.5)


def hall_with_offices() -> Any:
    """The occupancy map of the hall and its offices (0.1 m cells).

    Examples
    --------
    >>> grid = hall_with_offices()
    >>> grid.is_free(np.array([[10.0, 6.0], [10.0, 7.2]])).tolist()  # the hall, its wall
    [True, False]
    """
    from factorgraph_nl.world.maps import OccupancyMap

    grid = np.full((130, 210), 100, dtype=np.int8)
    grid[50:70, 5:200] = 0  # the hall
    for x in NORTH_DOORS:
        c = round(x * 10)
        grid[74:104, c - 15 : c + 15] = 0  # the office
        grid[70:74, c - 4 : c + 5] = 0  # its door
    for x in SOUTH_DOORS:
        c = round(x * 10)
        grid[16:46, c - 15 : c + 15] = 0
        grid[46:50, c - 4 : c + 5] = 0
    return OccupancyMap.from_array(grid, resolution=0.1, name="offices")


_WORLD: list[Any] = []


def offices_world() -> Any:
    """The world of :func:`hall_with_offices` (built once per process).

    Examples
    --------
    >>> len(offices_world().roadmap.pathlets) > 5
    True
    """
    if not _WORLD:
        from factorgraph_nl.world import world_from_map

        _WORLD.append(world_from_map(hall_with_offices()))
    return _WORLD[0]
