"""Small polyline helpers shared by the skeleton tracer and the roadmap queries."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = [
    "arc_lengths",
    "cells_crossed",
    "densify",
    "polyline_between",
    "simplify_in_free_space",
]


def arc_lengths(points: np.ndarray) -> np.ndarray:
    """Cumulative length at each vertex of a (K, 2) polyline, starting at 0.

    Examples
    --------
    >>> arc_lengths(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]])).tolist()
    [0.0, 5.0, 6.0]
    """
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(steps)])


def densify(points: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Points along a polyline at most ``spacing`` apart, with their arc positions.

    Every vertex is kept; each segment is cut into equal parts.

    Examples
    --------
    >>> samples, positions = densify(np.array([[0.0, 0.0], [1.0, 0.0]]), 0.4)
    >>> samples[:, 0].round(3).tolist(), positions.round(3).tolist()
    ([0.0, 0.333, 0.667, 1.0], [0.0, 0.333, 0.667, 1.0])
    """
    points = np.asarray(points, dtype=np.float64)
    if len(points) < 2:
        return points.copy(), np.zeros(len(points))
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    parts = np.maximum(1, np.ceil(steps / spacing).astype(np.int64))
    # fractions 0, 1/p, ..., (p-1)/p for each segment, then the last vertex
    segment = np.repeat(np.arange(len(steps)), parts)
    offsets = np.arange(parts.sum()) - np.repeat(np.cumsum(parts) - parts, parts)
    fraction = offsets / parts[segment]
    starts = points[segment]
    samples = starts + fraction[:, None] * (points[segment + 1] - starts)
    positions = np.concatenate([[0.0], np.cumsum(steps)])[segment] + fraction * steps[segment]
    samples = np.vstack([samples, points[-1:]])
    positions = np.concatenate([positions, [steps.sum()]])
    return samples, positions


def polyline_between(points: np.ndarray, start: float, end: float) -> np.ndarray:
    """The part of a polyline between two arc positions; reversed when ``end < start``.

    Examples
    --------
    >>> line = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])
    >>> polyline_between(line, 1.0, 3.0).tolist()
    [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0]]
    >>> polyline_between(line, 3.0, 1.0).tolist()
    [[2.0, 1.0], [2.0, 0.0], [1.0, 0.0]]
    """
    if end < start:
        return polyline_between(points, end, start)[::-1]
    lengths = arc_lengths(points)
    start = float(np.clip(start, 0.0, lengths[-1]))
    end = float(np.clip(end, 0.0, lengths[-1]))
    inner = points[(lengths > start) & (lengths < end)]
    first = np.array([np.interp(start, lengths, points[:, k]) for k in (0, 1)])
    last = np.array([np.interp(end, lengths, points[:, k]) for k in (0, 1)])
    return np.vstack([first, inner, last])


def _deviations(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    direction = b - a
    norm2 = float(direction @ direction)
    if norm2 == 0.0:
        return np.linalg.norm(points - a, axis=1)
    t = np.clip((points - a) @ direction / norm2, 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * direction), axis=1)


def simplify_in_free_space(
    points: np.ndarray,
    tolerance: float,
    segment_is_free: Callable[[np.ndarray, np.ndarray], bool],
) -> np.ndarray:
    """Douglas–Peucker simplification that also splits any segment leaving free space.

    Examples
    --------
    >>> line = np.array([[0.0, 0.0], [1.0, 0.05], [2.0, 0.0], [3.0, 1.0]])
    >>> simplify_in_free_space(line, 0.1, lambda a, b: True).tolist()
    [[0.0, 0.0], [2.0, 0.0], [3.0, 1.0]]
    """
    points = np.asarray(points, dtype=np.float64)
    if len(points) <= 2:
        return points.copy()
    keep = np.zeros(len(points), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        first, last = stack.pop()
        if last <= first + 1:
            continue
        deviation = _deviations(points[first + 1 : last], points[first], points[last])
        split = first + 1 + int(np.argmax(deviation))
        if deviation.max() > tolerance or not segment_is_free(points[first], points[last]):
            keep[split] = True
            stack.extend([(first, split), (split, last)])
    return points[keep]


def cells_crossed(a: np.ndarray, b: np.ndarray, *, unique: bool = True) -> np.ndarray:
    """Every grid cell (row, col) a segment touches; a, b are (col, row) in cell units.

    Exact, not sampled: the cells of the pieces between grid-line crossings, the cells at the
    crossings themselves, and the cells on both sides of any grid line or corner a point of
    the segment lies on (so no sampler, however fine, finds a cell this misses). With
    ``unique=False`` cells may repeat (faster, for membership tests).

    Examples
    --------
    >>> cells_crossed(np.array([0.5, 0.5]), np.array([2.5, 0.5])).tolist()
    [[0, 0], [0, 1], [0, 2]]
    >>> sorted(map(tuple, cells_crossed(np.array([0.5, 0.5]), np.array([1.5, 1.5])).tolist()))
    [(0, 0), (0, 1), (1, 0), (1, 1)]
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    delta = b - a
    crossings = [np.array([0.0, 1.0])]
    for axis in (0, 1):
        if delta[axis] != 0.0:
            low, high = sorted((a[axis], b[axis]))
            lines = np.arange(np.floor(low) + 1.0, np.ceil(high))
            crossings.append((lines - a[axis]) / delta[axis])
    t = np.sort(np.clip(np.concatenate(crossings), 0.0, 1.0))
    t = np.concatenate([t, (t[:-1] + t[1:]) / 2.0])
    points = (a + t[:, None] * delta)[:, ::-1]  # (row, col)
    cells = np.floor(points).astype(np.int64)
    # on a grid line (or corner) the cells on the other side count too: rounding may go there
    on_line = np.abs(points - np.round(points)) < 1e-9
    extra = [cells]
    for shift in ([1, 0], [0, 1], [1, 1]):
        shift = np.array(shift, dtype=bool)
        chosen = np.all(on_line[:, shift], axis=1)
        extra.append(np.round(points[chosen]).astype(np.int64) - shift.astype(np.int64))
        extra[-1][:, ~shift] = cells[chosen][:, ~shift]
    cells = np.vstack(extra)
    return np.unique(cells, axis=0) if unique else cells
