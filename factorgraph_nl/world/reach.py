"""Where the robot stands to be "at" an object: free space within arm's reach, in view.

Objects come from detections, and a refrigerator, copier or server rack is an obstacle to
the laser that saw it, so an object's own cell is often occupied or unknown. "Go to the
refrigerator" then means: the nearest free pose, with room for the robot, from which the
object is within arm's reach and nothing stands in between.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["REACH", "approach_point", "free_within_reach"]

#: Arm's reach (m): how close a free pose must be to an object to count as at it.
REACH = 1.0


def _disc_offsets(radius: float, step: float) -> np.ndarray:
    r = np.arange(-radius, radius + step / 2, step)
    grid = np.stack(np.meshgrid(r, r), axis=-1).reshape(-1, 2)
    return grid[np.hypot(grid[:, 0], grid[:, 1]) <= radius + 1e-9]


def free_within_reach(occupancy_map: Any, xy: np.ndarray, reach: float = REACH) -> bool:
    """Whether some free cell lies within ``reach`` metres of ``xy``.

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = np.zeros((10, 10)); grid[:, 5:] = 100  # free on the left half (x < 5 m)
    >>> m = OccupancyMap.from_array(grid, resolution=1.0)
    >>> free_within_reach(m, np.array([5.5, 5.0])), free_within_reach(m, np.array([8.5, 5.0]))
    (True, False)
    """
    step = min(float(occupancy_map.resolution), reach / 4)
    points = np.asarray(xy, dtype=np.float64).reshape(1, 2) + _disc_offsets(reach, step)
    return bool(np.any(occupancy_map.is_free(points)))


def approach_point(
    occupancy_map: Any,
    xy: np.ndarray,
    *,
    reach: float = REACH,
    clearance: float = 0.3,
) -> np.ndarray | None:
    """The free point nearest to the object at ``xy`` where the robot fits and sees it.

    Candidates lie within ``reach`` of the object; each must be free with ``clearance``
    metres around it (the robot's radius), and the line from it to the object must be
    free until it enters the obstacle the object is in, and stay in it (a free gap after
    the first blocked point means another wall stands in between). ``None`` when no
    candidate is left. An object on a free cell, with room around it, is its own
    approach point.

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = np.zeros((40, 40)); grid[:, 20:] = 100  # a wall from x = 2 m on (0.1 m cells)
    >>> m = OccupancyMap.from_array(grid, resolution=0.1)
    >>> point = approach_point(m, np.array([2.05, 2.0]))  # a fridge inside the wall
    >>> bool(m.is_free(point)), round(float(np.hypot(*(point - [2.05, 2.0]))), 1) <= 1.0
    (True, True)
    >>> approach_point(m, np.array([3.9, 2.0])) is None  # 1.9 m deep into the wall
    True
    """
    target = np.asarray(xy, dtype=np.float64).reshape(2)
    step = float(occupancy_map.resolution)
    candidates = target + _disc_offsets(reach, step)
    candidates = candidates[occupancy_map.is_free(candidates)]
    if len(candidates) == 0:
        return None
    angles = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    ring = clearance * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    roomy = occupancy_map.is_free(candidates[:, None, :] + ring[None, :, :]).all(axis=1)
    candidates = candidates[roomy]
    order = np.argsort(np.hypot(*(candidates - target).T), kind="stable")
    for point in candidates[order]:
        distance = float(np.hypot(*(target - point)))
        n = max(2, int(np.ceil(distance / (step / 2))) + 1)
        line = point + np.linspace(0.0, 1.0, n)[:, None] * (target - point)
        blocked = ~occupancy_map.is_free(line)
        if not blocked.any():
            return point
        first = int(np.argmax(blocked))
        if blocked[first:].all():  # the line enters one obstacle and ends in it: the object's
            return point
    return None
