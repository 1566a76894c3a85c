"""Relations to the robot's own sides: "the kitchen on your left", "the door on your right".

The side is the robot's, not the landmark's: a path's heading is the direction of its first
:data:`HEADING_RUN` metres, and the landmark is on its left when the landmark's centre lies
more than :data:`SIDE_MARGIN` to the left of that line (to the right for "on your right").
The path must also reach the landmark (end within :data:`REACH` of it): "take the room on
your left" goes there. These margins are the planner's own (docs/margins.md).
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import relation
from factorgraph_nl.models.relations._measure import measure
from factorgraph_nl.models.verbs._common import soft_at_least, soft_at_most
from factorgraph_nl.world.entities import Region

__all__ = ["HEADING_RUN", "REACH", "SIDE_MARGIN", "on_your_left", "on_your_right", "side_offset"]

#: Metres of path whose direction is the robot's heading.
HEADING_RUN = 1.0
#: Metres to one side of the heading line the landmark's centre must lie.
SIDE_MARGIN = 0.3
#: Metres from the landmark within which the path must end.
REACH = 0.5

_ROOM = Region(np.array([[3.0, 1.5], [5.0, 1.5], [5.0, 3.5], [3.0, 3.5]]))  # ahead, left
_TO_LEFT_ROOM = np.array([[[0.0, 0], [2, 0], [4, 0], [4, 2.5]]])
_TURN_BACK = np.array([[[5.0, 0], [3, 0], [4, 0], [4, 2.5]]])  # heading -x: the room is right


def side_offset(path: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Signed metres from each path's heading line to ``point`` (positive: on the left).

    Examples
    --------
    >>> side_offset(_TO_LEFT_ROOM, np.array([4.0, 2.5])).tolist()
    [2.5]
    """
    path = np.asarray(path, dtype=float)
    start = path[:, 0]
    run = np.linalg.norm(path - start[:, None], axis=-1)
    ahead = np.argmax(run >= HEADING_RUN, axis=1)
    ahead = np.where(run.max(axis=1) >= HEADING_RUN, ahead, path.shape[1] - 1)
    heading = path[np.arange(len(path)), ahead] - start
    heading /= np.maximum(np.linalg.norm(heading, axis=-1, keepdims=True), 1e-9)
    rel = np.asarray(point, float) - start
    return heading[:, 0] * rel[:, 1] - heading[:, 1] * rel[:, 0]


def _side(path: np.ndarray, landmark: Region, sign: float) -> np.ndarray:
    offset = sign * side_offset(path, landmark.centroid)
    return soft_at_least(offset, SIDE_MARGIN, 0.1) + soft_at_most(
        measure(path, landmark).end, REACH, 0.25
    )


@relation("on your left", aliases=("on the left", "to your left"))
def on_your_left(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The landmark lies left of the path's heading, and the path goes there.

    Examples
    --------
    >>> (on_your_left(np.concatenate([_TO_LEFT_ROOM, _TURN_BACK]), _ROOM) > -1).tolist()
    [True, False]
    """
    return _side(path, landmark, 1.0)


@relation("on your right", aliases=("on the right", "to your right"))
def on_your_right(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The landmark lies right of the path's heading, and the path goes there.

    Examples
    --------
    >>> (on_your_right(np.concatenate([_TO_LEFT_ROOM, _TURN_BACK]), _ROOM) > -1).tolist()
    [False, True]
    """
    return _side(path, landmark, -1.0)
