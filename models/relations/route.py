"""Relations about the way a path goes: past, through, by, along, across, around, down."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import relation
from factorgraph_nl.models.relations._measure import measure
from factorgraph_nl.models.verbs._common import soft_at_least, soft_at_most
from factorgraph_nl.world.entities import Region

_SQUARE = Region(np.array([[4.0, -1], [6, -1], [6, 1], [4, 1]]))
_STRAIGHT = np.array([[[0.0, 0], [3, 0], [5, 0], [7, 0], [10, 0]]])
_STOP = np.array([[[0.0, 0], [1, 0], [2, 0], [2.5, 0], [3, 0]]])
_BOTH = np.concatenate([_STRAIGHT, _STOP])
_AWAY = np.concatenate([_STRAIGHT, _STRAIGHT + np.array([0.0, 5.0])])  # the second runs 5 m off


@relation("past", aliases=("beyond", "after"))
def past(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path comes within 3 m of the landmark and ends at least 3 m beyond it.

    Examples
    --------
    >>> (past(_BOTH, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    beyond = np.einsum("nd,nd->n", path[:, -1] - landmark.centroid, path[:, 0] - landmark.centroid)
    return (
        soft_at_most(m.closest, 3.0, 0.5)
        + soft_at_least(m.end, 3.0, 0.5)
        + soft_at_most(beyond, 0.0, 1.0)
    )


def crossing(path: np.ndarray, landmark: Region) -> np.ndarray:
    """(N,): how far apart each path enters the landmark and last leaves it (0 for a path
    that never enters): across it, or back out. Where it crosses the edge is taken half way
    between the states either side (states are a second apart).

    Examples
    --------
    >>> back = np.array([[[0.0, 0], [3, 0], [5, 0], [3, 0.5], [0, 0.5]]])
    >>> crossing(np.concatenate([_STRAIGHT, back]), _SQUARE).round(2).tolist()
    [2.0, 0.25]
    """
    inside = landmark.contains(path)
    steps = inside.shape[1]
    first = inside.argmax(axis=1)
    last = steps - 1 - inside[:, ::-1].argmax(axis=1)
    rows = np.arange(len(path))
    before = 0.5 * (path[rows, np.maximum(first - 1, 0)] + path[rows, first])
    after = 0.5 * (path[rows, np.minimum(last + 1, steps - 1)] + path[rows, last])
    return np.where(inside.any(axis=1), np.linalg.norm(after - before, axis=-1), 0.0)


def narrow_width(landmark: Region) -> float:
    """The landmark's narrower side (m): of its bounding box, or a disc's diameter.

    Examples
    --------
    >>> narrow_width(_SQUARE), narrow_width(Region.disc((0.0, 0.0), 0.5))
    (2.0, 1.0)
    """
    if landmark.radius is not None:
        return 2.0 * float(landmark.radius)
    span = landmark.polygon.max(axis=0) - landmark.polygon.min(axis=0)
    return float(span.min())


@relation("through", aliases=("via", "between", "under"))
def through(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path starts outside the landmark, enters it and ends outside, having crossed it:
    it leaves at least 0.6 of the landmark's narrower side from where it came in (into the
    lobby and back out the same way is not through it).

    Examples
    --------
    >>> (through(_BOTH, _SQUARE) > -1).tolist()
    [True, False]
    >>> back = np.array([[[0.0, 0], [3, 0], [5, 0], [3, 0.5], [0, 0.5]]])
    >>> bool(through(back, _SQUARE)[0] < -1)
    True
    """
    m = measure(path, landmark)
    across = 0.6 * narrow_width(landmark)  # the planner's own margin: well across it
    return (
        soft_at_most(m.closest, 0.0, 0.1)
        + soft_at_least(m.start, 0.25, 0.25)
        + soft_at_least(m.end, 0.25, 0.25)
        + soft_at_least(crossing(path, landmark), across, max(0.25, 0.1 * across))
    )


@relation("by")
def by(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path passes within 1.5 m of the landmark somewhere (without stopping there).

    Examples
    --------
    >>> (by(_AWAY, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    return soft_at_most(m.closest, 1.5, 0.3) + soft_at_least(m.end, 1.0, 0.5)


@relation("along")
def along(path: np.ndarray, landmark: Region) -> np.ndarray:
    """Most of the path runs within 1.5 m of the landmark, over at least 3 m.

    Examples
    --------
    >>> strip = Region(np.array([[0.0, -0.5], [10, -0.5], [10, 0.5], [0, 0.5]]))
    >>> (along(_AWAY, strip) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    return soft_at_most(m.distance, 1.5, 0.3).mean(axis=1) + soft_at_least(m.length, 3.0, 1.0)


@relation("across", aliases=("over",))
def across(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path crosses the landmark: it enters it, and ends on the far side of the centre.

    Examples
    --------
    >>> (across(_BOTH, _SQUARE) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    start = path[:, 0] - landmark.centroid
    end = path[:, -1] - landmark.centroid
    opposite = -np.einsum("nd,nd->n", start, end) / np.maximum(
        np.linalg.norm(start, axis=-1) * np.linalg.norm(end, axis=-1), 1e-9
    )
    return soft_at_most(m.closest, 0.0, 0.1) + soft_at_least(opposite, 0.5, 0.2)


@relation("around")
def around(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path sweeps at least half a turn around the landmark's centre, staying outside.

    Examples
    --------
    >>> angle = np.linspace(0, 1.5 * np.pi, 12)
    >>> arc = np.stack([5 + 3 * np.cos(angle), 3 * np.sin(angle)], -1)[None]
    >>> line = np.stack([np.linspace(0, 10, 12), np.full(12, 3.0)], -1)[None]
    >>> (around(np.concatenate([arc, line]), _SQUARE) > -1).tolist()
    [True, False]
    """
    rel = path - landmark.centroid
    heading = np.unwrap(np.arctan2(rel[..., 1], rel[..., 0]), axis=1)
    sweep = np.abs(heading[:, -1] - heading[:, 0])
    outside = (~measure(path, landmark).inside).mean(axis=1)
    return soft_at_least(sweep, np.pi, 0.3) + np.log(0.05 + 0.95 * outside)


@relation("down", aliases=("up",))
def down(path: np.ndarray, landmark: Region) -> np.ndarray:
    """The path runs inside (or close to) the landmark, a hall, for at least 3 m.

    Examples
    --------
    >>> hall = Region(np.array([[0.0, -1], [10, -1], [10, 1], [0, 1]]))
    >>> (down(_AWAY, hall) > -1).tolist()
    [True, False]
    """
    m = measure(path, landmark)
    return soft_at_most(m.distance, 0.5, 0.25).mean(axis=1) + soft_at_least(m.length, 3.0, 0.5)
