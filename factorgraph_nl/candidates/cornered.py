"""Whether a robot could run on from a pursuer once its plan ends: a dead end is a trap.

A plan is only so long. Against someone who walks at the robot wherever it goes, a plan that
ends deep in a dead end looks safe when the pursuer is still on the way at the horizon's end,
and the trap is sprung a few seconds later. :func:`escape_room` measures, for where the robot
ends and where the pursuer has got to then, how far the robot could still get from the
pursuer by running on along the roadmap without passing near them: the farthest point, in
metres of the pursuer's own walk, of the part of the roadmap the robot can reach once the
roadmap within ``block`` of the pursuer is taken away.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from factorgraph_nl.world.roadmap_points import RoadmapPoints, roadmap_points

__all__ = ["escape_room"]

#: Metres apart two places where a part of the roadmap meets the pursuer's zone must be for
#: that part to run round the pursuer (a loop past them) rather than end in a dead end.
WAY_ROUND = 2.0


def _rooms_from(graph: RoadmapPoints, points: np.ndarray, block: float) -> np.ndarray:
    """(U, points): the escape room of a robot at each point, for a pursuer at each of the
    roadmap points ``points``. Each row is kept with the graph: a chase comes back to the
    same points again and again."""
    known = graph.cache.setdefault("rooms", {})
    missing = [int(i) for i in np.unique(points) if (int(i), block) not in known]
    if missing:
        rows = _compute_rooms(graph, np.array(missing), block)
        for index, row in zip(missing, rows, strict=True):
            known[index, block] = row
    return np.stack([known[int(i), block] for i in points])


def _compute_rooms(graph: RoadmapPoints, starts: np.ndarray, block: float) -> np.ndarray:
    matrix = graph.matrix
    pursuers = graph.xy[starts]
    walks = dijkstra(matrix, indices=starts)  # one search for all
    walks = np.where(np.isfinite(walks), walks, 0.0)
    rooms = np.zeros_like(walks)
    n = len(graph.xy)
    row_of = np.repeat(np.arange(n), np.diff(matrix.indptr))
    for k, pursuer in enumerate(pursuers):
        free = np.ones(n, dtype=bool)
        free[graph.tree.query_ball_point(pursuer, block)] = False
        link = free[row_of] & free[matrix.indices]
        indptr = np.concatenate([[0], np.cumsum(np.bincount(row_of[link], minlength=n))])
        kept = csr_matrix((matrix.data[link], matrix.indices[link], indptr), shape=(n, n))
        _, label = connected_components(kept, directed=False)
        room = np.zeros(label.max() + 1)
        np.maximum.at(room, label, np.where(free, walks[k], 0.0))
        # Where each part of the roadmap meets the pursuer's zone: a part that meets it in
        # two places apart runs round the pursuer (a loop), and the robot can get past.
        meets = free[row_of] & ~free[matrix.indices]
        for part in np.unique(label[row_of[meets]]):
            edge = graph.xy[np.unique(row_of[meets][label[row_of[meets]] == part])]
            if len(edge) > 1 and np.ptp(edge, axis=0).max() > WAY_ROUND:
                room[part] = np.inf
        rooms[k] = np.where(free, room[label], 0.0)
    return rooms


def escape_room(
    roadmap: Any, robot_end: np.ndarray, pursuer_end: np.ndarray, *, block: float
) -> np.ndarray:
    """Per row, how far (m of the pursuer's walk) the robot could still get from the pursuer.

    ``robot_end`` and ``pursuer_end`` are (N, 2): where each plan leaves the robot and the
    pursuer. From the roadmap point nearest the robot, it may run on along the roadmap (cut
    into points about a metre apart, :mod:`~factorgraph_nl.world.roadmap_points`) through
    every point farther than ``block`` from the pursuer; the room is the farthest point it
    can so reach, measured along the roadmap from the pursuer, or infinite when that part of
    the roadmap meets the pursuer's zone in two places more than :data:`WAY_ROUND` apart (it
    runs round them: a loop the robot can keep going on). A robot within ``block`` of the
    pursuer has no room (0).

    Examples
    --------
    A corridor (x 1-19) with a dead-end branch north at x = 10 (up to y = 5): with the
    pursuer at the branch's mouth, a robot up the branch can get no farther than the
    branch's end, 3.2 m up from them; one in the corridor can run on to its west end,
    9.7 m along the roadmap from them.

    >>> from factorgraph_nl.testing import corridor_world
    >>> roadmap = corridor_world().roadmap
    >>> rooms = escape_room(roadmap, np.array([[10.0, 5.0], [4.0, 1.0]]),
    ...                     np.array([[10.0, 1.5], [10.0, 1.5]]), block=1.0)
    >>> [round(float(room), 1) for room in rooms]
    [3.2, 9.7]
    """
    graph = roadmap_points(roadmap)
    robot_end = np.asarray(robot_end, dtype=float).reshape(-1, 2)
    pursuer_end = np.asarray(pursuer_end, dtype=float).reshape(-1, 2)
    _, on = graph.tree.query(robot_end)
    # Each pursuer end is taken at the roadmap point nearest it (at most half a metre off
    # along the roadmap): a few dozen graph searches per re-plan, not one per plan.
    _, at = graph.tree.query(pursuer_end)
    points, inverse = np.unique(np.atleast_1d(at), return_inverse=True)
    rooms = _rooms_from(graph, points, block)
    return rooms[inverse.reshape(-1), on]
